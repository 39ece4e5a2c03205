// Web worker: computes chunks of iso-value maps and of design searches with
// ortho3r-core (wasm). No drawing here. A job and its answer are JSON
// strings (see crates/web/src/wire.rs): one crossing of the wasm boundary
// each. Every job is answered, with a failure if need be.
import init, { work, warm_up } from './ortho3r-web.js';

const ready = init();

// the engine warmed up while the page is idle (see `warm_up`): one round
// at a time, so that a job never waits for more than a round, and no more
// once the first job came (it warms the engine itself); a failed warm-up
// is only a slower first job. "warm" tells the page it is over.
const WARM_ROUNDS = 30;
let jobs = 0;
ready.then(() => {
  let k = 0;
  const round = () => {
    if (jobs > 0 || k >= WARM_ROUNDS) { self.postMessage('warm'); return; }
    try { warm_up(k++, WARM_ROUNDS); } catch (err) {
      console.warn(`ortho3r worker warm-up: ${err}`); self.postMessage('warm'); return;
    }
    setTimeout(round, 0);
  };
  setTimeout(round, 0);
}, () => { self.postMessage('warm'); /* init failed: every job answers with the failure */ });

self.onmessage = async (event) => {
  jobs += 1;
  try {
    await ready;
    self.postMessage(work(event.data));
  } catch (err) {
    self.postMessage(JSON.stringify({ Failed: String(err) }));
  }
};
