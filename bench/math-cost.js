#!/usr/bin/env node
// What computing with lib/math costs against Math: 200 human evaluations
// under the walk recipe's settings (locomotion, simbicon), each round once
// with this tree's lib and once with a baseline tree's (a checkout from before
// lib/math), interleaved, in one process; the median of the rounds' time
// ratios. Both must give the same fitness to the bit (on Node 20, lib/math
// is Math). With an elite.json, its chromosome is 10 of the 200 (a walker
// lasts its whole evaluation; random chromosomes mostly fall early).
//
//   mkdir /tmp/base && git archive 663f501 | tar -x -C /tmp/base && ln -s "$PWD/node_modules" /tmp/base/
//   node bench/math-cost.js /tmp/base [ELITE.json] [ROUNDS]
import { readFileSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [base, eliteFile, rounds = '9'] = process.argv.slice(2);
if (!base) throw new Error('usage: node bench/math-cost.js BASELINE_TREE [ELITE.json] [ROUNDS]');
// Trees before lib/internals.js exported everything from lib/index.js.
const entry = (root) => pathToFileURL(resolve(root, existsSync(resolve(root, 'lib/internals.js')) ? 'lib/internals.js' : 'lib/index.js')).href;
const A = await import(entry(new URL('../', import.meta.url).pathname));
const B = await import(entry(base));
const elite = eliteFile ? JSON.parse(readFileSync(eliteFile, 'utf8')) : null;
const ROUNDS = Number(rounds);

const setup = async (L) => {
  const engine = await L.loadEngine();
  const model = L.loadPreset('human');
  const config = L.resolveConfig(elite?.config ?? { fitness: 'locomotion', controller: 'simbicon', optimizer: 'cmaes', seed: 1 });
  const genes = L.controllerGenes(model, L.controllerSpec(config), L.bodyFacts?.(model));
  const r = L.createRandom(99);
  const chromosomes = [...(elite ? Array(10).fill(elite.chromosome) : []), ...Array.from({ length: elite ? 190 : 200 }, () => L.randomGenes(genes, r))];
  return { L, engine, model, sim: L.simulationOptions(config), chromosomes };
};
const run = (s) => {
  const t = performance.now();
  let steps = 0;
  const f = [];
  for (const c of s.chromosomes) { const r = s.L.simulate(s.engine, s.model, c, s.sim); steps += r.steps; f.push(r.fitness.total); }
  return { ms: performance.now() - t, steps, f };
};

const ours = await setup(A);
const theirs = await setup(B);
const ratios = [];
let same = true, steps = 0, msOurs = 0, msTheirs = 0;
for (let k = 0; k < ROUNDS; k++) {
  // alternate which goes first, so neither always gets the warmer caches
  const [x, y] = k % 2 ? [theirs, ours] : [ours, theirs];
  const rx = run(x), ry = run(y);
  const [ro, rt] = k % 2 ? [ry, rx] : [rx, ry];
  ratios.push(ro.ms / rt.ms); msOurs += ro.ms; msTheirs += rt.ms; steps = ro.steps;
  same &&= ro.f.every((v, i) => Object.is(v, rt.f[i]));
}
ratios.sort((p, q) => p - q);
console.log(JSON.stringify({
  evaluations: ours.chromosomes.length, rounds: ROUNDS, stepsPerRound: steps, libMathMs: Math.round(msOurs), mathMs: Math.round(msTheirs),
  medianRatio: Number(ratios[ROUNDS >> 1].toFixed(3)), ratios: ratios.map((r) => Number(r.toFixed(3))), sameFitness: same,
}));
