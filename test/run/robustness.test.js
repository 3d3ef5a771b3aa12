// How robust an elite's gait is (lib/run/robustness.js): disturbed replays,
// counted as the goal reached and, for a profile that judges walks, as
// staying up the whole time and still walking by the walk verdict.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { measureRobustness, disturbedReplay } from '../../lib/run/robustness.js';
import { walkVerdict } from '../../lib/gait/walk.js';
import { parseEliteDocument } from '../../lib/run/elite.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

const elite = (path) => JSON.parse(readFileSync(new URL(path, import.meta.url), 'utf8'));

describe('measureRobustness', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('asks of a locomotion elite whether each disturbed replay stayed up the whole time and still walks, by the walk verdict', () => {
    const doc = elite('../../docs/media/elites/human-fixed-seed1.json');
    const r = measureRobustness(doc, engine, { trials: 3, seed: 4 });
    expect(r.walk).toBeDefined();
    expect(Object.values(r.walk.gaits).reduce((a, b) => a + b, 0)).toBe(3);
    // the same trials, judged one by one
    const seconds = parseEliteDocument(doc).config.maxSteps / 60;
    let up = 0;
    for (let k = 0; k < 3; k++) {
      const { result } = disturbedReplay(doc, engine, { trial: k, seed: 4, recordEvery: 1 });
      if (walkVerdict(result.trajectory, { seconds, gravity: 10 }).survived >= seconds - 1 / 120) up += 1;
    }
    expect(r.walk.stayedUp).toBe(up);
    expect(r.walk.walking).toBeLessThanOrEqual(r.walk.stayedUp);
  });

  it('leaves the walk out for a profile that does not judge walks (it ends at the goal line)', () => {
    const r = measureRobustness(elite('../fixtures/elites/mudfish-natural.json'), engine, { trials: 2, seed: 1 });
    expect(r.walk).toBeUndefined();
    expect(r.trials).toBe(2);
  });
});
