// A run directory where a file is expected: `render`, `plot` and
// `export-animation` take either a run's file or its directory.
import { existsSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { SkelevoError } from '../../support/errors.js';

/**
 * The file a run directory holds, or the path itself when it is a file:
 * `render` and `plot` take either.
 * @param {string} path
 * @param {string} name  the run file wanted: elite.json, generations.jsonl
 */
export function runFile(path, name) {
  if (!existsSync(path) || !statSync(path).isDirectory()) return path;
  const file = join(path, name);
  if (!existsSync(file)) throw new SkelevoError(`holds no ${name}: is it a run directory?`, { file: path });
  return file;
}
