// `skelevo validate` knows every file a run and its exports write: beside the
// skeleton, elite, config and checkpoint (test/node/documents/invalid-files.test.js),
// an export's animation.json and a MAP-Elites run's archive.json, each checked
// by the code that reads it, each fault one line naming the file and field.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync, cpSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateFile } from '../../../lib/node/documents/validate.js';
import { runEvolution } from '../../../lib/node/runs/run.js';
import { prepareRun } from '../../../lib/node/runs/prepare.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';
import { loadEngine } from '../../../lib/node/engines/engine-loader.js';
import { prepareReplay } from '../../../lib/node/render/render.js';
import { keyframeAnimation } from '../../../lib/animation/keyframes.js';
import { writeAnimationFiles } from '../../../lib/node/render/animation-files.js';
import { runSkelevo as skelevo } from '../../support/cli.js';

const dir = mkdtempSync(join(tmpdir(), 'skelevo-validate-'));
const write = (name, doc) => { const f = join(dir, name); writeFileSync(f, JSON.stringify(doc)); return f; };
/** The one line validate's error gives. */
const errorOf = (file) => { try { validateFile(file); } catch (e) { return String(e); } return null; };

describe('validate: animation.json and archive.json', () => {
  let animation;
  let archive;
  beforeAll(async () => {
    const run = await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine: 'box2d-wasm', outDir: join(dir, 'run'), config: { optimizer: 'map-elites', evaluations: 40, seed: 1 } }), workers: 1 });
    archive = JSON.parse(readFileSync(join(run.outDir, 'archive.json'), 'utf8'));
    const replay = prepareReplay(JSON.parse(readFileSync(run.files.elite, 'utf8')), await loadEngine('box2d-wasm'));
    animation = JSON.parse(JSON.stringify(keyframeAnimation(replay)));
  });

  it('says what a valid animation.json holds', () => {
    const file = write('animation.json', animation);
    expect(validateFile(file)).toEqual({
      kind: 'animation',
      summary: `valid animation of "mudfish" (${animation.bones.length} bones, ${animation.frames} frames, ${animation.duration.toFixed(2)} s)`,
    });
  });

  it("names the file and the field of a broken animation.json, as its schema's", () => {
    const bones = animation.bones.map((b, i) => (i === 1 ? { ...b, kind: 'triangle' } : b));
    expect(errorOf(write('bad-kind.json', { ...animation, bones }))).toBe(`${dir}/bad-kind.json: bones[1].kind: expected one of "box", "circle", found string "triangle"`);
    // it used to say "format: unknown field", as of a skeleton
    expect(errorOf(write('bad-format.json', { ...animation, format: 'skelevo-animaton' })))
      .toBe(`${dir}/bad-format.json: format: expected "skelevo-animation", found string "skelevo-animaton"`);
    const { timeStep, ...noStep } = animation;
    expect(errorOf(write('no-step.json', noStep))).toBe(`${dir}/no-step.json: timeStep: required field is missing`);
  });

  it('says what a valid archive.json holds', () => {
    const file = write('archive.json', archive);
    expect(validateFile(file)).toEqual({
      kind: 'archive',
      summary: `valid archive of "mudfish" (${archive.cells.length} ${archive.cells.length === 1 ? 'cell' : 'cells'} filled, coverage ${Math.round(archive.coverage * 100)}%)`,
    });
  });

  it("names the cell and field of a broken archive.json, each cell's elite checked as an elite file is", () => {
    expect(archive.cells.length).toBeGreaterThan(1);
    const cells = structuredClone(archive.cells);
    cells[1].elite.chromosome = cells[1].elite.chromosome.slice(1);
    expect(errorOf(write('short.json', { ...archive, cells }))).toBe(`${dir}/short.json: cells[1].elite.chromosome: expected 21 genes (7 for each of 3 joints), found 20`);
    expect(errorOf(write('no-cells.json', { ...archive, cells: {} }))).toBe(`${dir}/no-cells.json: cells: expected an array of cells`);
    expect(errorOf(write('no-index.json', { ...archive, cells: [{ ...archive.cells[0], index: -1 }] })))
      .toBe(`${dir}/no-index.json: cells[0].index: expected the cell's index in the grid, an integer in [0, 99], found -1`);
    expect(errorOf(write('version.json', { ...archive, version: 9 }))).toBe(`${dir}/version.json: version: expected version 1, found 9`);
  });

  it('checks each field an archive is read by: its descriptor, its numbers, each cell once in its own place, each elite with a score', () => {
    const cell = archive.cells[0];
    const cases = [
      [{ descriptor: { names: ['upright'], bins: [0] } }, /descriptor\.ranges: expected 1 ranges|descriptor\.bins\[0\]: expected an integer in \[1, 10000\], found 0/],
      [{ coverage: '1' }, /coverage: expected a number, found "1"$/],
      [{ cells: [cell, cell] }, new RegExp(`cells\\[1\\]\\.index: expected each cell once, found index ${cell.index} again$`)],
      [{ cells: [{ ...cell, bin: [99, 99] }] }, /cells\[0\]\.bin: expected the bins of index \d+, \[\d+,\d+\], found \[99,99\]$/],
      [{ cells: [{ ...cell, descriptor: [0.5] }] }, /cells\[0\]\.descriptor: expected 2 numbers, one per measure, found \[0\.5\]$/],
      [{ cells: [{ ...cell, elite: { ...cell.elite, fitness: {} } }] }, /cells\[0\]\.elite\.fitness: expected the elite's fitness terms, with a total, found \{\}$/],
      [{ cells: Array.from({ length: 101 }, (_, i) => ({ ...cell, index: i })) }, /cells: expected at most the grid's 100 cells, found 101$/],
    ];
    for (const [change, message] of cases) expect(errorOf(write('broken-archive.json', { ...archive, ...change })), JSON.stringify(change).slice(0, 80)).toMatch(message);
  });

  it('skelevo validate prints one line for each, and exits 0, or 2 for a broken one', async () => {
    const ok = await skelevo(['validate', write('archive.json', archive)]);
    expect(ok.status).toBe(0);
    expect(ok.stdout).toMatch(/archive\.json: valid archive of "mudfish"/);
    const bad = await skelevo(['validate', join(dir, 'bad-kind.json')]);
    expect(bad.status).toBe(2);
    expect(bad.stderr.trim().split('\n')).toHaveLength(1);
    expect(bad.stderr).toMatch(/bad-kind\.json: bones\[1\]\.kind: /);
  });
});

