// @ts-check
// The page's end of a run's population feed (GET /api/runs/:id/population):
// open only while the view wants it, so that a page nobody watches costs
// the run nothing. Only the latest generation matters: each one replaces
// the one before, and a reconnect (EventSource's own) starts at the latest.
import { runPath, openEvents } from './api.js';

/**
 * @param {(generation: any) => void} onGeneration
 * @param {(state: 'open' | 'done' | 'unavailable') => void} onState
 */
export function createPopulationStream(onGeneration, onState) {
  /** @type {EventSource | null} */
  let source = null;
  /** @type {string | null} */
  let id = null;
  let wanted = false;
  let over = false;

  function close() {
    source?.close();
    source = null;
  }
  function open() {
    if (source || !id || over) return;
    const mine = openEvents(runPath(id, '/population'));
    source = mine;
    mine.addEventListener('open', () => { if (source === mine) onState('open'); });
    mine.addEventListener('population', (e) => { if (source === mine) onGeneration(JSON.parse(/** @type {MessageEvent} */ (e).data)); });
    mine.addEventListener('done', () => {
      if (source !== mine) return;
      over = true; // the run is over: its last generation stays on screen, nothing more will come
      close();
      onState('done');
    });
    mine.addEventListener('error', () => {
      // a 404 (a run on disk only) is not retried by EventSource: it ends CLOSED
      if (source === mine && mine.readyState === EventSource.CLOSED) { close(); onState('unavailable'); }
    });
  }
  return {
    /** The run whose population is wanted (null: none). */
    /** @param {string | null} runId */
    setRun(runId) {
      if (runId === id) return;
      close();
      id = runId;
      over = false;
      if (wanted) open();
    },
    /** Whether the view is watching now (ticked, the tab visible, the canvas on screen). */
    /** @param {boolean} on */
    want(on) {
      wanted = on;
      if (on) open(); else close();
    },
    /** Whether the run said it is over (a resumed run has a new feed to open). */
    get over() { return over; },
    get open() { return source !== null; },
  };
}
