// skelevo replay: re-simulate an elite and say whether it scores what it
// recorded; on an unseen track, how it does there; under disturbances, how
// often it still gets there.
import {
  SkelevoError, describeEngine, replayEliteFile, measureRobustness, judgeWalk, bodySizes, runFile, goalWords, DEFAULT_BODY_RANGE,
} from '../../lib/internals.js';
import { Option } from 'commander';
import { integer } from '../parse.js';
import { printFitness, printGait, printWalk, printBody, termsOf } from '../print.js';
import { namingFlags } from '../exits.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('replay')
    .description('re-simulate an elite, print its fitness terms, and fail if they differ from the recorded ones')
    .argument('<file>', 'elite.json, or a run directory (its elite.json)')
    .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
    .option('--json', 'print one JSON object: the replay\'s fitness terms, gait metrics and outcome, for scripts and CI', false)
    .option('--terrain-seed <s>', 'replay on the elite\'s kind of terrain with this seed, an unseen track: says how it does there (no check against the recording)', integer(0))
    .option('--perturb-trials <n>', 'then replay it n more times under seeded disturbances (a push on the torso at 0.5–3 s, ground friction ±30%) and print the share that still reach the goal; render --perturb-trial k draws trial k', integer(1))
    .addOption(new Option('--perturb <n>', 'the same as --perturb-trials (its name before 0.2)').argParser(integer(1)).conflicts('perturbTrials').hideHelp())
    .option('--perturb-seed <s>', 'with --perturb-trials: the seed of those disturbances', integer(0), 1)
    .option('--cell <index>', 'replay the elite of this cell of a MAP-Elites archive.json (or of a run directory\'s), by its index in the grid', integer(0))
    .action((path, o, cmd) => replay(cli, path, o, cmd));
}

/**
 * @typedef {object} ReplayFlags  replay's flags, as commander parsed them
 * @property {string} [engine]
 * @property {boolean} json
 * @property {number} [terrainSeed]
 * @property {number} [perturbTrials]
 * @property {number} [perturb]
 * @property {number} perturbSeed
 * @property {number} [cell]
 */

