// Web worker: computes chunks of iso-value maps and of design searches with
// ortho3r-core (wasm). No drawing here; the typed reply goes back to the page.
import init, { map_chunk, design_chunk } from './ortho3r-web.js';

const ready = init();

self.onmessage = async (event) => {
  await ready;
  const job = event.data;
  const design = job.query !== undefined;
  try {
    self.postMessage(design ? design_chunk(job) : map_chunk(job));
  } catch (err) {
    self.postMessage(design
      ? { gen: job.gen, start: job.start, evals: { Err: String(err) } }
      : { gen: job.gen, start: job.start, values: { Err: String(err) } });
  }
};
