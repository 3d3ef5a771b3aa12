// Runs with each optimizer, end to end: the same seed gives byte-identical
// files on any number of worker threads, the budget of evaluations ends the
// run, elites record their optimizer and replay exactly, and a MAP-Elites
// run's archive.json holds complete elite documents.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync, existsSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runEvolution, readCheckpoint } from '../../lib/node/runs/run.js';
import { prepareRun } from '../../lib/node/runs/prepare.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { replayElite } from '../../lib/run/replay.js';
import { readArchiveFile } from '../../lib/node/documents/archive-file.js';
import { diverseCells } from '../../lib/node/render/archive-media.js';
import { itWith, itLongEach } from '../support/requirements.js';
import { runSkelevo as skelevo } from '../support/cli.js';

const withoutTimes = (dir) => readFileSync(join(dir, 'generations.jsonl'), 'utf8').trim().split('\n')
  .map((l) => { const { seconds, ...g } = JSON.parse(l); return JSON.stringify(g); }).join('\n');

let engine;
beforeAll(async () => { engine = await loadEngine('box2d-wasm'); });

async function run(config, workers, extra = {}) {
  const outDir = mkdtempSync(join(tmpdir(), `skelevo-opt-${config.optimizer}-${workers}-`));
  const summary = await runEvolution({ run: await prepareRun({ model: loadPreset('spider'), engine: 'box2d-wasm', config, outDir }), workers, archiveMedia: false, ...extra });
  return { outDir, summary, elite: readFileSync(join(outDir, 'elite.json'), 'utf8'), generations: withoutTimes(outDir) };
}

