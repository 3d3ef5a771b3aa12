// The goal of declaring kinds once (issue 33), for a fitness profile: a
// throwaway profile is added as one file and its line in the registry, and
// it then evolves, replays exactly, resumes to the same elite as an unbroken
// run, and appears in the schemas, the registry listing and the studio's
// form, with nothing else hand-edited.
import { describe, it, expect, afterAll } from 'vitest';
import { rmSync } from 'node:fs';
import { copyWithKind, evolveReplayResume } from '../support/package-copy.js';

const dirs = [];
afterAll(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

const KIND = `// A throwaway profile: progress alone, from the term library.
import { composeProfile } from './compose.js';

export const farthestProfile = composeProfile({
  name: 'farthest', label: 'the farthest head', description: 'how far the head gets, nothing else',
  weights: { progress: 1000 },
});
`;

describe('a new fitness profile: one file and its registry line', () => {
  it('evolves, replays, resumes and reaches the schemas, the listing and the form, with nothing else hand-edited', () => {
    const copy = copyWithKind({
      file: 'lib/fitness/farthest.js', text: KIND, registry: 'lib/fitness/index.js',
      edits: [["import { TERMS } from './terms.js';\n", "import { TERMS } from './terms.js';\nimport { farthestProfile } from './farthest.js';\n"],
        ['  locomotion: locomotionProfile,\n});', '  locomotion: locomotionProfile,\n  farthest: farthestProfile,\n});']],
    });
    dirs.push(copy.dir);
    expect(copy.added).toBe(2); // its import and its line in the registry
    expect(copy.build.status, copy.build.stderr).toBe(0);
    expect(copy.changed.filter((f) => !copy.generated.has(f))).toEqual(['lib/fitness/farthest.js', 'lib/fitness/index.js']);

    const listed = copy.node(['--input-type=module', '-e', `
      const { registryDescriptors } = await import('./lib/core-internals.js');
      const { RUN_FIELDS } = await import('./studio/run-options.js');
      const kind = registryDescriptors().fitness.find((c) => c.name === 'farthest');
      console.log(JSON.stringify({ kind, choices: RUN_FIELDS.find((f) => f.key === 'fitness').choices.map((c) => c.value) }));`]);
    expect(listed.status, listed.stderr).toBe(0);
    const { kind, choices } = JSON.parse(listed.stdout);
    expect(kind).toMatchObject({ label: 'the farthest head', description: 'how far the head gets, nothing else' });
    expect(choices).toContain('farthest');
    const schemas = ['config', 'elite', 'checkpoint'].map((s) => copy.after[`schemas/${s}.schema.json`]);
    expect(schemas.filter((s) => s.includes('"farthest"')).length).toBeGreaterThan(0);

    const run = evolveReplayResume(copy, ['--fitness', 'farthest']);
    expect(run.step, run.result?.stderr).toBe('done');
    expect(run.part.config.fitness).toBe('farthest');
    expect(Object.keys(run.part.fitness).sort()).toEqual(['progress', 'total']);
    expect([run.part.chromosome, run.part.fitness]).toEqual([run.whole.chromosome, run.whole.fitness]);
  });
});
