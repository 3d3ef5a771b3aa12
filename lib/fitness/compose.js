// A fitness profile made of library terms (lib/fitness/terms.js): the total
// is Σ weight × term, and each weighted term is reported on its own. This is
// how the `natural` profile is built, and how a user defines one in a config
// file ({ "name": "…", "terms": { "progress": 100000, … } }).
import { TERMS, uprightness, termContext } from './terms.js';
import { ConfigError } from '../support/errors.js';

/** Seconds a creature may stay fully fallen (uprightness 0) before its evaluation ends. */
export const FALLEN_TIME = 0.5;

/**
 * @param {{ name: string, weights: Record<string, number>, endWhenFallen?: boolean, description?: string }} spec
 *   weights: term name → default weight; endWhenFallen: end an evaluation once the
 *   creature has been fully fallen for FALLEN_TIME (an open-loop gait does not get up)
 * @returns {import('./index.js').FitnessProfile}
 */
export function composeProfile({ name, weights, endWhenFallen = false, description }) {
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
    description,
    terms,
    weights: Object.freeze({ ...weights }),
    needs: Object.freeze(needs),
    createScorer(model, w, run) {
      const c = termContext(model, run);
      const { timeStep } = run;
      const states = names.map((t) => TERMS[t].init());
      const observers = names.map((t, i) => [TERMS[t].observe, states[i]]).filter(([o]) => o);
      const fallenSteps = Math.max(1, Math.round(FALLEN_TIME / timeStep));
      let fallen = 0;
      return {
        observe(m) {
          const u = uprightness(m);
          for (const [o, s] of observers) o(s, m, u, c);
          fallen = u === 0 ? fallen + 1 : 0;
          return m.headTouched || m.goalReached || (endWhenFallen && fallen >= fallenSteps);
        },
        finish(m) {
          const out = { total: 0 };
          let total = 0;
          names.forEach((t, i) => {
            // 0 + x: a zero term is +0, never -0 (JSON would turn -0 into 0 and break exact replay)
            const v = 0 + w[t] * TERMS[t].value(states[i], m, c);
            out[t] = v;
            total += v;
          });
          out.total = total;
          return /** @type {any} */ (out);
        },
      };
    },
    failed(w) {
      // Below anything a run can score: every term at its worst reachable value,
      // with no progress. Finite, so that it survives JSON and roulette.
      const out = { total: 0 };
      let total = 0;
      for (const t of names) {
        const worst = t === 'progress' ? -2 : ['finish', 'upright', 'height', 'jump', 'climb'].includes(t) ? 0 : -2;
        const v = 0 + w[t] * worst;
        out[t] = v;
        total += v;
      }
      out.total = total;
      return /** @type {any} */ (out);
    },
    goalLevel: (w) => w.progress ?? 0,
  });
}
