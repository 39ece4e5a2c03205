// Web worker: computes chunks of iso-value maps and of design searches with
// ortho3r-core (wasm). No drawing here. A map job and its reply are JSON
// strings (one crossing of the wasm boundary each); a design job and its
// reply are plain objects. Every job is answered, with an error if need be.
import init, { map_chunk, design_chunk, warm_up } from './ortho3r-web.js';

const ready = init();

// the engine warmed up while the page is idle (see `warm_up`): one round
// at a time, so that a job never waits for more than a round, and no more
// once the first job came (it warms the engine itself); a failed warm-up
// is only a slower first job
const WARM_ROUNDS = 30;
let jobs = 0;
ready.then(() => {
  let k = 0;
  const round = () => {
    if (jobs > 0 || k >= WARM_ROUNDS) return;
    try { warm_up(k++, WARM_ROUNDS); } catch (err) { console.warn(`ortho3r worker warm-up: ${err}`); return; }
    setTimeout(round, 0);
  };
  setTimeout(round, 0);
}, () => { /* init failed: every job answers with the error */ });

self.onmessage = async (event) => {
  jobs += 1;
  const job = event.data;
  const map = typeof job === 'string';
  try {
    await ready;
    self.postMessage(map ? map_chunk(job) : design_chunk(job));
  } catch (err) {
    if (map) {
      let j = {};
      try { j = JSON.parse(job); } catch { /* not JSON: no generation to answer */ }
      self.postMessage(JSON.stringify({ gen: j.gen ?? 0, start: j.start ?? 0, values: { Err: String(err) } }));
    } else {
      self.postMessage({ gen: job.gen, start: job.start, evals: { Err: String(err) } });
    }
  }
};