describe('validate: a checkpoint, as resume reads it', () => {
  let run;
  beforeAll(async () => {
    run = await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine: 'box2d-wasm', outDir: join(dir, 'cp-run'), config: { generations: 3, populationSize: 6, seed: 2 } }), workers: 1 });
  });
  const copy = (name) => {
    const to = join(dir, name);
    cpSync(run.outDir, to, { recursive: true });
    return to;
  };

  it('says a checkpoint is valid, and that the run files beside it agree with it', () => {
    expect(validateFile(run.files.checkpoint)).toEqual({ kind: 'checkpoint', summary: 'valid checkpoint of "mudfish" after 3 generations, and the run files beside it agree with it' });
    // away from its run, the document alone
    const alone = write('alone-checkpoint.json', JSON.parse(readFileSync(run.files.checkpoint, 'utf8')));
    expect(validateFile(alone)).toEqual({ kind: 'checkpoint', summary: 'valid checkpoint of "mudfish" after 3 generations' });
  });

  it('refuses a checkpoint whose content does not match its hash, as resume does', () => {
    const cp = JSON.parse(readFileSync(run.files.checkpoint, 'utf8'));
    cp.state.best[0].score += 1;
    expect(errorOf(write('edited-checkpoint.json', cp))).toMatch(/edited-checkpoint\.json: integrity\.content: its content does not match its integrity hash/);
  });

  it('refuses a checkpoint whose run files beside it were edited, as resume does', async () => {
    const to = copy('cp-edited');
    const file = join(to, 'generations.jsonl');
    writeFileSync(file, readFileSync(file, 'utf8').replace('"generation":1,', '"generation":1,"note":1,'));
    expect(errorOf(join(to, 'checkpoint.json'))).toBe(`${file}: its first 3 lines do not match the checkpoint's hash of generations.jsonl: was it edited by hand, or damaged? (resume changes nothing until the run's files agree with their checkpoint)`);
    const cli = await skelevo(['validate', join(to, 'checkpoint.json')]);
    expect([cli.status, cli.stderr.trim().split('\n').length]).toEqual([2, 1]);
  });
});

