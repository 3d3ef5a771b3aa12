// What a file's format version says about how its run was scored
// (lib/run/versions.js): the "locomotion" of a file written before the feet
// were measured is the profile it then was, locomotion-v1, so that it replays
// and resumes to the bit; today's files and a user's settings mean today's.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { recordedConfig, FEET_FORMAT } from '../../lib/run/versions.js';
import { parseEliteDocument, ELITE_FORMAT_VERSION } from '../../lib/run/elite.js';
import { replayElite } from '../../lib/run/replay.js';
import { parseConfigDocument } from '../../lib/node/documents/config-file.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

const legacy = JSON.parse(readFileSync(new URL('../../docs/media/elites/human-fixed-seed1.json', import.meta.url), 'utf8'));

describe('recordedConfig', () => {
  it('reads an older file\'s "locomotion" as locomotion-v1, and leaves everything else as it is', () => {
    expect(recordedConfig({ fitness: 'locomotion', seed: 3 }, 'elite', 3)).toEqual({ fitness: 'locomotion-v1', seed: 3 });
    expect(recordedConfig({ fitness: 'locomotion' }, 'elite', FEET_FORMAT.elite)).toEqual({ fitness: 'locomotion' });
    expect(recordedConfig({ fitness: 'locomotion' }, 'config', 2)).toEqual({ fitness: 'locomotion-v1' });
    expect(recordedConfig({ fitness: 'locomotion' }, 'checkpoint', 3)).toEqual({ fitness: 'locomotion-v1' });
    expect(recordedConfig({ fitness: 'natural' }, 'elite', 1)).toEqual({ fitness: 'natural' });
    // no version: a settings file a user wrote, which means today's profiles
    expect(recordedConfig({ fitness: 'locomotion' }, 'config', undefined)).toEqual({ fitness: 'locomotion' });
  });

  it('is what the elite, config and checkpoint readers apply', () => {
    expect(ELITE_FORMAT_VERSION).toBe(FEET_FORMAT.elite);
    expect(legacy.version).toBeLessThan(FEET_FORMAT.elite);
    expect(parseEliteDocument(legacy).config.fitness).toBe('locomotion-v1');
    expect(parseEliteDocument({ ...legacy, version: FEET_FORMAT.elite, fitness: { ...legacy.fitness, effort: 0, head: 0 } }).config.fitness).toBe('locomotion');
    expect(parseConfigDocument({ version: 2, config: legacy.config }).fitness).toBe('locomotion-v1');
    expect(parseConfigDocument({ version: 3, config: legacy.config }).fitness).toBe('locomotion');
    expect(parseConfigDocument(legacy.config).fitness).toBe('locomotion');
  });
});

describe('an elite written before the feet were measured', () => {
  let engine;
  beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

  it('replays to the bit under the profile it was scored with', () => {
    const r = replayElite(legacy, engine);
    expect(r.matches).toBe(true);
    expect(r.result.fitness.total).toBe(legacy.fitness.total);
  });
});
