// Web worker: computes chunks of iso-value maps with ortho3r-core (wasm).
// No drawing here (plotters needs `window`); values go back to the page.
import init, { map_chunk } from './ortho3r-web.js';

const ready = init();

self.onmessage = async (event) => {
  await ready;
  const job = event.data;
  try {
    const values = map_chunk(job);
    self.postMessage({ gen: job.gen, start: job.start, values }, [values.buffer]);
  } catch (err) {
    self.postMessage({ gen: job.gen, start: job.start, error: String(err) });
  }
};
