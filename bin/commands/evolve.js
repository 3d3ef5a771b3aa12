// skelevo evolve: a run's flags to a prepared run, the run, its progress and
// its summary. The settings are the library's table (RUN_FLAGS); how a run
// starts, resumes or is refused, and every default, is the library's
// (prepareRun, runEvolution): this file reads flags and prints.
import { availableParallelism } from 'node:os';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { Option } from 'commander';
import {
  DEFAULT_ENGINE, DEFAULT_PRESET, POOL_DEFAULTS, listPresets, readConfigFile, configFromFlags, prepareRun, runEvolution,
  redactUrl, checkWorkers, maxWorkers, goalWords, DEFAULT_CONTROLLER,
} from '../../lib/internals.js';
import { integer, threadsOrAuto, runFlagOptions, givenRunFlags, directory } from '../parse.js';
import { printFitness, printWalk } from '../print.js';
import { namingFlags, EXIT_STOPPED } from '../exits.js';
import { createProgress } from '../progress.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  const cmd = program.command('evolve')
    .description('evolve a creature and write elite.json, generations.jsonl and config.json into --out')
    .addOption(new Option('--preset <name>', `built-in creature (${listPresets().join(', ')}; default ${DEFAULT_PRESET})`).conflicts('skeleton'))
    .option('--skeleton <file>', 'skeleton JSON file');
  for (const option of runFlagOptions()) cmd.addOption(option);
  cmd
    .option('--config <file>', 'run settings from a JSON file (a run\'s config.json, or a bare settings object); flags given here override it')
    .option('--engine <name|path>', `physics adapter: a built-in name or a module path (default: ${DEFAULT_ENGINE}; a resumed run's own)`)
    .addOption(new Option('--workers <n|auto>', `worker threads evaluating the population. auto: one per core (${availableParallelism()} here), never more than the population, started once the run is long enough to gain from them, `
      + `with the main thread evaluating until they are warm (the default); N: every evaluation on one of N workers, at most ${maxWorkers()} here (the larger of 8 and the cores), never more than the population; 1 evaluates inline`)
      .argParser(threadsOrAuto((n) => checkWorkers(n, '--workers'))))
    .addOption(new Option('--threads <n|auto>', 'the same as --workers (the word render and worker use)').argParser(threadsOrAuto((n) => checkWorkers(n, '--threads'))).conflicts('workers'))
    .option('--queue <url>', 'evaluate on `skelevo worker` processes through Redis (redis://HOST:PORT[/DB], rediss:// for TLS)')
    .option('--eval-timeout <ms>', `time limit of one evaluation on a worker, counted from its start: an evaluation that overruns it is stopped and run again, then marked failed (default: ${POOL_DEFAULTS.evaluationTimeout})`, integer(1))
    .option('--render-every <k>', 'render the elite to renders/generation-N.gif when it improves, at most every k generations (needs node-canvas)', integer(1))
    .option('--out <dir>', 'output directory (default: runs/<creature>-seed<seed>)', directory)
    .option('--resume <dir>', 'continue the run in <dir> from its checkpoint (same result as if it had never stopped)')
    .option('--checkpoint-every <k>', 'generations between checkpoints (default: 1)', integer(1))
    .option('--force', 'start over in a directory that holds a run (its files move to replaced-N/)', false)
    .option('--quiet', 'print only the final summary', false)
    .action((o, cmd) => evolve(cli, o, cmd));
}

/**
 * evolve's flags, as commander parsed them: these, and the run flags (RUN_FLAGS) by their attribute names.
 * @typedef {{
 *   preset?: string, skeleton?: string, config?: string, engine: string, workers: number | 'auto', threads?: number | 'auto',
 *   queue?: string, evalTimeout: number, renderEvery?: number, out?: string, resume?: string, checkpointEvery: number,
 *   force: boolean, quiet: boolean, terrain?: string, terrainSeed?: number,
 * } & Record<string, unknown>} EvolveFlags
 */

