#!/usr/bin/env node
// npm run bench:locomotion: do the creatures walk for as long as you watch,
// as animals walk? Presets × seeds, each an evolution under the `locomotion`
// profile (CMA-ES, at most 6,000 evaluations; the simbicon controller for a
// creature with two or more legs, the cpg controller for one without), and
// for each the final elite's walk verdict (lib/gait/walk.js: survived, Froude
// number, torso tilt, head bob and low point, gait loop, natural) and its feet
// (lib/gait/feet.js: the gait, the airborne share, each foot's duty factor),
// the evaluations and wall seconds to the run's first walking elite (a walk
// by its feet, and natural), and the run's wall time.
// Runs are independent: --jobs N runs N at once, each in a process of its own
// on one thread (so that its wall time is its own); with --jobs 1 --workers
// auto a run has the whole machine, as a user's would.
//
// Usage: node bench/locomotion.js [--presets human,spider|file.json] [--seeds 1-10] [--evaluations 6000]
//   [--optimizer cmaes] [--controller auto|simbicon|cpg|…] [--froude F] [--config '{"motorStrength":2}'] [--jobs 2]
//   [--workers 1] [--elites DIR] [--pushes 50] [--terrain hills --terrain-samples 3 --unseen 10] [--json]
// --pushes N replays each final elite under N disturbances (replay --perturb-trials) and counts those that
// stayed up and still walk; --terrain breeds on that ground (each seed's own track, --terrain-samples of them)
// and --unseen K replays each final elite on K tracks it never saw (seeds 1001 on), judging each.
import { parseArgs } from 'node:util';
import { availableParallelism, loadavg } from 'node:os';
import { createRunner } from './locomotion/processes.js';
import { listPresets, loadPreset, loadSkeletonFile, findLegs } from '../lib/internals.js';
import { seedRange, median } from './support.js';

const { values } = parseArgs({
  options: {
    presets: { type: 'string' },
    seeds: { type: 'string', default: '1-10' },
    evaluations: { type: 'string', default: '6000' },
    optimizer: { type: 'string', default: 'cmaes' },
    controller: { type: 'string', default: 'auto' },
    froude: { type: 'string' },
    config: { type: 'string', default: '{}' },
    jobs: { type: 'string', default: String(availableParallelism()) },
    workers: { type: 'string', default: '1' },
    elites: { type: 'string' },
    json: { type: 'boolean', default: false },
    pushes: { type: 'string', default: '0' },
    terrain: { type: 'string' },
    'terrain-samples': { type: 'string', default: '1' },
    unseen: { type: 'string', default: '0' },
  },
});
const creatures = values.presets ? values.presets.split(',') : ['human', 'spider', 'mudfish', 'strider', 'snake', 'chain'];
const seeds = seedRange(values.seeds);
const extra = JSON.parse(values.config);
const workers = values.workers === 'auto' ? 'auto' : Number(values.workers);
const jobs = Number(values.jobs);
const runInProcess = createRunner(jobs);

function f(x, d) { return x === null || x === undefined ? '—' : x.toFixed(d); }
/** A walk by its feet, and natural: what the goals count (a creature without legs: natural). */
const walks = (w) => Boolean(w?.natural && (w.gait === 'walk' || w.gait === 'crawl' || w.gait === undefined));
const duties = (w) => (w?.feet?.length ? w.feet.map((x) => x.duty.toFixed(2)).join('/') : '—');

const started = performance.now();
const load0 = loadavg()[0];
const tasks = [];
/** The controller a creature runs with: with --controller auto, simbicon on two or more legs, else cpg. */
const controllerOf = (creature) => {
  if (values.controller !== 'auto') return values.controller;
  const model = creature.endsWith('.json') ? loadSkeletonFile(creature) : loadPreset(creature);
  return findLegs(model).legs.length >= 2 ? 'simbicon' : 'cpg';
};
const froude = values.froude === undefined ? {} : { locomotion: { ...extra.locomotion, froude: Number(values.froude) } };
for (const creature of creatures) for (const seed of seeds) {
  const config = { seed, optimizer: values.optimizer, controller: controllerOf(creature), fitness: 'locomotion', evaluations: Number(values.evaluations), ...extra, ...froude };
  const ground = values.terrain ? { terrain: { kind: values.terrain, seed }, unseen: Array.from({ length: Number(values.unseen) }, (_, i) => 1001 + i) } : {};
  if (values.terrain) config.terrainSamples = Number(values['terrain-samples']);
  tasks.push({ creature, seed, run: runInProcess({ creature, config, workers, elitesDir: values.elites, pushes: Number(values.pushes), ...ground }) });
}
const rows = [];
for (const t of tasks) {
  const r = await t.run;
  rows.push({ creature: t.creature, seed: t.seed, ...r });
  if (!values.json) process.stderr.write(`${t.creature} seed ${t.seed}: ${line(rows.at(-1))}\n`);
}

