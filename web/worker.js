// Web worker: computes chunks of iso-value maps with ortho3r-core (wasm).
// No drawing here; the typed reply goes back to the page.
import init, { map_chunk } from './ortho3r-web.js';

const ready = init();

self.onmessage = async (event) => {
  await ready;
  const job = event.data;
  try {
    self.postMessage(map_chunk(job));
  } catch (err) {
    self.postMessage({ gen: job.gen, start: job.start, values: { Err: String(err) } });
  }
};
