// Distributed evaluation, measured on this machine with a local Redis:
// evaluations/s inline on one thread, on the local worker pool (one thread a
// core), and through the BullMQ queue with one `skelevo worker` using every
// core and with one single-thread worker a core, at population 100 with full
// 1,200-step evaluations. Then the queue's per-job overhead for several job
// sizes, measured with one-step evaluations, and the job size on a real
// evolved population (evaluations of 5 to 1,200 steps). From the measured
// costs (one evaluation on one thread, one job's overhead) it projects the
// speed-up of 8, 32 and 128 single-thread workers, for the default job size
// and for the best one.
import { spawn, spawnSync } from 'node:child_process';
import { createServer } from 'node:net';
import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { loadPreset, loadEngine, createPoolEvaluator, createInlineEvaluator, resolveConfig, QUEUE_DEFAULTS, evolve } from '../lib/internals.js';
import { simulationOptions } from '../lib/run/config.js';
import { createQueueEvaluator } from '../lib/node/queue/queue-evaluator.js';
import { jobSizeFor } from '../lib/node/queue/job-size.js';

const BIN = fileURLToPath(new URL('../bin/skelevo.js', import.meta.url));
const freePort = () => new Promise((resolve) => { const s = createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); }); });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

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

/** Seconds to evaluate every generation of `gens`, after one generation of warm-up. */
async function time(ev, gens) {
  await ev.evaluate(gens[0]);
  const t = performance.now();
  for (const g of gens) await ev.evaluate(g);
  return (performance.now() - t) / 1000;
}

/**
 * Speed-up of W single-thread workers over one thread inline, at population
 * P, job size J: inline takes P × c; the queue ceil(jobs / W) rounds of
 * (J × c + h), where h is the per-job overhead.
 */
const projected = (W, P, J, c, h) => (P * c) / (Math.ceil(Math.ceil(P / J) / W) * (J * c + h));

