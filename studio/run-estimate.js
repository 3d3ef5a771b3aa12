// @ts-check
// How long the run the form describes will take here, said beside start
// ("about 1 min 20 s on this machine"): the server (or, in the static page,
// this page's workers) evaluates part of the run's first generation for real
// and scales the time to the run's budget (lib/run/estimate.js). Measured
// again when the creature, the goal or a setting changes, a moment after the
// last change; never while a run this page shows is going, whose threads it
// would share.
import { debug } from './debug.js';
import { api } from './api.js';
import { duration, count } from './format.js';
import { within } from './dom.js';

/** ms after the last change before measuring */
const SETTLE_MS = 600;
/** ms between looks at whether the run on screen has ended */
const BUSY_RETRY_MS = 5000;

/**
 * What the page says of an estimate (lib/run/estimate.js's RunEstimate).
 * @param {import('../lib/run/estimate.js').RunEstimate} e
 */
export function estimateWords(e) {
  const workers = `${e.workers} worker${e.workers === 1 ? '' : 's'}`;
  const longer = e.wholeLength > 1.5 * e.seconds ? `; longer as its creatures learn to stay up, up to ${duration(e.wholeLength)}` : '';
  return {
    headline: `about ${duration(e.seconds)} on this machine`,
    detail: `an estimate: ${count(e.evaluations)} evaluations at ${e.rate >= 10 ? count(e.rate) : e.rate.toFixed(1)} a second on ${workers}, timed on ${e.timed} of its first generation${longer}`,
  };
}

/**
 * @param {{ root: HTMLElement, read: () => ReturnType<typeof import('./run-options.js').readRunOptions>,
 *   creature: () => unknown, valid: () => boolean, busy: () => boolean }} page
 *   root: the panel whose #estimate it writes; read: the form's options; creature: the skeleton drawn; busy: a run this page shows is going
 */
export function createRunEstimate({ root, read, creature, valid, busy }) {
  const out = within(root).part('estimate');
  let seq = 0;
  /** @type {ReturnType<typeof setTimeout> | null} */
  let timer = null;
  /** @param {string} text @param {string} [detail]  said after it, in plain weight */
  const say = (text, detail = '') => {
    const head = document.createElement('strong');
    head.textContent = text;
    const rest = document.createElement('span');
    rest.className = 'estimate-detail';
    rest.textContent = detail ? ` (${detail})` : '';
    out.replaceChildren(head, rest);
  };

  async function measure() {
    timer = null;
    const n = ++seq;
    if (!valid()) { say('how long a run takes is measured once the creature is valid'); return; }
    const { options, problem } = read();
    if (problem) { say('how long a run takes is measured once the settings are valid'); return; }
    if (busy()) {
      say('how long the next run takes is measured when this one is not going');
      timer = setTimeout(measure, BUSY_RETRY_MS);
      return;
    }
    say('measuring how long this run takes on this machine…');
    try {
      const e = /** @type {import('../lib/run/estimate.js').RunEstimate} */ (await api('/api/estimate', { skeleton: creature(), options }));
      if (n !== seq) return;
      const w = estimateWords(e);
      say(w.headline, w.detail);
      debug.estimate = e;
    } catch (err) {
      if (n !== seq) return;
      say(`no estimate: ${err instanceof Error ? err.message : String(err)}`);
    }
  }

  return {
    /** Something the estimate depends on changed: measured again once changes settle. */
    changed() {
      seq += 1; // an answer on its way is of the old setup
      if (timer) clearTimeout(timer);
      timer = setTimeout(measure, SETTLE_MS);
    },
  };
}
