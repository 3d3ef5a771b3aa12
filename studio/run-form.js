// @ts-check
// The Evolve form on its panel: its fields (run-options.js renders and reads
// them), the goal's two lines under the toolbar, the advanced group kept as
// the user left it, and the ground the next run will stand on. The other
// components reach the form only through what this returns: runs read and
// fill it, the estimate reads it, the editor previews its ground.
import { within } from './dom.js';
import { load, save } from './storage.js';
import { renderRunOptions, readRunOptions, showProblem, showRunOptions, fillFromRecipe, goalSetup } from './run-options.js';

/**
 * @param {{ root: HTMLElement, creature: () => unknown }} o
 *   root: the panel that holds the form (#evolve-panel); creature: the skeleton document drawn
 */
export function createRunForm({ root, creature }) {
  const { part, partOf } = within(root);
  const form = partOf('run-options', HTMLFormElement);
  renderRunOptions(form, undefined, { creature });
  const recipe = partOf('recipe', HTMLSelectElement);
  const terrain = partOf('terrain', HTMLSelectElement);
  const terrainSeed = partOf('terrain-seed', HTMLInputElement);

  // The form opens on the goal: what it asks of the creature, and the setup it recommends
  function showGoal() {
    const g = goalSetup(recipe.value, creature());
    part('goal-summary').textContent = g ? `Goal: ${g.summary}.` : '';
    part('goal-setup').textContent = g?.setup ?? '';
  }
  recipe.addEventListener('change', showGoal);
  // the advanced settings open as the user last left them (closed the first time)
  const advanced = partOf('advanced', HTMLDetailsElement);
  advanced.open = load('local', 'advanced') === true;
  advanced.addEventListener('toggle', () => save('local', 'advanced', advanced.open));
  // a problem is said as it is typed, and goes once it is fixed
  form.addEventListener('input', () => showProblem(form, readRunOptions(form).problem));

  return {
    /** The options the form asks for, or its first problem (run-options.js readRunOptions). */
    read: () => readRunOptions(form),
    /** @param {Parameters<typeof showProblem>[1]} problem  shown at its field; null clears them all */
    showProblem: (problem) => showProblem(form, problem),
    /**
     * The form takes a run's settings and ground (a run opened, a share link).
     * @param {Parameters<typeof showRunOptions>[1]} config
     * @param {Parameters<typeof showRunOptions>[2]} ground
     */
    show: (config, ground) => showRunOptions(form, config, ground),
    /**
     * The creature drawn changed: the goal's picks follow it (walk: simbicon on two or more legs, else cpg) once it is valid, and its words with them.
     * @param {unknown} doc
     * @param {boolean} valid
     */
    creatureChanged(doc, valid) {
      if (valid) fillFromRecipe(form, doc, { only: 'picked' });
      showGoal();
    },
    /** The goal's lines again (the page has started, its creature loaded). */
    showGoal,
    /** The ground the form's terrain asks for, or null for the drawing's own ("as drawn"). */
    ground: () => (terrain.value ? { kind: terrain.value, seed: Number(terrainSeed.value) } : null),
    /** @param {() => void} f  called as the terrain or its seed is changed, while typed too */
    onGroundChange(f) {
      for (const input of [terrain, terrainSeed]) for (const type of ['input', 'change']) input.addEventListener(type, f);
    },
    /** @param {() => void} f  called on any change to the form's fields, while typed too */
    onChange(f) {
      for (const type of ['change', 'input']) form.addEventListener(type, f);
    },
  };
}
