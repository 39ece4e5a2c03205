// Web worker: computes chunks of iso-value maps and of design searches with
// ortho3r-core (wasm). No drawing here. A map job and its reply are JSON
// strings (one crossing of the wasm boundary each); a design job and its
// reply are plain objects. Every job is answered, with an error if need be.
import init, { map_chunk, design_chunk, warm_up } from './ortho3r-web.js';

// the engine warmed up before the first job (see `warm_up`); a failed
// warm-up is only a slower first job
const ready = init().then(() => {
  try { warm_up(30); } catch (err) { console.warn(`ortho3r worker warm-up: ${err}`); }
});

self.onmessage = async (event) => {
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
