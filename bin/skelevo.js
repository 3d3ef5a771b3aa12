#!/usr/bin/env node
// The skelevo command line: parses flags, calls the library, prints, and
// turns errors into one line and their class's exit code (0 ok, 1 runtime
// failure, 2 bad usage or bad input, 130 stopped by a signal). Run policy
// (resume rules, engines, files) lives in the library, not here.
import { Command, InvalidArgumentError, Option, CommanderError } from 'commander';
import { spawn } from 'node:child_process';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import {
  DEFAULT_CONFIG, DEFAULT_ENGINE, BUILTIN_ADAPTERS, SkelevoError, VERSION, describeEngine,
  listPresets, loadPreset, loadSkeletonFile, loadEngine, runEvolution, readEliteFile, replayEliteFile, engineForElite,
  bodyLength, POOL_DEFAULTS, TERRAIN_KINDS, TASK_NAMES, withTerrain, startStudio, checkAdapter, startQueueWorker, PROFILES, readConfigFile,
  CONTROLLER_NAMES, measureRobustness, disturbedReplay, BODY_MODES, DEFAULT_BODY_RANGE, bodySizes,
  RENDER_DEFAULTS, prepareReplay, renderGif, renderPngSequence, readGenerations, plotGenerations, goalLevelOf, validateFile,
  findGaitLoop, LOOP_DEFAULTS, LOCOMOTION_DEFAULTS, judgeWalk, WALK_BARS, writeAnimationFiles, renderSvgSequence, renderSpriteSheet, SPRITE_STYLE, readRunElites, renderFilm, FILM_DEFAULTS, runFile,
  redactUrl, checkWorkers, maxWorkers, OPTIMIZER_NAMES, SELECTIONS, checkEnvironment,
} from '../lib/index.js';
import { createProgress } from './progress.js';

// A reader that stops reading (`skelevo replay … | head`) is not an error:
// what it wanted has been written, and the rest has nowhere to go.
process.stdout.on('error', (e) => {
  if (/** @type {NodeJS.ErrnoException} */ (e).code === 'EPIPE') process.exit(0);
  throw e;
});

const EXIT_USAGE = 2;
const EXIT_STOPPED = 130;

const integer = (min) => (value) => {
  const n = Number(value);
  if (!/^-?\d+$/.test(value.trim()) || !Number.isSafeInteger(n) || n < min) {
    throw new InvalidArgumentError(`expected an integer >= ${min}, got "${value}"`);
  }
  return n;
};
const real = (min, max) => (value) => {
  const n = Number(value);
  if (value.trim() === '' || !Number.isFinite(n) || n < min || n > max) {
    throw new InvalidArgumentError(`expected a number in [${min}, ${max}], got "${value}"`);
  }
  return n;
};
const positive = (value) => {
  const n = Number(value);
  if (value.trim() === '' || !Number.isFinite(n) || n <= 0) throw new InvalidArgumentError(`expected a number > 0, got "${value}"`);
  return n;
};

const fmt = (x) => (Number.isInteger(x) ? String(x) : x.toFixed(2));

/** A fitness's terms in print order: the profile's, then the total. */
const termsOf = (f) => [...Object.keys(f).filter((k) => k !== 'total'), 'total'];

/** The gait metrics, one per line, in their units. */
function printGait(out, g) {
  const n = (x, d) => (x === null ? '—' : x.toFixed(d));
  out.write('gait:\n');
  out.write(`  upright     ${n(g.upright, 3)}  (share of steps with the head at 60% of its height or more)\n`);
  out.write(`  maxTilt     ${n(g.maxTilt, 1)}°  (largest torso rotation)\n`);
  out.write(`  speed       ${n(g.speed, 3)} m/s\n`);
  out.write(`  stepsToGoal ${g.stepsToGoal ?? '— (not reached)'}\n`);
  out.write(`  costOfTransport ${n(g.costOfTransport, 3)}\n`);
  out.write(`  period      ${g.period === null ? '— (not periodic)' : `${g.period.toFixed(3)} s`}\n`);
  const duty = Object.entries(g.dutyFactors).map(([b, d]) => `${b} ${d.toFixed(2)}`).join(', ');
  out.write(`  dutyFactors ${duty || '— (no bone touched the ground)'}\n`);
}

/** The walk verdict, each field against its bar. */
function printWalk(out, w) {
  if (!w) return;
  const n = (x, d) => (x === null ? '—' : x.toFixed(d));
  const b = WALK_BARS;
  out.write(`walk over ${w.seconds} s with the goal out of reach: ${w.natural ? 'natural' : 'not natural'}${w.headRidesLow ? ' (its head rides on the ground: head contact and height are not judged)' : ''}\n`);
  out.write(`  survived    ${n(w.survived, 2)} s  (of ${w.seconds})\n`);
  out.write(`  froude      ${n(w.froude, 3)}  (${b.froudeMin} to ${b.froudeMax}: v²/(g h) of the torso's mean speed after ${b.settle} s)\n`);
  out.write(`  tiltRms     ${w.tiltRms === null ? '—' : `${n(w.tiltRms, 1)}°`}  (at most ${b.tiltRms}°)\n`);
  out.write(`  headBob     ${n(w.headBob, 3)}  (at most ${b.headBob} of the head's starting height)\n`);
  out.write(`  headLow     ${n(w.headLow, 3)}  (at least ${b.headLow})\n`);
  out.write(`  loopSeam    ${w.loopSeam === null ? '— (no gait cycle)' : `${(w.loopSeam * 100).toFixed(2)}%`}  (at most ${b.loopSeam * 100}% of its size)\n`);
}

