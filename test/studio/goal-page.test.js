// The Evolve form's goal picker, in Chromium: its choices are the library's
// recipes, choosing one fills the fields (the controller from the creature
// drawn, as the library picks it), choosing none puts the defaults back, and
// a run started from it records its recipe and shows it again.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { RECIPE_NAMES, DEFAULT_CONFIG } from '../../lib/index.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText, VIEWPORTS } from './page.js';

describeWith(['chromium'], 'studio goal picker', () => {
  let studio;
  let browser;
  let runsDir;
  beforeAll(async () => {
    runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-goal-'));
    studio = await startStudio({ port: 0, runsDir, workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  const values = (page, ids) => Promise.all(ids.map((id) => page.locator(`#${id}`).inputValue()));
  const shown = (page, id) => page.locator(`#${id}`).isVisible();

  it('fills the form from a recipe, picks the controller from the creature, and puts the defaults back', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.wide);
    expect(await page.locator('#recipe option').evaluateAll((os) => os.map((o) => /** @type {HTMLOptionElement} */ (o).value))).toEqual([...RECIPE_NAMES]);
    expect(await page.locator('#recipe').inputValue()).toBe('reach');
    expect([await shown(page, 'generations'), await shown(page, 'evaluations')]).toEqual([true, false]);

    await page.selectOption('#preset', 'human');
    await page.selectOption('#recipe', 'walk');
    expect(await values(page, ['fitness', 'optimizer', 'controller', 'evaluations', 'task'])).toEqual(['locomotion', 'cmaes', 'simbicon', '6000', 'distance']);
    expect([await shown(page, 'generations'), await shown(page, 'evaluations'), await shown(page, 'locomotion-seconds')]).toEqual([false, true, true]);
    // a creature without two legs walks on the cpg
    await page.selectOption('#preset', 'snake');
    await waitText(page, '#validation', /^valid/);
    expect(await page.locator('#controller').inputValue()).toBe('cpg');

    await page.selectOption('#recipe', 'climb');
    expect(await values(page, ['task', 'terrain', 'fitness', 'controller', 'optimizer', 'evaluations'])).toEqual(['climb', 'stairs', 'report', 'open-loop', 'cmaes', '2000']);
    await page.selectOption('#recipe', 'reach');
    expect(await values(page, ['task', 'terrain', 'fitness', 'controller', 'optimizer', 'generations']))
      .toEqual([DEFAULT_CONFIG.task, '', DEFAULT_CONFIG.fitness, DEFAULT_CONFIG.controller, DEFAULT_CONFIG.optimizer, '100']);
    expect([await shown(page, 'generations'), await shown(page, 'evaluations')]).toEqual([true, false]);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);

  it('starts a run of the recipe that records it, and shows it again with the run', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.wide);
    await page.selectOption('#preset', 'human');
    await page.selectOption('#recipe', 'walk');
    await page.fill('#evaluations', '12');
    await page.fill('#locomotion-seconds', '1');
    const id = await startRun(page);
    const { config } = JSON.parse(readFileSync(join(runsDir, id, 'config.json'), 'utf8'));
    expect(config).toMatchObject({ fromRecipe: 'walk', fitness: 'locomotion', optimizer: 'cmaes', controller: 'simbicon', evaluations: 12 });
    // another page opening the run shows its goal and its settings
    await page.selectOption('#recipe', 'reach');
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await waitText(page, '#run-status', new RegExp(`^${id}: finished`));
    expect(await values(page, ['recipe', 'controller', 'evaluations'])).toEqual(['walk', 'simbicon', '12']);
    expect(errors).toEqual([]);
    await context.close();
  }, 90_000);
});
