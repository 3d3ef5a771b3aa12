// A run's creature checked against its config, once: the ground its task and
// terrain samples need, and the limits of what the run would simulate. Where
// the run is prepared checks the pair; the run loop and the Node run take a
// pair already checked as it is (as resolveConfig's results are taken).
import { checkRunGround } from '../fitness/tasks.js';
import { checkRunLimits } from './run-limits.js';
import { isResolvedConfig } from '../support/resolved.js';

/** Each creature, with the resolved configs it has been checked against. */
const CHECKED = new WeakMap();

/**
 * Checks `model` against the resolved `config` unless that pair has been
 * checked already (a config that is not resolveConfig's is checked every time,
 * since it may still change).
 * @param {import('../creature/skeleton.js').SkeletonModel} model
 * @param {import('./config.js').RunConfig} config  resolved
 */
export function checkRun(model, config) {
  if (CHECKED.get(model)?.has(config)) return;
  checkRunGround(model, config);
  checkRunLimits(model, config);
  if (!isResolvedConfig(config)) return;
  if (!CHECKED.has(model)) CHECKED.set(model, new WeakSet());
  CHECKED.get(model).add(config);
}
