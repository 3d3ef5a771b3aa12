// @ts-check
// The population view's leaderboard: a short ranked list beside what the
// canvas shows, each row its rank, its score and the metres it walked, and
// a button: in the live view a click follows that creature (the camera and
// the solid drawing go to it), in the timelapse it plays that generation's
// champion. Rows are rebuilt only when what they rank changes, never per
// frame, so that a row keeps the keyboard's focus while the view plays.

import { points } from './format.js';

/**
 * @typedef {{ key: number, name: string, fitness: number, metres: number, current: boolean }} BoardRow
 */

/**
 * @param {HTMLOListElement} list
 * @param {HTMLElement} caption
 * @param {(key: number) => void} onPick
 */
export function createBoard(list, caption, onPick) {
  let drawn = '';
  list.addEventListener('click', (e) => {
    const b = /** @type {HTMLElement} */ (e.target).closest('button');
    if (b) onPick(Number(b.dataset.key));
  });
  return {
    /**
     * @param {string} title  what is ranked ("generation 12, best first")
     * @param {BoardRow[]} rows  best first
     * @param {string} action  what a click does ("follow", "play")
     */
    show(title, rows, action) {
      const key = JSON.stringify([title, rows, action]);
      if (key === drawn) return;
      drawn = key;
      caption.textContent = title;
      const focused = document.activeElement instanceof HTMLElement && list.contains(document.activeElement) ? document.activeElement.dataset.key : null;
      list.replaceChildren(...rows.map((r, i) => {
        const li = document.createElement('li');
        const b = document.createElement('button');
        b.type = 'button';
        b.dataset.key = String(r.key);
        b.textContent = `${i + 1}. ${r.name} · ${r.metres.toFixed(2)} m · ${points(r.fitness)}`;
        // its name is its text (what a speech-input user says); what a click does, and the unit of the score, in its title
        b.title = `${action} ${r.name}: ${r.metres.toFixed(2)} m, ${points(r.fitness)} points`;
        b.setAttribute('aria-pressed', String(r.current));
        li.append(b);
        return li;
      }));
      if (focused !== null) /** @type {HTMLElement | null} */ (list.querySelector(`button[data-key="${focused}"]`))?.focus();
    },
  };
}