describe.each([
  ['cmaes', { optimizer: 'cmaes', seed: 3, evaluations: 300 }],
  ['map-elites', { optimizer: 'map-elites', seed: 3, evaluations: 300 }],
])('%s runs', (name, config) => {
  const runs = {};

  const sameOn = async (workers) => {
    runs[workers] = await run(config, workers);
    if (workers === 1) return;
    expect(runs[workers].elite).toBe(runs[1].elite);
    expect(runs[workers].generations).toBe(runs[1].generations);
    if (name === 'map-elites') {
      expect(readFileSync(join(runs[workers].outDir, 'archive.json'), 'utf8')).toBe(readFileSync(join(runs[1].outDir, 'archive.json'), 'utf8'));
    }
  };
  const title = 'give the same elite.json and generations.jsonl, byte for byte, on %i worker(s)';
  it.each([1, 2])(title, sameOn);
  itLongEach([3])(title, sameOn); // 2 threads already split a generation

  it('stops at the first generation that reaches the budget, and counts every evaluation', async () => {
    const { summary, outDir } = runs[1] ?? await run(config, 1);
    const lines = readFileSync(join(outDir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const total = lines.reduce((a, l) => a + l.evaluations, 0);
    expect(total).toBe(summary.evaluations);
    expect(total).toBeGreaterThanOrEqual(300);
    expect(total - lines.at(-1).evaluations).toBeLessThan(300);
    expect(summary.stopped).toBe(false);
    expect(summary.generations).toBe(lines.length);
    // generations was set from the budget, so only the budget bound
    expect(JSON.parse(readFileSync(join(outDir, 'config.json'), 'utf8')).config.generations).toBe(300);
  });

  it('records its optimizer in the elite, which replays exactly, and checkpoints a state resume accepts', async () => {
    const { elite, outDir } = runs[1] ?? await run(config, 1);
    const doc = JSON.parse(elite);
    expect(doc.config.optimizer).toBe(name);
    expect(replayElite(doc, engine).matches).toBe(true);
    const cp = readCheckpoint(outDir);
    expect(cp.doc.state.optimizer).toBe(name);
    expect(cp.config).toEqual(doc.config);
  });
});

describe('a MAP-Elites run', () => {
  let outDir;
  beforeAll(async () => {
    outDir = mkdtempSync(join(tmpdir(), 'skelevo-archive-'));
    await runEvolution({ run: await prepareRun({ model: loadPreset('mudfish'), engine: 'box2d-wasm', config: { optimizer: 'map-elites', seed: 2, evaluations: 400 }, outDir }), workers: 1, archiveMedia: false });
  });

  it('writes archive.json: every cell a complete elite document that replays to its recorded fitness', () => {
    const doc = readArchiveFile(join(outDir, 'archive.json'));
    expect(doc.cells.length).toBeGreaterThan(20);
    expect(doc.descriptor.names).toEqual(['upright', 'tilt']);
    const last = JSON.parse(readFileSync(join(outDir, 'generations.jsonl'), 'utf8').trim().split('\n').at(-1));
    expect(doc.coverage).toBe(last.coverage);
    expect(doc.qdScore).toBe(last.qdScore);
    expect(doc.cells.map((c) => c.index)).toEqual([...doc.cells.map((c) => c.index)].sort((a, b) => a - b));
    for (const c of doc.cells.slice(0, 6)) {
      expect(Object.keys(c).sort()).toEqual(['bin', 'descriptor', 'elite', 'index']);
      expect(c.elite.config.optimizer).toBe('map-elites');
      const r = replayElite(c.elite, engine);
      expect(r.matches).toBe(true);
      // the cell is where the replayed motion puts it: its gait, measured again
      expect(r.result.descriptor).toEqual(c.descriptor);
    }
    // a behaviour space, not one point: the cells' gaits differ
    expect(new Set(doc.cells.map((c) => c.descriptor[0])).size).toBeGreaterThan(3);
    expect(new Set(doc.cells.map((c) => c.descriptor[1])).size).toBeGreaterThan(3);
    // the run's elite is the archive's best
    const best = Math.max(...doc.cells.map((c) => c.elite.fitness.total));
    expect(JSON.parse(readFileSync(join(outDir, 'elite.json'), 'utf8')).fitness.total).toBe(best);
  });

  it('reports coverage and QD-score on every line of generations.jsonl, never decreasing', () => {
    const lines = readFileSync(join(outDir, 'generations.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    for (let i = 1; i < lines.length; i++) {
      expect(lines[i].coverage).toBeGreaterThanOrEqual(lines[i - 1].coverage);
      expect(lines[i].qdScore).toBeGreaterThanOrEqual(lines[i - 1].qdScore);
    }
  });

  it('chooses gallery cells far apart, those at the goal first', async () => {
    const doc = readArchiveFile(join(outDir, 'archive.json'));
    const picked = diverseCells(doc.cells, 4);
    expect(new Set(picked.map((c) => c.index)).size).toBe(picked.length);
    const atGoal = doc.cells.filter((c) => c.elite.goalReached).length;
    picked.slice(0, Math.min(4, atGoal)).forEach((c) => expect(c.elite.goalReached).toBe(true));
  });

  itWith(['canvas'], 'draws archive.png and gallery.gif with the CLI, and `skelevo replay` takes a cell as it is', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-archive-cli-'));
    const r = await skelevo(['evolve', '--preset', 'mudfish', '--optimizer', 'map-elites', '--evaluations', '60', '--seed', '5', '--workers', '1', '--quiet', '--out', 'run'], cwd);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/wrote run\/elite\.json, run\/generations\.jsonl, run\/config\.json, run\/archive\.json, run\/archive\.png, run\/gallery\.gif\n/);
    expect(readdirSync(join(cwd, 'run')).sort()).toEqual(['.skelevo-run', 'archive.json', 'archive.png', 'champions.jsonl', 'checkpoint.json', 'config.json', 'elite.json', 'elites.jsonl', 'gallery.gif', 'generations.jsonl']);
    const png = readFileSync(join(cwd, 'run', 'archive.png'));
    expect(png.subarray(1, 4).toString()).toBe('PNG');
    expect(readFileSync(join(cwd, 'run', 'gallery.gif')).subarray(0, 6).toString()).toBe('GIF89a');
    const doc = readArchiveFile(join(cwd, 'run', 'archive.json'));
    const cell = doc.cells.at(-1);
    const file = join(cwd, 'cell.json');
    writeFileSync(file, JSON.stringify(cell.elite));
    const replay = await skelevo(['replay', file], cwd);
    expect(replay.status).toBe(0);
    expect(replay.stdout).toMatch(/fitness matches the recording exactly/);
    // the same cell by its index, from the run directory: replayed and rendered without copying it out
    const byIndex = await skelevo(['replay', 'run', '--cell', String(cell.index)], cwd);
    expect([byIndex.stderr, byIndex.status]).toEqual(['', 0]);
    expect(byIndex.stdout).toMatch(new RegExp(`total +${cell.elite.fitness.total.toFixed(4).replace('.', '\\.')}\n`));
    expect(byIndex.stdout).toMatch(/fitness matches the recording exactly/);
    const drawn = await skelevo(['render', 'run', '--cell', String(cell.index), '--out', 'cell', '--fps', '10'], cwd);
    expect([drawn.stderr, drawn.status]).toEqual(['', 0]);
    expect(readFileSync(join(cwd, 'cell', 'replay.gif')).subarray(0, 6).toString()).toBe('GIF89a');
    const missing = await skelevo(['replay', 'run', '--cell', '100000'], cwd);
    expect(missing.status).toBe(2);
    expect(missing.stderr).toMatch(/^skelevo: run\/archive\.json: --cell: the archive has no cell 100000: it holds \d+ cells, \[[\d,]+\]\n$/);
  }, 120_000);
});

describe('the CLI', () => {
  it('takes --optimizer and --evaluations, names its flags in errors, and prints the evaluations used', async () => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-opt-cli-'));
    const cli = (args) => skelevo(['evolve', ...args], cwd);
    const ok = await cli(['--preset', 'mudfish', '--optimizer', 'cmaes', '--evaluations', '60', '--population', '6', '--workers', '1', '--quiet', '--out', 'run']);
    expect(ok.stderr).toBe('');
    expect(ok.status).toBe(0);
    expect(ok.stdout).toMatch(/\(10 generations, 60 evaluations\)/);
    const config = JSON.parse(readFileSync(join(cwd, 'run', 'config.json'), 'utf8')).config;
    expect(config).toMatchObject({ optimizer: 'cmaes', evaluations: 60, generations: 60, populationSize: 20 });
    expect(config.cmaes.populationSize).toBe(6);
    const bad = await cli(['--preset', 'mudfish', '--optimizer', 'pso']);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/^skelevo: --optimizer: expected one of ga, cmaes, map-elites, found "pso"\n/);
    const small = await cli(['--preset', 'mudfish', '--optimizer', 'cmaes', '--population', '1']);
    expect(small.status).toBe(2);
    // resume may raise the budget, and the run continues to it
    const more = await skelevo(['evolve', '--resume', 'run', '--evaluations', '90', '--quiet', '--workers', '1'], cwd);
    expect(more.stderr).toBe('');
    expect(more.stdout).toMatch(/\(15 generations, 90 evaluations\)/);
    expect(existsSync(join(cwd, 'run', 'archive.json'))).toBe(false);
  });
});