function line(r) {
  const w = r.walk;
  return `${w?.natural ? 'natural' : 'no     '} ${String(w?.gait ?? '—').padEnd(5)} airborne ${w?.flight === null || w?.flight === undefined ? '—  ' : `${(w.flight * 100).toFixed(0).padStart(2)}%`} duty ${duties(w)}  `
    + `survived ${f(w?.survived, 1).padStart(4)} s  Fr ${f(w?.froude, 3).padStart(6)} (${f(r.speed, 2)} m/s)  tilt ${f(w?.tiltRms, 1).padStart(5)}°  `
    + `bob ${f(w?.headBob, 2)}  low ${f(w?.headLow, 2)}  loop ${f(w?.loopSeam, 3)}  first walk ${r.firstWalkEvaluations ?? '—'} evals / ${f(r.firstWalkSeconds, 0)} s  wall ${f(r.seconds, 0)} s  fitness ${f(r.fitness.total, 0)}`;
}

if (values.json) {
  console.log(JSON.stringify(rows));
} else {
  console.log(`bench:locomotion: ${values.optimizer}, ${values.controller} controller, ${values.evaluations} evaluations, seeds ${values.seeds}, `
    + `froude ${values.froude ?? 'the profile\'s'}, config ${values.config}, ${jobs} run(s) at once on ${workers} thread(s) each; load ${load0.toFixed(2)} at start, ${loadavg()[0].toFixed(2)} at end, `
    + `${((performance.now() - started) / 60000).toFixed(1)} min`);
  const head = '| creature | controller | seeds | walks (walk + natural) | natural | gaits | airborne (median) | duty (median) | survived 20 s | loop | Froude (median) | tiltRms ° (median) | headBob (median) | evaluations to first walk (median) | wall s (median) |';
  console.log(head);
  console.log(head.replace(/[^|]+/g, '---'));
  for (const c of creatures) {
    const mine = rows.filter((r) => r.creature === c);
    const w = mine.map((r) => r.walk);
    const med = (k) => median(w.map((x) => x?.[k]).filter((x) => x !== null && x !== undefined));
    const m1 = median(mine.map((r) => r.firstWalkEvaluations ?? Infinity));
    const gaits = Object.entries(w.reduce((a, x) => ({ ...a, [x?.gait ?? '—']: (a[x?.gait ?? '—'] ?? 0) + 1 }), {})).map(([g, n]) => `${g} ${n}`).join(', ');
    const duty = median(w.flatMap((x) => x?.feet?.map((ft) => ft.duty) ?? []));
    console.log(`| ${c} | ${controllerOf(c)} | ${values.seeds} | ${w.filter(walks).length}/${mine.length} | ${w.filter((x) => x?.natural).length}/${mine.length} | ${gaits} `
      + `| ${Number.isNaN(med('flight')) ? '—' : `${(med('flight') * 100).toFixed(0)}%`} | ${Number.isNaN(duty) ? '—' : f(duty, 2)} | ${w.filter((x) => x && x.survived >= x.seconds - 1e-9).length}/${mine.length} `
      + `| ${w.filter((x) => x?.loopSeam !== null && x?.loopSeam <= 0.05).length}/${mine.length} | ${f(med('froude'), 3)} | ${f(med('tiltRms'), 1)} | ${f(med('headBob'), 2)} `
      + `| ${Number.isFinite(m1) ? m1 : `> ${values.evaluations}`} | ${f(median(mine.map((r) => r.seconds)), 0)} |`);
  }
  if (Number(values.pushes) > 0) {
    console.log(`\npushes: each final elite replayed under ${values.pushes} disturbances (replay --perturb-trials, seed 1), those of the walking elites counted`);
    for (const c of creatures) {
      const walking = rows.filter((r) => r.creature === c && walks(r.walk) && r.robustness);
      const up = walking.reduce((a, r) => a + r.robustness.stayedUp, 0), on = walking.reduce((a, r) => a + r.robustness.walking, 0);
      const all = walking.length * Number(values.pushes);
      if (!all) { console.log(`  ${c}: no walking elite`); continue; }
      console.log(`  ${c}: ${walking.length} walking elites; ${up} of ${all} disturbed replays stayed up the whole time (${f((100 * up) / all, 0)}%), ${on} still walking naturally (${f((100 * on) / all, 0)}%)`);
    }
  }
  if (values.terrain && Number(values.unseen) > 0) {
    console.log(`\nunseen ${values.terrain}: each final elite, bred on ${values['terrain-samples']} track(s) of its seed, replayed on ${values.unseen} tracks it never saw (seeds 1001 on)`);
    for (const c of creatures) {
      for (const r of rows.filter((x) => x.creature === c)) {
        const up = r.unseen.filter((u) => u.survived >= r.walk.seconds - 1e-9).length, on = r.unseen.filter((u) => u.natural && u.gait === 'walk').length;
        console.log(`  ${c} seed ${r.seed}: stayed up on ${up} of ${r.unseen.length}, walked on ${on} of ${r.unseen.length}`);
      }
    }
  }
  const human = rows.filter((r) => r.creature === 'human');
  if (human.length) {
    const t = median(human.map((r) => r.firstWalkSeconds ?? Infinity));
    console.log(`\nmedian wall time to the human's first walking elite: ${Number.isFinite(t) ? `${t.toFixed(0)} s` : 'not reached on half the seeds'} (goal <= 60 s; ${jobs} run(s) at once)`);
  }
}
