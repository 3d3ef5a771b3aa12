// The evolution film: every improved elite of a run, in the order the run
// found them, each replayed for a few seconds and labelled with its
// generation and fitness, in one GIF. A run's improved elites are in its
// elites.jsonl (lib/node/runs/run.js writes one line per improvement,
// lib/node/documents/run-elites.js reads them); a run from before that file
// has its last elite only (elite.json), and its film is that one elite.
import { prepareReplay, writeGifFile } from './render.js';
import { loadCanvas } from './canvas.js';
import { encodeGifFrames, checkGifFps, RENDER_DEFAULTS } from './render-chunks.js';
import { renderThreads, renderChunks } from './render-threads.js';
import { clipTrajectory } from '../../simulation/trajectory.js';
import { resolveProfile } from '../../fitness/index.js';
import { ConfigError } from '../../support/errors.js';
import { refuseUnknown } from '../../support/options.js';

/** @type {Readonly<{ seconds: number, holdEnd: number, width: number, height: number, fps: number }>} s of each elite's replay, s of its last frame held */
export const FILM_DEFAULTS = Object.freeze({ seconds: 2, holdEnd: 0.5, width: 480, height: 270, fps: 30 });

/**
 * Where an elite's clip starts, s into its replay. A profile that declares a
 * settle (locomotion) has its elites stand up from the drawn pose first, the
 * same in every elite of a run; the gait it judges comes after, and is what
 * the film shows, as much of it as the replay holds.
 * @param {import('../../run/elite.js').ParsedElite} elite
 * @param {import('../../simulation/trajectory.js').Trajectory} t
 * @param {number} seconds  the clip's length
 */
export function filmStart(elite, t, seconds) {
  const settle = resolveProfile(elite.config.fitness).settle;
  if (!settle) return 0;
  const duration = t.steps[t.frameCount - 1] * t.timeStep;
  return Math.max(0, Math.min(settle, duration - seconds));
}

/**
 * @typedef {object} FilmOptions
 * @property {number} [seconds]   s of each elite's replay (2)
 * @property {number} [holdEnd]   s each elite's last frame is held (0.5)
 * @property {number} [width]
 * @property {number} [height]
 * @property {number} [fps]
 * @property {number | 'auto'} [threads]  threads drawing (auto); the file is the same on any number
 * @property {Partial<import('../../render/style.js').RenderStyle>} [style]
 */

/**
 * Renders a run's film to a GIF, atomically. Each elite is re-simulated and
 * checked against its recorded fitness first.
 * @param {import('../../run/elite.js').ParsedElite[]} elites  readRunElites(dir).elites
 * @param {import('../../simulation/physics-adapter.js').Engine} engine
 * @param {string} file
 * @param {FilmOptions} [options]
 * @returns {Promise<{ frames: number, bytes: number, elites: number }>}
 */
export async function renderFilm(elites, engine, file, options = {}) {
  refuseUnknown(options, ['seconds', 'holdEnd', 'width', 'height', 'fps', 'threads', 'style']);
  const { threads, seconds, ...o } = { ...FILM_DEFAULTS, ...options };
  if (!(seconds > 0 && seconds <= 3600)) throw new ConfigError(`expected seconds in (0, 3600], found ${seconds}`, { path: 'seconds' });
  for (const k of /** @type {const} */ (['width', 'height', 'fps'])) {
    if (!Number.isInteger(o[k]) || o[k] < 1 || o[k] > 8192) throw new ConfigError(`expected an integer in [1, 8192], found ${o[k]}`, { path: k });
  }
  if (!(o.holdEnd >= 0 && o.holdEnd <= 60)) throw new ConfigError(`expected seconds in [0, 60], found ${o.holdEnd}`, { path: 'holdEnd' });
  checkGifFps(o.fps);
  if (elites.length === 0) throw new ConfigError('a film needs at least one elite', { path: 'elites' });
  const replays = elites.map((elite, k) => {
    const r = prepareReplay(elite, engine, { file: elite.file });
    return {
      ...r,
      trajectory: clipTrajectory(r.trajectory, seconds, filmStart(elite, r.trajectory, seconds)),
      label: [`fitness ${r.fitness.total.toFixed(1)}`, `improvement ${k + 1} of ${elites.length}`],
    };
  });
  const drawing = { ...RENDER_DEFAULTS, ...o };
  const frames = replays.reduce((n, r) => n + Math.floor(r.trajectory.steps[r.trajectory.frameCount - 1] * r.trajectory.timeStep * o.fps + 1e-9) + 1 + Math.round(o.holdEnd * o.fps), 0);
  const n = Math.min(renderThreads(threads, frames, o.width, o.height), replays.length);
  const canvasLib = await loadCanvas();
  /** @type {[number, number][]} */
  const chunks = replays.map((_, k) => [k, k + 1]);
  const parts = await renderChunks({
    chunks, threads: n,
    here: (k) => encodeGifFrames(canvasLib, replays[k], drawing, 0, Infinity, { opensFile: k === 0 }),
    task: { kind: 'film', replay: replays, options: drawing },
    fromWorker: (d) => d.bytes,
  });
  return { frames, bytes: writeGifFile(file, parts), elites: replays.length };
}
