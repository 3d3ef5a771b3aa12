// Determinism, end to end. The same seed and config give byte-identical
// elite.json and generations.jsonl (timings aside) whatever the number of
// worker threads; and one fixed run is pinned to committed values, in the
// spirit of Box2D v3's test_determinism.c, so that a change of code, engine
// build or Node version that alters results is caught. (The golden run
// predates the gait metrics and the generations' spread: its generations hash
// covers the report's own fields, which must not change; the elite's gait is
// checked elsewhere, and the spread is compared across worker counts here.)
//
// When a change is meant to alter results, regenerate the golden file with
//   UPDATE_GOLDEN=1 npx vitest run test/determinism.test.js
// and say why in the commit message.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runEvolution } from '../lib/node/runs/run.js';
import { prepareRun } from '../lib/node/runs/prepare.js';
import { loadPreset } from '../lib/node/runs/presets.js';
import { loadEngine } from '../lib/node/engines/engine-loader.js';
import { replayElite } from '../lib/run/replay.js';
import { trajectoryHash } from '../lib/simulation/trajectory.js';

const GOLDEN = fileURLToPath(new URL('./golden/determinism.json', import.meta.url));
const RUN = { preset: 'spider', config: { seed: 3, generations: 15 } }; // its elite improves up to generation 13

async function runWith(workers) {
  const outDir = mkdtempSync(join(tmpdir(), `skelevo-det-${workers}-`));
  const engine = await loadEngine('box2d-wasm');
  await runEvolution({ run: await prepareRun({ model: loadPreset(RUN.preset), engine, config: RUN.config, outDir }), workers });
  const elite = readFileSync(join(outDir, 'elite.json'), 'utf8');
  const generations = readFileSync(join(outDir, 'generations.jsonl'), 'utf8').trim().split('\n')
    .map((line) => { const { seconds, gait, ...rest } = JSON.parse(line); return JSON.stringify(rest); }).join('\n');
  const replay = replayElite(JSON.parse(elite), engine, { recordEvery: 1 });
  return { elite, generations, replay };
}

const sha = (s) => createHash('sha256').update(s).digest('hex');

describe('determinism', () => {
  const runs = {};

  it.each([1, 2, 3, 8])('gives the same elite.json and generations.jsonl, byte for byte, on %i worker(s)', async (workers) => {
    runs[workers] = await runWith(workers);
    if (workers === 1) return;
    expect(runs[workers].elite).toBe(runs[1].elite);
    expect(runs[workers].generations).toBe(runs[1].generations);
    expect(runs[workers].generations).toContain('"spread":{"score":[');
  });

  it('matches the committed golden run: elite, fitness and the hash of its replayed trajectory', async () => {
    const { elite, generations, replay } = runs[1] ?? await runWith(1);
    const doc = JSON.parse(elite);
    const actual = {
      preset: RUN.preset,
      config: RUN.config,
      engine: doc.engine,
      eliteGeneration: doc.generation,
      fitness: doc.fitness,
      chromosomeSha256: sha(JSON.stringify(doc.chromosome)),
      generationsSha256: sha(generations.split('\n').map((line) => { const { spread, ...rest } = JSON.parse(line); return JSON.stringify(rest); }).join('\n')),
      trajectory: { frames: replay.result.trajectory.frameCount, hash: trajectoryHash(replay.result.trajectory) },
    };
    expect(replay.matches).toBe(true);
    if (process.env.UPDATE_GOLDEN) writeFileSync(GOLDEN, `${JSON.stringify(actual, null, 2)}\n`);
    const golden = JSON.parse(readFileSync(GOLDEN, 'utf8'));
    expect(actual).toEqual(golden);
  });
});
