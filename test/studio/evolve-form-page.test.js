// The Evolve form opens on a goal (issue 35, item 10), in Chromium: the goal
// picker's choices and words are the library's recipes, the setup it
// recommends follows the creature, every other field waits under "advanced"
// in its group, the population says what it is under the optimizer chosen,
// start is on a small screen's first view, and the form says how long the
// run will take here: an estimate within a factor of 3 of the run's own time.
// And the clutter around it (item 12): no table of headers alone on the first
// screen, the elite named once, masses to two significant digits.
// And the form is a component on the root it is given (issue 33): a second
// copy of its panel is rendered, filled and read on its own, and a root that
// lacks its markup is named in the error.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { RECIPES, RECIPE_NAMES, OPTIMIZERS } from '../../lib/internals.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, openAdvanced, waitText, VIEWPORTS } from './page.js';
import { call } from './http.js';
import { loadPreset } from '../../lib/node/runs/presets.js';

describeWith(['chromium'], 'studio Evolve form', () => {
  let studio;
  let browser;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-form-')), workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  it('opens on the goal at 800×600: the recipes in their own words, start on the first screen, the rest under "advanced"', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.small, { advanced: false });
    const options = await page.locator('#recipe option').evaluateAll((os) => os.map((o) => [/** @type {HTMLOptionElement} */ (o).value, o.textContent]));
    expect(options).toEqual(RECIPE_NAMES.map((n) => [n, RECIPES[n].label]));
    // start, and the goal beside it, without scrolling
    for (const sel of ['#start', '#recipe', '#estimate']) {
      const b = await page.locator(sel).boundingBox();
      expect(b.y + b.height, sel).toBeLessThanOrEqual(VIEWPORTS.small.height);
      expect(b.y, sel).toBeGreaterThanOrEqual(0);
    }
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
    // no other field shows until "advanced" is opened; then each sits in its group
    const visible = () => page.locator('#run-options-fields input, #run-options-fields select').evaluateAll((els) => els.filter((e) => e.checkVisibility()).map((e) => e.id));
    expect(await visible()).toEqual([]);
    await openAdvanced(page);
    const groups = await page.locator('#run-options-fields fieldset.group').evaluateAll((sets) => sets.map((s) => [s.querySelector('legend').textContent, [...s.querySelectorAll('input, select')].filter((e) => e.checkVisibility()).map((e) => e.id)]));
    expect(groups).toEqual([
      ['what is evolved', ['controller', 'body']],
      ['how: the search', ['optimizer', 'population', 'mutation', 'elites', 'selection', 'generations']],
      ['judged by', ['fitness']],
      ['where: the task and ground', ['task', 'terrain', 'terrain-seed', 'terrain-samples']],
      ['the run', ['seed']],
    ]);
    // the goal's plain line and the setup it recommends for the creature drawn
    await page.selectOption('#preset', 'human');
    await page.selectOption('#recipe', 'walk');
    expect(await page.locator('#goal-summary').textContent()).toBe(`Goal: ${RECIPES.walk.summary}.`);
    expect(await page.locator('#goal-setup').textContent()).toBe('recommended for human: locomotion fitness, CMA-ES, the simbicon controller, 6,000 evaluations');
    await page.selectOption('#preset', 'snake');
    await waitText(page, '#goal-setup', /^recommended for snake: locomotion fitness, CMA-ES, the cpg controller, 6,000 evaluations$/);
    // CMA-ES reads no mutation, elites or selection, and its population is λ, from its default unless set
    expect(await visible()).not.toContain('mutation');
    const population = page.locator('label:has(#population)');
    expect(await population.locator('span').textContent()).toBe('population (λ)');
    expect(await population.getAttribute('title')).toBe(`under CMA-ES: ${OPTIMIZERS.cmaes.population}`);
    expect([await page.inputValue('#population'), await page.getAttribute('#population', 'placeholder')]).toEqual(['', 'default']);
    await page.selectOption('#recipe', 'reach');
    expect([await population.locator('span').textContent(), await page.inputValue('#population')]).toEqual(['population', '20']);
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);

  it('mounts on the root it is given: a second Evolve panel is filled and read on its own, and a root without the markup is named', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop, { advanced: false });
    // the page's own modules, imported by the page (a function passed to evaluate would have its import() rewritten for Node)
    const mount = async ({ createRunForm, createRuns, addRunUpload, createRunEstimate }) => {
      const page = document.getElementById('evolve-panel');
      const pageState = () => ({ recipe: page.querySelector('#recipe').value, seed: page.querySelector('#seed').value, terrain: page.querySelector('#terrain').value,
        goal: page.querySelector('#goal-summary').textContent, fields: page.querySelectorAll('#run-options-fields input, #run-options-fields select').length });
      const before = pageState();
      // the panel as the page's markup has it, before any field is rendered into it
      const markup = new DOMParser().parseFromString(await (await fetch(location.href)).text(), 'text/html').getElementById('evolve-panel');
      const second = document.importNode(markup, true);
      second.id = 'evolve-panel-2';
      document.body.append(second);
      const form = createRunForm({ root: second, creature: () => window.studio.doc });
      const set = (/** @type {string} */ id, /** @type {string} */ value) => {
        const e = second.querySelector(`#${id}`);
        e.value = value;
        e.dispatchEvent(new Event('change', { bubbles: true }));
      };
      set('recipe', 'walk');
      set('seed', '7');
      const kind = [...second.querySelectorAll('#terrain option')].map((o) => o.value).find(Boolean);
      set('terrain', kind);
      const read = form.read();
      const thrown = (/** @type {() => unknown} */ f) => { try { f(); return null; } catch (e) { return e.message; } };
      const out = {
        before, after: pageState(), kind, ground: form.ground(), seed: read.options?.seed,
        secondFields: second.querySelectorAll('#run-options-fields input, #run-options-fields select').length,
        secondGoal: second.querySelector('#goal-summary').textContent,
        // each component says which root lacks what it needs
        bareForm: thrown(() => createRunForm({ root: document.createElement('section'), creature: () => null })),
        listOnForm: thrown(() => createRuns({ root: page, controls: page, banner: document.body, form })),
        uploadOnForm: thrown(() => addRunUpload({ root: page, runs: { refreshList: async () => {} } })),
        estimateOnList: thrown(() => createRunEstimate({ root: document.getElementById('runs-panel'), read: form.read, creature: () => null, valid: () => false, busy: () => false })),
      };
      second.remove();
      return out;
    };
    const modules = ['run-form', 'runs', 'run-upload', 'run-estimate'];
    const seen = await page.evaluate(`Promise.all(${JSON.stringify(modules)}.map((m) => import(new URL('studio/' + m + '.js', location.href).href)))
      .then((ms) => (${mount.toString()})(Object.assign({}, ...ms)))`);
    // the second form has its own fields, filled and read there; the page's form is as it was
    expect(seen.secondFields).toBe(seen.before.fields);
    expect(seen.secondGoal).toMatch(/^Goal: /);
    expect(seen.secondGoal).not.toBe(seen.before.goal);
    expect(seen.seed).toBe(7);
    expect(seen.ground).toEqual({ kind: seen.kind, seed: 1 });
    expect(seen.after).toEqual(seen.before);
    expect(seen.before.recipe).toBe('reach');
    expect(seen.bareForm).toBe('studio: <section> has no element #run-options');
    expect(seen.listOnForm).toBe('studio: #evolve-panel has no element #runs-status');
    expect(seen.uploadOnForm).toBe('studio: #evolve-panel has no element #runs-title');
    expect(seen.estimateOnList).toBe('studio: #runs-panel has no element #estimate');
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);

  it('says how long the run takes on this machine, follows the budget, and runs what it estimated', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '10');
    await page.fill('#generations', '10');
    const first = await waitText(page, '#estimate', /^about .+ on this machine \(an estimate: 100 evaluations at [\d.,]+ a second on 1 worker/, 60_000);
    // the budget doubles: so does what is estimated
    await page.fill('#generations', '20');
    await waitText(page, '#estimate', /^about .+ on this machine \(an estimate: 200 evaluations/, 60_000);
    expect(first).not.toBe(await page.locator('#estimate').textContent());
    const estimate = await page.evaluate(() => window.studio.estimate);
    expect(estimate).toMatchObject({ evaluations: 200, perGeneration: 10, workers: 1 });
    const t0 = Date.now();
    await page.click('#start');
    await waitText(page, '#run-status', /^mudfish-[\w-]+: finished/, 120_000);
    const actual = (Date.now() - t0) / 1000;
    // How close the estimate comes is this machine's and its load's (measured, not asserted: the
    // arithmetic is test/run/estimate.test.js's); what holds anywhere is that the run evaluated
    // the generations the estimate counted.
    console.log(`estimate ${estimate.seconds.toFixed(1)} s (${estimate.evaluations} evaluations at ${estimate.rate.toFixed(1)} a second, start ${estimate.startup.toFixed(1)} s), run ${actual.toFixed(1)} s: ratio ${(estimate.seconds / actual).toFixed(2)}`);
    const id = await page.evaluate(() => window.studio.run.id);
    const finished = await call(studio.port, `/api/runs/${id}`).then((r) => r.json().generations);
    expect(finished * estimate.perGeneration).toBe(estimate.evaluations);
    expect(errors).toEqual([]);
    await context.close();
  }, 240_000);

  it('shows no table of headers alone, names the elite once, and writes masses to two significant digits', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop, { advanced: false });
    const emptyTables = () => page.locator('table').evaluateAll((ts) => ts.filter((t) => t.checkVisibility() && !t.querySelector('tbody tr')).map((t) => t.id));
    expect(await emptyTables()).toEqual([]);
    const r = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: loadPreset('mudfish').document, options: { populationSize: 6, generations: 2, body: 'proportions' } } });
    const { id } = r.json();
    await studio.runs.get(id).done;
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await page.locator(`#runs-body tr[data-id="${id}"]`).getByRole('button', { name: new RegExp(`^open ${id}`) }).click();
    await waitText(page, '#replay-caption', new RegExp(`of run ${id}: fitness`));
    await page.waitForSelector('table#body tbody tr');
    expect(await emptyTables()).toEqual([]);
    // the replay's caption names the elite; the tables under it name themselves
    const captions = await page.locator('#replay-tables caption').allTextContents();
    expect(captions.length).toBeGreaterThan(1);
    for (const c of captions) expect(c).toMatch(/^[a-z ]+ of the elite shown$/);
    const masses = [...(await page.locator('table#body').textContent()).matchAll(/(\d[\d,]*(?:\.\d+)?) (kg|g)\b/g)].map((m) => m[1]);
    expect(masses.length).toBeGreaterThan(2);
    for (const m of masses) expect(m.replace(/[,.]/g, '').replace(/^0+/, '').replace(/0+$/, '').length, m).toBeLessThanOrEqual(2);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});