function printFitness(out, f) {
  for (const k of termsOf(f)) out.write(`  ${k.padEnd(12)}${f[k].toFixed(4).padStart(14)}\n`);
}

/** A replay's gait loop, reported on stdout; a refusal names the elite's file. */
function gaitLoopOf(replay, file, tolerance) {
  let loop;
  try {
    loop = findGaitLoop(replay.trajectory, { tolerance });
  } catch (e) {
    if (e instanceof SkelevoError) e.file ??= file;
    throw e;
  }
  process.stdout.write(`gait loop: frames ${loop.startFrame}–${loop.startFrame + loop.length} of the replay (${(loop.startFrame * replay.trajectory.timeStep).toFixed(2)} s on), `
    + `${loop.cycles} cycle${loop.cycles === 1 ? '' : 's'} of ${loop.period.toFixed(3)} s, ${loop.duration.toFixed(3)} s a pass, ${loop.speed.toFixed(3)} m/s; `
    + `seam pose error ${(loop.seamError * 1000).toFixed(1)} mm = ${((loop.seamError / loop.size) * 100).toFixed(2)}% of the creature's size `
    + `(${(loop.relativeSeamError * 100).toFixed(2)}% with the motion through the seam, tolerance ${(tolerance * 100).toFixed(1)}%)\n`);
  return loop;
}

/** Library options by the flag that sets them, so that an error about one names what the user typed. */
const FLAGS = {
  seed: '--seed', generations: '--generations', populationSize: '--population', mutationRate: '--mutation-rate', elites: '--elites',
  maxSteps: '--steps', motorStrength: '--motor-strength', stopAtGoal: '--stop-at-goal', engine: '--engine', workers: '--workers',
  evaluationTimeout: '--eval-timeout', queue: '--queue', renderEvery: '--render-every', checkpointEvery: '--checkpoint-every',
  optimizer: '--optimizer', evaluations: '--evaluations', 'cmaes.populationSize': '--population', selection: '--selection', fitness: '--fitness',
  terrain: '--terrain', terrainSeed: '--terrain-seed', task: '--task', terrainSamples: '--terrain-samples',
  controller: '--controller', perturbTrain: '--perturb-train', lockDuration: '--lock-duration', 'locomotion.seconds': '--seconds', 'locomotion.froude': '--froude',
  body: '--body', bodyRange: '--body-range',
};

const program = new Command()
  .name('skelevo')
  .description('Evolve 2D skeletal creatures with a genetic algorithm on real physics.')
  .version(VERSION)
  .showHelpAfterError('(run with --help for usage)')
  .configureOutput({ outputError: (str, write) => write(str) })
  .exitOverride();

