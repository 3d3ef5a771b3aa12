#!/usr/bin/env node
// The skelevo command line: parses flags, calls the library, prints, and
// turns errors into one line and an exit code (0 ok, 1 runtime failure,
// 2 bad usage or bad input). Nothing here simulates or evolves by itself.
import { Command, InvalidArgumentError, Option, CommanderError } from 'commander';
import { spawn } from 'node:child_process';
import { startStudio } from '../lib/node/studio/server.js';
import { redactUrl } from '../lib/node/queue/redact.js';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import {
  DEFAULT_CONFIG, DEFAULT_ENGINE, BUILTIN_ADAPTERS, SkelevoError, ReplayMismatchError, VERSION,
  listPresets, loadPreset, loadSkeletonFile, loadEngine, runEvolution, replayElite, readEliteFile,
  parseEliteDocument, bodyLength, POOL_DEFAULTS,
  RENDER_DEFAULTS, prepareReplay, renderGif, renderPngSequence, readGenerations, plotGenerations,
  readCheckpoint, holdsRun, archiveRun, validateFile, startQueueWorker,
} from '../lib/index.js';
import { createProgress } from './progress.js';
import { checkAdapter } from '../lib/node/conformance.js';

const EXIT_RUNTIME = 1;
const EXIT_USAGE = 2;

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

function printFitness(out, f) {
  for (const k of ['distance', 'backtrack', 'headContact', 'time', 'total']) out.write(`  ${k.padEnd(12)}${f[k].toFixed(4).padStart(14)}\n`);
}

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
  .option('--population <n>', 'individuals per generation, elites included', integer(2), DEFAULT_CONFIG.populationSize)
  .option('--mutation-rate <r>', 'per-gene probability of resampling', real(0, 1), DEFAULT_CONFIG.mutationRate)
  .option('--elites <k>', 'best-of-run individuals carried over unchanged', integer(0), DEFAULT_CONFIG.elites)
  .option('--seed <s>', 'random seed, an integer', integer(0), DEFAULT_CONFIG.seed)
  .option('--steps <n>', 'physics steps per evaluation, 60 per simulated second', integer(1), DEFAULT_CONFIG.maxSteps)
  .option('--motor-strength <x>', 'motor torque scale (see README, "Motors")', positive, DEFAULT_CONFIG.motorStrength)
  .option('--stop-at-goal', 'stop at the first generation whose elite reaches the goal', false)
  .option('--engine <name|path>', 'physics adapter: a built-in name or a module path', DEFAULT_ENGINE)
  .option('--workers <n>', 'worker threads evaluating the population; 1 evaluates inline', integer(1), availableParallelism())
  .option('--queue <url>', 'evaluate on `skelevo worker` processes through Redis (redis://HOST:PORT[/DB], rediss:// for TLS)')
  .option('--eval-timeout <ms>', 'time limit of one evaluation on a worker before it is stopped and retried', integer(1), POOL_DEFAULTS.evaluationTimeout)
  .option('--render-every <k>', 'render the elite to renders/generation-N.gif when it improves, at most every k generations (needs node-canvas)', integer(1))
  .option('--out <dir>', 'output directory (default: runs/<creature>-seed<seed>)')
  .option('--resume <dir>', 'continue the run in <dir> from its checkpoint (same result as if it had never stopped)')
  .option('--checkpoint-every <k>', 'generations between checkpoints', integer(1), 1)
  .option('--force', 'start over in a directory that holds a run (its files move to replaced-N/)', false)
  .option('--quiet', 'print only the final summary', false)
  .action(async (o, cmd) => {
    const fromCli = (k) => cmd.getOptionValueSource(k) === 'cli';
    if (o.resume) {
      const clash = ['preset', 'skeleton', 'population', 'mutationRate', 'elites', 'seed', 'steps', 'motorStrength', 'stopAtGoal', 'out', 'force']
        .find((k) => fromCli(k));
      if (clash) throw new SkelevoError(`cannot be combined with --resume: a resumed run keeps its own settings (only --generations, --workers and --eval-timeout may be given)`, { path: `--${clash.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}` });
    }
    let model;
    let outDir;
    let engineSpec = o.engine;
    if (o.resume) {
      const cp = readCheckpoint(o.resume);
      model = cp.model;
      outDir = o.resume;
      if (!fromCli('engine')) engineSpec = cp.doc.engine.name;
    } else {
      if (!o.preset && !o.skeleton) o.preset = 'mudfish';
      model = o.preset ? loadPreset(o.preset) : loadSkeletonFile(o.skeleton);
      outDir = o.out ?? join('runs', `${model.name}-seed${o.seed}`);
      if (holdsRun(outDir) && !o.force) {
        throw new SkelevoError('already holds a run: pass --resume to continue it, --force to start over (its files move to replaced-N/), or choose another --out', { file: outDir });
      }
    }
    const engine = await loadEngine(engineSpec);
    if (o.force && !o.resume) {
      const moved = archiveRun(outDir);
      if (moved) process.stderr.write(`moved the earlier run's files to ${moved}\n`);
    }
    const config = o.resume
      ? (fromCli('generations') ? { generations: o.generations } : {})
      : {
        seed: o.seed, generations: o.generations, populationSize: o.population, mutationRate: o.mutationRate,
        elites: o.elites, maxSteps: o.steps, motorStrength: o.motorStrength, stopAtGoal: o.stopAtGoal,
      };
    const controller = new AbortController();
    const onSignal = () => {
      if (controller.signal.aborted) process.exit(130);
      controller.abort();
      process.stderr.write('\nstopping: the files keep the last completed generation (press Ctrl-C again to quit now)\n');
    };
    process.on('SIGINT', onSignal);
    process.on('SIGTERM', onSignal);
    const progress = createProgress({ total: o.resume && !fromCli('generations') ? readCheckpoint(o.resume).config.generations : o.generations, quiet: o.quiet, stream: process.stderr });
    process.stderr.write(`evolving ${model.name} (${model.joints.length} joints, goal ${model.goal.distance} m) `
      + `with ${engine.name} ${engine.version} on ${o.queue ? `queue workers via ${redactUrl(o.queue)}` : o.workers === 1 ? 'the main thread' : `${o.workers} worker threads`}, `
      + `${o.resume ? `resuming from its checkpoint in ${outDir}` : `seed ${o.seed}, into ${outDir}`}\n`);
    let result;
    try {
      result = await runEvolution({
        model, engine, config, outDir, signal: controller.signal, workers: o.workers, evaluationTimeout: o.evalTimeout,
        queue: o.queue, engineSpec,
        renderEvery: o.renderEvery ?? 0, render: { width: 480, height: 270 },
        resume: Boolean(o.resume), checkpointEvery: o.checkpointEvery,
        onGeneration: (s) => progress.update(s.report),
      });
    } finally {
      progress.stop();
      process.off('SIGINT', onSignal);
      process.off('SIGTERM', onSignal);
    }
    const e = result.elite;
    if (e) {
      process.stdout.write(`${model.name}: elite fitness ${e.fitness.total.toFixed(2)} from generation ${e.generation}`
        + `, goal ${result.firstGoalGeneration === null ? 'not reached' : `first reached in generation ${result.firstGoalGeneration}`}`
        + ` (${result.generations} generations)\n`);
      printFitness(process.stdout, e.fitness);
      process.stdout.write(`wrote ${result.files.elite}, ${result.files.generations}, ${result.files.config}\n`);
    }
    if (result.stopped) {
      process.stderr.write(`stopped after ${result.generations} completed generations\n`);
      process.exitCode = 130;
    }
  });

