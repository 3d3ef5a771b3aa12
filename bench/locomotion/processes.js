// Runs of the locomotion bench (and the morphology bench, which compares
// bodies on the same runs), each in a process of its own so that its wall
// time is its own, at most `jobs` at once.
import { execFile } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const RUN_ONE = fileURLToPath(new URL('./run-one.js', import.meta.url));

/**
 * @param {number} jobs  runs at once
 * @returns {(task: object) => Promise<any>}  runs one task (run-one.js's argument), resolving with what it printed
 */
export function createRunner(jobs) {
  let running = 0;
  const waiting = [];
  const slot = () => (running < jobs ? (running += 1, Promise.resolve()) : new Promise((resolve) => waiting.push(resolve)));
  const release = () => { const next = waiting.shift(); if (next) next(); else running -= 1; };
  return async (task) => {
    await slot();
    try {
      return await new Promise((resolve, reject) => {
        execFile(process.execPath, [RUN_ONE, JSON.stringify(task)], { maxBuffer: 1 << 24 }, (err, stdout) => (err ? reject(err) : resolve(JSON.parse(stdout))));
      });
    } finally {
      release();
    }
  };
}
