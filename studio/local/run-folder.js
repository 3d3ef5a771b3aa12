// A run kept in this browser as the run folder `skelevo evolve --out` writes
// (lib/node/runs/run.js): its marker, config.json, generations.jsonl,
// elites.jsonl and elite.json, in the same formats to the byte, so that
// `skelevo replay`, `render` and the studio's list read a downloaded run as
// one of their own. (checkpoint.json is not among them: its integrity seal
// is Node's, so `evolve --resume` has nothing to continue from.)
import { VERSION, engineIdentity, runtimeIdentity } from '../../lib/core.js';

/** config.json's version, as lib/node/runs/run.js writes it (CONFIG_FILE_VERSION). */
export const CONFIG_FILE_VERSION = 3;

const pretty = (v) => `${JSON.stringify(v, null, 2)}\n`;
const lines = (vs) => vs.map((v) => `${JSON.stringify(v)}\n`).join('');

/** An elite's line in elites.jsonl: what differs from elite to elite of one run (as run.js's eliteLine). */
export function eliteLine(doc) {
  const { generation, chromosome, fitness, goalReached, steps, gait } = doc;
  const body = doc.body ? { skeleton: doc.skeleton, body: doc.body } : {};
  return { generation, fitness, goalReached, steps, ...(gait ? { gait } : {}), chromosome, ...body };
}

/**
 * @param {{ record: any, model: any, config: any, reports: object[], elites: any[], engine: any }} run
 * @returns {{ name: string, text: string }[]}
 */
export function runFolderFiles({ model, config, reports, elites, engine }) {
  const files = [
    { name: '.skelevo-run', text: pretty({ kind: 'skelevo-run', version: 1, skelevo: VERSION }) },
    { name: 'config.json', text: pretty({ version: CONFIG_FILE_VERSION, skelevo: VERSION, creature: model.name, config, engine: engineIdentity(engine), runtime: runtimeIdentity() }) },
    { name: 'generations.jsonl', text: lines(reports) },
    { name: 'elites.jsonl', text: lines(elites.map(eliteLine)) },
  ];
  if (elites.length) files.push({ name: 'elite.json', text: pretty(elites.at(-1)) });
  return files;
}
