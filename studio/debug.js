// @ts-check
// The page's one test hook. The browser tests (test/studio/) read what the
// page shows that its pixels cannot say exactly (a replay's fitness to the
// last bit, how many frames were drawn, the population view's counters) from
// window.studio. Components write here, and only here, so that the hook's
// shape is stated once and type-checked; nothing in the page reads it back
// except app.js, which keeps the editor's current creature in it.

/**
 * @typedef {object} ReplayShown what the replay view shows
 * @property {string} name
 * @property {number} generation
 * @property {string | null} runId
 * @property {{ total: number } & Record<string, unknown>} fitness
 * @property {unknown} gait
 * @property {unknown} walk
 * @property {string} caption
 * @property {string} where
 * @property {string | null} replayedIn  where it was replayed: 'browser' or 'server'
 * @property {boolean | undefined} matches
 * @property {{ kind: string, seed: number | null } | null} terrain  seed: null for a terrain drawn without one
 */

/**
 * @typedef {object} ArchiveShown the MAP-Elites archive the archive view shows
 * @property {string} runId
 * @property {number} cells
 * @property {number} coverage
 * @property {number} atGoal
 */

/**
 * @typedef {object} StudioDebug
 * @property {unknown} doc the editor's skeleton document
 * @property {boolean} valid whether it validates
 * @property {unknown[]} generations the shown run's generation reports
 * @property {ReplayShown | null} replay
 * @property {number} framesDrawn replay frames drawn since the page opened
 * @property {{ id: string } | null} run the run shown
 * @property {ArchiveShown | null} archive
 * @property {import('./population-view.js').PopulationCounters | null} population the population view's counters
 * @property {number | null} shareMs how long the last share link took to read
 * @property {unknown} estimate the last run estimate the server gave (/api/estimate)
 * @property {number} runsListed how many times the runs list was drawn
 * @property {(() => { scale: number, left: number, groundY: number }) | null} editorView where the editor's view is, so a drag can aim at metres
 * @property {boolean} ready the page has started
 */

/** @type {StudioDebug} */
export const debug = {
  doc: null, valid: false, generations: [], replay: null, framesDrawn: 0, run: null, archive: null,
  population: null, shareMs: null, estimate: null, runsListed: 0, editorView: null, ready: false,
};

Object.assign(window, { studio: debug });
