#!/usr/bin/env node
// npm run bench:optimizers: every creature × optimizer × seed at one fixed
// budget of evaluations, and how often and how fast each optimizer reaches
// the goal. Runs are inline on one thread (the results are the same on any
// number of threads; see test/determinism.test.js), one after another.
//
// Usage: node bench/optimizers.js [--creatures a,b] [--optimizers ga,cmaes,map-elites]
//   [--seeds 1-10] [--evaluations 6000] [--stop-at-goal] [--fitness PROFILE] [--markdown] [--out FILE]
//
// Evaluations to the goal are counted to the end of the generation in which
// the elite first reached it (generations.jsonl's `evaluations` summed to its
// first line with goalReached). A median over seeds counts a seed that never
// reached the goal as beyond the budget. The gait columns are the final
// elite's gait metrics (lib/gait/metrics.js), medians over the seeds at the goal.
import { parseArgs } from 'node:util';
import { writeFileSync } from 'node:fs';
import { evolve, listPresets, loadPreset, loadEngine } from '../lib/index.js';
import { seedRange, median } from './support.js';

const { values } = parseArgs({
  options: {
    creatures: { type: 'string' },
    optimizers: { type: 'string', default: 'ga,cmaes,map-elites' },
    seeds: { type: 'string', default: '1-10' },
    evaluations: { type: 'string', default: '6000' },
    'stop-at-goal': { type: 'boolean', default: false },
    fitness: { type: 'string' },
    markdown: { type: 'boolean', default: false },
    out: { type: 'string' },
  },
});

const creatures = values.creatures ? values.creatures.split(',') : listPresets();
const optimizers = values.optimizers.split(',');
const seeds = seedRange(values.seeds);
const budget = Number(values.evaluations);
const engine = await loadEngine();

const gaitOf = (elite) => elite?.gait ?? elite?.details?.gait ?? null;
const fmt = (x, d = 0) => (x === null || x === undefined || Number.isNaN(x) ? '—' : Number.isFinite(x) ? x.toFixed(d) : `> ${budget}`);

const rows = [];
const t0 = performance.now();
for (const name of creatures) {
  const model = loadPreset(name);
  for (const optimizer of optimizers) {
    for (const seed of seeds) {
      const t = performance.now();
      const config = { seed, optimizer, evaluations: budget, stopAtGoal: values['stop-at-goal'], ...(values.fitness ? { fitness: values.fitness } : {}) };
      const run = await evolve({ model, engine, workers: 1, config });
      const last = run.reports.at(-1);
      const gait = gaitOf(run.elite);
      // how far the final elite got: the profile's progress term as a share (natural), or the report's distance
      const f = run.elite.fitness;
      const w = run.config.fitnessWeights;
      const progress = f.progress !== undefined && w.progress ? f.progress / w.progress : f.distance !== undefined && w.goal ? f.distance / w.goal : null;
      const row = {
        creature: name, optimizer, seed,
        goal: run.firstGoalEvaluations !== null,
        toGoal: run.firstGoalEvaluations,
        evaluations: run.evaluations,
        elite: run.elite.fitness.total,
        progress,
        upright: gait?.upright ?? null,
        maxTilt: gait?.maxTilt ?? null,
        speed: gait?.speed ?? null,
        coverage: last.coverage ?? null,
        cells: last.cells ?? null,
        restarts: last.restarts ?? null,
        seconds: (performance.now() - t) / 1000,
      };
      rows.push(row);
      if (!values.markdown) {
        console.log([name, optimizer, seed, row.goal ? `goal at ${row.toGoal}` : 'no goal', `elite ${row.elite.toFixed(1)}`,
          row.coverage !== null ? `coverage ${row.coverage.toFixed(2)}` : '', row.restarts !== null ? `restarts ${row.restarts}` : '',
          `${row.seconds.toFixed(1)} s`].filter(Boolean).join('\t'));
      }
    }
  }
}

