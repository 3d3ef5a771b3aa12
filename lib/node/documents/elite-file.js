// An elite file and the engine to replay it on: the one it records, unless
// the caller names another (then the replay is a comparison, not a check).
import { readJsonFile } from '../io/files.js';
import { parseEliteDocument } from '../../run/elite.js';
import { loadEngine, BUILTIN_ADAPTERS, DEFAULT_ENGINE } from '../engines/engine-loader.js';
import { replayElite, assertReplayMatches } from '../../run/replay.js';
import { EngineError, ConfigError } from '../../support/errors.js';
import { brief } from '../../support/brief.js';
import { readArchiveFile } from './archive-file.js';

/**
 * Reads and checks an elite file, ready to replay or render.
 * @param {string} file
 * @returns {import('../../run/elite.js').ParsedElite}
 */
export function readEliteFile(file) {
  return parseEliteDocument(readJsonFile(file), { file });
}

/**
 * The elite of one cell of a MAP-Elites archive.json, checked as an elite
 * file is: a cell's elite is a whole elite document.
 * @param {string} file  archive.json
 * @param {number} index  the cell's index in the grid (as archive.json and the studio name it)
 * @returns {import('../../run/elite.js').ParsedElite}
 */
export function readArchiveCell(file, index) {
  const doc = readArchiveFile(file);
  const at = doc.cells.findIndex(/** @param {{ index: number }} c */ (c) => c.index === index);
  if (at < 0) {
    const held = doc.cells.map(/** @param {{ index: number }} c */ (c) => c.index);
    throw new ConfigError(`the archive has no cell ${index}: it holds ${held.length} cells${held.length ? `, ${brief(held)}` : ''}`, { file, path: '--cell' });
  }
  return parseEliteDocument(doc.cells[at].elite, { file });
}

/**
 * The engine an elite replays on: `given` if any, else the one it records.
 * @param {import('../../run/elite.js').ParsedElite} elite
 * @param {import('../../simulation/physics-adapter.js').EngineSpec} [given]  name, module path, adapter module or engine
 */
export async function engineForElite(elite, given) {
  if (given !== undefined) return loadEngine(given);
  const name = elite.engine?.name ?? DEFAULT_ENGINE;
  if (!Object.hasOwn(BUILTIN_ADAPTERS, name)) {
    throw new EngineError(`recorded with engine ${brief(name)}, which is not built in: give its adapter module (--engine PATH)`, { file: elite.file, path: 'engine' });
  }
  return loadEngine(name);
}

/**
 * Replays an elite file. On the engine build that recorded it the replay is
 * a check: any difference throws ReplayMismatchError. On another engine it is
 * a comparison (engines do not reproduce each other's chaotic walks): the
 * differences are returned, never thrown.
 * On an unseen terrain seed (`terrainSeed`) there is nothing to check against: the
 * result says how the elite did there.
 * With `cell`, the file is a MAP-Elites archive.json and the elite that cell's.
 * @param {string} file
 * @param {{ engine?: import('../../simulation/physics-adapter.js').EngineSpec, recordEvery?: number, gait?: boolean, terrainSeed?: number, cell?: number }} [options]
 */
export async function replayEliteFile(file, { engine: given, recordEvery, gait, terrainSeed, cell } = {}) {
  const elite = cell === undefined ? readEliteFile(file) : readArchiveCell(file, cell);
  const engine = await engineForElite(elite, given);
  const r = replayElite(elite, engine, { recordEvery, gait, terrainSeed });
  // A comparison is what the user asks for with an engine of their own; an
  // elite that names no engine, or another build, replayed on the one it
  // names is a check all the same, or deleting its engine field would pass
  // any fitness it claims.
  if (!r.unseen && (r.sameEngine || given === undefined)) assertReplayMatches(r, { file });
  return { ...r, engine };
}
