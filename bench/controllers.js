#!/usr/bin/env node
// npm run bench:controllers: creatures × controllers × seeds with CMA-ES and
// the `natural` profile at one fixed budget of evaluations. For each run:
// whether its elite reached the goal, whether it walks (goal, upright ≥ 0.9,
// maxTilt ≤ 45°: lib/run/robustness.js, WALK), the evaluations to each (to the
// end of the generation whose elite first did it), and the share of
// disturbed replays (lib/simulation/perturbation.js, the replay stream: never the draws
// training used) that still reach the goal. A variant `KIND+ptK` breeds with
// --perturb-train K. Then the evaluation speed of `neural` against
// `open-loop`, measured in the same run: interleaved rounds over the same
// number of random individuals, physics steps per second, as a ratio.
// Runs are inline on one thread (results are the same on any number of
// threads: test/node/controller-runs.test.js), one after another.
//
// Usage: node bench/controllers.js [--creatures human,spider] [--variants open-loop,cpg,neural,cpg+pt3]
//   [--seeds 1-10] [--evaluations 3000] [--perturb 50] [--speed-rounds 5] [--hidden H] [--speed-only] [--markdown] [--out FILE]
import { parseArgs } from 'node:util';
import { writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import {
  evolve, loadPreset, loadEngine, createEliteDocument, measureRobustness, walks, simulate, randomGenes, createRandom,
  controllerGenes, controllerSpec, resolveConfig, simulationOptions,
} from '../lib/internals.js';
import { buildCreature, motorTorques } from '../lib/simulation/simulate.js';
import { createControllerFor } from '../lib/controllers/index.js';
import { bodyFacts } from '../lib/creature/body-facts.js';
import { createSenses } from '../lib/controllers/senses.js';
import { seedRange, median } from './support.js';

const { values } = parseArgs({
  options: {
    creatures: { type: 'string', default: 'human,spider' },
    variants: { type: 'string', default: 'open-loop,cpg,neural,open-loop+pt3,cpg+pt3' },
    seeds: { type: 'string', default: '1-10' },
    evaluations: { type: 'string', default: '3000' },
    perturb: { type: 'string', default: '50' },
    'speed-rounds': { type: 'string', default: '5' },
    hidden: { type: 'string' },
    'speed-only': { type: 'boolean', default: false },
    markdown: { type: 'boolean', default: false },
    out: { type: 'string' },
  },
});

const creatures = values.creatures.split(',');
const variants = (values['speed-only'] ? [] : values.variants.split(',')).map((v) => {
  const [kind, pt] = v.split('+pt');
  return { label: v, kind, perturbTrain: pt ? Number(pt) : 0 };
});
const seeds = seedRange(values.seeds);
const budget = Number(values.evaluations);
const trials = Number(values.perturb);
const engine = await loadEngine();
const fmt = (x, d = 0) => (x === null || x === undefined || Number.isNaN(x) ? '—' : Number.isFinite(x) ? x.toFixed(d) : `> ${budget}`);
const configOf = (kind, seed, perturbTrain) => ({
  seed, optimizer: 'cmaes', fitness: 'natural', evaluations: budget, controller: kind,
  ...(perturbTrain ? { perturbTrain } : {}),
  ...(kind === 'neural' && values.hidden !== undefined ? { neural: { hidden: Number(values.hidden) } } : {}),
});

console.log(`npm run bench:controllers: ${engine.name} ${engine.version}, CMA-ES, natural profile, ${budget} evaluations, seeds ${values.seeds}, `
  + `${trials} disturbed replays each; load average at start ${loadavg().map((l) => l.toFixed(2)).join(' ')}`);
const rows = [];
const t0 = performance.now();
for (const name of creatures) {
  const model = loadPreset(name);
  for (const { label, kind, perturbTrain } of variants) {
    for (const seed of seeds) {
      const t = performance.now();
      let toWalk = null;
      const run = await evolve({
        model, engine, workers: 1, config: configOf(kind, seed, perturbTrain),
        onGeneration: (s) => { if (toWalk === null && walks(s.elite)) toWalk = s.evaluations; },
      });
      const doc = createEliteDocument({ model, elite: run.elite, config: run.config, engine });
      const robust = trials > 0 ? measureRobustness(doc, engine, { trials, seed: 1 }) : null;
      const g = run.elite.gait;
      const row = {
        creature: name, variant: label, seed, goal: run.elite.goalReached, walks: walks(run.elite),
        toGoal: run.firstGoalEvaluations, toWalk, upright: g?.upright, maxTilt: g?.maxTilt, speed: g?.speed,
        reached: robust?.reached ?? null, walked: robust?.walked ?? null, seconds: (performance.now() - t) / 1000,
      };
      rows.push(row);
      console.log(`${name.padEnd(8)} ${label.padEnd(14)} seed ${String(seed).padStart(2)}  goal ${row.goal ? 'yes' : 'no '}  walks ${row.walks ? 'yes' : 'no '}`
        + `  to goal ${fmt(row.toGoal).padStart(5)}  to walk ${fmt(row.toWalk).padStart(5)}  upright ${fmt(row.upright, 2)}  maxTilt ${fmt(row.maxTilt, 1).padStart(5)}°`
        + `  disturbed at goal ${row.reached ?? '—'}/${trials}  (${row.seconds.toFixed(0)} s)`);
    }
  }
}

const summary = [];
for (const name of creatures) {
  for (const { label } of variants) {
    const rs = rows.filter((r) => r.creature === name && r.variant === label);
    summary.push({
      creature: name, variant: label, runs: rs.length,
      goal: rs.filter((r) => r.goal).length, walks: rs.filter((r) => r.walks).length,
      toGoal: median(rs.map((r) => r.toGoal ?? Infinity)), toWalk: median(rs.map((r) => r.toWalk ?? Infinity)),
      robust: trials > 0 ? rs.reduce((a, r) => a + r.reached, 0) / (rs.length * trials) : NaN,
      robustWalk: trials > 0 ? rs.reduce((a, r) => a + r.walked, 0) / (rs.length * trials) : NaN,
    });
  }
}

// Speed: neural against open-loop on the same creatures, interleaved rounds.
const speed = [];
const ROUNDS = Number(values['speed-rounds']);
for (const name of creatures) {
  const model = loadPreset(name);
  const sims = ['open-loop', 'neural'].map((kind) => {
    const config = resolveConfig(configOf(kind, 1, 0));
    const genes = controllerGenes(model, controllerSpec(config), bodyFacts(model));
    const r = createRandom(7);
    return { kind, sim: { ...simulationOptions(config), fitness: 'report', maxSteps: 600 }, chromosomes: Array.from({ length: 20 }, () => randomGenes(genes, r)) };
  });
  const rate = (s) => {
    const t = performance.now();
    let steps = 0;
    for (const c of s.chromosomes) steps += simulate(engine, model, c, s.sim).steps;
    return steps / ((performance.now() - t) / 1000);
  };
  const ratios = [];
  const rates = { 'open-loop': [], neural: [] };
  for (let round = -1; round < ROUNDS; round++) { // round −1 warms the JIT up
    const [a, b] = [rate(sims[0]), rate(sims[1])];
    if (round >= 0) { ratios.push(b / a); rates['open-loop'].push(a); rates.neural.push(b); }
  }
  speed.push({ creature: name, openLoop: median(rates['open-loop']), neural: median(rates.neural), ratio: median(ratios) });
}

// The controller's own cost per step against the physics step's, timed
// separately inside one loop (sensing, deciding and commanding the motors vs
// world.step()), on the same random individuals: what the controller adds,
// whatever the physics it leads to.
const cost = [];
for (const name of creatures) {
  const model = loadPreset(name);
  const row = { creature: name };
  for (const kind of ['open-loop', 'neural']) {
    const config = resolveConfig(configOf(kind, 1, 0));
    const spec = controllerSpec(config);
    const r = createRandom(7);
    let control = 0, physics = 0;
    for (let round = -1; round < ROUNDS; round++) {
      for (let i = 0; i < 10; i++) {
        const ctrl = /** @type {any} */ (createControllerFor(model, spec, randomGenes(controllerGenes(model, spec, bodyFacts(model)), r), bodyFacts(model)));
        const world = engine.createWorld({ gravity: model.world.gravity, timeStep: config.timeStep, velocityIterations: config.velocityIterations, positionIterations: config.positionIterations });
        const creature = buildCreature(world, model, ctrl, motorTorques(model, config.motorStrength));
        const n = creature.joints.length;
        const angles = new Float64Array(n), speeds = new Float64Array(n), motors = new Float64Array(n);
        const senses = ctrl.drive ? createSenses(world, creature, ctrl.needs, { bones: model.bones.length, timeStep: config.timeStep, angles, speeds }) : null;
        for (let k = 0; k < 600; k++) {
          const t0 = performance.now();
          for (let j = 0; j < n; j++) { angles[j] = world.getJointAngle(creature.joints[j]); speeds[j] = world.getJointSpeed(creature.joints[j]); }
          if (senses) { senses.read(); ctrl.drive(senses, motors); for (let j = 0; j < n; j++) world.setMotorSpeed(creature.joints[j], motors[j]); }
          else for (let j = 0; j < n; j++) world.setMotorSpeed(creature.joints[j], ctrl.update(j, angles[j], speeds[j]));
          const t1 = performance.now();
          world.step();
          const t2 = performance.now();
          if (round >= 0) { control += t1 - t0; physics += t2 - t1; }
        }
        world.destroy();
      }
    }
    row[kind] = { control, physics };
  }
  cost.push(row);
}

const lines = [];
const out = (s) => { lines.push(s); console.log(s); };
out('');
out(`summary (${seeds.length} seeds; medians count a seed that never got there as beyond the budget; disturbed: share of ${trials} replays per elite):`);
if (values.markdown) {
  out('| creature | controller | goal | walks | evaluations to goal | to walk | disturbed at goal | disturbed walking |');
  out('|---|---|---|---|---|---|---|---|');
}
for (const s of summary) {
  const cells = [s.creature, s.variant, `${s.goal}/${s.runs}`, `${s.walks}/${s.runs}`, fmt(s.toGoal), fmt(s.toWalk), `${fmt(100 * s.robust)}%`, `${fmt(100 * s.robustWalk)}%`];
  out(values.markdown ? `| ${cells.join(' | ')} |`
    : `${cells[0].padEnd(8)} ${cells[1].padEnd(14)} goal ${cells[2].padStart(5)}  walks ${cells[3].padStart(5)}  to goal ${cells[4].padStart(7)}  to walk ${cells[5].padStart(7)}  disturbed at goal ${cells[6].padStart(4)}  walking ${cells[7].padStart(4)}`);
}
out('');
out(`evaluation speed, neural / open-loop (physics steps per second, 20 random individuals × 600 steps, median of ${ROUNDS} interleaved rounds; target ≥ 0.75):`);
for (const s of speed) out(`${s.creature.padEnd(8)} open-loop ${s.openLoop.toFixed(0).padStart(7)} steps/s  neural ${s.neural.toFixed(0).padStart(7)} steps/s  ratio ${s.ratio.toFixed(3)}`);
out('');
out(`the controller's own cost per step (reading joints and senses, deciding, commanding the motors) against world.step()'s, 10 random individuals × 600 steps × ${ROUNDS} rounds:`);
for (const c of cost) {
  const share = (k) => c[k].control / c[k].physics;
  const perStep = (k, w) => (1000 * c[k][w]) / (10 * 600 * ROUNDS);
  out(`${c.creature.padEnd(8)} open-loop ${perStep('open-loop', 'control').toFixed(2)} µs/step (${(100 * share('open-loop')).toFixed(1)}% of its physics)  `
    + `neural ${perStep('neural', 'control').toFixed(2)} µs/step (${(100 * share('neural')).toFixed(1)}% of its physics, ${perStep('neural', 'physics').toFixed(1)} µs)  `
    + `neural's time per step / open-loop's ${((c.neural.control + c.neural.physics) / (c['open-loop'].control + c['open-loop'].physics)).toFixed(3)}`);
}
out(`(${((performance.now() - t0) / 1000).toFixed(0)} s in all; load average now ${loadavg().map((l) => l.toFixed(2)).join(' ')})`);
if (values.out) writeFileSync(values.out, `${JSON.stringify({ rows, summary, speed, cost }, null, 2)}\n`);