program.command('replay')
  .description('re-simulate an elite, print its fitness terms, and fail if they differ from the recorded ones')
  .argument('<file>', 'elite.json')
  .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
  .action(async (file, o) => {
    const doc = readEliteFile(file);
    const parsed = parseEliteDocument(doc, { file });
    const engine = await loadEngine(o.engine ?? parsed.engine?.name ?? DEFAULT_ENGINE);
    const rec = parsed.engine ?? {};
    if (rec.name !== engine.name || rec.version !== engine.version || (rec.build && rec.build !== engine.build)) {
      process.stderr.write(`note: recorded with ${rec.name} ${rec.version}${rec.build ? ` (${rec.build})` : ''}, `
        + `replaying with ${engine.name} ${engine.version}${engine.build ? ` (${engine.build})` : ''}: results may differ\n`);
    }
    const r = replayElite(doc, engine, { file });
    process.stdout.write(`${parsed.model.name}: ${r.result.steps} steps, head ${r.result.headTouched ? 'touched the ground' : 'kept off the ground'}, `
      + `goal ${r.result.goalReached ? 'reached' : 'not reached'}, max distance ${r.result.maxDistance.toFixed(3)} m\n`);
    const otherEngine = rec.name !== engine.name || rec.version !== engine.version || (rec.build ?? engine.build) !== engine.build;
    if (otherEngine) {
      // Another engine is expected to differ: report how, do not fail.
      process.stdout.write(`  ${'term'.padEnd(12)}${`recorded (${rec.name})`.padStart(22)}${`replayed (${engine.name})`.padStart(22)}${'difference'.padStart(14)}\n`);
      for (const k of ['distance', 'backtrack', 'headContact', 'time', 'total']) {
        process.stdout.write(`  ${k.padEnd(12)}${r.recorded[k].toFixed(4).padStart(22)}${r.result.fitness[k].toFixed(4).padStart(22)}${(r.result.fitness[k] - r.recorded[k]).toFixed(4).padStart(14)}\n`);
      }
      process.stdout.write(r.matches ? 'fitness matches the recording exactly\n' : 'fitness differs on the other engine, as expected (see docs/adapters.md)\n');
      return;
    }
    printFitness(process.stdout, r.result.fitness);
    if (!r.matches) {
      const diff = r.differences.map((d) => `${d.term} recorded ${d.recorded}, replayed ${d.replayed}`).join('; ');
      throw new ReplayMismatchError(`fitness differs from the recording: ${diff}`, { file });
    }
    process.stdout.write('fitness matches the recording exactly\n');
  });

