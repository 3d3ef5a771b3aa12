// Distributed evaluation, measured on this machine with a local Redis:
// evaluations/s inline on one thread, on the local worker pool (one thread a
// core), and through the BullMQ queue with one `skelevo worker` using every
// core and with one single-thread worker a core, at population 100 with full
// 1,200-step evaluations; then the queue's per-job overhead. From the two
// measured costs (one evaluation on one thread, one job's overhead) it
// projects the speed-up for 8, 32 and 128 single-thread workers.
import { spawn, spawnSync } from 'node:child_process';
import { createServer } from 'node:net';
import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { loadPreset, loadEngine, createPoolEvaluator, createInlineEvaluator, resolveConfig, QUEUE_DEFAULTS } from '../lib/index.js';
import { simulationOptions } from '../lib/config.js';
import { createQueueEvaluator } from '../lib/node/queue/queue-evaluator.js';

const BIN = fileURLToPath(new URL('../bin/skelevo.js', import.meta.url));
const freePort = () => new Promise((resolve) => { const s = createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); }); });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function startWorkers(url, n, threads) {
  const children = [];
  for (let i = 0; i < n; i++) {
    const c = spawn(process.execPath, [BIN, 'worker', '--queue', url, '--threads', String(threads)], { stdio: ['ignore', 'ignore', 'pipe'] });
    await new Promise((resolve) => { let log = ''; c.stderr.on('data', (d) => { log += d; if (log.includes('worker ready')) resolve(); }); });
    children.push(c);
  }
  return children;
}
const stopAll = (children) => Promise.all(children.map((c) => new Promise((r) => { c.on('exit', r); c.kill('SIGTERM'); })));

async function time(ev, gens) {
  await ev.evaluate(gens[0]); // warm
  const t = performance.now();
  for (const g of gens) await ev.evaluate(g);
  return (performance.now() - t) / 1000;
}

export async function runQueueBench() {
  let url = process.env.SKELEVO_BENCH_REDIS_URL;
  let redis;
  if (!url) {
    if (spawnSync('which', ['redis-server']).status !== 0) { console.log('\ndistributed: skipped (no redis-server; apt-get install redis-server)'); return; }
    const port = await freePort();
    redis = spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
    url = `redis://127.0.0.1:${port}`;
    await sleep(300);
  }
  try {
    const engine = await loadEngine('box2d-wasm');
    const model = loadPreset('snake');
    const sim = simulationOptions(resolveConfig({}));
    // a snake lying still runs the full 1,200 steps without touching its head
    const still = Array.from({ length: model.joints.length }, () => [1, -1, 2, 0, 10, 5, 0]).flat();
    const gens = Array.from({ length: 3 }, () => Array.from({ length: 100 }, () => still.slice()));
    const cores = availableParallelism();
    const row = (label, s, extra = '') => console.log(`  ${label.padEnd(44)}${(gens.length * 100 / s).toFixed(0).padStart(6)} evals/s  ${(tPool / s).toFixed(2)}×${extra}`);

    // One thread, no queue: the cost of one evaluation, measured, not
    // derived from the pool (which need not scale by exactly its thread count).
    const tInline = await time(createInlineEvaluator(engine, model, sim), gens);
    const pool = createPoolEvaluator({ engine, model, simulation: sim, workers: cores });
    const tPool = await time(pool, gens);
    await pool.close();
    console.log(`\ndistributed evaluation on this machine (local Redis, ${cores} cores), population 100, 1,200-step evaluations`);
    row('inline, 1 thread', tInline);
    row(`local pool, ${cores} threads`, tPool);
    for (const [n, threads] of [[1, cores], [cores, 1]]) {
      const ws = await startWorkers(url, n, threads);
      const ev = await createQueueEvaluator({ url, engine, model, simulation: sim });
      const tq = await time(ev, gens);
      await ev.close();
      await stopAll(ws);
      row(`queue, ${n} worker process(es) × ${threads} thread(s)`, tq, `  (queue overhead ${((tq / tPool - 1) * 100).toFixed(1)} %, goal <= 10 %)`);
    }

    // per-job overhead: one-step evaluations, one worker process, one thread
    const tiny = { ...sim, maxSteps: 1 };
    const ws = await startWorkers(url, 1, 1);
    const ev = await createQueueEvaluator({ url, engine, model, simulation: tiny, tuning: { jobSize: 1 } });
    const jobs = Array.from({ length: 5 }, () => Array.from({ length: 40 }, () => still.slice()));
    const tJobs = await time(ev, jobs);
    await ev.close();
    await stopAll(ws);
    const h = tJobs / (jobs.length * 40); // s per job (one worker, jobs in sequence)
    const c = tInline / (gens.length * 100); // s per 1,200-step evaluation on one thread, measured inline
    const J = QUEUE_DEFAULTS.jobSize;
    console.log(`  per-job overhead ${(h * 1000).toFixed(2)} ms; one 1,200-step snake evaluation ${(c * 1000).toFixed(1)} ms on one thread; ${J} individuals a job`);
    console.log('\nprojected speed-up of W single-thread workers over one thread evaluating inline, from the measured evaluation and job costs:');
    console.log('  (inline: population × evaluation; W workers: ceil(jobs / W) rounds × (job size × evaluation + job overhead))');
    console.log('  workers   population 20   population 100   population 1000');
    for (const W of [8, 32, 128]) {
      const cells = [20, 100, 1000].map((P) => {
        const rounds = Math.ceil(Math.ceil(P / J) / W);
        return `${((P * c) / (rounds * (J * c + h))).toFixed(1)}×`.padStart(15);
      });
      console.log(`  ${String(W).padStart(7)} ${cells.join('  ')}`);
    }
    console.log(`  (a generation cannot use more than population / ${J} workers: beyond that, more machines do not help)`);
  } finally {
    redis?.kill();
  }
}
