#!/usr/bin/env bash
# ortho3r developer entry point: one script, three verbs.
#
#   scripts/ortho3r.sh serve   install what is missing, build the page, serve it
#   scripts/ortho3r.sh test    install what is missing, run every test
#   scripts/ortho3r.sh setup   only install what is missing
#   scripts/ortho3r.sh check   the quick static checks (fmt, structure, clippy, docs)
#
# Everything is idempotent and fast when already installed. Tools that would
# download binaries on their own (trunk's wasm-bindgen / wasm-opt, playwright's
# browsers) are pointed at what this script installs; wasm-opt is npm's
# binaryen 132 (tests/e2e/package.json; Debian's wasm-opt 108 breaks externref
# tables).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
export PATH="$HOME/.cargo/bin:$PATH"
TRUNK_VERSION="0.21.14"
WASM_PACK_VERSION="0.15.1"
log() { printf '\033[1m[ortho3r]\033[0m %s\n' "$*" >&2; }

wasm_bindgen_version() {
  # The CLI must match the library version pinned in Cargo.lock exactly.
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock
}

setup() {
  if ! rustup target list --installed 2>/dev/null | grep -q '^wasm32-unknown-unknown$'; then
    log "adding the wasm32-unknown-unknown target"
    rustup target add wasm32-unknown-unknown
  fi
  local wbg; wbg="$(wasm_bindgen_version)"
  if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wbg" ]; then
    log "installing wasm-bindgen-cli $wbg (once, ~8 min)"
    # no --locked: its lock file names a crate version the registry no longer serves
    CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
      cargo install --force wasm-bindgen-cli@"$wbg"
  fi
  if [ "$(trunk --version 2>/dev/null | awk '{print $2}')" != "$TRUNK_VERSION" ]; then
    log "installing trunk $TRUNK_VERSION (once, ~8 min)"
    CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
      cargo install --locked --force trunk@"$TRUNK_VERSION"
  fi
  if [ "$(wasm-pack --version 2>/dev/null | awk '{print $2}')" != "$WASM_PACK_VERSION" ]; then
    log "installing wasm-pack $WASM_PACK_VERSION (once, ~3 min)"
    CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
      cargo install --locked --force wasm-pack@"$WASM_PACK_VERSION"
  fi
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
    log "installing chromium and chromium-driver from Debian"
    local sudo=""; [ "$(id -u)" = 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq chromium chromium-driver >/dev/null
  fi
  if [ ! -d tests/e2e/node_modules/playwright-core ] || [ ! -x tests/e2e/node_modules/.bin/wasm-opt ] \
    || [ ! -f tests/e2e/node_modules/axe-core/axe.min.js ]; then
    log "installing playwright-core, binaryen and axe-core (npm; the browser is Debian's chromium)"
    (cd tests/e2e && npm ci --no-audit --no-fund --silent)
  fi
  # trunk finds wasm-opt (binaryen 132, pinned in Trunk.toml) on PATH
  export PATH="$ROOT/tests/e2e/node_modules/.bin:$PATH"
  # trunk builds offline: make sure every crate is in the local registry.
  cargo fetch --locked -q
  export TRUNK_TOOLS_WASM_BINDGEN="$wbg"
}

# The Python package: a virtual environment in target/py-venv with the
# package built from crates/py (maturin, the PEP 517 backend, from PyPI),
# pytest and matplotlib; rebuilt only when the Rust or Python sources change.
PY_VENV="$ROOT/target/py-venv"
setup_python() {
  if [ ! -x "$PY_VENV/bin/python" ]; then
    log "creating the Python virtual environment target/py-venv"
    python3 -m venv "$PY_VENV"
  fi
  local stamp; stamp="$(find crates/py/Cargo.toml crates/py/pyproject.toml crates/py/src \
    crates/py/python/ortho3r crates/core/Cargo.toml crates/core/src -type f | LC_ALL=C sort \
    | xargs cat | sha1sum | cut -c1-16)"
  if [ "$(cat "$PY_VENV/.ortho3r-stamp" 2>/dev/null)" != "$stamp" ]; then
    log "building and installing the Python package (pip install ./crates/py, ~1 min)"
    "$PY_VENV/bin/pip" install -q --disable-pip-version-check ./crates/py pytest matplotlib
    echo "$stamp" > "$PY_VENV/.ortho3r-stamp"
  fi
}

# The npm package: wasm-pack with the wasm-bindgen on PATH (no downloads).
build_npm() {
  log "building the npm package (wasm-pack, target/npm/ortho3r)"
  wasm-pack --quiet build crates/js --release --target web --mode no-install \
    --out-dir ../../target/npm/ortho3r --out-name ortho3r
}

build_page() {
  log "building the page (trunk, release)"
  trunk build --release
}

serve() {
  setup
  build_page
  local addr="${ORTHO3R_ADDR:-127.0.0.1}" port="${ORTHO3R_PORT:-8080}"
  log "serving at http://$addr:$port/#d3=2&d4=1.5&r2=1"
  exec trunk serve --release --address "$addr" --port "$port"
}

# The static checks: formatting, the structure rules (no import circle, a
# pure page model, small files), clippy natively and for wasm, the core's
# documentation without a warning.
static_checks() {
  log "cargo fmt --check; the structure rules (no import circle, a pure page model, small files)"
  cargo fmt --all -- --check
  python3 scripts/check_layers.py
  log "cargo clippy (workspace, all targets, native) and wasm; the core's docs"
  cargo clippy --workspace --all-targets --locked -q -- -D warnings
  cargo clippy -p ortho3r-core --features nalgebra,parallel --all-targets --locked -q -- -D warnings
  cargo clippy -p ortho3r-web --target wasm32-unknown-unknown --all-targets --locked -q -- -D warnings
  RUSTDOCFLAGS="-D warnings" cargo doc -p ortho3r-core --features nalgebra,parallel --no-deps --locked -q
}

run_tests() {
  setup
  local t0=$SECONDS
  static_checks
  log "native tests"
  cargo test --workspace --locked --release
  log "the core's nalgebra types"
  cargo test -p ortho3r-core --features nalgebra --locked --release --doc -q
  log "wasm-bindgen tests of ortho3r-web in headless Chromium"
  CHROMEDRIVER="$(command -v chromedriver)" \
    cargo test -p ortho3r-web --target wasm32-unknown-unknown --locked
  log "the Python package: rustfmt, clippy, pytest against the CLI"
  (cd crates/py && cargo fmt -- --check && cargo clippy -q -- -D warnings)
  cargo build --release --locked -p ortho3r-cli
  setup_python
  (cd crates/py && ORTHO3R_CLI="$ROOT/target/release/ortho3r" "$PY_VENV/bin/python" -m pytest -q tests)
  log "the npm package: node tests against the CLI"
  build_npm
  (cd tests/js && ORTHO3R_ROOT="$ROOT" node --test --test-reporter=spec)
  log "end-to-end browser test"
  cargo build --release --locked -p ortho3r-cli
  build_page
  (cd tests/e2e && ORTHO3R_ROOT="$ROOT" node --test --test-reporter=spec)
  log "all tests passed in $((SECONDS - t0)) s"
}

case "${1:-}" in
  setup) setup; setup_python ;;
  serve) serve ;;
  test) run_tests ;;
  check) static_checks ;;
  *) echo "usage: $0 {serve|test|setup|check}" >&2; exit 2 ;;
esac
