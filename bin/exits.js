// Exit codes (0 ok, 1 runtime failure, 2 bad usage or bad input, 130 stopped
// by a signal), signals, and the flag an error names.
import { SkelevoError, flagForPath } from '../lib/internals.js';

export const EXIT_USAGE = 2;
export const EXIT_STOPPED = 130;

/**
 * Runs `f`; an option's error then names the flag the user typed (a file's
 * error keeps its field), `names` covering paths of the command's own. A
 * setting with no flag of its own came from the settings file, if one was
 * given, and its error names that file.
 * @template T
 * @param {() => T | Promise<T>} f
 * @param {Record<string, string>} [names]  path → flag
 * @param {string} [settingsFile]  the --config file the settings came from
 * @returns {Promise<T>}
 */
export async function namingFlags(f, names = {}, settingsFile) {
  try {
    return await f();
  } catch (e) {
    if (e instanceof SkelevoError && !e.file && e.path) {
      const flag = names[e.path] ?? flagForPath(e.path);
      if (flag) e.path = flag;
      else if (settingsFile) e.file = settingsFile;
    }
    throw e;
  }
}

/**
 * Resolves on the first SIGINT or SIGTERM; a second one exits at once.
 * @returns {Promise<void>}
 */
export function untilSignal() {
  return new Promise((resolve) => {
    const stop = () => {
      process.off('SIGINT', stop);
      process.off('SIGTERM', stop);
      process.once('SIGINT', () => process.exit(EXIT_STOPPED));
      process.once('SIGTERM', () => process.exit(EXIT_STOPPED));
      resolve();
    };
    process.on('SIGINT', stop);
    process.on('SIGTERM', stop);
  });
}
