// @ts-check
// A MAP-Elites run's archive: one button per cell of its behaviour space,
// coloured by fitness and ringed where the cell reaches the goal; clicking
// one plays that cell's elite in the replay. Buttons rather than a canvas, so
// that every cell has a name a screen reader and a keyboard can reach.
import { debug } from './debug.js';
import { api, runPath } from './api.js';
import { goalWords } from './goal-words.js';
import { within } from './dom.js';

const fmt = (/** @type {number} */ x) => (Math.abs(x) >= 1000 ? x.toFixed(0) : x.toFixed(1));

/**
 * viridis at t in [0, 1], coarsely: the heat map's colours (archive.png uses the same ramp).
 * @param {number} t
 */
function colour(t) {
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  const x = Math.min(1, Math.max(0, t)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  const c = stops[i].map((v, k) => Math.round(v + (stops[i + 1][k] - v) * f));
  return { css: `rgb(${c.join(',')})`, dark: 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2] < 140 };
}

/**
 * The archive, on the panel `root` that carries its markup (index.html's
 * #archive-panel), which it hides while the run shown has no archive. A cell
 * plays in the replay, another panel: through the replay's own calls only.
 * @param {{ root: HTMLElement, replay: {
 *   play: (runId: string, cell: { index: number, label: string, fitness: number, goalReached: boolean }) => void,
 *   reveal: () => void } }} o
 */
export function createArchiveView({ root, replay }) {
  const { part } = within(root);
  const grid = part('archive-grid');
  const caption = part('archive-caption');
  const xTicks = part('archive-x');
  const yTicks = part('archive-y');
  const legend = part('archive-legend');
  const axes = part('archive-axes');
  let token = 0;

  function hide() {
    token += 1;
    root.hidden = true;
    grid.replaceChildren();
    debug.archive = null;
  }

  /**
   * @typedef {{ index: number, bin: number[], descriptor: number[], fitness: number, goalReached: boolean }} Cell  an archive.json cell, as read
   * @param {string} runId
   * @param {{ cells: Cell[], coverage: number, descriptor: { names: string[], bins: number[], ranges: [number, number][] } }} doc  the run's archive.json
   * @param {string | undefined} task
   * @param {string | undefined} fitness
   */
  function render(runId, doc, task, fitness) {
    const words = goalWords(task, fitness);
    const { names, bins } = doc.descriptor;
    const label = (/** @type {Cell} */ c) => names.map((n, i) => `${n} ${c.descriptor[i].toFixed(2)}`).join(', ');
    const lo = Math.min(...doc.cells.map((c) => c.fitness));
    const hi = Math.max(...doc.cells.map((c) => c.fitness));
    const atGoal = doc.cells.filter((c) => c.goalReached).length;
    caption.textContent = `${doc.cells.length} of ${bins.reduce((a, b) => a * b, 1)} cells filled (${(doc.coverage * 100).toFixed(0)} %) · ◯ ${words.ring}: ${atGoal} · `
      + `${names.join(' × ')} · pick a cell to replay its elite`;
    const button = (/** @type {Cell} */ c) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = `cell${c.goalReached ? ' goal' : ''}`;
      const { css, dark } = colour(hi > lo ? (c.fitness - lo) / (hi - lo) : 1);
      b.style.background = css;
      if (dark) b.classList.add('dark');
      b.textContent = c.goalReached ? '◯' : '';
      const text = `cell ${c.index}: ${label(c)}, fitness ${fmt(c.fitness)}${c.goalReached ? ` ${words.mark}` : ''}`;
      b.setAttribute('aria-label', text);
      b.title = text;
      b.dataset.cell = String(c.index);
      b.onclick = () => {
        replay.play(runId, { index: c.index, label: label(c), fitness: c.fitness, goalReached: c.goalReached });
        // the archive sits below the replay: without this the cell plays where the user cannot see it
        replay.reveal();
      };
      return b;
    };
    if (bins.length === 2) {
      // first measure across, second up, as archive.png draws it
      grid.className = 'archive-grid';
      grid.style.gridTemplateColumns = `repeat(${bins[0]}, minmax(0, 1fr))`;
      const byBin = new Map(doc.cells.map((c) => [`${c.bin[0]},${c.bin[1]}`, c]));
      const items = [];
      for (let y = bins[1] - 1; y >= 0; y--) {
        for (let x = 0; x < bins[0]; x++) {
          const c = byBin.get(`${x},${y}`);
          if (c) items.push(button(c));
          else { const e = document.createElement('span'); e.className = 'cell empty'; items.push(e); }
        }
      }
      grid.replaceChildren(...items);
    } else {
      grid.className = 'archive-list';
      grid.style.gridTemplateColumns = '';
      grid.replaceChildren(...[...doc.cells].sort((a, b) => b.fitness - a.fitness).map(button));
    }
    /** @type {(el: HTMLElement, range: [number, number], reverse: boolean) => void} */
    const ticks = (el, [a, b], reverse) => {
      const values = [a, (a + b) / 2, b].map((v) => String(Number(v.toFixed(2))));
      el.replaceChildren(...(reverse ? values.reverse() : values).map((v) => Object.assign(document.createElement('span'), { textContent: v })));
    };
    if (bins.length === 2) {
      ticks(xTicks, doc.descriptor.ranges[0], false);
      ticks(yTicks, doc.descriptor.ranges[1], true);
    } else { xTicks.replaceChildren(); yTicks.replaceChildren(); }
    const ramp = Object.assign(document.createElement('span'), { className: 'ramp' });
    ramp.setAttribute('aria-hidden', 'true');
    legend.replaceChildren(`colour: fitness ${fmt(lo)}`, ramp, `${fmt(hi)} · ◯ ${words.ring} · grey: no elite`);
    axes.textContent = bins.length === 2 ? `across: ${names[0]} (${doc.descriptor.ranges[0].join('–')}) · up: ${names[1]} (${doc.descriptor.ranges[1].join('–')})` : '';
    root.hidden = false;
    debug.archive = { runId, cells: doc.cells.length, coverage: doc.coverage, atGoal };
  }

  return {
    hide,
    /**
     * Shows run `id`'s archive if it has one (a MAP-Elites run that has ended); hides the panel otherwise.
     * @param {string} id
     * @param {string} [task]
     * @param {string} [fitness]
     */
    async show(id, task, fitness) {
      const mine = ++token;
      let doc;
      try {
        doc = /** @type {Parameters<typeof render>[1]} */ (await api(runPath(id, '/archive')));
      } catch {
        if (mine === token) hide();
        return;
      }
      if (mine === token) render(id, doc, task, fitness);
    },
  };
}
