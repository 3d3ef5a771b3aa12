#!/usr/bin/env node
// npm run bench:morphology: does a body that evolves with its gait walk
// better than the drawn one? Presets × seeds, each seed evolved twice under
// the `locomotion` profile with the same evaluation budget (CMA-ES and the
// cpg controller by default, 6,000 evaluations): once with the drawn body
// (`fixed`) and once with `--body proportions` (or --body's mode). For each
// creature: how many of each walk naturally (elite.walk.natural), on how
// many seeds the evolving body scored higher, the fitness of the evolving
// body as a ratio to the fixed body's of the same seed, and the evolved
// proportions (each bone's length and width over the drawn ones, medians
// over seeds), with the bones that look unlike an animal's flagged. The
// sign test says how often that many wins would come by chance alone.
// Runs go through bench/locomotion/run-one.js, one process each.
//
// Usage: node bench/morphology.js [--presets human,spider,strider] [--seeds 1-10] [--evaluations 6000]
//   [--body proportions] [--body-range 0.5] [--jobs 2] [--json]
import { parseArgs } from 'node:util';
import { availableParallelism, loadavg, tmpdir } from 'node:os';
import { createRunner } from './locomotion/processes.js';
import { mkdtempSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadPreset, validateSkeleton } from '../lib/index.js';
import { seedRange, median } from './support.js';

const { values } = parseArgs({
  options: {
    presets: { type: 'string', default: 'human,spider,strider' },
    seeds: { type: 'string', default: '1-10' },
    evaluations: { type: 'string', default: '6000' },
    body: { type: 'string', default: 'proportions' },
    'body-range': { type: 'string' },
    jobs: { type: 'string', default: String(availableParallelism()) },
    json: { type: 'boolean', default: false },
  },
});
const creatures = values.presets.split(',');
const seeds = seedRange(values.seeds);
const jobs = Number(values.jobs);
const elitesDir = mkdtempSync(join(tmpdir(), 'skelevo-bench-morphology-'));
const runInProcess = createRunner(jobs);

const started = performance.now();
const load0 = loadavg()[0];
const MODES = ['fixed', values.body];
const tasks = [];
for (const creature of creatures) for (const seed of seeds) for (const body of MODES) {
  const config = {
    seed, optimizer: 'cmaes', controller: 'cpg', fitness: 'locomotion', evaluations: Number(values.evaluations),
    ...(body === 'fixed' ? {} : { body, ...(values['body-range'] ? { bodyRange: Number(values['body-range']) } : {}) }),
  };
  tasks.push({ creature, seed, body, run: runInProcess({ creature, config, workers: 1, elitesDir: join(elitesDir, body) }) });
}
const rows = [];
for (const t of tasks) {
  // a run killed from outside (a shared machine's) is reported, and its seed left out of both columns
  const r = await t.run.catch((e) => ({ error: String(e.signal ?? e.code ?? e.message) }));
  if (r.error) {
    rows.push({ creature: t.creature, seed: t.seed, body: t.body, error: r.error });
    process.stderr.write(`${t.creature} seed ${t.seed} ${t.body.padEnd(22)} failed (${r.error})\n`);
    continue;
  }
  const elite = JSON.parse(readFileSync(join(elitesDir, t.body, `${t.creature}-seed${t.seed}.json`), 'utf8'));
  rows.push({ creature: t.creature, seed: t.seed, body: t.body, natural: Boolean(r.walk?.natural), fitness: r.fitness.total, seconds: r.seconds, skeleton: elite.skeleton });
  if (!values.json) process.stderr.write(`${t.creature} seed ${t.seed} ${t.body.padEnd(22)} ${r.walk?.natural ? 'natural' : 'no     '} fitness ${r.fitness.total.toFixed(1)}  wall ${r.seconds.toFixed(0)} s\n`);
}