program.command('evolve')
  .description('evolve a creature and write elite.json, generations.jsonl and config.json into --out')
  .addOption(new Option('--preset <name>', `built-in creature (${listPresets().join(', ')})`).conflicts('skeleton'))
  .option('--skeleton <file>', 'skeleton JSON file')
  .option('--generations <n>', 'generations to run', integer(1), DEFAULT_CONFIG.generations)
  .option('--population <n>', 'individuals per generation, elites included; for CMA-ES the population of its first run, by default 4 + ⌊3 ln n⌋; for MAP-Elites its batch', integer(2), DEFAULT_CONFIG.populationSize)
  .option('--mutation-rate <r>', 'per-gene probability of resampling', real(0, 1), DEFAULT_CONFIG.mutationRate)
  .option('--elites <k>', 'best-of-run individuals carried over unchanged', integer(0), DEFAULT_CONFIG.elites)
  .option('--seed <s>', 'random seed, an integer', integer(0), DEFAULT_CONFIG.seed)
  .addOption(new Option('--optimizer <name>', 'the search: the report\'s genetic algorithm, CMA-ES, or MAP-Elites (an archive of many different gaits; see docs/optimizers.md)')
    .choices(OPTIMIZER_NAMES).default(DEFAULT_CONFIG.optimizer))
  .addOption(new Option('--controller <kind>', 'what drives the joints: the report\'s open loop, a central pattern generator with tilt feedback, or a small neural network (see docs/controllers.md); settings go in --config')
    .choices(CONTROLLER_NAMES).default(DEFAULT_CONFIG.controller))
  .addOption(new Option('--body <mode>', 'whether the body evolves too: the drawn body, each bone\'s length, width and joint place as genes, or those with mirrored limbs kept equal (see docs/morphology.md)')
    .choices(BODY_MODES).default('fixed'))
  .option('--body-range <r>', `with an evolving body: how far its sizes may stray from the drawn ones, as a share (default ${DEFAULT_BODY_RANGE}: ±${DEFAULT_BODY_RANGE * 100}%)`, real(0, 1))
  .option('--perturb-train <k>', 'score each individual by the worst of k disturbed trials (a push on the torso, ground friction ±30%), to breed robust gaits', integer(0))
  .option('--evaluations <n>', 'a budget of evaluations, for every optimizer: the run ends after the generation that reaches it (given alone, it is the only limit)', integer(1))
  .option('--steps <n>', 'physics steps per evaluation, 60 per simulated second', integer(1), DEFAULT_CONFIG.maxSteps)
  .option('--motor-strength <x>', 'motor torque scale (see README, "Motors")', positive, DEFAULT_CONFIG.motorStrength)
  .option('--stop-at-goal', 'stop at the first generation whose elite reaches the goal', false)
  .addOption(new Option('--selection <kind>', 'how the GA picks parents (roulette is the report\'s; see docs/fitness.md)').choices(Object.keys(SELECTIONS)).default(DEFAULT_CONFIG.selection))
  .option('--fitness <profile>', `fitness profile: ${Object.keys(PROFILES).join(', ')} (see docs/fitness.md); a profile of your own goes in --config`, 'report')
  .option('--seconds <s>', `with --fitness locomotion: seconds every evaluation lasts, unless the creature falls first (default ${LOCOMOTION_DEFAULTS.seconds})`, positive)
  .option('--froude <F>', `with --fitness locomotion: the target speed as a Froude number v²/(g h), h the torso's starting height; people walk near 0.25 (default ${LOCOMOTION_DEFAULTS.froude})`, positive)
  .option('--terrain <kind>', `the ground, over the skeleton's own: ${TERRAIN_KINDS.filter((k) => k !== 'polyline').join(', ')} (sizes in the creature's body lengths; a polyline goes in the skeleton, see README "Terrain")`)
  .option('--terrain-seed <s>', 'the seed of a seeded terrain (hills, stairs, gaps, stumps, course)', integer(0))
  .option('--task <kind>', `what the creature is asked to do: ${TASK_NAMES.join(', ')} (see docs/tasks.md)`)
  .option('--terrain-samples <k>', 'score each individual over k terrain seeds (the terrain\'s seed and the ones after it), to breed for a kind of ground rather than one track', integer(1))
  .option('--config <file>', 'run settings from a JSON file (a run\'s config.json, or a bare settings object); flags given here override it')
  .option('--engine <name|path>', 'physics adapter: a built-in name or a module path', DEFAULT_ENGINE)
  .option('--workers <n|auto>', `worker threads evaluating the population. auto: one per core (${availableParallelism()} here), never more than the population, started once the run is long enough to gain from them, `
    + `with the main thread evaluating until they are warm; N: every evaluation on one of N workers, at most ${maxWorkers()} here (the larger of 8 and the cores), never more than the population; 1 evaluates inline`,
    (v) => {
      if (v.trim() === 'auto') return 'auto';
      if (!/^\s*\d+\s*$/.test(v)) throw new InvalidArgumentError(`expected an integer >= 1 or "auto", got "${v}"`);
      return checkWorkers(integer(1)(v), '--workers');
    }, 'auto')
  .option('--queue <url>', 'evaluate on `skelevo worker` processes through Redis (redis://HOST:PORT[/DB], rediss:// for TLS)')
  .option('--eval-timeout <ms>', 'time limit of one evaluation on a worker, counted from its start: an evaluation that overruns it is stopped and run again, then marked failed', integer(1), POOL_DEFAULTS.evaluationTimeout)
  .option('--render-every <k>', 'render the elite to renders/generation-N.gif when it improves, at most every k generations (needs node-canvas)', integer(1))
  .option('--out <dir>', 'output directory (default: runs/<creature>-seed<seed>)')
  .option('--resume <dir>', 'continue the run in <dir> from its checkpoint (same result as if it had never stopped)')
  .option('--checkpoint-every <k>', 'generations between checkpoints', integer(1), 1)
  .option('--force', 'start over in a directory that holds a run (its files move to replaced-N/)', false)
  .option('--quiet', 'print only the final summary', false)
  .action(async (o, cmd) => {
    // Only what the user typed: defaults are the library's to apply, and a
    // resumed run must be told only what it may change.
    const given = (k) => cmd.getOptionValueSource(k) === 'cli';
    const pick = (pairs) => Object.fromEntries(pairs.filter(([flag]) => given(flag)).map(([flag, key]) => [key, o[flag]]));
    const config = {
      ...(o.config ? readConfigFile(o.config) : {}),
      ...pick([['seed', 'seed'], ['generations', 'generations'], ['population', 'populationSize'], ['mutationRate', 'mutationRate'],
        ['elites', 'elites'], ['steps', 'maxSteps'], ['motorStrength', 'motorStrength'], ['stopAtGoal', 'stopAtGoal'], ['fitness', 'fitness'], ['selection', 'selection'],
        ['task', 'task'], ['terrainSamples', 'terrainSamples'], ['optimizer', 'optimizer'], ['evaluations', 'evaluations'],
        ['controller', 'controller'], ['perturbTrain', 'perturbTrain'], ['body', 'body'], ['bodyRange', 'bodyRange']]),
    };
    // The locomotion profile's own settings.
    if (given('seconds') || given('froude')) {
      config.locomotion = { ...config.locomotion, ...(given('seconds') ? { seconds: o.seconds } : {}), ...(given('froude') ? { froude: o.froude } : {}) };
    }
    // CMA-ES sizes its own population; --population sets its first one.
    if (config.optimizer === 'cmaes' && given('population')) {
      config.cmaes = { ...config.cmaes, populationSize: config.populationSize };
      delete config.populationSize;
    }
    if (o.resume && (o.preset || o.skeleton || o.out || o.force || o.terrain || o.terrainSeed !== undefined)) {
      const flag = o.preset ? '--preset' : o.skeleton ? '--skeleton' : o.out ? '--out' : o.force ? '--force' : o.terrain ? '--terrain' : '--terrain-seed';
      throw new SkelevoError('cannot be combined with --resume: a resumed run keeps its own skeleton, terrain and directory', { path: flag });
    }
    let model;
    try {
      model = o.resume ? undefined : withTerrain(o.skeleton ? loadSkeletonFile(o.skeleton) : loadPreset(o.preset ?? 'mudfish'), { kind: o.terrain, seed: o.terrainSeed });
    } catch (e) {
      if (e instanceof SkelevoError && !e.file && FLAGS[e.path]) e.path = FLAGS[e.path];
      throw e;
    }
    const controller = new AbortController();
    const onSignal = () => {
      if (controller.signal.aborted) process.exit(EXIT_STOPPED);
      controller.abort();
      process.stderr.write('\nstopping: the files keep the last completed generation (press Ctrl-C again to quit now)\n');
    };
    process.on('SIGINT', onSignal);
    process.on('SIGTERM', onSignal);
    /** @type {ReturnType<typeof createProgress> | null} */
    let progress = null;
    let name = model?.name;
    let result;
    try {
      result = await runEvolution({
        model, config, outDir: o.resume ?? o.out, resume: Boolean(o.resume), force: o.force,
        engine: given('engine') || !o.resume ? o.engine : undefined,
        signal: controller.signal, workers: o.workers, evaluationTimeout: o.evalTimeout, queue: o.queue,
        renderEvery: o.renderEvery ?? 0, render: { width: 480, height: 270 }, checkpointEvery: o.checkpointEvery,
        onNotice: (message) => process.stderr.write(`note: ${message}\n`),
        onStart: (run) => {
          name = run.model.name;
          if (run.archived) process.stderr.write(`moved the earlier run's files to ${run.archived}\n`);
          if (!o.quiet) process.stderr.write(`evolving ${run.model.name} (${run.model.joints.length} joints, goal ${run.model.goal.distance} m) with ${run.config.optimizer}${run.config.controller !== 'open-loop' ? ` and the ${run.config.controller} controller` : ''} `
            + `with ${run.engine.name} ${run.engine.version} on ${o.queue ? `queue workers via ${redactUrl(o.queue)}` : run.threads === 1 ? 'the main thread'
              : o.workers === 'auto' ? `up to ${run.threads} worker threads (auto: the main thread until they pay)` : `${run.threads} worker threads`}, `
            + `${run.resumed ? `resuming from its checkpoint in ${run.outDir}` : `seed ${run.config.seed}, into ${run.outDir}`}\n`);
          progress = createProgress({ total: run.config.evaluations ?? run.config.generations, unit: run.config.evaluations ? 'evaluations' : 'generations', quiet: o.quiet, stream: process.stderr });
        },
        onGeneration: (s) => progress?.update(s.report, s.evaluations),
      });
    } catch (e) {
      // An option's error names the flag the user typed (a file's error keeps its field).
      if (e instanceof SkelevoError && !e.file && FLAGS[e.path]) e.path = FLAGS[e.path];
      throw e;
    } finally {
      progress?.stop();
      process.off('SIGINT', onSignal);
      process.off('SIGTERM', onSignal);
    }
    const e = result.elite;
    if (e) {
      process.stdout.write(`${name}: elite fitness ${e.fitness.total.toFixed(2)} from generation ${e.generation}`
        + (e.walk ? `, ${e.walk.natural ? 'walks naturally' : 'does not walk naturally'}${result.firstNaturalGeneration === null ? '' : ` (the first natural elite came in generation ${result.firstNaturalGeneration})`}`
          : `, goal ${result.firstGoalGeneration === null ? 'not reached' : `first reached in generation ${result.firstGoalGeneration}`}`)
        + ` (${result.generations} generations, ${result.evaluations} evaluations)\n`);
      printFitness(process.stdout, e.fitness);
      printWalk(process.stdout, e.walk);
      process.stdout.write(`wrote ${result.files.elite}, ${result.files.generations}, ${result.files.config}${result.files.archive ? `, ${result.files.archive}` : ''}\n`);
    }
    if (result.stopped) {
      process.stderr.write(`stopped after ${result.generations} completed generations\n`);
      process.exitCode = EXIT_STOPPED;
    }
  });

