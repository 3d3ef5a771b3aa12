// The goal of declaring kinds once (issue 33): adding a controller kind is one
// new file and its line in the registry, nothing else hand-edited. In a copy
// of the package, a throwaway kind (every joint at one evolved speed, one gene,
// in the creature's own time: it reads the body the run hands it) is added
// that way, `npm run build:validators` regenerates what is derived, and the
// kind then evolves, replays exactly, resumes to the same elite as an unbroken
// run, has its settings checked with one-line errors, and appears in the
// schemas, the registry listing, the docs' tables and the studio's form.
import { describe, it, expect, afterAll } from 'vitest';
import { writeFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { copyWithKind, evolveReplayResume } from '../support/package-copy.js';

const dirs = [];
afterAll(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

const KIND = `// A throwaway kind: every joint driven at one evolved speed, times a setting, per natural time.
import { numberIn, withSpec } from '../support/options.js';

export const constant = Object.freeze({
  name: 'constant',
  label: 'one constant speed',
  settingsKey: 'constant',
  description: 'every joint at the same evolved motor speed; no senses',
  defaults: Object.freeze({ scale: 1 }),
  rules: { scale: withSpec(numberIn(0, 10), { description: 'times the gene, rad/s' }) },
  genes: () => [Object.freeze({ name: 'speed', min: -3, max: 3, kind: 'real', unit: 'rad/s', description: 'every joint\\'s speed' })],
  create(model, settings, chromosome, body) {
    const n = model.joints.length;
    const speed = (chromosome[0] * settings.scale) / body.naturalTime;
    return {
      jointCount: n, lower: new Float64Array(n).fill(-1), upper: new Float64Array(n).fill(1), needs: {},
      drive(senses, out) { out.fill(speed); },
    };
  },
});
`;

describe('a new controller kind: one file and its registry line', () => {
  it('evolves, replays, resumes and reaches the schemas, the listing, the docs and the form, with nothing else hand-edited', () => {
    const copy = copyWithKind({
      file: 'lib/controllers/constant.js', text: KIND, registry: 'lib/controllers/index.js',
      edits: [["import { simbicon } from './simbicon/index.js';\n", "import { simbicon } from './simbicon/index.js';\nimport { constant } from './constant.js';\n"],
        ['  simbicon,\n});', '  simbicon,\n  constant,\n});']],
    });
    dirs.push(copy.dir);
    const { dir, build, changed, generated, after, node, skelevo } = copy;
    expect(copy.added).toBe(2); // its import and its line in the registry
    expect(build.status, build.stderr).toBe(0);

    // what changed beyond the two edits is what the build generates
    expect(changed.filter((f) => !generated.has(f))).toEqual(['lib/controllers/constant.js', 'lib/controllers/index.js']);
    expect(changed).toEqual(expect.arrayContaining(['schemas/config.schema.json', 'schemas/elite.schema.json', 'lib/generated/validators.js', 'docs/controllers.md']));
    const config = JSON.parse(after['schemas/config.schema.json']);
    expect(config.properties.controller.enum).toContain('constant');
    expect(config.properties.constant.properties.scale).toMatchObject({ type: 'number', minimum: 0, maximum: 10, default: 1 });
    expect(JSON.parse(after['schemas/elite.schema.json']).properties.controller.properties.kind.enum).toContain('constant');
    expect(after['docs/controllers.md']).toMatch(/<!-- generated: controller-settings-constant -->\n\| setting \(`config.constant`\)[^]*\| `scale` \| 1 \| a number in \[0, 10\] \| times the gene, rad\/s \|/);

    // the registry listing a form reads, and the studio's form itself
    const listed = node(['--input-type=module', '-e', `
      const { registryDescriptors, resolveConfig } = await import('./lib/core-internals.js');
      let refused;
      try { resolveConfig({ controller: 'constant', constant: { scale: 11 } }); } catch (e) { refused = \`\${e.path}: \${e.message}\`; }
      const { RUN_FIELDS } = await import('./studio/run-options.js');
      const kind = registryDescriptors().controllers.find((c) => c.name === 'constant');
      const field = RUN_FIELDS.find((f) => f.key === 'controller');
      console.log(JSON.stringify({ kind, choices: field.choices.map((c) => c.value), refused }));`]);
    expect(listed.status, listed.stderr).toBe(0);
    const { kind, choices, refused } = JSON.parse(listed.stdout);
    expect(refused).toBe('constant.scale: expected a number in [0, 10], found 11');
    expect(kind).toMatchObject({ label: 'one constant speed', settingsKey: 'constant', settings: { scale: { default: 1 } } });
    expect(choices).toContain('constant');

    // evolve, replay exactly, resume to the same elite as a run that never stopped
    const run = evolveReplayResume(copy, ['--controller', 'constant']);
    expect(run.step, run.result?.stderr).toBe('done');
    expect(run.part.config).toMatchObject({ controller: 'constant', constant: { scale: 1 } });
    expect(run.part.chromosome).toHaveLength(1);
    expect([run.part.chromosome, run.part.fitness]).toEqual([run.whole.chromosome, run.whole.fitness]);

    // its settings are checked by its spec in the schema (a file's) and its rule (resolveConfig), with one line naming the setting
    writeFileSync(join(dir, 'bad.json'), JSON.stringify({ controller: 'constant', constant: { scale: 11 } }));
    const bad = skelevo(['evolve', '--preset', 'mudfish', '--config', 'bad.json', '--generations', '1', '--out', 'bad']);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toBe('skelevo: bad.json: constant.scale: expected a number <= 10, found number 11\n');
  });
});
