// The goal of declaring kinds once (issue 33): adding a controller kind is one
// new file and its line in the registry, nothing else hand-edited. In a copy
// of the package, a throwaway kind (every joint at one evolved speed, one gene)
// is added that way, `npm run build:validators` regenerates what is derived,
// and the kind then evolves, replays exactly, resumes to the same elite as an
// unbroken run, has its settings checked with one-line errors, and appears in
// the schemas, the registry listing, the docs' tables and the studio's form.
import { describe, it, expect, afterAll } from 'vitest';
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, writeFileSync, symlinkSync, realpathSync, rmSync, readdirSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const COPIED = ['lib', 'bin', 'adapters', 'schemas', 'scripts', 'studio', 'fixtures', 'docs', 'package.json'];
const dirs = [];
afterAll(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

const KIND = `// A throwaway kind: every joint driven at one evolved speed, times a setting.
import { numberIn, withSpec } from '../support/options.js';

export const constant = Object.freeze({
  name: 'constant',
  label: 'one constant speed',
  settingsKey: 'constant',
  description: 'every joint at the same evolved motor speed; no senses',
  defaults: Object.freeze({ scale: 1 }),
  rules: { scale: withSpec(numberIn(0, 10), { description: 'times the gene, rad/s' }) },
  genes: () => [Object.freeze({ name: 'speed', min: -3, max: 3, kind: 'real', unit: 'rad/s', description: 'every joint\\'s speed' })],
  create(model, settings, chromosome) {
    const n = model.joints.length;
    const speed = chromosome[0] * settings.scale;
    return {
      jointCount: n, lower: new Float64Array(n).fill(-1), upper: new Float64Array(n).fill(1), needs: {},
      drive(senses, out) { out.fill(speed); },
    };
  },
});
`;

/** Every file under dir, relative, with its bytes. */
function snapshot(dir) {
  const out = {};
  const walk = (d) => {
    for (const f of readdirSync(d)) {
      const p = join(d, f);
      if (f === 'node_modules') continue;
      if (statSync(p).isDirectory()) walk(p);
      else out[relative(dir, p)] = readFileSync(p, 'utf8');
    }
  };
  walk(dir);
  return out;
}

describe('a new controller kind: one file and its registry line', () => {
  it('evolves, replays, resumes and reaches the schemas, the listing, the docs and the form, with nothing else hand-edited', () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-new-kind-'));
    dirs.push(dir);
    for (const f of COPIED) cpSync(join(ROOT, f), join(dir, f), { recursive: true });
    symlinkSync(realpathSync(join(ROOT, 'node_modules')), join(dir, 'node_modules'), 'dir');
    const before = snapshot(dir);

    // the two hand edits: the kind's file, and its line (with its import) in the registry
    writeFileSync(join(dir, 'lib/controllers/constant.js'), KIND);
    const index = join(dir, 'lib/controllers/index.js');
    const text = readFileSync(index, 'utf8');
    const edited = text.replace("import { simbicon } from './simbicon/index.js';\n", "import { simbicon } from './simbicon/index.js';\nimport { constant } from './constant.js';\n")
      .replace("Object.freeze({ 'open-loop': openLoop, cpg, neural, simbicon })", "Object.freeze({ 'open-loop': openLoop, cpg, neural, simbicon, constant })");
    expect(edited.split('\n').length - text.split('\n').length).toBe(1);
    writeFileSync(index, edited);
    const node = (args, cwd = dir) => spawnSync(process.execPath, args, { cwd, encoding: 'utf8', env: { ...process.env, CI: 'true' } });
    const build = node(['scripts/build-validators.js']);
    expect(build.status, build.stderr).toBe(0);

    // what changed beyond the two edits is what the build generates
    const after = snapshot(dir);
    const changed = Object.keys(after).filter((f) => after[f] !== before[f]).sort();
    const generated = new Set(build.stdout.match(/^wrote (.+)$/gm).map((l) => l.slice('wrote '.length)));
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
    const skelevo = (args) => node([join(dir, 'bin/skelevo.js'), ...args]);
    const evolve = (out, generations, extra = []) => skelevo(['evolve', '--preset', 'mudfish', '--controller', 'constant', '--generations', String(generations),
      '--population', '6', '--steps', '120', '--workers', '1', '--quiet', ...extra, ...(out ? ['--out', out] : [])]);
    const first = evolve('part', 2);
    expect(first.status, first.stderr).toBe(0);
    const replay = skelevo(['replay', 'part/elite.json']);
    expect(replay.status, replay.stderr).toBe(0);
    expect(replay.stdout).toMatch(/fitness matches the recording exactly/);
    const resumed = skelevo(['evolve', '--resume', 'part', '--generations', '4', '--workers', '1', '--quiet']);
    expect(resumed.status, resumed.stderr).toBe(0);
    const whole = evolve('whole', 4);
    expect(whole.status, whole.stderr).toBe(0);
    const elite = (d) => JSON.parse(readFileSync(join(dir, d, 'elite.json'), 'utf8'));
    expect(elite('part').config).toMatchObject({ controller: 'constant', constant: { scale: 1 } });
    expect(elite('part').chromosome).toHaveLength(1);
    expect([elite('part').chromosome, elite('part').fitness]).toEqual([elite('whole').chromosome, elite('whole').fitness]);

    // its settings are checked by its spec in the schema (a file's) and its rule (resolveConfig), with one line naming the setting
    writeFileSync(join(dir, 'bad.json'), JSON.stringify({ controller: 'constant', constant: { scale: 11 } }));
    const bad = skelevo(['evolve', '--preset', 'mudfish', '--config', 'bad.json', '--generations', '1', '--out', 'bad']);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toBe('skelevo: bad.json: constant.scale: expected a number <= 10, found number 11\n');
  });
});
