// The replay panel and the chart, in Chromium: what the elite list selects,
// what the canvas draws, what the caption and the terms say are always one
// elite of one named run (or an import), through runs started one after the
// other, "follow the newest" on and off, and an import. The scrub bar says
// the time and where the goal is; the terms say their units; the chart has a
// view in which gains after the goal show.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, waitText, fitnessIn, VIEWPORTS } from './page.js';
import { eliteOf } from './http.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';

describeWith(['chromium'], 'studio replay and chart, used for real', () => {
  let studio;
  let browser;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-replay-')), workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  async function run(page, { seed, generations = 3 }) {
    await page.fill('#seed', String(seed));
    await page.fill('#generations', String(generations));
    return startRun(page, ` · generation ${generations} of ${generations}`);
  }
  /** What the user sees of the replay: the list's choice, the caption, the total in the terms. */
  const seen = (page) => page.evaluate(() => {
    const list = /** @type {HTMLSelectElement} */ (document.getElementById('elites-list'));
    const option = list.selectedOptions[0];
    const total = [...document.querySelectorAll('#terms tbody tr')].find((tr) => tr.firstElementChild.textContent === 'total');
    return {
      option: option?.textContent ?? '', group: option?.parentElement.tagName === 'OPTGROUP' ? option.parentElement.label : '',
      caption: document.getElementById('replay-caption').textContent, total: total ? total.children[1].textContent : null,
    };
  });
  /** The three agree on one fitness (the list and caption show one decimal). */
  function agree(s) {
    expect(fitnessIn(s.option)).toBe(fitnessIn(s.caption));
    expect(Number(s.total.replace(/,/g, '')).toFixed(1)).toBe(fitnessIn(s.caption).toFixed(1));
  }
  const pick = (page, label) => page.selectOption('#elites-list', { label });
  // the fitness lines' legend; the metres line (each champion's walk, as the population view measures it while
  // it plays) joins it whenever the view has measured one, which these tests do not wait for, and the spread's
  // bands (test/studio/spread-page.test.js) once a generation has one
  const legendOf = (page) => page.evaluate(() => /** @type {any} */ (window).Chart.getChart(document.getElementById('chart')).legend.legendItems
    .map((i) => i.text).filter((t) => !['champion walked (m)', 'spread'].includes(t)));

  it('runs with the fitness profile picked in the form, and shows the replayed elite\'s gait with its units', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    await page.selectOption('#fitness', 'natural');
    await page.selectOption('#selection', 'tournament');
    await run(page, { seed: 3, generations: 2 });
    await page.waitForFunction(() => window.studio.replay?.gait);
    // the natural profile's terms, not the report's
    const terms = await page.locator('#terms tbody tr > :first-child').allTextContents();
    expect(terms).toEqual(['progress', 'survival', 'finish', 'tilt', 'energy', 'total']);
    const gait = Object.fromEntries((await page.locator('#gait tbody tr').evaluateAll((rows) => rows.map((r) => [r.children[0].textContent, r.children[1].textContent]))));
    const replay = await page.evaluate(() => window.studio.replay.gait);
    expect(gait.upright).toBe(replay.maxTilt > 90 ? 'tipped over' : `${Math.round(replay.upright * 100)}%`);
    expect(gait['max tilt']).toBe(`${Math.round(replay.maxTilt)}°`);
    expect(gait.speed).toMatch(/^-?[\d.]+ m\/s$/);
    expect(Object.keys(gait)).toEqual(['upright', 'max tilt', 'speed', 'steps to goal', 'cost of transport', 'period', 'duty factors']);
    // natural scores go on past the goal: the chart marks no goal level, in its lines or its legend
    expect(await legendOf(page)).toEqual(['elite', 'best', 'mean', 'worst']);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('calls the goal distance a marker under the locomotion profile, in the gait table and the time label', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    await page.selectOption('#fitness', 'locomotion');
    await page.fill('#locomotion-seconds', '2');
    await run(page, { seed: 3, generations: 2 });
    await page.waitForFunction(() => window.studio.replay?.gait);
    const rows = await page.locator('#gait tbody tr').evaluateAll((trs) => trs.map((r) => r.children[0].textContent));
    expect(rows).toContain('steps to the marker');
    expect(rows).not.toContain('steps to goal');
    expect(await page.textContent('#replay-time')).toMatch(/ · (to marker [\d.]+ m|past the marker)$/);
    expect(await page.textContent('#run-status')).not.toMatch(/goal/);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('runs on the terrain and with the task picked in the form, and replays on that ground with the task\'s terms', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    await page.selectOption('#task', 'climb');
    await page.selectOption('#terrain', 'stairs');
    await page.fill('#terrain-seed', '4');
    await run(page, { seed: 2, generations: 2 });
    await page.waitForFunction(() => window.studio.replay?.terrain);
    expect(await page.evaluate(() => window.studio.replay.terrain)).toEqual({ kind: 'stairs', seed: 4 });
    const terms = await page.locator('#terms tbody tr > :first-child').allTextContents();
    expect(terms).toEqual(['distance', 'backtrack', 'head contact', 'time', 'climb', 'total']);
    // a climb is done at the top of the stairs: what the head's distance measures is named the goal line, everywhere
    const gaitRows = await page.locator('#gait tbody tr > :first-child').allTextContents();
    expect(gaitRows).toContain('steps to the goal line');
    expect(gaitRows).not.toContain('steps to goal');
    expect(await page.textContent('#replay-time')).toMatch(/ · (to goal line [\d.]+ m|goal line reached at [\d.]+ s)$/);
    expect(await page.textContent('#run-status')).not.toMatch(/goal reached/);
    for (const label of await page.locator('#elites-list option').allTextContents()) expect(label).not.toMatch(/\(goal\)/);
    // the form's name for a bad seed, checked in the page
    await page.fill('#terrain-seed', '-1');
    await page.click('#start');
    await waitText(page, '#options-error', /^terrain seed: expected an integer in \[0, 4294967295\], found -1$/);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('always shows one elite of one named run in the list, the canvas, the caption and the terms', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '6');
    const a = await run(page, { seed: 1 });
    await waitText(page, '#replay-caption', new RegExp(`of run ${a}: fitness`));
    agree(await seen(page));

    // follow off, generation 0 of run A, then a run B with seed 2
    await page.uncheck('#follow');
    const first = (await seen(page)) && await page.locator('#elites-list option').first().textContent();
    expect(first).toMatch(/^generation 0: /);
    await pick(page, first);
    await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation 0 of run ${a}: fitness`));
    const a0 = await seen(page);
    agree(a0);
    expect(a0.group).toBe(`run ${a}`);
    const b = await run(page, { seed: 2 });
    const afterB = await seen(page);
    // nothing of run A is shown while run B's elites are listed
    expect(afterB.caption).toBe(`pick an elite of run ${b} ("follow the newest" is off)`);
    expect(afterB.option).toBe('pick an elite');
    expect(afterB.total).toBeNull();
    expect(await page.locator('#elites-list optgroup').getAttribute('label')).toBe(`run ${b}`);
    await pick(page, await page.locator('#elites-list optgroup option').first().textContent());
    await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation 0 of run ${b}: fitness`));
    agree(await seen(page));

    // follow on: run B's newest, then run C's, never one of another run
    await page.check('#follow');
    const newestB = await page.locator('#elites-list optgroup option').last().textContent();
    await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation ${/generation (\d+)/.exec(newestB)[1]} of run ${b}: fitness`));
    agree(await seen(page));
    await page.fill('#seed', '3');
    await page.click('#start');
    const c = (await waitText(page, '#run-status', /^mudfish-[\w-]+: (evaluating|generation)/)).split(':')[0];
    expect(c).not.toBe(b);
    // (run ids are directory names: C's may be B's with a suffix, so each is matched whole)
    expect((await seen(page)).caption).toMatch(new RegExp(`run ${c}(:|$)`));
    await waitText(page, '#run-status', new RegExp(`^${c}: finished`), 60_000);
    const newestC = await page.locator('#elites-list optgroup option').last().textContent();
    await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation ${/generation (\d+)/.exec(newestC)[1]} of run ${c}: fitness`));
    const shownC = await seen(page);
    agree(shownC);
    expect(shownC.option).toBe(newestC);

    // an import is selected in the list as what plays, and says it is not from a run
    await page.click('#export');
    await page.click('#import');
    await waitText(page, '#elite-result', 'imported: replays to its recorded fitness exactly');
    const imported = await seen(page);
    expect(imported.group).toBe('imported');
    expect(imported.option).toMatch(/^imported mudfish, generation \d+: /);
    expect(imported.caption).toMatch(/^mudfish, generation \d+, imported \(not from a run\): fitness /);
    agree(imported);
    expect(await page.locator('#follow').isChecked()).toBe(false);
    expect(errors).toEqual([]);
    await context.close();
  }, 180_000);

  it('calls a creature that tipped over not upright, however high its head, and names the goal line apart from a climb\'s goal', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    // the page's own module, in the page (the string keeps vitest from rewriting its import)
    await page.evaluate("import('/studio/replay-tables.js').then((m) => { window.tables = m; })");
    const rows = await page.evaluate(() => {
      const { renderReplayTables } = /** @type {any} */ (window).tables;
      const box = document.createElement('div');
      const gait = { upright: 1, maxTilt: 95, speed: 0.2, stepsToGoal: null, costOfTransport: null, dutyFactors: {}, period: null };
      renderReplayTables(box, { fitness: { total: 1 }, gait, elite: { config: { task: 'climb' } } }, 'x');
      return Object.fromEntries([...box.querySelectorAll('#gait tbody tr')].map((tr) => [tr.children[0].textContent, [tr.children[1].textContent, tr.children[2].textContent]]));
    });
    expect(rows.upright).toEqual(['tipped over', 'its torso turned past 90° (its head was at 60% of its starting height or more on 100% of steps)']);
    expect(rows['max tilt'][0]).toBe('95°');
    expect(rows['steps to the goal line']).toEqual(['not crossed', "when the head crossed the goal line, which is not the climb task's goal (the top of the stairs)"]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('imports an elite from a file, and says how a mismatched one differs in rounded numbers', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    // an elite whose recorded terms are all 0: its replay differs in every one that moved
    const elite = eliteOf(loadPreset('mudfish').document, {}, await loadEngine('box2d-wasm'));
    const file = join(mkdtempSync(join(tmpdir(), 'skelevo-studio-import-')), 'mudfish-elite.json');
    writeFileSync(file, JSON.stringify(elite));
    await page.setInputFiles('#import-file', file);
    const text = await waitText(page, '#elite-result', /^imported, but it replays differently: /);
    expect(text).toMatch(/total recorded 0\.00, replayed -?[\d,]+\.\d\d(;|$)/);
    expect(text).not.toMatch(/\d\.\d{3,}/);
    expect(JSON.parse(await page.inputValue('#elite-json'))).toEqual(elite);
    await waitText(page, '#replay-caption', /^mudfish, generation 0, imported \(not from a run\): fitness/);
    // a file that is not JSON says which file
    const bad = join(mkdtempSync(join(tmpdir(), 'skelevo-studio-import-')), 'notes.json');
    writeFileSync(bad, 'not json');
    await page.setInputFiles('#import-file', bad);
    await waitText(page, '#elite-result', /^import failed: notes\.json: not valid JSON: /);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('says when picking an elite lets go of "follow the newest", and follows the next run again', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    await page.selectOption('#preset', 'mudfish');
    await page.fill('#population', '4');
    const a = await run(page, { seed: 5, generations: 2 });
    await waitText(page, '#replay-caption', new RegExp(`of run ${a}: fitness`));
    // an older elite, picked from the list: following lets go, visibly
    const replayTop = async () => (await page.locator('#replay').boundingBox()).y;
    const top = await replayTop();
    await pick(page, await page.locator('#elites-list optgroup option').first().textContent());
    expect(await page.isChecked('#follow')).toBe(false);
    // the note takes what is left of the toolbar's line: the replay does not move down for it
    expect(await replayTop()).toBe(top);
    expect(await page.textContent('#follow-note')).toBe('off: your pick stays on screen');
    // the next run is followed: its newest elite plays, not run A's pick
    const b = await run(page, { seed: 6, generations: 2 });
    expect(await page.isChecked('#follow')).toBe(true);
    expect(await page.textContent('#follow-note')).toBe('');
    const newestB = await page.locator('#elites-list optgroup option').last().textContent();
    await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation ${/generation (\d+)/.exec(newestB)[1]} of run ${b}: fitness`));
    // an import lets go too, and the next run takes over from it
    await page.click('#export');
    await page.click('#import');
    await waitText(page, '#elite-result', /^imported/);
    expect(await page.isChecked('#follow')).toBe(false);
    expect(await page.textContent('#follow-note')).toBe('off: the import stays on screen');
    const c = await run(page, { seed: 7, generations: 2 });
    expect(await page.isChecked('#follow')).toBe(true);
    await waitText(page, '#replay-caption', new RegExp(`of run ${c}: fitness`));
    expect(await page.locator('#elites-list optgroup').first().getAttribute('label')).toBe(`run ${c}`);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('labels the scrub bar with the time and the goal, ending at the moment the goal is reached; the terms say their units; the chart zooms on the elite', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    // a goal 1 m away: the elite reaches it in generation 0, and goes on getting faster
    await page.fill('#goal', '1');
    await page.press('#goal', 'Enter');
    await page.fill('#population', '6');
    const id = await run(page, { seed: 1, generations: 8 });
    await waitText(page, '#replay-caption', new RegExp(`^mudfish, generation \\d+ of run ${id}: fitness 99`));

    const slider = page.getByRole('slider', { name: 'time' });
    await slider.focus();
    await page.keyboard.press('End');
    const end = await waitText(page, '#replay-time', /^t = ([\d.]+) s of \1 s · goal reached at \1 s$/);
    expect(await slider.getAttribute('aria-valuetext')).toBe(end);
    const seconds = Number(/of ([\d.]+) s/.exec(end)[1]);
    await page.keyboard.press('Home');
    expect(await waitText(page, '#replay-time', /^t = 0\.00 s/)).toBe(`t = 0.00 s of ${seconds.toFixed(2)} s · to goal 1.00 m`);
    // back from the end, past the half second the last pose is held for
    await page.keyboard.press('End');
    for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowLeft');
    expect(await page.locator('#replay-time').textContent()).toMatch(/ · to goal 0\.\d\d m$/);

    // the terms, in their units: the time term is points for steps, and the steps are the replay's
    const rows = await page.locator('#terms tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
    expect(await page.locator('#terms thead th').allTextContents()).toEqual(['term', 'points', 'what it measured']);
    const byTerm = Object.fromEntries(rows.map(([t, ...rest]) => [t, rest]));
    expect(byTerm.distance[1]).toBe('furthest head progress 1 m of 1 m (100,000 a metre)');
    const [, steps, s] = /^(\d+) steps = ([\d.]+) s \(−0\.01 a step\)$/.exec(byTerm.time[1]);
    expect(Number(s)).toBeCloseTo(seconds, 2);
    expect(Number(steps)).toBe(Math.round(seconds * 60));
    expect(Number(byTerm.time[0])).toBeCloseTo(-0.01 * Number(steps), 6);
    expect(byTerm['head contact'][1]).toBe('head never touched the ground');

    // the chart: on the whole range the elite is flat once the goal is reached; zoomed, its gains show
    const eliteSpan = () => page.evaluate(() => {
      const ys = /** @type {any} */ (window).Chart.getChart(document.getElementById('chart')).getDatasetMeta(0).data.map((p) => p.y);
      return Math.max(...ys) - Math.min(...ys);
    });
    await page.selectOption('#chart-view', 'all');
    expect(await eliteSpan()).toBeLessThan(3);
    expect(await legendOf(page)).toEqual(['elite', 'best', 'mean', 'worst', 'goal (100,000)']);
    await page.selectOption('#chart-view', 'zoom');
    expect(await eliteSpan()).toBeGreaterThan(40);
    expect(await page.evaluate(() => /** @type {any} */ (window).Chart.getChart(document.getElementById('chart')).options.scales.x.title.text))
      .toBe('generation · fitness zoomed on the elite from generation 0');
    // at 800×600 the chart is 140 px high: each axis title fits along its axis, uncut
    await page.setViewportSize({ width: 800, height: 600 });
    await page.waitForFunction(() => /** @type {any} */ (window).Chart.getChart(document.getElementById('chart')).height < 150);
    const fits = await page.evaluate(() => {
      const chart = /** @type {any} */ (window).Chart.getChart(document.getElementById('chart'));
      chart.ctx.font = '12px system-ui, sans-serif';
      return ['x', 'y'].map((k) => {
        const s = chart.scales[k];
        return { axis: k, text: chart.ctx.measureText(s.options.title.text).width, room: k === 'x' ? s.width : s.height };
      });
    });
    for (const f of fits) expect(f.text, f.axis).toBeLessThanOrEqual(f.room);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('works on the root it is given: a copy of the panel imports on its own, and a root without an element is named', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    const before = await page.evaluate(() => ({ caption: document.getElementById('replay-caption').textContent, result: document.getElementById('elite-result').textContent }));
    // the page's own modules, mounted again on copies of their panels: ids repeat, so only a lookup under the root finds the copy's
    // (a string: vitest would rewrite an import() written in this file)
    await page.evaluate("Promise.all([import('/studio/replay.js'), import('/studio/archive-view.js')]).then(([r, a]) => { window.modules = { ...r, ...a }; })");
    const refused = await page.evaluate(() => {
      const { createReplay, createArchiveView } = /** @type {any} */ (window).modules;
      const copy = (/** @type {string} */ id, /** @type {string} */ as) => {
        const c = /** @type {HTMLElement} */ (document.getElementById(id).cloneNode(true));
        c.id = as;
        document.body.append(c);
        return c;
      };
      const replay = createReplay({ root: copy('replay-panel', 'replay-copy') });
      const noScrub = copy('replay-panel', 'replay-no-scrub');
      noScrub.querySelector('#scrub').remove();
      const noGrid = copy('archive-panel', 'archive-no-grid');
      noGrid.querySelector('#archive-grid').remove();
      const said = (/** @type {() => unknown} */ f) => { try { f(); return 'made'; } catch (e) { return /** @type {Error} */ (e).message; } };
      return [said(() => createReplay({ root: noScrub })), said(() => createArchiveView({ root: noGrid, replay }))];
    });
    expect(refused).toEqual(['studio: #replay-no-scrub has no element #scrub', 'studio: #archive-no-grid has no element #archive-grid']);
    const elite = eliteOf(loadPreset('mudfish').document, {}, await loadEngine('box2d-wasm'));
    await page.fill('#replay-copy #elite-json', JSON.stringify(elite));
    await page.click('#replay-copy #import');
    await waitText(page, '#replay-copy #elite-result', /^imported, but it replays differently: /);
    await waitText(page, '#replay-copy #replay-caption', /^mudfish, generation 0, imported \(not from a run\): fitness/);
    expect(await page.locator('#replay-copy #elites-list option').allTextContents()).toEqual([expect.stringMatching(/^imported mudfish, generation 0: /)]);
    // the page's own panel saw none of it
    expect(await page.evaluate(() => ({ caption: document.getElementById('replay-caption').textContent, result: document.getElementById('elite-result').textContent }))).toEqual(before);
    expect(await page.locator('#replay-panel #elites-list option').allTextContents()).toEqual(['no elite yet']);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);
});
