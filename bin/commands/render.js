// skelevo render: an elite re-simulated, checked and drawn — frames, a GIF,
// a sprite sheet, one gait cycle (--loop), a disturbed trial, or a run's
// every improved elite (--film).
import { join } from 'node:path';
import { Option } from 'commander';
import {
  SkelevoError, ReplayMismatchError, RENDER_DEFAULTS, GIF_MAX_FPS, LOOP_DEFAULTS, FILM_DEFAULTS, SPRITE_STYLE, SPRITE_FRAME, readEliteFile, engineForElite, prepareReplay,
  disturbedReplay, readArchiveCell, renderGif, renderPngSequence, renderSvgSequence, renderSpriteSheet, readRunElites, renderFilm, runFile,
} from '../../lib/internals.js';
import { integer, integerIn, real, positive, threadsOrAuto, directory } from '../parse.js';
import { namingFlags } from '../exits.js';
import { gaitLoopOf, LOOP_CUTS } from '../print.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('render')
    .description('re-simulate an elite, check its fitness, and render it: PNG or SVG frames, an animated GIF, or a sprite sheet; '
      + 'with --loop one seamless gait cycle in place; with --film every improved elite of a run')
    .argument('<path>', 'elite.json, or a run directory (its elite.json)')
    .requiredOption('--out <dir>', 'output directory (required)', directory)
    .addOption(new Option('--format <format>', 'what to write: PNG frames, a GIF, both, SVG frames, or a sprite sheet (PNG atlas + TexturePacker JSON hash)')
      .choices(['png', 'gif', 'both', 'svg', 'spritesheet']).default('gif'))
    .option('--loop', 'one seamless gait cycle (or a few) in place, camera moving with the torso; refused when the motion has no cycle', false)
    .option('--footfalls', 'draw the footfall diagram under the creature: a bar per foot, solid while it is on the ground, a cursor at the frame shown (a creature with legs; GIF and PNG frames)', false)
    .addOption(new Option('--loop-cut <where>', 'with --loop: cut the loop from the motion past the goal (the simulation run on with the goal out of reach) or from the recorded replay, before the goal')
      .choices(LOOP_CUTS).default('past-goal'))
    .option('--seam-tolerance <share>', 'with --loop: the largest seam pose error accepted, as a share of the creature\'s size', real(0.0001, 1), LOOP_DEFAULTS.tolerance)
    .option('--film', 'every improved elite of the run directory, in order, labelled with generation and fitness, into film.gif', false)
    .option('--film-seconds <s>', 'with --film: seconds of each elite\'s replay', positive, FILM_DEFAULTS.seconds)
    .option('--fps <n>', `frames per second of simulated time (a GIF's at most ${GIF_MAX_FPS}: browsers play faster GIF delays slower)`, integer(1), RENDER_DEFAULTS.fps)
    .option('--width <px>', `image (or sprite frame) width (default ${RENDER_DEFAULTS.width}; a sprite's ${SPRITE_FRAME.width}; a film's ${FILM_DEFAULTS.width})`, integer(16))
    .option('--height <px>', `image (or sprite frame) height (default ${RENDER_DEFAULTS.height}; a sprite's ${SPRITE_FRAME.height}; a film's ${FILM_DEFAULTS.height})`, integer(16))
    .option('--columns <n>', 'with --format spritesheet: frames per row (default: a near-square atlas)', integer(1))
    .addOption(new Option('--transparent', 'the creature alone, on transparency (default for a sprite sheet; PNG and SVG frames take it too; a GIF cannot be)').conflicts('opaque'))
    .option('--opaque', 'the sky and ground behind the creature (default for PNG and SVG frames and GIFs; a sprite sheet takes it too)')
    .option('--hold <s>', `seconds to hold the last frame (default ${RENDER_DEFAULTS.holdEnd}; a film's ${FILM_DEFAULTS.holdEnd})`, real(0, 60))
    .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
    .addOption(new Option('--threads <n|auto>', 'threads drawing the frames (auto: one per core once the render is big enough to gain from them); the files are the same on any number')
      .argParser(threadsOrAuto()).default('auto'))
    .addOption(new Option('--workers <n|auto>', 'the same as --threads (the word evolve uses)').argParser(threadsOrAuto()).conflicts('threads'))
    .option('--perturb-trial <k>', 'render disturbed replay k (1-based) of `replay --perturb-trials`, after checking the undisturbed one', integer(1))
    .option('--perturb-seed <s>', 'with --perturb-trial: the seed of the disturbances', integer(0), 1)
    .option('--cell <index>', 'render the elite of this cell of a MAP-Elites archive.json (or of a run directory\'s), by its index in the grid', integer(0))
    .option('--allow-mismatch', 'render an elite whose replay no longer scores what it recorded (another engine build or runtime, an edited file), saying by how much, rather than refusing it', false)
    .action((path, o, cmd) => namingFlags(() => render(cli, path, o, cmd), {
      width: '--width', height: '--height', fps: '--fps', holdEnd: '--hold', columns: '--columns', engine: '--engine', trials: '--perturb-trial', trial: '--perturb-trial',
      threads: cmd.getOptionValueSource('workers') === 'cli' ? '--workers' : '--threads',
    }));
}