const f = (x, d) => (x === null || x === undefined || Number.isNaN(x) ? '—' : x.toFixed(d));
// The sign test: the chance of at least `wins` of `n` paired seeds going to
// the evolving body if the body made no difference (each seed then a coin
// flip). 8 of 10 is 0.055; 5 of 10, 0.62.
function signTest(wins, n) {
  let p = 0;
  let c = 1; // C(n, 0)
  for (let k = 0; k <= n; k++) {
    if (k >= wins) p += c;
    c = (c * (n - k)) / (k + 1);
  }
  return p / 2 ** n;
}
// What would look unlike an animal: a bone drawn slender that evolved at
// least half as wide as it is long (a limb turned block; a bone drawn that
// blocky, like the human's abdomen, is the drawing's).
function oddities(skeleton, drawn) {
  const m = validateSkeleton(skeleton);
  return m.bones.flatMap((b, i) => {
    const l = 2 * b.halfLength, d = drawn.bones[i];
    if (b.width >= l / 2 && d.width < d.halfLength) return [`${b.id} ${(b.width * 100).toFixed(0)} cm wide, ${(l * 100).toFixed(0)} cm long (drawn ${(d.width * 100).toFixed(0)} by ${(d.halfLength * 200).toFixed(0)})`];
    return [];
  });
}

const summary = creatures.map((c) => {
  const drawn = loadPreset(c);
  const pairs = seeds.map((seed) => ({
    fixed: rows.find((r) => r.creature === c && r.seed === seed && r.body === 'fixed'),
    evolving: rows.find((r) => r.creature === c && r.seed === seed && r.body === values.body),
  })).filter((p) => !p.fixed.error && !p.evolving.error);
  const ratios = pairs.map((p) => p.evolving.fitness / p.fixed.fitness);
  const proportions = Object.fromEntries(drawn.bones.map((b, i) => {
    const evolved = pairs.map((p) => validateSkeleton(p.evolving.skeleton).bones[i]);
    return [b.id, { length: median(evolved.map((e) => e.halfLength / b.halfLength)), width: median(evolved.map((e) => e.width / b.width)) }];
  }));
  return {
    creature: c,
    natural: { fixed: pairs.filter((p) => p.fixed.natural).length, evolving: pairs.filter((p) => p.evolving.natural).length },
    wins: pairs.filter((p) => p.evolving.fitness > p.fixed.fitness).length,
    signTest: signTest(pairs.filter((p) => p.evolving.fitness > p.fixed.fitness).length, pairs.length),
    // a ratio of two negative scores reads backwards: its sign says which side of zero each was
    medianRatio: median(ratios),
    fixedPositive: pairs.filter((p) => p.fixed.fitness > 0).length,
    medianFitness: { fixed: median(pairs.map((p) => p.fixed.fitness)), evolving: median(pairs.map((p) => p.evolving.fitness)) },
    proportions,
    oddities: pairs.flatMap((p) => oddities(p.evolving.skeleton, drawn).map((o) => `seed ${p.evolving.seed}: ${o}`)),
    seeds: pairs.length,
  };
});

if (values.json) {
  console.log(JSON.stringify({ rows: rows.map(({ skeleton, ...r }) => r), summary }));
} else {
  console.log(`bench:morphology: cmaes, cpg controller, locomotion, ${values.evaluations} evaluations each, seeds ${values.seeds}, body ${values.body}`
    + `${values['body-range'] ? ` range ${values['body-range']}` : ''}; ${jobs} run(s) at once; load ${load0.toFixed(2)} at start, ${loadavg()[0].toFixed(2)} at end, `
    + `${((performance.now() - started) / 60000).toFixed(1)} min`);
  console.log(`| creature | natural, fixed | natural, ${values.body} | ${values.body} scored higher | sign test p | fitness ratio (median, ${values.body} / fixed) | median fitness fixed | median fitness ${values.body} |`);
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const s of summary) {
    console.log(`| ${s.creature} | ${s.natural.fixed}/${s.seeds} | ${s.natural.evolving}/${s.seeds} | ${s.wins}/${s.seeds} | ${f(s.signTest, 3)} | ${f(s.medianRatio, 3)}${s.fixedPositive < s.seeds ? ` (fixed below 0 on ${s.seeds - s.fixedPositive})` : ''} `
      + `| ${f(s.medianFitness.fixed, 1)} | ${f(s.medianFitness.evolving, 1)} |`);
  }
  for (const s of summary) {
    console.log(`\n${s.creature}: evolved length × and width × the drawn (medians over seeds)`);
    console.log(Object.entries(s.proportions).map(([id, p]) => `  ${id.padEnd(16)} length ×${f(p.length, 2)}  width ×${f(p.width, 2)}`).join('\n'));
    if (s.oddities.length) console.log(`  unlike an animal (a bone drawn slender, evolved at least half as wide as it is long):\n    ${s.oddities.join('\n    ')}`);
  }
}