program.command('replay')
  .description('re-simulate an elite, print its fitness terms, and fail if they differ from the recorded ones')
  .argument('<file>', 'elite.json, or a run directory (its elite.json)')
  .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
  .option('--json', 'print one JSON object: the replay\'s fitness terms, gait metrics and outcome, for scripts and CI', false)
  .option('--terrain-seed <s>', 'replay on the elite\'s kind of terrain with this seed, an unseen track: says how it does there (no check against the recording)', integer(0))
  .option('--perturb <n>', 'then replay it n more times under seeded disturbances (a push on the torso at 0.5–3 s, ground friction ±30%) and print the share that still reach the goal', integer(1))
  .option('--perturb-seed <s>', 'seed of those disturbances', integer(0), 1)
  .action(async (path, o) => {
    // a run directory stands for its elite, as in render and plot
    const file = runFile(path, 'elite.json');
    let r;
    try {
      r = await replayEliteFile(file, { engine: o.engine, gait: true, terrainSeed: o.terrainSeed });
    } catch (e) {
      if (e instanceof SkelevoError && e.path === 'terrainSeed') e.path = '--terrain-seed';
      throw e;
    }
    const { engine, elite } = r;
    const spec = elite.model.world.terrain;
    const terrain = { kind: spec.kind, seed: o.terrainSeed ?? spec.seed ?? null };
    const robustness = o.perturb ? measureRobustness(elite, engine, { trials: o.perturb, seed: o.perturbSeed }) : null;
    // judged as a viewer would: for the whole time, with the goal out of reach (not on an unseen track)
    const walk = r.unseen ? null : judgeWalk(elite, engine);
    if (o.json) {
      const { steps, goalReached, headTouched, maxDistance } = r.result;
      process.stdout.write(`${JSON.stringify({
        creature: elite.model.name, controller: elite.controller.kind, task: elite.config.task, terrain, unseen: r.unseen,
        fitness: r.result.fitness, gait: r.result.gait, walk, steps, goalReached, headTouched, maxDistance,
        matches: r.unseen ? null : r.matches, engine: engine.name, recordedEngine: elite.engine?.name ?? null,
        ...(robustness ? { robustness } : {}),
        ...(elite.drawnModel ? { body: { mode: elite.document.body.mode, range: elite.document.body.range, drawn: bodySizes(elite.drawnModel), evolved: bodySizes(elite.model) } } : {}),
      })}\n`);
      return;
    }
    const printRobustness = () => {
      if (!robustness) return;
      const { trials, reached, walked, seed, gait: g } = robustness;
      process.stdout.write(`robustness: ${reached} of ${trials} disturbed replays reached the goal (${((100 * reached) / trials).toFixed(0)}%), `
        + `${walked} walking upright (seed ${seed})\n`);
      process.stdout.write(`  mean upright ${g.upright.toFixed(3)}, largest maxTilt ${g.maxTilt.toFixed(1)}°, mean speed ${g.speed.toFixed(3)} m/s\n`);
    };
    if (r.unseen) {
      process.stdout.write(`${elite.model.name} on ${terrain.kind} seed ${terrain.seed} (unseen): ${r.result.steps} steps, `
        + `${elite.config.task === 'distance' ? 'goal' : `task ${elite.config.task}`} ${r.result.goalReached ? 'reached' : 'not reached'}, max distance ${r.result.maxDistance.toFixed(3)} m\n`);
      printFitness(process.stdout, r.result.fitness);
      printGait(process.stdout, r.result.gait);
      printRobustness();
      return;
    }
    const rec = elite.engine ?? { name: 'an unrecorded engine', version: '?' };
    if (!r.sameEngine) {
      process.stderr.write(`note: recorded with ${describeEngine(rec)}, replaying with ${describeEngine(engine)}: results may differ\n`);
    }
    process.stdout.write(`${elite.model.name}: ${r.result.steps} steps, head ${r.result.headTouched ? 'touched the ground' : 'kept off the ground'}, `
      + `${elite.config.task === 'distance' ? 'goal' : `task ${elite.config.task}`} ${r.result.goalReached ? 'reached' : 'not reached'}, max distance ${r.result.maxDistance.toFixed(3)} m\n`);
    if (!r.sameEngine) {
      // Another engine is expected to differ: report how (the library did not fail it).
      process.stdout.write(`  ${'term'.padEnd(12)}${`recorded (${rec.name})`.padStart(22)}${`replayed (${engine.name})`.padStart(22)}${'difference'.padStart(14)}\n`);
      for (const k of termsOf(r.recorded)) {
        process.stdout.write(`  ${k.padEnd(12)}${r.recorded[k].toFixed(4).padStart(22)}${r.result.fitness[k].toFixed(4).padStart(22)}${(r.result.fitness[k] - r.recorded[k]).toFixed(4).padStart(14)}\n`);
      }
      process.stdout.write(r.matches ? 'fitness matches the recording exactly\n' : 'fitness differs on the other engine, as expected (see docs/adapters.md)\n');
      printRobustness();
      return;
    }
    printFitness(process.stdout, r.result.fitness);
    printGait(process.stdout, r.result.gait);
    printWalk(process.stdout, walk);
    process.stdout.write('fitness matches the recording exactly\n');
    printRobustness();
  });

