#!/usr/bin/env python3
"""The workspace's structure rules: no import circle (among the modules of each crate, among
its top-level folders, among the crates); the page's model never touches the browser; in
crates/web no source file over 400 lines and no function over 80 (tests aside).

A module's imports are the `crate::a::b` / `super::…` paths in its code (comments, doc
comments and `#[cfg(test)]` items left out: tests may look across layers), resolved to the
longest module path that exists. A module depends on its own submodules freely (a folder's
`mod.rs` declares them); any other cycle is reported. Crate dependencies come from the
`[dependencies]` of each Cargo.toml. Exit status 1 when a cycle is found.

    python3 scripts/check_layers.py            # every crate of the workspace
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CRATES = sorted(p.parent for p in (ROOT / "crates").glob("*/Cargo.toml"))


def strip(src: str) -> str:
    """The source without comments, string literals and `#[cfg(test)]` items."""
    src = re.sub(r"/\*.*?\*/", "", src, flags=re.S)
    src = re.sub(r"//[^\n]*", "", src)
    src = re.sub(r'"(?:\\.|[^"\\])*"', '""', src)
    out, i = [], 0
    while True:
        j = src.find("#[cfg(test)]", i)
        if j < 0:
            out.append(src[i:])
            break
        out.append(src[i:j])
        # skip the next item: up to its `;` or its balanced `{…}`
        k = j + len("#[cfg(test)]")
        depth = 0
        while k < len(src):
            c = src[k]
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    k += 1
                    break
            elif c == ";" and depth == 0:
                k += 1
                break
            k += 1
        i = k
    return "".join(out)


def modules(src_dir: pathlib.Path):
    """module path (tuple) -> file, for every .rs under src/."""
    mods = {}
    for f in src_dir.rglob("*.rs"):
        rel = f.relative_to(src_dir).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] in ("lib", "main", "mod"):
            parts = parts[:-1]
        if parts and parts[0] == "bin":
            continue
        mods[tuple(parts)] = f
    return mods


def crate_cycles(crate: pathlib.Path):
    """Cycles among the modules of a crate, then among its top-level rooms
    (a folder and its submodules count as one)."""
    src = crate / "src"
    if not src.is_dir():
        return []
    mods = modules(src)
    graph = {m: set() for m in mods}
    for m, f in mods.items():
        code = strip(f.read_text())
        for kind, path in re.findall(r"\b(crate|super)((?:::\w+)+)", code):
            parts = path.strip(":").split("::")
            # `super` is the parent module, for a folder's mod.rs as for a file
            base = () if kind == "crate" else m[:-1]
            full = base + tuple(parts)
            # the longest prefix that is a module
            target = None
            for n in range(len(full), 0, -1):
                if full[:n] in mods:
                    target = full[:n]
                    break
            if target is None or target == m:
                continue
            # a module and its own submodules, or its parents' declarations, are one room
            if target[: len(m)] == m or m[: len(target)] == target:
                continue
            graph[m].add(target)
        # `use` lists: `use crate::{a, b::c}`
        for kind, body in re.findall(r"\buse\s+(crate|super)::\{([^;]*)\}", code):
            base = () if kind == "crate" else m[:-1]
            for name in re.findall(r"(?:^|[,{]\s*)(\w+)", body):
                t = base + (name,)
                if t in mods and t != m and t[: len(m)] != m and m[: len(t)] != t:
                    graph[m].add(t)
    rooms = {}
    for m, targets in graph.items():
        for t in targets:
            if m and t and m[0] != t[0]:
                rooms.setdefault((m[0],), set()).add((t[0],))
    return find_cycles(graph) + [["room " + r[0] for r in c] for c in find_cycles(rooms)]


def find_cycles(graph):
    """Every elementary cycle, reported once by its smallest rotation (Tarjan SCCs)."""
    index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                sccs.append(comp)

    sys.setrecursionlimit(10000)
    for v in list(graph):
        if v not in index:
            visit(v)
    return sccs


def crate_graph():
    graph = {}
    for c in CRATES:
        toml = (c / "Cargo.toml").read_text()
        name = re.search(r'^name\s*=\s*"([^"]+)"', toml, re.M).group(1)
        deps = set()
        section = None
        for line in toml.splitlines():
            s = re.match(r"^\[(.*)\]", line)
            if s:
                section = s.group(1)
                continue
            if section in ("dependencies", "build-dependencies"):
                d = re.match(r"^(ortho3r[\w-]*)", line)
                if d:
                    deps.add(d.group(1))
        graph[name] = deps
    return graph


WEB = ROOT / "crates" / "web" / "src"
MAX_FILE, MAX_FN = 400, 80


def without_tests(src: str) -> str:
    """The source up to its `#[cfg(test)]` module (tests aside)."""
    i = src.find("#[cfg(test)]\nmod tests")
    return src if i < 0 else src[:i]


def long_functions(src: str):
    """(name, first line, length) of every fn longer than MAX_FN lines."""
    lines = src.split("\n")
    out = []
    for i, l in enumerate(lines):
        m = re.match(r"^\s*(?:pub(?:\([^)]*\))?\s+)?fn\s+(\w+)", l)
        if not m:
            continue
        indent = len(l) - len(l.lstrip())
        depth, started = 0, False
        for j in range(i, len(lines)):
            t = re.sub(r'"(?:\\.|[^"\\])*"', '""', lines[j].split("//")[0])
            depth += t.count("{") - t.count("}")
            started |= "{" in t
            if started and depth <= 0:
                if j - i + 1 > MAX_FN:
                    out.append((m.group(1), i + 1, j - i + 1))
                break
            if not started and t.rstrip().endswith(";"):
                break
        del indent
    return out


def web_rules():
    bad = []
    for f in sorted(WEB.rglob("*.rs")):
        rel = f.relative_to(ROOT)
        if f.name == "tests.rs":
            continue
        src = without_tests(f.read_text())
        n = src.count("\n")
        if n > MAX_FILE:
            bad.append(f"{rel}: {n} lines (at most {MAX_FILE}, tests aside)")
        for name, line, length in long_functions(src):
            bad.append(f"{rel}:{line}: fn {name} is {length} lines (at most {MAX_FN})")
        if "model" in f.relative_to(WEB).parts[:1]:
            code = strip(src)
            for word in ("web_sys", "js_sys", "wasm_bindgen", "gloo_", "crate::browser"):
                if word in code:
                    bad.append(f"{rel}: the model mentions {word}")
    return bad


def main():
    bad = 0
    for line in web_rules():
        bad += 1
        print(line)
    for c in CRATES:
        for comp in crate_cycles(c):
            bad += 1
            names = ", ".join(m if isinstance(m, str) else "::".join(m) or "crate" for m in sorted(comp, key=str))
            print(f"{c.name}: modules import each other in a circle: {names}")
    for comp in find_cycles(crate_graph()):
        bad += 1
        print(f"crates import each other in a circle: {', '.join(sorted(comp))}")
    if bad:
        sys.exit(1)
    print(f"no import circle among the modules of {len(CRATES)} crates, nor among the crates; "
          f"crates/web: a pure model, files <= {MAX_FILE} lines, functions <= {MAX_FN}")


if __name__ == "__main__":
    main()
