// @ts-check
// The replay panel's physics off the page's thread: a module worker that
// replays one elite document on the page's own box2d-wasm build and core
// (the population view's, population-worker.js), and answers what the server
// would (lib/run/replay-reply.js), so that the panel reads one reply whoever
// replayed it. A document the library refuses is said as the library says it
// (`invalid`); an engine that cannot load or traps is `engine`, and the page
// asks the server instead.
import { parseStudioElite, replayReply, SkelevoError } from '../lib/core-internals.js';
import { createEngine } from '../adapters/box2d-wasm-browser.js';
import { box2dBase } from './box2d-base.js';

let engine = null;

self.onmessage = async ({ data }) => {
  const { job, elite, echo } = data;
  try {
    parseStudioElite(elite);
  } catch (err) {
    if (!(err instanceof SkelevoError)) throw err;
    self.postMessage({ job, error: String(err), path: err.path, kind: 'invalid' });
    return;
  }
  try {
    engine ??= await createEngine({ base: box2dBase() });
    self.postMessage({ job, reply: replayReply(elite, engine, { echo }) });
  } catch (err) {
    engine = null; // a trapped engine's memory may be half-made: the next replay loads a fresh one
    self.postMessage({ job, error: err instanceof Error ? err.message : String(err), kind: err instanceof SkelevoError ? 'invalid' : 'engine' });
  }
};