program.command('render')
  .description('re-simulate an elite, check its fitness, and render it: PNG or SVG frames, an animated GIF, or a sprite sheet; '
    + 'with --loop one seamless gait cycle in place; with --film every improved elite of a run')
  .argument('<path>', 'elite.json, or a run directory (its elite.json)')
  .requiredOption('--out <dir>', 'output directory')
  .addOption(new Option('--format <format>', 'what to write: PNG frames, a GIF, both, SVG frames, or a sprite sheet (PNG atlas + TexturePacker JSON hash)')
    .choices(['png', 'gif', 'both', 'svg', 'spritesheet']).default('gif'))
  .option('--loop', 'one seamless gait cycle (or a few) in place, camera moving with the torso; refused when the motion has no cycle', false)
  .option('--seam-tolerance <share>', 'with --loop: the largest seam pose error accepted, as a share of the creature\'s size', (v) => real(0.0001, 1)(v), LOOP_DEFAULTS.tolerance)
  .option('--film', 'every improved elite of the run directory, in order, labelled with generation and fitness, into film.gif', false)
  .option('--film-seconds <s>', 'with --film: seconds of each elite\'s replay', positive, FILM_DEFAULTS.seconds)
  .option('--fps <n>', 'frames per second of simulated time', integer(1), RENDER_DEFAULTS.fps)
  .option('--width <px>', 'image (or sprite frame) width', integer(16))
  .option('--height <px>', 'image (or sprite frame) height', integer(16))
  .option('--columns <n>', 'sprite sheet: frames per row (default: a near-square atlas)', integer(1))
  .option('--opaque', 'sprite sheet: draw the sky and ground behind each frame (default: the creature alone, on transparency)', false)
  .option('--transparent', 'PNG and SVG frames: the creature alone, on transparency', false)
  .option('--hold <s>', 'seconds to hold the last frame', (v) => real(0, 60)(v), RENDER_DEFAULTS.holdEnd)
  .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
  .option('--threads <n|auto>', 'threads drawing the frames (auto: one per core once the render is big enough to gain from them); the files are the same on any number',
    (v) => {
      if (v.trim() === 'auto') return 'auto';
      if (!/^\s*\d+\s*$/.test(v)) throw new InvalidArgumentError(`expected an integer >= 1 or "auto", got "${v}"`);
      return integer(1)(v);
    }, 'auto')
  .option('--perturb-trial <k>', 'render disturbed replay k (1-based) of `replay --perturb`, after checking the undisturbed one', integer(1))
  .option('--perturb-seed <s>', 'seed of the disturbances', integer(0), 1)
  .action(async (path, o, cmd) => {
    const given = (k) => cmd.getOptionValueSource(k) === 'cli';
    if (o.film) {
      for (const flag of ['loop', 'columns', 'opaque', 'transparent', 'perturbTrial']) if (o[flag]) throw new SkelevoError('cannot be combined with --film', { path: `--${flag.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}` });
      if (given('format') && o.format !== 'gif') throw new SkelevoError('a film is a GIF: give --format gif or none', { path: '--format' });
      const { elites, complete } = readRunElites(path);
      if (!complete) process.stderr.write(`note: ${path} holds no elites.jsonl (a run from before skelevo kept every improved elite): the film has its last elite only\n`);
      const engine = await engineForElite(elites.at(-1), o.engine);
      const file = join(o.out, 'film.gif');
      const r = await renderFilm(elites, engine, file, {
        seconds: o.filmSeconds, fps: o.fps, threads: o.threads, ...(given('hold') ? { holdEnd: o.hold } : {}),
        ...(o.width ? { width: o.width } : {}), ...(o.height ? { height: o.height } : {}),
      });
      process.stdout.write(`wrote ${file} (${r.elites} elites, ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB)\n`);
      return;
    }
    // flags that do not go together, before any simulating
    if (o.transparent && !['png', 'svg'].includes(o.format)) throw new SkelevoError('is for PNG and SVG frames (a sprite sheet is transparent unless --opaque; a GIF cannot be)', { path: '--transparent' });
    if (o.format !== 'spritesheet' && (o.columns || o.opaque)) throw new SkelevoError('is for --format spritesheet', { path: o.columns ? '--columns' : '--opaque' });
    const file = runFile(path, 'elite.json');
    const elite = readEliteFile(file);
    const engine = await engineForElite(elite, o.engine);
    let replay = prepareReplay(elite, engine, { file, pastTheGoal: o.loop && !o.perturbTrial });
    if (o.perturbTrial) {
      const { result, perturbation: p } = disturbedReplay(elite, engine, { trial: o.perturbTrial - 1, seed: o.perturbSeed, recordEvery: 1 });
      replay = { ...replay, trajectory: result.trajectory, fitness: result.fitness };
      process.stdout.write(`disturbed replay ${o.perturbTrial} (seed ${o.perturbSeed}): pushed ${p.pushImpulse[0] > 0 ? 'forwards' : 'backwards'} at ${(p.pushStep * elite.config.timeStep).toFixed(2)} s, `
        + `friction ×${p.frictionScale.toFixed(2)}; goal ${result.goalReached ? 'reached' : 'not reached'}\n`);
    }
    /** @type {import('../lib/node/render/render.js').DrawOptions} */
    const options = {
      fps: o.fps, width: o.width ?? RENDER_DEFAULTS.width, height: o.height ?? RENDER_DEFAULTS.height, holdEnd: o.hold,
      ...(o.transparent ? { style: SPRITE_STYLE } : {}),
    };
    if (o.loop) options.loop = gaitLoopOf(replay, file, o.seamTolerance);
    if (o.format === 'spritesheet') {
      const size = { width: o.width ?? 256, height: o.height ?? 256 };
      const r = await renderSpriteSheet(replay, join(o.out, 'spritesheet.png'), { ...options, ...size, columns: o.columns, transparent: !o.opaque });
      process.stdout.write(`wrote ${r.image} (${r.frames} frames of ${size.width}×${size.height} px in ${r.columns} columns, ${r.size.w}×${r.size.h} px) and ${r.atlas}\n`);
      return;
    }
    if (o.format === 'svg') {
      const r = await renderSvgSequence(replay, o.out, options);
      process.stdout.write(`wrote ${r.frames} frames to ${join(o.out, 'frame-00001.svg')} …\n`);
      return;
    }
    const fileOptions = { ...options, threads: o.threads };
    if (o.format !== 'gif') {
      const r = await renderPngSequence(replay, o.out, fileOptions);
      process.stdout.write(`wrote ${r.frames} frames to ${join(o.out, 'frame-00001.png')} …\n`);
    }
    if (o.format !== 'png') {
      const gif = join(o.out, o.loop ? 'loop.gif' : 'replay.gif');
      const r = await renderGif(replay, gif, fileOptions);
      process.stdout.write(`wrote ${gif} (${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB)\n`);
    }
  });

