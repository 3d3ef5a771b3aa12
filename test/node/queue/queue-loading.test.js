// The queue's parts that need no Redis: `import 'skelevo'` does not load
// BullMQ or ioredis (they are most of its import time) until a queue is used,
// and the queue's tuning is checked. Real node processes, with a module hook
// that records what each one resolves.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { evolve } from '../../../lib/node/evaluation/evolve.js';
import { loadPreset } from '../../../lib/node/runs/presets.js';

const ROOT = fileURLToPath(new URL('../../../', import.meta.url));
const RECORD = fileURLToPath(new URL('../../fixtures/record-imports.js', import.meta.url));
const QUEUE_PACKAGES = /\/node_modules\/(bullmq|ioredis)\//;

/** Runs node on `args`, returning its output and the module URLs it resolved. */
function traced(args) {
  const file = join(mkdtempSync(join(tmpdir(), 'skelevo-imports-')), 'resolved.txt');
  const r = spawnSync(process.execPath, ['--import', RECORD, ...args], { cwd: ROOT, encoding: 'utf8', timeout: 60_000, env: { ...process.env, RECORD_IMPORTS: file } });
  const urls = existsSync(file) ? readFileSync(file, 'utf8').split('\n').filter(Boolean) : [];
  return { ...r, urls, queue: urls.filter((u) => QUEUE_PACKAGES.test(u)) };
}
const script = (code) => traced(['--input-type=module', '-e', code]);

describe('loading the queue', () => {
  it('import "skelevo" loads neither bullmq nor ioredis, yet exports startQueueWorker and QUEUE_DEFAULTS', () => {
    const r = script(`const s = await import('./lib/index.js');
      console.log(typeof s.startQueueWorker, s.QUEUE_DEFAULTS.jobSize, typeof s.evolve);`);
    expect(r.stderr).toBe('');
    expect(r.stdout.trim()).toBe('function auto function');
    expect(r.urls.some((u) => u.includes('/node_modules/piscina/'))).toBe(true); // the record works
    expect(r.queue).toEqual([]);
  });

  it('the CLI loads them only for the commands that use a queue', () => {
    const r = traced([join(ROOT, 'bin/skelevo.js'), 'presets']);
    expect(r.status).toBe(0);
    expect(r.queue).toEqual([]);
  });

  it('evolve({ queue }) loads them', () => {
    const r = script(`const s = await import('./lib/index.js');
      await s.evolve({ model: s.loadPreset('mudfish'), queue: 'redis://127.0.0.1:1', config: { generations: 1 } }).catch((e) => console.log(String(e)));`);
    expect(r.stdout.trim()).toMatch(/^queue: cannot reach Redis at redis:\/\/127\.0\.0\.1:1/);
    expect(r.queue.some((u) => u.includes('/bullmq/'))).toBe(true);
    expect(r.queue.some((u) => u.includes('/ioredis/'))).toBe(true);
  });

  it('startQueueWorker loads them, and checks its engines before it connects', () => {
    const r = script(`const s = await import('./lib/index.js');
      await s.startQueueWorker({ url: 'redis://127.0.0.1:1', engines: ['data:text/javascript,export const name = 1'] }).catch((e) => console.log(String(e)));`);
    expect(r.stdout.trim()).toBe('engine: refusing engine "data:text/javascript,export const name = 1": a data: URL is not a local file (give a built-in name, a file path or a file: URL)');
    expect(r.queue.some((u) => u.includes('/bullmq/'))).toBe(true);
  });
});

describe('queue tuning', () => {
  const run = (queueTuning) => evolve({ model: loadPreset('mudfish'), queue: 'redis://127.0.0.1:1', queueTuning, config: { generations: 1 } });

  it.each([
    [{ settingsTtl: 'soon' }, 'queueTuning.settingsTtl: expected an integer >= 100, found "soon"'],
    [{ settingsTtl: 10 }, 'queueTuning.settingsTtl: expected an integer >= 100, found 10'],
    [{ jobSize: 0 }, 'queueTuning.jobSize: expected an integer >= 1 or "auto", found 0'],
    [{ jobsize: 5 }, 'queueTuning.jobsize: unknown queue setting (known: jobSize, attempts, backoff, generationTimeout, settingsTtl, noWorkerNotice)'],
  ])('refuses %j with one line naming the field', async (tuning, message) => {
    const e = await run(tuning).catch((x) => x);
    expect(e.name).toBe('ConfigError');
    expect(String(e)).toBe(message);
  });
});