/** @param {import('../program.js').Cli} cli @param {EvolveFlags} o @param {import('commander').Command} cmd */
async function evolve(cli, o, cmd) {
  // Only what the user typed: defaults are the library's to apply, and a
  // resumed run must be told only what it may change.
  /** @param {string} k */
  const given = (k) => cmd.getOptionValueSource(k) === 'cli';
  const workers = o.threads ?? o.workers;
  // Only what the user typed: defaults are the library's to apply, and a
  // resumed run must be told only what it may change (prepareRun refuses the rest).
  const run = await namingFlags(() => prepareRun({
    preset: o.preset, skeleton: o.skeleton, outDir: o.out, force: o.force, resume: o.resume, engine: o.engine,
    terrain: o.terrain !== undefined || o.terrainSeed !== undefined ? { kind: o.terrain, seed: o.terrainSeed } : undefined,
    config: configFromFlags(givenRunFlags(cmd, o), o.config ? readConfigFile(o.config) : {}),
  }), { preset: '--preset', skeleton: '--skeleton', terrainSeed: '--terrain-seed' }, o.config);
  const controller = new AbortController();
  const onSignal = () => {
    if (controller.signal.aborted) process.exit(EXIT_STOPPED);
    controller.abort();
    cli.err.write('\nstopping: the files keep the last completed generation (press Ctrl-C again to quit now)\n');
  };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);
  /** @type {ReturnType<typeof createProgress> | null} */
  let progress = null;
  let result;
  try {
    result = await namingFlags(() => runEvolution({
      run, signal: controller.signal, workers, evaluationTimeout: o.evalTimeout, queue: o.queue,
      renderEvery: o.renderEvery ?? 0, checkpointEvery: o.checkpointEvery,
      onNotice: (message) => cli.err.write(`note: ${message}\n`),
      onStart: (r) => {
        if (r.archived) cli.err.write(`moved the earlier run's files to ${r.archived}\n`);
        if (!o.quiet) cli.err.write(`${startLine(r, o.queue)}\n`);
        progress = createProgress({ total: r.config.evaluations ?? r.config.generations, unit: r.config.evaluations ? 'evaluations' : 'generations', quiet: o.quiet, stream: cli.err });
      },
      onGeneration: (s) => progress?.update(s.report, s.evaluations),
    }), { workers: given('threads') ? '--threads' : '--workers' });
  } finally {
    // onStart may have set it: the checker does not see the callback run
    /** @type {ReturnType<typeof createProgress> | null} */ (progress)?.stop();
    process.off('SIGINT', onSignal);
    process.off('SIGTERM', onSignal);
  }
  printSummary(cli.out, run.model.name, result, run.config);
  if (result.stopped) {
    cli.err.write(`stopped after ${result.generations} completed generations\n`);
    cli.exitCode = EXIT_STOPPED;
  }
}

/**
 * What the run is, once everything is checked.
 * @param {Parameters<NonNullable<import('../../lib/node/runs/run.js').RunOptions['onStart']>>[0]} r
 * @param {string | undefined} queue
 */
function startLine(r, queue) {
  const controller = r.config.controller !== DEFAULT_CONTROLLER ? ` and the ${r.config.controller} controller` : '';
  const where = queue ? `queue workers via ${redactUrl(queue)}` : r.threads === 1 ? 'the main thread'
    : r.workers === 'auto' ? `up to ${r.threads} worker threads (auto: the main thread until they pay)` : `${r.threads} worker threads`;
  const recipe = r.config.fromRecipe ? `, recipe ${r.config.fromRecipe},` : '';
  return `evolving ${r.model.name} (${r.model.joints.length} joints, goal ${r.model.goal.distance} m)${recipe} with ${r.config.optimizer}${controller} `
    + `with ${r.engine.name} ${r.engine.version} on ${where}, `
    + `${r.resumed ? `resuming from its checkpoint in ${r.outDir}` : `seed ${r.config.seed}, into ${r.outDir}`}`;
}

/**
 * @param {{ write: (s: string) => unknown }} out
 * @param {string} name
 * @param {import('../../lib/node/runs/run.js').RunOnDisk} result
 * @param {import('../../lib/run/config.js').RunConfig} config
 */
function printSummary(out, name, result, config) {
  const e = result.elite;
  if (!e) return;
  // what reaching means is the task's (a jump's height, a climb's top), and under locomotion the line is a marker
  const words = goalWords(config.task, config.fitness);
  out.write(`${name}: elite fitness ${e.fitness.total.toFixed(2)} from generation ${e.generation}`
    + (e.walk ? `, ${e.walk.natural ? 'walks naturally' : 'does not walk naturally'}${result.firstNaturalGeneration === null ? '' : ` (the first natural elite came in generation ${result.firstNaturalGeneration})`}`
      : `, ${result.firstGoalGeneration === null ? words.notDone : `${words.first} in generation ${result.firstGoalGeneration}`}`)
    + ` (${result.generations} generations, ${result.evaluations} evaluations)\n`);
  printFitness(out, e.fitness);
  printWalk(out, e.walk, words);
  // an archive's pictures are drawn only where node-canvas is: named when they were
  const pictures = result.files.archive ? ['archive.png', 'gallery.gif'].map((f) => join(dirname(/** @type {string} */ (result.files.archive)), f)).filter((f) => existsSync(f)) : [];
  const written = [result.files.elite, result.files.generations, result.files.config, result.files.archive, ...pictures].filter(Boolean);
  out.write(`wrote ${written.join(', ')}\n`);
}