program.command('export-animation')
  .description('re-simulate an elite, check its fitness, and write its bones\' keyframes: animation.json (skelevo\'s format, docs/animation.md) and animation.spine.json (Spine JSON)')
  .argument('<path>', 'elite.json, or a run directory (its elite.json)')
  .requiredOption('--out <dir>', 'output directory')
  .option('--loop', 'one seamless gait cycle, in place (as render --loop cuts it); refused when the motion has no cycle', false)
  .option('--seam-tolerance <share>', 'with --loop: the largest seam pose error accepted, as a share of the creature\'s size', (v) => real(0.0001, 1)(v), LOOP_DEFAULTS.tolerance)
  .option('--position-tolerance <m>', 'keep only the keys needed to re-create every frame within this many metres (0: every frame)', (v) => real(0, 10)(v), 0)
  .option('--rotation-tolerance <deg>', 'and within this many degrees (0: every frame)', (v) => real(0, 180)(v), 0)
  .option('--scale <px>', 'Spine units per metre', positive, 100)
  .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
  .action(async (path, o) => {
    const file = runFile(path, 'elite.json');
    const elite = readEliteFile(file);
    const replay = prepareReplay(elite, await engineForElite(elite, o.engine), { file, pastTheGoal: o.loop });
    const loop = o.loop ? gaitLoopOf(replay, file, o.seamTolerance) : null;
    const r = writeAnimationFiles(replay, o.out, { loop, position: o.positionTolerance, rotation: (o.rotationTolerance * Math.PI) / 180, scale: o.scale });
    process.stdout.write(`wrote ${r.files.join(' and ')} (${r.doc.bones.length} bones, ${r.doc.frames} frames over ${r.doc.duration.toFixed(2)} s; `
      + `${r.keys} keys, ${r.spineKeys} Spine keys)\n`);
  });

