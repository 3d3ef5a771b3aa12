// A queue worker started before its Redis: it says once that Redis cannot be
// reached, then one line per attempt at doubling intervals, and starts
// taking jobs as soon as Redis answers. Needs a redis-server to start late.
import { it, expect } from 'vitest';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { availableParallelism } from 'node:os';
import { startQueueWorker } from '../../../lib/node/queue/queue-worker.js';
import { describeWith } from '../../support/requirements.js';

const freePort = () => new Promise((resolve) => { const s = createServer().listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); }); });
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

describeWith(['redis'], 'a worker started before its Redis', () => {
  it('logs one line per attempt at growing intervals, then starts once Redis answers', async () => {
    const port = await freePort();
    const url = `redis://127.0.0.1:${port}`;
    const lines = [];
    const log = (line) => lines.push({ at: Date.now(), line });
    const started = startQueueWorker({ url, threads: 1, log, retry: { first: 100, max: 800 } });
    while (lines.length < 4) await sleep(20);
    const server = spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
    try {
      const worker = await started;
      await worker.close();
    } finally {
      server.kill();
    }
    const text = lines.map((l) => l.line);
    expect(text[0]).toMatch(new RegExp(`^cannot reach Redis at redis://127\\.0\\.0\\.1:${port} \\(connect ECONNREFUSED 127\\.0\\.0\\.1:${port}\\): trying again in 0\\.1 s, then at growing intervals`));
    const attempts = text.findIndex((l) => l.startsWith('reached Redis'));
    expect(attempts).toBeGreaterThanOrEqual(4);
    // one line per attempt, numbered in order, each wait twice the last (up to the cap)
    text.slice(1, attempts).forEach((l, i) => expect(l).toMatch(new RegExp(`^attempt ${i + 2}: still cannot reach Redis \\(connect ECONNREFUSED [^)]+\\); next attempt in ${Math.min(0.8, 0.1 * 2 ** (i + 1))} s$`)));
    const gaps = lines.slice(1, attempts).map((l, i) => l.at - lines[i].at);
    gaps.forEach((g, i) => expect(g).toBeGreaterThanOrEqual(Math.min(800, 100 * 2 ** i) - 5));
    expect(text[attempts]).toBe(`reached Redis at ${url} on attempt ${attempts + 1}`);
    expect(text[attempts + 1]).toMatch(/^worker ready on /);
    expect(text.filter((l) => /queue error/.test(l))).toEqual([]);
  }, 60_000);
});

describeWith(['redis'], "a worker's defaults", () => {
  it("are skelevo worker's: one thread per core, twice as many jobs at once, a 30 s lock and the pool's time limit", async () => {
    // the test Redis, or one of its own as the test above starts
    let server = null;
    let url = process.env.SKELEVO_TEST_REDIS_URL;
    if (!url) {
      const port = await freePort();
      server = spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
      url = `redis://127.0.0.1:${port}`;
    }
    const lines = [];
    const worker = await startQueueWorker({ url, log: (line) => lines.push(line) });
    try {
      const threads = availableParallelism();
      expect(worker.settings).toEqual({ threads, concurrency: 2 * threads, lockDuration: 30_000, evaluationTimeout: 30_000 });
      expect(lines.at(-1)).toMatch(new RegExp(`^worker ready on .*, ${2 * threads} job\\(s\\) at a time, ${threads} thread\\(s\\)`));
      const told = await startQueueWorker({ url, threads: 3, log: () => {} });
      expect(told.settings).toMatchObject({ threads: 3, concurrency: 6 });
      await told.close();
    } finally {
      await worker.close();
      server?.kill();
    }
  }, 30_000);
});