export async function runQueueBench() {
  let url = process.env.SKELEVO_BENCH_REDIS_URL;
  let redis;
  if (!url) {
    if (spawnSync('which', ['redis-server']).status !== 0) { console.log('\ndistributed: skipped (no redis-server; apt-get install redis-server)'); return null; }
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
    const J0 = QUEUE_DEFAULTS.jobSize; // 'auto'

    // One thread, no queue: the cost of one evaluation, measured, not
    // derived from the pool (which need not scale by exactly its thread count).
    const tInline = await time(createInlineEvaluator(engine, model, sim), gens);
    const pool = createPoolEvaluator({ engine, model, simulation: sim, workers: cores });
    const tPool = await time(pool, gens);
    await pool.close();
    const row = (label, s, extra = '') => console.log(`  ${label.padEnd(44)}${(gens.length * 100 / s).toFixed(0).padStart(6)} evals/s  ${(tPool / s).toFixed(2)}×${extra}`);
    console.log(`\ndistributed evaluation on this machine (local Redis, ${cores} cores), population 100, 1,200-step evaluations, job size ${J0}`);
    row('inline, 1 thread', tInline);
    row(`local pool, ${cores} threads`, tPool);
    const overheads = {};
    for (const [n, threads] of [[1, cores], [cores, 1]]) {
      const ws = await startWorkers(url, n, threads);
      const ev = await createQueueEvaluator({ url, engine, model, simulation: sim });
      const tq = await time(ev, gens);
      await ev.close();
      await stopAll(ws);
      overheads[`${n}x${threads}`] = tq / tPool - 1;
      row(`queue, ${n} worker process(es) × ${threads} thread(s)`, tq, `  (queue overhead ${((tq / tPool - 1) * 100).toFixed(1)} %, goal <= 10 %)`);
    }

    // Per-job cost by job size: one-step evaluations, one worker process,
    // one thread, jobs in sequence. A straight line through them gives the
    // overhead of a job (its intercept) apart from the evaluations in it.
    const tiny = { ...simulationOptions(resolveConfig({})), maxSteps: 1 };
    const tinyGens = Array.from({ length: 5 }, () => Array.from({ length: 40 }, () => still.slice()));
    const sizes = [1, 2, 5, 10, 20, 50];
    const perJob = {};
    const ws = await startWorkers(url, 1, 1);
    for (let round = 0; round < 3; round++) {
      for (const J of sizes) {
        const ev = await createQueueEvaluator({ url, engine, model, simulation: tiny, tuning: { jobSize: J } });
        const s = await time(ev, tinyGens);
        await ev.close();
        (perJob[J] ??= []).push(s / (tinyGens.length * Math.ceil(40 / J)));
      }
    }
    await stopAll(ws);
    const T = sizes.map((J) => median(perJob[J]));
    const mx = sizes.reduce((a, b) => a + b, 0) / sizes.length;
    const my = T.reduce((a, b) => a + b, 0) / T.length;
    const slope = sizes.reduce((a, J, i) => a + (J - mx) * (T[i] - my), 0) / sizes.reduce((a, J) => a + (J - mx) ** 2, 0);
    const h = Math.max(0, my - slope * mx);
    const c = tInline / (gens.length * 100); // s per 1,200-step evaluation on one thread, measured inline
    console.log(`\n  time per job (one worker, one thread, one-step evaluations, median of 3): ${sizes.map((J, i) => `${J} a job ${(T[i] * 1000).toFixed(2)} ms`).join(', ')}`);
    console.log(`  per-job overhead ${(h * 1000).toFixed(2)} ms (the line's intercept; ${(slope * 1000).toFixed(3)} ms per one-step individual); one 1,200-step snake evaluation ${(c * 1000).toFixed(1)} ms on one thread`);

    // The job size on a real population: generation 40 of a human run at
    // population 100, whose evaluations last from a few steps to 1,200.
    const human = loadPreset('human');
    const hsim = simulationOptions(resolveConfig({}));
    let population;
    await evolve({ model: human, workers: 1, config: { seed: 1, generations: 40, populationSize: 100 }, onGeneration: (s) => { population = s.state.population.map((i) => i.chromosome); } });
    const real = Array.from({ length: 3 }, () => population.map((x) => x.slice()));
    const tRealInline = await time(createInlineEvaluator(engine, human, hsim), real);
    const pw = await startWorkers(url, 1, cores);
    const tried = [1, 2, 5, 10, 25, 50];
    const realRates = {};
    for (let round = 0; round < 3; round++) { // interleaved, median of three: the machines are noisy
      for (const J of tried) {
        const ev = await createQueueEvaluator({ url, engine, model: human, simulation: hsim, tuning: { jobSize: J } });
        (realRates[J] ??= []).push(tRealInline / (await time(ev, real)));
        await ev.close();
      }
    }
    await stopAll(pw);
    const mean = tRealInline / (real.length * population.length);
    const auto = jobSizeFor(population.length, cores);
    console.log(`\n  job size on an evolved population (human, generation 40, population ${population.length}, mean evaluation ${(mean * 1000).toFixed(2)} ms), one worker × ${cores} threads, vs inline, median of 3:`);
    console.log(`  ${tried.map((J) => `${J} a job ${median(realRates[J]).toFixed(2)}×`).join(', ')}  (auto here: ${auto} a job)`);

    console.log('\nprojected speed-up of W single-thread workers over one thread evaluating inline, from the measured evaluation and job costs:');
    console.log('  (inline: population × evaluation; W workers: ceil(jobs / W) rounds × (job size × evaluation + job overhead))');
    for (const [label, cost] of [['1,200-step evaluations', c], [`evolved-population evaluations (${(mean * 1000).toFixed(2)} ms)`, mean]]) {
      console.log(`  ${label}: job size auto (two jobs a thread) | the best size`);
      console.log('  workers   population 20            population 100           population 1000');
      for (const W of [8, 32, 128]) {
        const cells = [20, 100, 1000].map((P) => {
          let best = 1;
          for (let J = 2; J <= 50; J++) if (projected(W, P, J, cost, h) > projected(W, P, best, cost, h)) best = J;
          const auto = jobSizeFor(P, W);
          return `${projected(W, P, auto, cost, h).toFixed(1)}× (${auto}) | ${projected(W, P, best, cost, h).toFixed(1)}× (${best})`.padEnd(24);
        });
        console.log(`  ${String(W).padStart(7)}   ${cells.join(' ')}`);
      }
    }
    console.log('  (a generation cannot use more workers than it has jobs: beyond population / job size, more machines do not help)');
    return { overheads, perJob: h };
  } finally {
    redis?.kill();
  }
}

if (import.meta.url === `file://${process.argv[1]}`) await runQueueBench();
