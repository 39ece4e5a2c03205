// Web worker: computes chunks of iso-value maps and of design searches with
// ortho3r-core (wasm). No drawing here; the typed reply goes back to the page.
// A map job and its reply are JSON strings (one crossing of the wasm
// boundary each); a design job is a plain object.
import init, { map_chunk, design_chunk, warm_up } from './ortho3r-web.js';

// the engine warmed up before the first job (see `warm_up`)
const ready = init().then(() => warm_up(30));

self.onmessage = async (event) => {
  await ready;
  const job = event.data;
  const map = typeof job === 'string';
  try {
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
