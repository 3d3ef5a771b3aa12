// Runs the shared adapter conformance suite (lib/node/testing/conformance.js) under
// vitest, one test per case, for one adapter.
import { describe, it, beforeAll } from 'vitest';
import { conformanceCases, runCase } from '../../lib/node/testing/conformance.js';

/**
 * @param {string} label
 * @param {() => Promise<import('../../lib/simulation/physics-adapter.js').Engine>} load
 */
export function describeAdapter(label, load) {
  describe(`physics adapter conformance: ${label}`, () => {
    let engine;
    beforeAll(async () => { engine = await load(); });
    for (const c of conformanceCases) it(c.name, () => runCase(c, engine));
  });
}
