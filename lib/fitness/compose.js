// A fitness profile made of library terms (lib/fitness/terms.js): the total
// is Σ weight × term, and each weighted term is reported on its own. This is
// how the `natural` profile is built, and how a user defines one in a config
// file ({ "name": "…", "terms": { "progress": 100000, … } }).
import { TERMS, termContext, addTerms, watchTerms } from './terms.js';
import { ConfigError } from '../support/errors.js';

/** Seconds a creature may stay fully fallen (uprightness 0) before its evaluation ends. */
export const FALLEN_TIME = 0.5;

/**
 * @param {{ name: string, weights: Record<string, number>, endWhenFallen?: boolean, label?: string, description?: string }} spec
 *   weights: term name → default weight; endWhenFallen: end an evaluation once the
 *   creature has been fully fallen for FALLEN_TIME (an open-loop gait does not get up)
 * @returns {import('./index.js').FitnessProfile}
 */
export function composeProfile({ name, weights, endWhenFallen = false, label, description }) {
  const names = Object.keys(weights);
  if (names.length === 0) throw new ConfigError('a profile needs at least one term', { path: 'fitness.terms' });
  for (const t of names) {
    if (!Object.hasOwn(TERMS, t)) throw new ConfigError(`unknown term (known: ${Object.keys(TERMS).join(', ')})`, { path: `fitness.terms.${t}` });
  }
  const needs = {};
  for (const t of names) Object.assign(needs, TERMS[t].needs);
  if (endWhenFallen) needs.torso = true;
  const terms = Object.freeze(['total', ...names]);
  return Object.freeze({
    name,
    // a user's own definition has none: its name is what it is called
    ...(label ? { label } : {}),
    description,
    terms,
    weights: Object.freeze({ ...weights }),
    needs: Object.freeze(needs),
    createScorer(model, w, run) {
      const c = termContext(model, run);
      const { timeStep } = run;
      const terms = watchTerms(names, c);
      const fallenSteps = Math.max(1, Math.round(FALLEN_TIME / timeStep));
      let fallen = 0;
      return {
        observe(m) {
          const u = terms.observe(m);
          fallen = u === 0 ? fallen + 1 : 0;
          return m.headTouched || m.goalReached || (endWhenFallen && fallen >= fallenSteps);
        },
        finish(m) {
          return /** @type {any} */ (addTerms({ total: 0 }, names, w, (t, i) => TERMS[t].value(terms.states[i], m, c)));
        },
      };
    },
    failed(w) {
      // Below anything a run can score: every term at its worst reachable value,
      // with no progress. Finite, so that it survives JSON and roulette.
      return /** @type {any} */ (addTerms({ total: 0 }, names, w, (t) => TERMS[t].worst));
    },
    goalLevel: (w) => w.progress ?? 0,
  });
}