/**
 * @typedef {object} RenderFlags  render's flags, as commander parsed them
 * @property {string} out
 * @property {'png' | 'gif' | 'both' | 'svg' | 'spritesheet'} format
 * @property {boolean} loop
 * @property {boolean} footfalls
 * @property {string} loopCut
 * @property {number} seamTolerance
 * @property {boolean} film
 * @property {number} filmSeconds
 * @property {number} fps
 * @property {number} [width]
 * @property {number} [height]
 * @property {number} [columns]
 * @property {boolean} [transparent]
 * @property {boolean} [opaque]
 * @property {number} [hold]
 * @property {string} [engine]
 * @property {number | 'auto'} threads
 * @property {number | 'auto'} [workers]
 * @property {number} [perturbTrial]
 * @property {number} perturbSeed
 * @property {number} [cell]
 * @property {boolean} allowMismatch
 */

/** @param {import('../program.js').Cli} cli @param {string} path @param {RenderFlags} o @param {import('commander').Command} cmd */
async function render(cli, path, o, cmd) {
  /** @param {string} k */
  const given = (k) => cmd.getOptionValueSource(k) === 'cli';
  const threads = o.workers ?? o.threads;
  if (given('perturbSeed') && !o.perturbTrial) throw new SkelevoError('is for --perturb-trial (the disturbances of a disturbed replay): give --perturb-trial, or leave it out', { path: '--perturb-seed' });
  if (given('hold') && o.loop) throw new SkelevoError('a loop plays on without an end to hold: leave --hold out with --loop', { path: '--hold' });
  // only PNG frames and GIFs are drawn on threads
  const threadsFlag = given('workers') ? '--workers' : given('threads') ? '--threads' : null;
  if (threadsFlag && !o.film && ['svg', 'spritesheet'].includes(o.format)) throw new SkelevoError(`${o.format === 'svg' ? 'SVG frames are' : 'a sprite sheet is'} drawn on one thread: leave it out, or give --format png, gif or both`, { path: threadsFlag });
  if (o.allowMismatch && o.film) throw new SkelevoError('cannot be combined with --film (a film\'s elites are each checked)', { path: '--allow-mismatch' });
  // a flag that would do nothing in this combination is refused, not ignored
  if (given('filmSeconds') && !o.film) throw new SkelevoError('is for --film (the seconds of each elite\'s replay in a run\'s film): give --film, or leave it out', { path: '--film-seconds' });
  for (const [key, flag] of [['seamTolerance', '--seam-tolerance'], ['loopCut', '--loop-cut']]) {
    if (given(key) && !o.loop) throw new SkelevoError('is for --loop (a gait loop): give --loop, or leave it out', { path: flag });
  }
  if ((o.film || ['gif', 'both'].includes(o.format)) && o.fps > GIF_MAX_FPS) {
    throw new SkelevoError(`a GIF plays at most ${GIF_MAX_FPS} frames a second (its delays are whole centiseconds, and browsers play one under 2 cs as 10 cs): give --fps ${GIF_MAX_FPS} or less, or --format png`, { path: '--fps' });
  }
  if (o.film && o.cell !== undefined) throw new SkelevoError('a film is of a run\'s improved elites, not of an archive\'s cell: give one or the other', { path: '--cell' });
  if (o.film) return film(cli, path, o, given, threads);
  // flags that do not go together, before any simulating
  if (o.transparent && ['gif', 'both'].includes(o.format)) throw new SkelevoError('a GIF cannot be transparent: give --format png, svg or spritesheet', { path: '--transparent' });
  if (o.format !== 'spritesheet' && o.columns) throw new SkelevoError('is for --format spritesheet', { path: '--columns' });
  if (o.footfalls && (o.format === 'spritesheet' || transparentOf(o))) throw new SkelevoError('the diagram is drawn in the ground: give --format gif, png or both, without --transparent', { path: '--footfalls' });
  const transparent = transparentOf(o);
  const file = runFile(path, o.cell === undefined ? 'elite.json' : 'archive.json');
  const elite = o.cell === undefined ? readEliteFile(file) : readArchiveCell(file, o.cell);
  const engine = await engineForElite(elite, o.engine);
  let replay = preparedOrNamed(elite, engine, { file, allowMismatch: o.allowMismatch, pastTheGoal: o.loop && !o.perturbTrial && o.loopCut === 'past-goal' });
  if (o.allowMismatch) noteMismatch(cli.err, elite, engine, replay, file);
  if (o.perturbTrial) {
    const { result, perturbation: p } = disturbedReplay(elite, engine, { trial: o.perturbTrial - 1, seed: o.perturbSeed, recordEvery: 1 });
    // recordEvery: 1 records the trajectory
    replay = { ...replay, trajectory: /** @type {import('../../lib/simulation/trajectory.js').Trajectory} */ (result.trajectory), fitness: result.fitness };
    cli.out.write(`disturbed replay ${o.perturbTrial} (seed ${o.perturbSeed}): pushed ${p.pushImpulse[0] > 0 ? 'forwards' : 'backwards'} at ${(p.pushStep * elite.config.timeStep).toFixed(2)} s, `
      + `friction ×${p.frictionScale.toFixed(2)}; goal ${result.goalReached ? 'reached' : 'not reached'}\n`);
  }
  const size = { ...(o.width ? { width: o.width } : {}), ...(o.height ? { height: o.height } : {}) };
  /** @type {Record<string, any>} */
  const options = { fps: o.fps, ...(o.hold !== undefined ? { holdEnd: o.hold } : {}), ...size, ...(transparent && o.format !== 'spritesheet' ? { style: SPRITE_STYLE } : {}) };
  if (o.loop) options.loop = gaitLoopOf(cli.out, replay, file, o.seamTolerance);
  if (o.footfalls) {
    if (!replay.trajectory.legs?.length) throw new SkelevoError(`${replay.name} has no legs (chains of bones that reach the ground from a branching bone): it has no footfalls to draw`, { path: '--footfalls' });
    options.footfalls = true;
  }
  const out = cli.out;
  if (o.format === 'spritesheet') {
    const r = await renderSpriteSheet(replay, join(o.out, 'spritesheet.png'), { ...options, columns: o.columns, transparent });
    const frame = { width: o.width ?? SPRITE_FRAME.width, height: o.height ?? SPRITE_FRAME.height };
    out.write(`wrote ${r.image} (${r.frames} frames of ${frame.width}×${frame.height} px in ${r.columns} columns, ${r.size.w}×${r.size.h} px) and ${r.atlas}\n`);
    return;
  }
  if (o.format === 'svg') {
    const r = await renderSvgSequence(replay, o.out, options);
    out.write(`wrote ${r.frames} frames to ${join(o.out, 'frame-00001.svg')} …\n`);
    return;
  }
  const fileOptions = { ...options, threads };
  if (o.format !== 'gif') {
    const r = await renderPngSequence(replay, o.out, fileOptions);
    out.write(`wrote ${r.frames} frames to ${join(o.out, 'frame-00001.png')} …\n`);
  }
  if (o.format !== 'png') {
    const gif = join(o.out, o.loop ? 'loop.gif' : 'replay.gif');
    const r = await renderGif(replay, gif, fileOptions);
    out.write(`wrote ${gif} (${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB)\n`);
  }
}