describe('validate: every kind of file skelevo reads or writes, known by what it holds', () => {
  let run;
  let out;
  beforeAll(async () => {
    run = await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine: 'box2d-wasm', outDir: join(dir, 'kinds-run'), config: { generations: 3, populationSize: 6, seed: 3 } }), workers: 1 });
    out = join(dir, 'kinds-out');
    const elite = JSON.parse(readFileSync(run.files.elite, 'utf8'));
    const replay = prepareReplay(elite, await loadEngine('box2d-wasm'));
    writeAnimationFiles(replay, out);
  });
  const kind = (file, options) => validateFile(file, options).kind;

  it("takes docs/fitness.md's settings file and a bare settings object as settings, not as a skeleton with unknown fields", () => {
    const docs = readFileSync(fileURLToPath(new URL('../../../docs/fitness.md', import.meta.url)), 'utf8');
    const mine = /cat > my-settings\.json <<'EOF'\n([\s\S]*?)\nEOF/.exec(docs)[1];
    const file = join(dir, 'my-settings.json');
    writeFileSync(file, mine);
    expect(validateFile(file)).toEqual({ kind: 'settings', summary: 'valid settings file (2 settings: fitness, selection)' });
    expect(validateFile(write('short.json', { generations: 10, mutationRate: 0.2 }))).toEqual({ kind: 'settings', summary: 'valid settings file (2 settings: generations, mutationRate)' });
    expect(validateFile(write('nothing.json', {}))).toEqual({ kind: 'settings', summary: 'valid settings file (every setting its default)' });
    // a bad setting is named as a setting
    expect(errorOf(write('bad-rate.json', { generations: 10, mutationRate: 3 }))).toBe(`${dir}/bad-rate.json: mutationRate: expected a number <= 1, found number 3`);
  });

  it("knows each of a run's files: config.json, elite.json, checkpoint.json, generations.jsonl, elites.jsonl, champions.jsonl and its marker", () => {
    const d = run.outDir;
    expect(kind(join(d, 'config.json'))).toBe('config');
    expect(kind(join(d, 'elite.json'))).toBe('elite');
    expect(kind(join(d, 'checkpoint.json'))).toBe('checkpoint');
    expect(validateFile(join(d, 'generations.jsonl'))).toEqual({ kind: 'generations', summary: 'valid generation log (3 generations, 0 to 2)' });
    expect(validateFile(join(d, 'elites.jsonl')).summary).toMatch(/^valid improved elites of "mudfish" \(\d+ elites?, each checked as an elite file is\)$/);
    expect(validateFile(join(d, 'champions.jsonl'))).toEqual({ kind: 'champions', summary: 'valid champions log (3 generations to generation 2, up to 5 champions each)' });
    expect(kind(join(d, '.skelevo-run'))).toBe('run-marker');
    // a champions line whose gene is not a number is named by its line and field
    const badChampions = join(dir, 'bad-champions.jsonl');
    writeFileSync(badChampions, readFileSync(join(d, 'champions.jsonl'), 'utf8').replace(/"chromosome":\[[-\d.e]+/, '"chromosome":["x"'));
    expect(errorOf(badChampions)).toBe(`${badChampions}: line 1 champions[0]: expected { index, fitness, chromosome: [numbers] }`);
    // one generation's line alone, in a file named .json, is still a generation log
    const one = join(dir, 'one-generation.json');
    writeFileSync(one, readFileSync(join(d, 'generations.jsonl'), 'utf8').split('\n')[0]);
    expect(validateFile(one)).toEqual({ kind: 'generations', summary: 'valid generation log (1 generation, 0 to 0)' });
    // a generation line with a broken number is named by its line, as plot reads it
    const broken = join(dir, 'broken-generations.jsonl');
    writeFileSync(broken, readFileSync(join(d, 'generations.jsonl'), 'utf8').replace('"generation":1,', '"generation":"one",'));
    expect(errorOf(broken)).toBe(`${broken}: generation: line 2: expected a number, found "one"`);
  });

  it("knows export-animation's Spine file and a sprite sheet's atlas, and checks what their readers rely on", () => {
    expect(validateFile(join(out, 'animation.spine.json')).summary).toMatch(/^valid Spine file \(Spine 4\.2\.00; 6 bones; 1 animation: "mudfish" of [\d.]+ s\)$/);
    expect(kind(join(out, 'animation.json'))).toBe('animation');
    const spine = JSON.parse(readFileSync(join(out, 'animation.spine.json'), 'utf8'));
    spine.bones[2].parent = 'fin';
    expect(errorOf(write('spine-bad.json', spine))).toBe(`${dir}/spine-bad.json: bones[2].parent: expected a bone listed before it, found "fin"`);
    const atlas = {
      frames: { 'a-0': { frame: { x: 0, y: 0, w: 8, h: 8 }, duration: 33 }, 'a-1': { frame: { x: 8, y: 0, w: 8, h: 8 }, duration: 34 } },
      animations: { a: ['a-0', 'a-1'] }, meta: { app: 'skelevo', image: 'a.png', size: { w: 16, h: 8 } },
    };
    expect(validateFile(write('atlas.json', atlas))).toEqual({ kind: 'spritesheet', summary: 'valid sprite sheet atlas (2 frames of 8×8 px in a.png, 16×8 px, 0.07 s)' });
    expect(errorOf(write('atlas-out.json', { ...atlas, meta: { ...atlas.meta, size: { w: 12, h: 8 } } })))
      .toBe(`${dir}/atlas-out.json: frames.a-1.frame: expected a rectangle inside the 12×8 px image, found {"x":8,"y":0,"w":8,"h":8}`);
    expect(errorOf(write('atlas-name.json', { ...atlas, animations: { a: ['a-0', 'a-2'] } })))
      .toBe(`${dir}/atlas-name.json: animations.a[1]: expected a frame's name, found "a-2", which frames does not have`);
  });

  it('says "not a file skelevo reads" of anything else, in one line, exit 2; --kind checks a file as the kind given', async () => {
    expect(errorOf(write('other.json', { hello: 1 }))).toBe(`${dir}/other.json: this is not a file skelevo reads or writes: none of its kinds has the fields "hello" `
      + '(give --kind skeleton|elite|settings|config|checkpoint|archive|animation|spritesheet|spine|generations|elites|champions|run-marker to check it as one)');
    const gif = join(dir, 'picture.gif');
    writeFileSync(gif, Buffer.from([0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 0x01, 0x00, 0xff]));
    expect(errorOf(gif)).toBe(`${gif}: this is not a file skelevo reads or writes: they are JSON or JSON lines, and this is not JSON (it starts with "GIF89a")`);
    const settings = write('as-skeleton.json', { generations: 10 });
    expect(errorOf(settings)).toBeNull();
    const cli = await skelevo(['validate', '--kind', 'skeleton', settings]);
    expect([cli.status, cli.stdout, cli.stderr]).toEqual([2, '', `skelevo: ${settings}: generations: unknown field (check its spelling)\n`]);
    const other = await skelevo(['validate', join(dir, 'other.json')]);
    expect([other.status, other.stderr.trim().split('\n').length]).toEqual([2, 1]);
    const e = (() => { try { validateFile(settings, { kind: 'picture' }); } catch (x) { return x; } return null; })();
    expect([e?.constructor.name, e?.path]).toEqual(['ConfigError', 'kind']);
    const wrong = await skelevo(['validate', '--kind', 'picture', settings]);
    expect(wrong.status).toBe(2);
    expect(wrong.stderr.split('\n')[0]).toMatch(/--kind/);
  });
});