program.command('plot')
  .description('plot elite, best, mean and worst fitness per generation to a PNG, and the elite\'s gait below when the run measured it')
  .argument('<path>', 'generations.jsonl, or a run directory (its generations.jsonl)')
  .requiredOption('--out <file>', 'PNG file to write')
  .option('--width <px>', 'image width', integer(100), 900)
  .option('--height <px>', 'image height (default 500, or 700 with the gait panel)', integer(100))
  .option('--title <text>', 'chart title', 'fitness per generation')
  .action(async (path, o) => {
    const file = runFile(path, 'generations.jsonl');
    const generations = readGenerations(file);
    await plotGenerations(generations, o.out, { width: o.width, height: o.height, title: o.title, goal: goalLevelOf(file) });
    process.stdout.write(`wrote ${o.out} (${generations.length} generations)\n`);
  });

program.command('check-adapter')
  .description('run the physics adapter conformance suite against an adapter module')
  .argument('<adapter>', 'a built-in adapter name or the path of an adapter module')
  .action(async (spec) => {
    const engine = await loadEngine(spec);
    const results = checkAdapter(engine);
    for (const r of results) {
      process.stdout.write(`${r.ok ? 'ok  ' : 'FAIL'} ${r.name}${r.ok ? '' : `\n     ${r.error}`}\n`);
    }
    const failed = results.filter((r) => !r.ok).length;
    process.stdout.write(`${engine.name} ${engine.version}: ${results.length - failed} passed, ${failed} failed\n`);
    // the adapter is the user's input, as a skeleton file is: a failing one is exit 2, like any input skelevo refuses
    if (failed) process.exitCode = EXIT_USAGE;
  });

program.command('studio')
  .description('open the browser studio: draw a skeleton, evolve it live, play and export its elites')
  .option('--port <n>', 'port on 127.0.0.1 (0: any free port)', integer(0), 0)
  .option('--open', 'open it in the default browser', false)
  .option('--runs <dir>', 'where runs started in the studio are written', 'runs')
  .option('--engine <name|path>', 'physics adapter', DEFAULT_ENGINE)
  .option('--workers <n>', `worker threads every run evaluates on, shared (default: one per core, ${availableParallelism()} here)`, (v) => checkWorkers(integer(1)(v), '--workers'))
  .option('--max-runs <n>', `runs going at once; one more is refused with a 503 (default: one per core, ${availableParallelism()} here)`, integer(1))
  .action(async (o) => {
    let studio;
    try {
      studio = await startStudio({
        port: o.port, runsDir: o.runs, engine: o.engine, workers: o.workers, maxRuns: o.maxRuns,
        onError: (e, r) => process.stderr.write(`skelevo studio: ${r.method} ${r.url}: ${/** @type {any} */ (e)?.stack ?? e}\n`),
      });
    } catch (e) {
      if (e instanceof SkelevoError && e.path === 'maxRuns') e.path = '--max-runs';
      throw e;
    }
    process.stdout.write(`skelevo studio on ${studio.url} (loopback only; Ctrl-C to stop)\n`);
    if (o.open) {
      const opener = process.platform === 'darwin' ? 'open' : process.platform === 'win32' ? 'start' : 'xdg-open';
      spawn(opener, [studio.url], { stdio: 'ignore', detached: true, shell: process.platform === 'win32' }).on('error', () => {
        process.stderr.write(`could not start a browser: open ${studio.url} yourself\n`);
      }).unref();
    }
    await new Promise((resolve) => {
      const stop = () => { process.off('SIGINT', stop); process.off('SIGTERM', stop); resolve(); };
      process.on('SIGINT', stop);
      process.on('SIGTERM', stop);
    });
    await studio.close();
  });