/** One meaning for both words, whatever the format: which one is the default is the format's. @param {RenderFlags} o */
const transparentOf = (o) => o.transparent ?? (o.opaque ? false : o.format === 'spritesheet');

/**
 * @param {import('../program.js').Cli} cli
 * @param {string} path
 * @param {RenderFlags} o
 * @param {(k: string) => boolean} given
 * @param {number | 'auto'} threads
 */
async function film(cli, path, o, given, threads) {
  for (const flag of /** @type {const} */ (['loop', 'footfalls', 'columns', 'opaque', 'transparent', 'perturbTrial'])) if (o[flag] !== undefined && o[flag] !== false) throw new SkelevoError('cannot be combined with --film', { path: `--${flag.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}` });
  if (given('format') && o.format !== 'gif') throw new SkelevoError('a film is a GIF: give --format gif or none', { path: '--format' });
  const { elites, complete } = readRunElites(path);
  if (!complete) cli.err.write(`note: ${path} holds no elites.jsonl (a run from before skelevo kept every improved elite): the film has its last elite only\n`);
  // readRunElites gives at least the run's last elite
  const engine = await engineForElite(/** @type {import('../../lib/run/elite.js').ParsedElite} */ (elites.at(-1)), o.engine);
  const file = join(o.out, 'film.gif');
  const r = await renderFilm(elites, engine, file, {
    seconds: o.filmSeconds, fps: o.fps, threads, ...(o.hold !== undefined ? { holdEnd: o.hold } : {}),
    ...(o.width ? { width: o.width } : {}), ...(o.height ? { height: o.height } : {}),
  });
  cli.out.write(`wrote ${file} (${r.elites} elites, ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB)\n`);
}

/**
 * prepareReplay, whose refusal of a mismatched elite names the flag that
 * renders it anyway.
 * @param {Parameters<typeof prepareReplay>} args
 */
export function preparedOrNamed(...args) {
  try {
    return prepareReplay(...args);
  } catch (e) {
    if (e instanceof ReplayMismatchError) e.message += '; --allow-mismatch renders it all the same';
    throw e;
  }
}

/**
 * Under --allow-mismatch, what the file claims against what is drawn, on stderr.
 * @param {{ write: (s: string) => unknown }} err
 * @param {import('../../lib/run/elite.js').ParsedElite} elite
 * @param {import('../../lib/simulation/physics-adapter.js').Engine} engine
 * @param {import('../../lib/run/render-replay.js').Replay} replay
 * @param {string} file
 */
export function noteMismatch(err, elite, engine, replay, file) {
  const recorded = elite.fitness.total, replayed = replay.fitness.total;
  if (recorded === replayed) return;
  err.write(`note: ${file}: replayed to fitness ${replayed.toFixed(4)} where it recorded ${recorded.toFixed(4)} (with ${engine.name} ${engine.version}): using the replay as it goes now, as --allow-mismatch asks\n`);
}
