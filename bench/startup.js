// Whole runs, start-up included: `skelevo evolve --preset human` as a user
// types it, with --workers auto (the default) and --workers 1, timed from
// spawning the process to its exit, interleaved, median of the rounds. A
// short run (40 generations) must never be slower with auto; a long one
// (300) should reach the machine's ceiling (ceiling.js, measured in the same
// rounds) but for the start-up it cannot hide.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, availableParallelism } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startCeiling } from './ceiling.js';

const BIN = fileURLToPath(new URL('../bin/skelevo.js', import.meta.url));
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function timeRun(generations, workers) {
  const dir = mkdtempSync(join(tmpdir(), 'skelevo-bench-run-'));
  try {
    const t = performance.now();
    const r = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'human', '--seed', '1', '--generations', String(generations), '--workers', workers, '--quiet', '--out', 'run'],
      { cwd: dir, encoding: 'utf8' });
    const s = (performance.now() - t) / 1000;
    if (r.status !== 0) throw new Error(`skelevo evolve failed: ${r.stderr}`);
    return s;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * @param {{ rounds?: number }} [options]
 * @returns {Promise<{ short: number, long: number, longOfCeiling: number, ceiling: number }>}
 *   short, long: speed-up of auto over --workers 1 (time with 1 / time with auto)
 */
export async function runStartupBench({ rounds = 3 } = {}) {
  const cores = availableParallelism();
  console.log(`\nwhole runs, start-up included: skelevo evolve --preset human --seed 1, --workers auto vs 1 (${cores} cores), median of ${rounds} interleaved rounds`);
  const one = await startCeiling('human', 1);
  const two = await startCeiling('human', Math.min(2, Math.max(cores, 2)));
  const times = { 40: { auto: [], 1: [] }, 300: { auto: [], 1: [] } };
  const ceiling = [];
  try {
    for (let round = 0; round < rounds; round++) {
      ceiling.push((await two.measure()) / (await one.measure()));
      for (const g of [40, 300]) for (const w of ['1', 'auto']) times[g][w].push(timeRun(g, w));
    }
  } finally {
    await one.close();
    await two.close();
  }
  const c = median(ceiling);
  const row = (g) => {
    const one1 = median(times[g][1]);
    const auto = median(times[g].auto);
    return { one1, auto, speedup: one1 / auto };
  };
  const short = row(40);
  const long = row(300);
  console.log(`  ${'generations'.padEnd(12)} ${'--workers 1'.padStart(12)} ${'--workers auto'.padStart(15)}   auto vs 1   of ceiling (${c.toFixed(2)}×)`);
  console.log(`  ${'40'.padEnd(12)} ${short.one1.toFixed(2).padStart(10)} s ${short.auto.toFixed(2).padStart(13)} s   ${short.speedup.toFixed(2).padStart(8)}×   ${(short.speedup / c).toFixed(2).padStart(8)}   (goal: auto never slower, >= 1.00×)`);
  console.log(`  ${'300'.padEnd(12)} ${long.one1.toFixed(2).padStart(10)} s ${long.auto.toFixed(2).padStart(13)} s   ${long.speedup.toFixed(2).padStart(8)}×   ${(long.speedup / c).toFixed(2).padStart(8)}   (goal >= 0.90 of the ceiling)`);
  return { short: short.speedup, long: long.speedup, longOfCeiling: long.speedup / c, ceiling: c };
}

if (import.meta.url === `file://${process.argv[1]}`) await runStartupBench();
