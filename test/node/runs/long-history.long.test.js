// A history longer than one string can hold (V8's is about 512 MiB): a
// 600 MB generations.jsonl, which a run within the generation limit writes.
// plot draws it and the studio lists it, each reading it a line at a time;
// before, plot died of an internal error and the studio's whole run list
// answered 500.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, cpSync, openSync, writeSync, closeSync, statSync, readFileSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { readGenerations, PLOT_REPORTS } from '../../../lib/node/documents/generations-file.js';
import { readRunDirectory } from '../../../lib/node/studio/run-directory.js';

const BIN = fileURLToPath(new URL('../../../bin/skelevo.js', import.meta.url));
const BYTES = 600 * 1024 * 1024;

describe('a history longer than one string', () => {
  let dir;
  let lines;
  beforeAll(() => {
    const cwd = mkdtempSync(join(tmpdir(), 'skelevo-long-history-'));
    expect(spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--generations', '1', '--population', '4', '--workers', '1', '--quiet', '--out', 'run'], { cwd }).status).toBe(0);
    dir = join(cwd, 'run');
    const first = JSON.parse(readFileSync(join(dir, 'generations.jsonl'), 'utf8'));
    const fd = openSync(join(dir, 'generations.jsonl'), 'w');
    lines = 0;
    for (let written = 0; written < BYTES;) {
      const chunk = Array.from({ length: 20_000 }, () => `${JSON.stringify({ ...first, generation: lines++ })}\n`).join('');
      writeSync(fd, chunk);
      written += Buffer.byteLength(chunk);
    }
    closeSync(fd);
    const config = JSON.parse(readFileSync(join(dir, 'config.json'), 'utf8'));
    writeFileSync(join(dir, 'config.json'), JSON.stringify({ ...config, config: { ...config.config, generations: 100_000_000 } }));
    expect(statSync(join(dir, 'generations.jsonl')).size).toBeGreaterThan(2 ** 29);
  }, 300_000);

  it('is plotted from reports kept evenly, the first and the last among them', () => {
    const kept = readGenerations(join(dir, 'generations.jsonl'));
    expect(kept.length).toBeLessThanOrEqual(PLOT_REPORTS + 1);
    expect(kept[0].generation).toBe(0);
    expect(kept.at(-1).generation).toBe(lines - 1);
    const gaps = new Set(kept.slice(1, -1).map((r, i) => r.generation - kept[i].generation));
    expect(gaps.size).toBe(1);
  }, 300_000);

  it('is listed by the studio with every generation counted', () => {
    expect(readRunDirectory(dir).summary).toMatchObject({ state: 'stopped', generations: lines, generation: lines - 1 });
  }, 300_000);
});
