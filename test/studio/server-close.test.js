// Closing the studio (Ctrl-C in `skelevo studio`) while a replay simulates:
// the replay's thread is terminated, which is the studio going, not a bug.
// Nothing reaches onError (which the CLI prints as an internal error), and
// the client gets a one-line 503 or its connection closed.
import { it, expect } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { call, eliteOf, chainSkeleton } from './http.js';

it('reports no internal error when it is closed in the middle of a replay', async () => {
  const bugs = [];
  const studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-close-')), onError: (e, r) => bugs.push(`${r.method} ${r.url}: ${e.message}`) });
  const engine = await loadEngine('box2d-wasm');
  // 20 bones for 12,000 steps: seconds of simulation, so that the close comes in the middle of it
  const elite = eliteOf(chainSkeleton(20), { maxSteps: 12_000 }, engine);
  const reply = call(studio.port, '/api/replay', { method: 'POST', body: { elite } })
    .then((r) => ({ status: r.status, error: r.json().error }), (e) => ({ hungUp: e.code }));
  await expect.poll(() => studio.simulations.running, { timeout: 10_000 }).toBe(1);
  await studio.close();
  const r = await reply;
  expect(r).toEqual(expect.toBeOneOf([
    { status: 503, error: 'the studio is shutting down: this request was not finished' },
    { hungUp: 'ECONNRESET' },
    { hungUp: 'EPIPE' },
  ]));
  expect(bugs).toEqual([]);
});