program.command('worker')
  .description('take evaluation jobs from a Redis queue (skelevo evolve --queue) and evaluate them here')
  .requiredOption('--queue <url>', 'redis://HOST:PORT[/DB] or rediss://… (a password in the URL is never printed)')
  .option('--concurrency <n>', 'jobs taken at once (default: twice --threads, so that no thread idles at the end of a job)', integer(1))
  .option('--threads <n>', 'worker threads evaluating each job on this machine', integer(1), availableParallelism())
  .option('--lock-duration <ms>', 'a job whose worker stops renewing its lock this long is re-run elsewhere', integer(500), 30_000)
  .option('--eval-timeout <ms>', 'time limit of one evaluation: one that overruns it is stopped and counts as failed; SIGTERM waits at most this long for the jobs under way', integer(1), POOL_DEFAULTS.evaluationTimeout)
  .option('--engine <path>', 'also run jobs of runs on this adapter module (relative to this directory; repeatable). '
    + `Built in: ${Object.keys(BUILTIN_ADAPTERS).join(', ')}. A run names its engine by adapter name, never by path`, (v, all = []) => [...all, v])
  .action(async (o) => {
    const log = (line) => process.stderr.write(`${new Date().toISOString()} ${line}\n`);
    let w;
    try {
      w = await startQueueWorker({
        url: o.queue, engines: o.engine ?? [], concurrency: o.concurrency ?? 2 * o.threads, threads: o.threads,
        lockDuration: o.lockDuration, evaluationTimeout: o.evalTimeout, log,
      });
    } catch (e) {
      if (e instanceof SkelevoError && !e.file && FLAGS[e.path]) e.path = FLAGS[e.path];
      throw e;
    }
    await new Promise((resolve) => {
      const stop = () => {
        process.off('SIGINT', stop);
        process.off('SIGTERM', stop);
        // a second signal stops at once
        process.once('SIGINT', () => process.exit(EXIT_STOPPED));
        process.once('SIGTERM', () => process.exit(EXIT_STOPPED));
        resolve();
      };
      process.on('SIGINT', stop);
      process.on('SIGTERM', stop);
    });
    log(`stopping: finishing the jobs under way (for at most ${o.evalTimeout} ms, --eval-timeout)`);
    await w.close();
  });

program.command('doctor')
  .description('check what this machine can do with skelevo: Node and npm, the physics engine, node-canvas, Chromium and Redis, with the command that fixes each thing missing')
  .option('--queue <url>', 'the Redis to try (default: redis://127.0.0.1:6379)')
  .action(async (o) => {
    const { checks, ok } = await checkEnvironment({ redisUrl: o.queue });
    const width = Math.max(...checks.map((c) => c.name.length));
    for (const c of checks) {
      process.stdout.write(`${c.ok ? 'ok     ' : c.core ? 'FAIL   ' : 'missing'} ${c.name.padEnd(width)}  ${c.detail}\n`);
      if (c.fix) process.stdout.write(`        ${' '.repeat(width)}  fix: ${c.fix}\n`);
    }
    const missing = checks.filter((c) => !c.ok);
    process.stdout.write(ok
      ? `skelevo works here${missing.length ? ` (without ${missing.map((c) => c.name).join(', ')})` : ', with everything'}\n`
      : `skelevo cannot run here: fix ${missing.filter((c) => c.core).map((c) => c.name).join(', ')} first\n`);
    if (!ok) process.exitCode = 1;
  });

program.command('presets')
  .description('list the built-in creatures')
  .action(() => {
    for (const name of listPresets()) {
      const m = loadPreset(name);
      process.stdout.write(`${name.padEnd(10)} ${String(m.joints.length).padStart(2)} joints, ${m.bones.length} bones, `
        + `body ${fmt(bodyLength(m))} m, goal ${m.goal.distance} m  ${m.document.description ?? ''}\n`);
    }
  });

program.command('validate')
  .description('check a skeleton, elite, config or checkpoint file')
  .argument('<file>', 'a JSON file skelevo reads')
  .action((file) => {
    process.stdout.write(`${file}: ${validateFile(file).summary}\n`);
  });

try {
  await program.parseAsync(process.argv);
} catch (e) {
  if (e instanceof CommanderError) {
    // Commander already printed its message (or the help / version text).
    process.exitCode = e.exitCode === 0 ? 0 : EXIT_USAGE;
  } else if (e instanceof SkelevoError) {
    process.stderr.write(`skelevo: ${e}\n`);
    process.exitCode = e.exitCode;
  } else {
    process.stderr.write(`skelevo: internal error (please report it): ${e?.stack ?? e}\n`);
    process.exitCode = 1;
  }
}