program.command('render')
  .description('re-simulate an elite, check its fitness, and render it to PNG frames and/or an animated GIF')
  .argument('<file>', 'elite.json')
  .requiredOption('--out <dir>', 'output directory')
  .addOption(new Option('--format <format>', 'what to write').choices(['png', 'gif', 'both']).default('gif'))
  .option('--fps <n>', 'frames per second of simulated time', integer(1), RENDER_DEFAULTS.fps)
  .option('--width <px>', 'image width', integer(16), RENDER_DEFAULTS.width)
  .option('--height <px>', 'image height', integer(16), RENDER_DEFAULTS.height)
  .option('--hold <s>', 'seconds to hold the last frame', (v) => real(0, 60)(v), RENDER_DEFAULTS.holdEnd)
  .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
  .action(async (file, o) => {
    const doc = readEliteFile(file);
    const parsed = parseEliteDocument(doc, { file });
    const engine = await loadEngine(o.engine ?? parsed.engine?.name ?? DEFAULT_ENGINE);
    const replay = prepareReplay(doc, engine, { file });
    const options = { fps: o.fps, width: o.width, height: o.height, holdEnd: o.hold };
    if (o.format !== 'gif') {
      const r = await renderPngSequence(replay, o.out, options);
      process.stdout.write(`wrote ${r.frames} frames to ${join(o.out, 'frame-00001.png')} …\n`);
    }
    if (o.format !== 'png') {
      const gif = join(o.out, 'replay.gif');
      const r = await renderGif(replay, gif, options);
      process.stdout.write(`wrote ${gif} (${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB)\n`);
    }
  });

program.command('plot')
  .description('plot elite, best, mean and worst fitness per generation to a PNG')
  .argument('<file>', 'generations.jsonl')
  .requiredOption('--out <file>', 'PNG file to write')
  .option('--width <px>', 'image width', integer(100), 900)
  .option('--height <px>', 'image height', integer(100), 500)
  .option('--title <text>', 'chart title', 'fitness per generation')
  .action(async (file, o) => {
    const generations = readGenerations(file);
    await plotGenerations(generations, o.out, { width: o.width, height: o.height, title: o.title });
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
    if (failed) process.exitCode = EXIT_RUNTIME;
  });

program.command('studio')
  .description('open the browser studio: draw a skeleton, evolve it live, play and export its elites')
  .option('--port <n>', 'port on 127.0.0.1 (0: any free port)', integer(0), 0)
  .option('--open', 'open it in the default browser', false)
  .option('--runs <dir>', 'where runs started in the studio are written', 'runs')
  .option('--engine <name|path>', 'physics adapter', DEFAULT_ENGINE)
  .action(async (o) => {
    const studio = await startStudio({ port: o.port, runsDir: o.runs, engine: o.engine });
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
  .option('--engine <path>', 'also run jobs of runs on this adapter module (relative to this directory; repeatable). '
    + `Built in: ${Object.keys(BUILTIN_ADAPTERS).join(', ')}. A run names its engine by adapter name, never by path`, (v, all = []) => [...all, v])
  .action(async (o) => {
    const log = (line) => process.stderr.write(`${new Date().toISOString()} ${line}\n`);
    const w = await startQueueWorker({ url: o.queue, engines: o.engine ?? [], concurrency: o.concurrency ?? 2 * o.threads, threads: o.threads, lockDuration: o.lockDuration, log });
    await new Promise((resolve) => {
      const stop = () => { process.off('SIGINT', stop); process.off('SIGTERM', stop); resolve(); };
      process.on('SIGINT', stop);
      process.on('SIGTERM', stop);
    });
    log('stopping: finishing the jobs under way');
    await w.close();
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
  } else if (e instanceof ReplayMismatchError) {
    process.stderr.write(`skelevo: ${e}\n`);
    process.exitCode = EXIT_RUNTIME;
  } else if (e instanceof SkelevoError) {
    process.stderr.write(`skelevo: ${e}\n`);
    // A missing engine or canvas is this machine's problem, not the input's.
    process.exitCode = ['EngineError', 'CanvasMissingError'].includes(e.name) ? EXIT_RUNTIME : EXIT_USAGE;
  } else {
    process.stderr.write(`skelevo: internal error (please report it): ${e?.stack ?? e}\n`);
    process.exitCode = EXIT_RUNTIME;
  }
}