// Goal-reaching cells of MAP-Elites' archive come from its last report; the
// archive itself is in a run directory when run through the CLI.
const summary = [];
for (const name of creatures) {
  for (const optimizer of optimizers) {
    const mine = rows.filter((r) => r.creature === name && r.optimizer === optimizer);
    const reached = mine.filter((r) => r.goal);
    const gaits = reached.map((r) => r);
    // "walks": the gait issue's bar, goal reached upright (≥ 0.9) without tilting past 45°
    const walks = mine.filter((r) => r.goal && r.upright !== null && r.upright >= 0.9 && r.maxTilt <= 45).length;
    summary.push({
      creature: name, optimizer,
      reached: `${reached.length}/${mine.length}`,
      walks: mine.some((r) => r.upright !== null) ? `${walks}/${mine.length}` : '—',
      median: median(mine.map((r) => (r.goal ? r.toGoal : Infinity))),
      progress: median(mine.map((r) => r.progress).filter((v) => v !== null)),
      upright: median(gaits.map((r) => r.upright).filter((v) => v !== null)),
      maxTilt: median(gaits.map((r) => r.maxTilt).filter((v) => v !== null)),
      speed: median(gaits.map((r) => r.speed).filter((v) => v !== null)),
      coverage: optimizer === 'map-elites' ? median(mine.map((r) => r.coverage)) : NaN,
      seconds: mine.reduce((a, r) => a + r.seconds, 0),
    });
  }
}

const lines = [];
lines.push(`${creatures.length} creatures × ${optimizers.length} optimizers × seeds ${values.seeds}, ${budget} evaluations each${values['stop-at-goal'] ? ', stopped at the goal' : ''}${values.fitness ? `, fitness ${values.fitness}` : ''}, ${engine.name} ${engine.version}`);
lines.push('');
lines.push('| creature | optimizer | reached the goal | median evaluations to goal | progress | walks | upright | maxTilt (°) | speed (m/s) | archive coverage | seconds |');
lines.push('|---|---|---|---|---|---|---|---|---|---|---|');
for (const s of summary) {
  lines.push(`| ${s.creature} | ${s.optimizer} | ${s.reached} | ${fmt(s.median)} | ${fmt(s.progress, 2)} | ${s.walks} | ${fmt(s.upright, 2)} | ${fmt(s.maxTilt, 0)} | ${fmt(s.speed, 2)} | ${Number.isNaN(s.coverage) ? '—' : `${(s.coverage * 100).toFixed(0)} %`} | ${s.seconds.toFixed(0)} |`);
}
lines.push('');
lines.push('"progress": median over all seeds of how far the final elite got, as a share of the goal (the natural profile counts only progress made upright). Gait columns: medians over the seeds that reached the goal, of the final elite. "walks": goal, upright ≥ 0.9 and maxTilt ≤ 45° (the gait issue\'s bar).');
lines.push('');
// The issue's targets, checked against the numbers above.
const get = (c, o) => summary.find((s) => s.creature === c && s.optimizer === o);
if (optimizers.includes('cmaes')) {
  for (const c of creatures) {
    const cma = get(c, 'cmaes');
    const ga = optimizers.includes('ga') ? get(c, 'ga') : null;
    const all = cma.reached.split('/')[0] === cma.reached.split('/')[1];
    const half = ga ? Number.isFinite(cma.median) && cma.median <= ga.median / 2 : null;
    lines.push(`- ${c}: CMA-ES reached the goal on ${cma.reached} seeds${ga ? `; median ${fmt(cma.median)} against the GA's ${fmt(ga.median)} (${half ? 'at most half: met' : 'more than half: not met'})` : ''}${all ? '' : ' (not every seed: not met)'}`);
  }
}
if (creatures.includes('chain')) {
  const best = optimizers.map((o) => get('chain', o)).sort((a, b) => Number(b.reached.split('/')[0]) - Number(a.reached.split('/')[0]))[0];
  lines.push(`- chain: best ${best.optimizer}, ${best.reached} seeds at the goal (target: at least 8 of 10)`);
}
lines.push(`\ntotal ${((performance.now() - t0) / 60000).toFixed(1)} min`);
const text = lines.join('\n');
console.log(values.markdown ? text : `\n${text}`);
if (values.out) writeFileSync(values.out, `${text}\n`);