/** @param {import('../program.js').Cli} cli @param {string} path @param {ReplayFlags} o @param {import('commander').Command} cmd */
async function replay(cli, path, o, cmd) {
  // a flag that would do nothing in this combination is refused, not ignored
  if (cmd.getOptionValueSource('perturbSeed') === 'cli' && !(o.perturbTrials ?? o.perturb)) {
    throw new SkelevoError('is for --perturb-trials (the disturbances of the disturbed replays): give --perturb-trials, or leave it out', { path: '--perturb-seed' });
  }
  // a run directory stands for its elite, as in render and plot
  const file = runFile(path, o.cell === undefined ? 'elite.json' : 'archive.json');
  const r = await namingFlags(() => replayEliteFile(file, { engine: o.engine, gait: true, terrainSeed: o.terrainSeed, cell: o.cell }));
  const { engine, elite } = r;
  const spec = elite.model.world.terrain;
  const terrain = { kind: spec.kind, seed: o.terrainSeed ?? spec.seed ?? null };
  const trials = o.perturbTrials ?? o.perturb;
  const robustness = trials ? await namingFlags(() => measureRobustness(elite, engine, { trials, seed: o.perturbSeed }), { trials: o.perturb ? '--perturb' : '--perturb-trials', seed: '--perturb-seed' }) : null;
  // judged as a viewer would: for the whole time, with the goal out of reach (not on an unseen track)
  const walk = r.unseen ? null : judgeWalk(elite, engine);
  const out = cli.out;
  // an evolved body is part of what was replayed: the drawn one is in the file beside it
  // the document passed its schema; one with a drawn model names how its body evolves
  const eliteDoc = /** @type {{ config: { body: string, bodyRange?: number } }} */ (elite.document);
  const body = elite.drawnModel ? {
    mode: eliteDoc.config.body, range: eliteDoc.config.bodyRange ?? DEFAULT_BODY_RANGE, drawn: bodySizes(elite.drawnModel), evolved: bodySizes(elite.model),
  } : null;
  if (o.json) {
    const { steps, goalReached, headTouched, maxDistance } = r.result;
    out.write(`${JSON.stringify({
      creature: elite.model.name, controller: elite.controller.kind, task: elite.config.task, terrain, unseen: r.unseen,
      fitness: r.result.fitness, gait: r.result.gait, walk, steps, goalReached, headTouched, maxDistance,
      matches: r.unseen ? null : r.matches, engine: engine.name, recordedEngine: elite.engine?.name ?? null,
      ...(robustness ? { robustness } : {}),
      ...(body ? { body: { ...body, range: eliteDoc.config.bodyRange } } : {}),
    })}\n`);
    return;
  }
  // "goal" means one thing: a climb's and a jump's are the task's; under locomotion the goal distance is a marker
  const words = goalWords(elite.config.task, elite.config.fitness);
  /** @param {boolean} ok */
  const reached = (ok) => (ok ? words.done : words.notDone);
  if (r.unseen) {
    out.write(`${elite.model.name} on ${terrain.kind} seed ${terrain.seed} (unseen): ${r.result.steps} steps, `
      + `${reached(r.result.goalReached)}, max distance ${r.result.maxDistance.toFixed(3)} m\n`);
    if (body) printBody(out, body);
    printFitness(out, r.result.fitness);
    printGait(out, /** @type {import('../../lib/gait/metrics.js').GaitMetrics} */ (r.result.gait), words); // replayed with gait: true
    printRobustness(out, robustness, words);
    return;
  }
  const rec = elite.engine ?? { name: 'an unrecorded engine', version: '?' };
  if (!r.sameEngine) cli.err.write(`note: recorded with ${describeEngine(rec)}, replaying with ${describeEngine(engine)}: results may differ\n`);
  out.write(`${elite.model.name}: ${r.result.steps} steps, head ${r.result.headTouched ? 'touched the ground' : 'kept off the ground'}, `
    + `${reached(r.result.goalReached)}, max distance ${r.result.maxDistance.toFixed(3)} m\n`);
  if (body) printBody(out, body);
  if (!r.sameEngine) {
    // Another engine is expected to differ: report how (the library did not fail it).
    out.write(`  ${'term'.padEnd(12)}${`recorded (${rec.name})`.padStart(22)}${`replayed (${engine.name})`.padStart(22)}${'difference'.padStart(14)}\n`);
    for (const k of termsOf(r.recorded)) {
      out.write(`  ${k.padEnd(12)}${r.recorded[k].toFixed(4).padStart(22)}${r.result.fitness[k].toFixed(4).padStart(22)}${(r.result.fitness[k] - r.recorded[k]).toFixed(4).padStart(14)}\n`);
    }
    out.write(r.matches ? 'fitness matches the recording exactly\n' : 'fitness differs on the other engine, as expected (see docs/adapters.md)\n');
    printRobustness(out, robustness, words);
    return;
  }
  printFitness(out, r.result.fitness);
  printGait(out, /** @type {import('../../lib/gait/metrics.js').GaitMetrics} */ (r.result.gait), words); // replayed with gait: true
  printWalk(out, walk, words);
  out.write('fitness matches the recording exactly\n');
  printRobustness(out, robustness, words);
}

/**
 * @param {{ write: (s: string) => unknown }} out
 * @param {import('../../lib/run/robustness.js').Robustness | null} robustness
 * @param {import('../../lib/fitness/goal-words.js').GoalWords} words
 */
function printRobustness(out, robustness, words) {
  if (!robustness) return;
  const { trials, reached, walked, seed, gait: g } = robustness;
  out.write(`robustness: ${reached} of ${trials} disturbed replays ${words.lineName === 'marker' ? 'passed the marker' : 'reached the goal'} (${((100 * reached) / trials).toFixed(0)}%), `
    + `${walked} walking upright (seed ${seed})\n`);
  out.write(`  mean upright ${g.upright.toFixed(3)}, largest maxTilt ${g.maxTilt.toFixed(1)}°, mean speed ${g.speed.toFixed(3)} m/s\n`);
  const w = robustness.walk;
  if (w) {
    const gaits = Object.entries(w.gaits).map(([k, n]) => `${k} ${n}`).join(', ');
    out.write(`  ${w.stayedUp} of ${trials} stayed up the whole time (${((100 * w.stayedUp) / trials).toFixed(0)}%), ${w.walking} still walking naturally (${((100 * w.walking) / trials).toFixed(0)}%); gaits: ${gaits}\n`);
  }
}
