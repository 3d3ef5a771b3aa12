// The skeleton editor used as people use it, in Chromium: JSON that is not a
// skeleton, an elite opened by mistake, slips of the mouse, messages that
// must go when they stop being true, a goal that must be reachable, the
// keyboard, the preset menu, and the run form's own names in its errors.
// Each test drives the page with the mouse and keyboard and checks what the
// page shows: its text, its buttons, and its canvas's pixels.
import { it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startStudio } from '../../lib/node/studio/server.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { loadPreset } from '../../lib/node/runs/presets.js';
import { loadEngine } from '../../lib/node/engines/engine-loader.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';
import { openPage, startRun, drag, dragPixels, screenOf, shownDoc, waitText, pixelsOf, hex, VIEWPORTS } from './page.js';
import { eliteOf, call } from './http.js';

const BONE = hex('#4a6fa5');
const SELECTED = hex('#b7791f');
const BAD = hex('#c62828');
const GOAL = hex('#2e9e44');
const WHITE = hex('#ffffff');
const libraryMessage = (doc) => { try { validateSkeleton(doc, { file: 'skeleton' }); return 'valid'; } catch (e) { return String(e); } };

describeWith(['chromium'], 'studio editor, used for real', () => {
  let studio;
  let browser;
  beforeAll(async () => {
    studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-editor-')), workers: 1 });
    browser = await launchChromium();
  }, 60_000);
  afterAll(async () => { await browser?.close(); await studio?.close(); });

  /** A fresh page (its own storage) with a three-bone creature drawn by mouse. */
  async function withCreature(viewport = VIEWPORTS.wide) {
    const p = await openPage(browser, studio, viewport);
    await drag(p.page, [0, 0.6], [1, 0.6]);
    await drag(p.page, [0.2, 0.6], [0, 0.05]);
    await drag(p.page, [0.8, 0.6], [1, 0.05]);
    await waitText(p.page, '#validation', 'valid: 3 bones, 2 joints');
    return p;
  }

  /** The editor's status line, once it says `text`. */
  const said = (page, text) => waitText(page, '#editor-message', text);

  it('draws a three-bone creature with the keyboard alone, saying each step in its status line, with each joint drawn', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    // the canvas is the next Tab stop after the goal field
    await page.locator('#goal').focus();
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('editor');
    expect(await page.locator('#editor-message').getAttribute('role')).toBe('status');
    await page.keyboard.press('a');
    await said(page, 'added the torso torso, its head on top: A adds a bone at its hips');
    await page.keyboard.press('a');
    await said(page, 'added bone bone1 to torso');
    // the joint at the hips: a white ring larger than the renderer's dot, and, its bone being selected, a ring in the
    // selection's colour just above the pivot, where the selected bone's own outline does not reach
    const [hx, hy] = await screenOf(page, [0, 0.5]);
    const box = await page.locator('#editor').boundingBox();
    const [px, py] = [hx - box.x, hy - box.y];
    const ring = () => pixelsOf(page, '#editor', WHITE, { tolerance: 6, region: [px - 3, py - 3, px + 3, py + 3] });
    const ringSelected = () => pixelsOf(page, '#editor', SELECTED, { tolerance: 40, region: [px - 2, py - 7.5, px + 2, py - 5] });
    expect((await ring()).count).toBeGreaterThan(10);
    expect((await ringSelected()).count).toBeGreaterThan(3);
    await page.keyboard.press('[');
    await said(page, 'selected torso (bone 1 of 2, the torso)');
    await page.keyboard.press('A');
    await said(page, 'added bone bone2 to torso');
    await page.keyboard.press('Shift+ArrowRight');
    await said(page, 'moved end of bone2 to (0.25, 0.20) m');
    await page.keyboard.press('ArrowUp');
    await said(page, 'moved end of bone2 to (0.25, 0.25) m');
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    expect((await shownDoc(page)).bones).toEqual([
      { id: 'torso', from: [0, 0.5], to: [0, 1], width: 0.1 },
      { id: 'bone1', parent: 'torso', from: [0, 0.5], to: [0, 0.2], width: 0.1 },
      { id: 'bone2', parent: 'torso', from: [0, 0.5], to: [0.25, 0.25], width: 0.1 },
    ]);
    await page.keyboard.press('Escape');
    await said(page, 'no bone selected: the arrows pan the view');
    expect((await ringSelected()).count).toBe(0);
    expect((await ring()).count).toBeGreaterThan(10);
    // Delete removes a limb, never the torso; undo brings the limb back
    await page.keyboard.press(']');
    await page.keyboard.press('Delete');
    await said(page, 'the torso carries every other bone: clear starts a new drawing');
    await page.keyboard.press(']');
    await page.keyboard.press(']');
    await page.keyboard.press('Delete');
    await said(page, 'deleted "bone2". Undo brings it back.');
    await page.keyboard.press('Control+z');
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('mirrors a limb with M and with the button into a skeleton the library validates and the server evolves', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    const human = loadPreset('human').document;
    const oneSided = { ...human, bones: human.bones.filter((b) => !b.id.startsWith('right-')) };
    await page.fill('#json', JSON.stringify(oneSided));
    await waitText(page, '#validation', 'valid: 7 bones, 6 joints');
    await page.locator('#editor').focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press(']');
    await said(page, 'selected left-thigh (bone 3 of 7, jointed to abdomen)');
    await page.keyboard.press('m');
    await said(page, 'mirrored left-thigh and the 2 bones below it: added right-thigh, right-shin, right-foot');
    // the arm, picked with the mouse and mirrored with the button
    await page.click('input[value=select]');
    const arm = oneSided.bones.find((b) => b.id === 'left-upper-arm');
    const [x, y] = await screenOf(page, [(arm.from[0] + arm.to[0]) / 2, (arm.from[1] + arm.to[1]) / 2]);
    await page.mouse.click(x, y);
    expect(await page.inputValue('#bone-name')).toBe('left-upper-arm');
    await page.click('#mirror');
    await said(page, 'mirrored left-upper-arm and the 1 bones below it: added right-upper-arm, right-forearm');
    await waitText(page, '#validation', 'valid: 12 bones, 11 joints');
    const doc = await shownDoc(page);
    expect(doc.bones.find((b) => b.id === 'right-thigh')).toEqual({ id: 'right-thigh', parent: 'abdomen', from: [0, 0.75], to: [-0.1, 0.4], width: 0.12 });
    expect(validateSkeleton(doc, { file: 'skeleton' }).joints).toHaveLength(11);
    // the torso cannot be mirrored: the button is greyed out, and M says why
    await page.locator('#editor').focus();
    await page.keyboard.press('Escape');
    await page.keyboard.press(']');
    expect(await page.locator('#mirror').isDisabled()).toBe(true);
    await page.keyboard.press('m');
    await said(page, 'mirror: the torso has no joint to mirror about; select a limb');
    // and the server takes it and evolves it
    const r = await call(studio.port, '/api/runs', { method: 'POST', body: { skeleton: doc, options: { populationSize: 4, generations: 1 } } });
    expect(r.status).toBe(200);
    const run = studio.runs.get(r.json().id);
    await run.done;
    expect(run.summary()).toMatchObject({ state: 'finished', generations: 1, creature: 'human' });
    expect(Number.isFinite(run.summary().bestFitness)).toBe(true);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('renames a bone in its field, its children following into the saved JSON, and refuses a name taken or empty in one line', async () => {
    const { page, errors, context } = await withCreature();
    await page.locator('#editor').focus();
    await page.keyboard.press(']');
    await page.keyboard.press(']');
    expect(await page.inputValue('#bone-name')).toBe('bone1');
    await page.fill('#bone-name', 'torso');
    await page.press('#bone-name', 'Enter');
    await said(page, 'bone name: expected a name no other bone has, found "torso" (bones[0])');
    expect(await page.locator('#bone-name').getAttribute('aria-invalid')).toBe('true');
    expect((await shownDoc(page)).bones[1].id).toBe('bone1');
    await page.fill('#bone-name', '');
    await page.press('#bone-name', 'Enter');
    await said(page, 'bone name: expected at least one character, found nothing');
    await page.fill('#bone-name', 'hip');
    await page.press('#bone-name', 'Enter');
    await said(page, 'renamed bone1 to hip');
    expect(await page.locator('#bone-name').getAttribute('aria-invalid')).toBeNull();
    // a child of the renamed bone, from the keyboard: its parent is the new name
    await page.locator('#editor').focus();
    await page.keyboard.press('a');
    await said(page, 'added bone bone3 to hip');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
    const saved = JSON.parse(readFileSync(await download.path(), 'utf8'));
    expect(saved.bones.map((b) => [b.id, b.parent])).toEqual([['torso', undefined], ['hip', 'torso'], ['bone2', 'torso'], ['bone3', 'hip']]);
    expect(libraryMessage(saved)).toBe('valid');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('says once what a drag on empty space does instead of panning without a word', async () => {
    const { page, errors, context } = await withCreature();
    const v0 = await page.evaluate(() => window.studio.editorView().left);
    await dragPixels(page, [2.5, 1.5], [-80, 0], { steps: 6 });
    await said(page, 'a drag on empty space pans the view; to add a bone, start the drag on an existing one (or select it and press A)');
    expect(await page.evaluate(() => window.studio.editorView().left)).toBeGreaterThan(v0);
    expect((await shownDoc(page)).bones).toHaveLength(3);
    // told once: the next pan is the user's own choice, and says nothing
    await page.locator('#editor').focus();
    await page.keyboard.press('Escape');
    await said(page, 'no bone selected: the arrows pan the view');
    await page.locator('#undo').focus(); // the status line, cleared by an edit
    await page.fill('#goal', '9');
    await page.press('#goal', 'Enter');
    await said(page, 'goal at 9 m');
    await dragPixels(page, [3, 1.5], [-80, 0], { steps: 6 });
    expect(await page.locator('#editor-message').textContent()).toBe('goal at 9 m');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('answers JSON that is not a skeleton with the library’s one-line message, and loads the skeleton of an elite', async () => {
    const { page, errors, context } = await withCreature();
    for (const text of ['{"version":1}', '[]', 'null', '{"version":1,"name":"x","head":{"radius":0.1},"bones":"none","goal":{"distance":1}}']) {
      await page.fill('#json', text);
      await waitText(page, '#validation', libraryMessage(JSON.parse(text)));
      // drawing on it is refused with a reason, not a crash
      await dragPixels(page, [0.5, 0.6], [60, 0]);
      expect(await page.locator('#editor-message').textContent()).toBe('the JSON is not a skeleton the mouse can edit: fix it, or undo');
    }
    expect(errors).toEqual([]);
    expect(await page.locator('#validation').textContent()).not.toMatch(/Cannot read|undefined/);

    // an elite's JSON pasted in, or opened as a file: its skeleton is what gets edited
    const engine = await loadEngine('box2d-wasm');
    const elite = eliteOf(loadPreset('mudfish').document, {}, engine);
    await page.fill('#json', JSON.stringify({ ...elite, generation: 4 }));
    await waitText(page, '#validation', 'valid: 4 bones, 3 joints');
    expect((await shownDoc(page)).name).toBe('mudfish');
    expect(await page.locator('#editor-message').textContent()).toBe('that was an elite (generation 4): its skeleton is loaded');
    const file = join(mkdtempSync(join(tmpdir(), 'skelevo-elite-file-')), 'spider-run-elite.json');
    writeFileSync(file, JSON.stringify({ ...eliteOf(loadPreset('spider').document, {}, engine), generation: 7 }));
    await page.setInputFiles('#open-file', file);
    await waitText(page, '#validation', 'valid: 11 bones, 10 joints');
    expect((await shownDoc(page)).name).toBe('spider');
    expect(await page.locator('#editor-message').textContent())
      .toBe('opened the skeleton of the elite in spider-run-elite.json (generation 7). Undo (Ctrl+Z) brings your drawing back.');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('refuses JSON nested past the limit, opened, pasted, imported or kept from last time, in one line and with no page error', async () => {
    const { page, errors, context } = await withCreature();
    // a skeleton's bones 200,000 arrays deep: JSON.parse reads it, the undo history's stringify overflowed its stack
    const deep = `{"version":1,"bones":${'['.repeat(200_000)}${']'.repeat(200_000)}}`;
    const file = join(mkdtempSync(join(tmpdir(), 'skelevo-deep-file-')), 'deep.json');
    writeFileSync(file, deep);
    const line = (whose) => `nests arrays and objects more than 64 deep (${whose}): skelevo writes none so deep`;
    await page.setInputFiles('#open-file', file);
    await said(page, `deep.json: ${line("skelevo's limit")}`);
    expect(await page.locator('#validation').textContent()).toBe('valid: 3 bones, 2 joints');
    await page.fill('#json', deep);
    await waitText(page, '#validation', `the JSON ${line("skelevo's limit")}`);
    await page.click('#undo');
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    // an elite is replayed within the studio's limits, and its text is bounded by them
    await page.setInputFiles('#import-file', file);
    await waitText(page, '#elite-result', `import failed: deep.json: ${line("the studio's limit")}`);
    expect(errors).toEqual([]);
    // a drawing kept from last time that nests so deep (another page of this origin wrote it) is as good as none
    await page.evaluate((text) => localStorage.setItem('skelevo.studio.doc', text), deep);
    await page.reload();
    await page.waitForFunction(() => window.studio?.ready);
    await waitText(page, '#validation', 'draw a torso to start');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('draws no bone for a slip of the mouse, and shows the bone it does draw', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    // a 5-pixel drag on the empty canvas: no torso hidden under its head
    await dragPixels(page, [0, 0.6], [5, 0]);
    expect((await shownDoc(page)).bones).toEqual([]);
    expect(await page.locator('#editor-message').textContent()).toBe('too short for a bone: drag at least 12 px (that was 5 px)');
    await drag(page, [0, 0.6], [1, 0.6]);
    expect((await shownDoc(page)).bones).toHaveLength(1);
    // a 3-pixel slip on the torso: no 5 cm bone along it
    await dragPixels(page, [0.5, 0.6], [3, 0]);
    expect((await shownDoc(page)).bones).toHaveLength(1);
    expect(await page.locator('#editor-message').textContent()).toMatch(/^too short for a bone/);
    // a real drag makes a bone, says so, and outlines it on top of everything
    await drag(page, [0.8, 0.6], [1, 0.05]);
    expect((await shownDoc(page)).bones.map((b) => b.id)).toEqual(['torso', 'bone1']);
    expect(await page.locator('#editor-message').textContent()).toMatch(/^added "bone1", 0\.59 m, jointed to "torso"/);
    const [x0, y0] = await screenOf(page, [0.8, 0.6]);
    const [x1, y1] = await screenOf(page, [1, 0.05]);
    const box = await page.locator('#editor').boundingBox();
    const region = [Math.min(x0, x1) - box.x - 12, Math.min(y0, y1) - box.y, Math.max(x0, x1) - box.x + 12, Math.max(y0, y1) - box.y];
    expect((await pixelsOf(page, '#editor', SELECTED, { region })).count).toBeGreaterThan(20);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('clears each message when it no longer holds, names the bad bone by id and marks it on the canvas', async () => {
    const { page, errors, context } = await withCreature();
    // a click on empty space explains itself, and the next edit clears that
    await dragPixels(page, [2.5, 1.5], [0, 0]);
    expect(await page.locator('#editor-message').textContent()).toMatch(/^to add a bone, start the drag on an existing one/);
    expect(await page.locator('#status').count()).toBe(0);
    await drag(page, [0.5, 0.6], [0.5, 1.1]);
    expect(await page.locator('#editor-message').textContent()).toMatch(/^added "bone3"/);

    const d = await shownDoc(page);
    d.bones[2].parent = 'shin';
    await page.fill('#json', JSON.stringify(d));
    await waitText(page, '#validation', 'skeleton: bones[2].parent: unknown bone "shin"');
    expect(await page.locator('#validation-bone').textContent()).toBe('bones[2] is bone "bone2", marked in red on the canvas');
    expect((await pixelsOf(page, '#editor', BAD)).count).toBeGreaterThan(30);
    await page.keyboard.press('Control+z');
    await waitText(page, '#validation', 'valid: 4 bones, 3 joints');
    expect(await page.locator('#validation-bone').textContent()).toBe('');
    expect((await pixelsOf(page, '#editor', BAD)).count).toBe(0);
    // JSON broken while typing: undo goes back to the text that parsed, and the error goes with it
    await page.fill('#json', '{"version": 1, "bones": [');
    await waitText(page, '#validation', /^the JSON does not parse: /);
    await page.click('#undo');
    await waitText(page, '#validation', 'valid: 4 bones, 3 joints');
    expect((await shownDoc(page)).bones).toHaveLength(4);

    // the import's result appears beside the import button, not in another panel
    await page.fill('#elite-json', '{"not json');
    await page.click('#import');
    const result = await waitText(page, '#elite-result', /^import failed: not valid JSON/);
    expect(result).toMatch(/^import failed: not valid JSON/);
    const [button, message] = await Promise.all(['#import', '#elite-result'].map((s) => page.locator(s).boundingBox()));
    expect(message.y - (button.y + button.height)).toBeLessThan(40);
    expect(message.y + message.height).toBeLessThanOrEqual(VIEWPORTS.wide.height);
    await page.fill('#elite-json', '');
    expect(await page.locator('#elite-result').textContent()).toBe('');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('says to draw a limb after the torso, and drops a message once it is stale: a refused start, a preset beside a JSON error, an import once another elite plays', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.click('#start');
    await waitText(page, '#start-error', 'the skeleton is not valid yet: draw a torso to start');
    await drag(page, [0, 0.6], [1, 0.6]);
    await waitText(page, '#validation', 'now draw a limb from the torso: start a drag on "torso"');
    expect(await page.textContent('#validation-bone')).toBe('');
    expect(await page.textContent('#start-error')).toBe('');
    // the preset's message does not stay beside the parse error of what was typed after it
    await page.selectOption('#preset', 'mudfish');
    await waitText(page, '#editor-message', /^loaded the mudfish preset/);
    await page.fill('#json', '{"version": 1, "bones": [');
    await waitText(page, '#validation', /^the JSON does not parse: /);
    expect(await page.textContent('#editor-message')).toBe('');
    await page.click('#undo');
    // an import's result is about the import: once a run's elite plays instead, it goes
    await page.fill('#population', '4');
    await page.fill('#generations', '1');
    await startRun(page);
    await waitText(page, '#replay-caption', /of run mudfish-[\w-]+: fitness/);
    await page.click('#export');
    await page.click('#import');
    await waitText(page, '#elite-result', 'imported: replays to its recorded fitness exactly');
    await page.fill('#seed', '2');
    await startRun(page);
    await waitText(page, '#replay-caption', /of run mudfish-[\w-]+: fitness/);
    expect(await page.textContent('#elite-result')).toBe('');
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('carries the bones jointed to an end dragged in the move tool, so that the skeleton stays valid', async () => {
    const { page, errors, context } = await withCreature();
    await drag(page, [1, 0.05], [1.2, 0.05]); // a foot on the second leg's end
    await waitText(page, '#validation', 'valid: 4 bones, 3 joints');
    await page.click('input[value=move]');
    // the torso's end, up and out: both legs' joints keep their place along it, and the foot comes along
    await drag(page, [1, 0.6], [1.2, 0.9]);
    const bones = (await shownDoc(page)).bones;
    expect(bones.map((b) => [b.id, b.from, b.to])).toEqual([
      ['torso', [0, 0.6], [1.2, 0.9]],
      ['bone1', [0.24, 0.66], [0.04, 0.11]],
      ['bone2', [0.96, 0.84], [1.16, 0.29]],
      ['bone3', [1.16, 0.29], [1.36, 0.29]],
    ]);
    await waitText(page, '#validation', 'valid: 4 bones, 3 joints');
    expect(errors).toEqual([]);
    await context.close();
  });

  for (const viewport of [VIEWPORTS.laptop, VIEWPORTS.small]) {
    it(`keeps the canvas where it is under the pointer as the preset menu's name changes (${viewport.width}×${viewport.height})`, async () => {
      const { page, errors, context } = await openPage(browser, studio, viewport, { advanced: false });
      // at 800×600 the Evolve form comes first and the editor under it: where a user scrolls to draw
      await page.locator('#editor').scrollIntoViewIfNeeded();
      const top = async () => (await page.locator('#editor').boundingBox()).y;
      const before = await top();
      await drag(page, [0, 0.6], [1, 0.6]);
      expect(await page.locator('#preset option:checked').textContent()).toBe('my-creature (your own)');
      expect(await top()).toBe(before);
      await page.selectOption('#preset', 'strider');
      expect(await top()).toBe(before);
      expect(errors).toEqual([]);
      await context.close();
    });
  }

  it('gives new bones the width set for them, not the width of the last bone selected', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'spider');
    await page.click('input[value=select]');
    const [x, y] = await screenOf(page, [0, 1]); // the torso, 0.2 m wide
    await page.mouse.click(x, y);
    expect(await page.inputValue('#width')).toBe('0.2');
    await page.fill('#width', '0.3');
    await page.press('#width', 'Enter');
    expect((await shownDoc(page)).bones[0].width).toBe(0.3);
    // back to drawing: the field says what new bones get, and they get it
    await page.click('input[value=draw]');
    expect(await page.inputValue('#width')).toBe('0.1');
    await drag(page, [0, 1.1], [0.4, 1.3]);
    expect((await shownDoc(page)).bones.at(-1).width).toBe(0.1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('previews in the editor the terrain the run form asks for, with its seed', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    await page.selectOption('#preset', 'mudfish');
    const GROUND = hex('#c9b79c');
    // ground above the drawing's own flat plane: the rows over y = 0
    const above = async () => {
      const [, y0] = await screenOf(page, [0, 0]);
      const box = await page.locator('#editor').boundingBox();
      return (await pixelsOf(page, '#editor', GROUND, { tolerance: 12, every: 2, region: [0, 0, box.width, y0 - box.y - 4] })).count;
    };
    expect(await above()).toBe(0);
    await page.selectOption('#terrain', 'stairs');
    const stairs = await above();
    expect(stairs).toBeGreaterThan(200);
    await page.fill('#terrain-seed', '7');
    await page.selectOption('#terrain', 'hills');
    const hills7 = await page.locator('#editor').screenshot();
    await page.fill('#terrain-seed', '8');
    expect((await page.locator('#editor').screenshot()).equals(hills7)).toBe(false);
    // as drawn: the drawing's own ground again, and the drawing itself never changed
    await page.selectOption('#terrain', '');
    expect(await above()).toBe(0);
    expect((await shownDoc(page)).world).toBeUndefined();
    expect(errors).toEqual([]);
    await context.close();
  });

  it('shows the default goal, lets it be dragged, zooms with the wheel, pans by dragging, and fits creature and goal', async () => {
    const { page, errors, context } = await openPage(browser, studio, VIEWPORTS.laptop);
    const box = await page.locator('#editor').boundingBox();
    const goalColumn = async () => {
      // the line, a few px wide from top to ground; not the few pixels of its label's text
      const px = await pixelsOf(page, '#editor', GOAL, { tolerance: 30 });
      return px.count > 300 ? px.xs.reduce((a, b) => a + b, 0) / px.count : null;
    };
    // the 8 m goal is on screen from the start
    const gx = await goalColumn();
    expect(gx).not.toBeNull();
    // and can be dragged, in the default tool, by 60 px
    await page.mouse.move(box.x + gx, box.y + 100);
    await page.mouse.down();
    await page.mouse.move(box.x + gx + 60, box.y + 100, { steps: 5 });
    await page.mouse.up();
    const goal = Number(await page.locator('#goal').inputValue());
    expect(goal).toBeGreaterThan(8.3);
    expect((await shownDoc(page)).goal.distance).toBe(goal);

    await drag(page, [0, 0.6], [1, 0.6]);
    await drag(page, [0.2, 0.6], [0, 0.05]);
    const bone = async () => {
      const px = await pixelsOf(page, '#editor', BONE, { tolerance: 20 });
      return { count: px.count, right: Math.max(...px.xs) };
    };
    const before = await bone();
    // the wheel zooms in around the pointer
    const [tx, ty] = await screenOf(page, [0.5, 0.6]);
    await page.mouse.move(tx, ty);
    for (let i = 0; i < 4; i++) await page.mouse.wheel(0, -240);
    const zoomed = await bone();
    expect(zoomed.count).toBeGreaterThan(before.count * 3);
    // a drag on empty space moves the view along with it
    await dragPixels(page, [0.5, 0.9], [-150, 0], { steps: 6 });
    const panned = await bone();
    expect(panned.right - zoomed.right).toBeCloseTo(-150, -1);
    expect(await goalColumn()).toBeNull(); // the goal is now far off to the right
    // fit shows the creature and the goal again, zoomed out
    await page.click('#fit');
    expect(await goalColumn()).not.toBeNull();
    expect((await bone()).count).toBeGreaterThan(0);
    expect((await bone()).count).toBeLessThan(zoomed.count);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('redoes with Ctrl+Shift+Z, greys out undo and redo with nothing to do, and its preset menu says what is loaded', async () => {
    const { page, errors, context } = await openPage(browser, studio);
    const disabled = async () => ({ undo: await page.locator('#undo').isDisabled(), redo: await page.locator('#redo').isDisabled() });
    const menu = () => page.locator('#preset option:checked').textContent();
    expect(await disabled()).toEqual({ undo: true, redo: true });
    expect(await menu()).toBe('choose a preset');
    await drag(page, [0, 0.6], [1, 0.6]);
    await drag(page, [0.2, 0.6], [0, 0.05]);
    expect(await disabled()).toEqual({ undo: false, redo: true });
    expect(await menu()).toBe('my-creature (your own)');
    await page.locator('#editor').focus();
    await page.keyboard.press('Control+z');
    expect((await shownDoc(page)).bones).toHaveLength(1);
    expect(await disabled()).toEqual({ undo: false, redo: false });
    await page.keyboard.press('Control+Shift+Z');
    expect((await shownDoc(page)).bones).toHaveLength(2);
    expect(await disabled()).toEqual({ undo: false, redo: true });

    // a preset over a drawing says how to get the drawing back, and undo does
    await page.selectOption('#preset', 'spider');
    expect(await menu()).toBe('spider');
    expect(await page.locator('#editor-message').textContent()).toBe('loaded the spider preset. Undo (Ctrl+Z) brings your drawing back.');
    await page.click('#undo');
    expect((await shownDoc(page)).bones.map((b) => b.id)).toEqual(['torso', 'bone1']);
    expect(await menu()).toBe('my-creature (your own)');
    await page.click('#redo');
    expect(await menu()).toBe('spider');
    await page.click('input[value=move]');
    const spider = loadPreset('spider').document;
    const end = spider.bones[3].to;
    await drag(page, end, [end[0] + 0.3, end[1]]);
    expect(await menu()).toBe('spider (edited)');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('drags the points of a polyline ground in the move tool, keeping x in order along it, and draws the ground', async () => {
    const { page, errors, context } = await withCreature();
    const d = await shownDoc(page);
    d.world = { terrain: { kind: 'polyline', points: [[-1, 0], [2, 0], [3, 0], [4, 0.2]] } };
    await page.fill('#json', JSON.stringify(d));
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    await page.check('input[name=mode][value=move]');
    await drag(page, [3, 0], [3.2, 0.3]);
    expect((await shownDoc(page)).world.terrain.points[2]).toEqual([3.2, 0.3]);
    expect(await page.locator('#editor-message').textContent()).toBe('ground point 2 at [3.2, 0.3]');
    // the ground rises to the point: ground colour above y = 0 under it
    const [x, y] = await screenOf(page, [3.2, 0.15]);
    const box = await page.locator('#editor').boundingBox();
    const colour = await page.evaluate(([px, py]) => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('editor'));
      const r = window.devicePixelRatio;
      return Array.from(c.getContext('2d').getImageData(Math.round(px * r), Math.round(py * r), 1, 1).data.slice(0, 3));
    }, [x - box.x, y - box.y]);
    expect(colour).toEqual(hex('#c9b79c'));
    // past its right neighbour, x stops at the neighbour's
    await drag(page, [3.2, 0.3], [5, 0.3]);
    expect((await shownDoc(page)).world.terrain.points[2]).toEqual([4, 0.3]);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    expect((await shownDoc(page)).world.terrain.points[2]).toEqual([3, 0]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('reports a negative width typed in the JSON and draws no block for it', async () => {
    const { page, errors, context } = await withCreature();
    const boneArea = async () => (await pixelsOf(page, '#editor', BONE, { tolerance: 20 })).count;
    const d = await shownDoc(page);
    const without = { ...d, bones: d.bones.slice(0, 2) };
    await page.fill('#json', JSON.stringify(without));
    await waitText(page, '#validation', 'valid: 2 bones, 1 joint');
    const area = await boneArea();
    d.bones[2].width = -1;
    await page.fill('#json', JSON.stringify(d));
    await waitText(page, '#validation', 'skeleton: bones[2].width: expected a number > 0, found number -1');
    expect(await page.locator('#validation-bone').textContent()).toBe('bones[2] is bone "bone2", marked in red on the canvas');
    expect(await boneArea()).toBeLessThan(area * 1.1);
    expect((await pixelsOf(page, '#editor', BAD)).count).toBeGreaterThan(20);
    // and the width field refuses one with its own name
    await page.fill('#width', '-0.2');
    await page.press('#width', 'Enter');
    expect(await page.locator('#editor-message').textContent()).toBe('width: expected a number > 0 (m), found -0.2');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('works on the root it is given: a second editor on a copy of the panel edits its own drawing, and lacks what its root lacks', async () => {
    const { page, errors, context } = await withCreature();
    const before = { json: await page.locator('#json').inputValue(), message: await page.locator('#editor-message').textContent() };
    // The copy sits in a form of its own so that its tool radios are a group of their own. A string, not a
    // function: the test runner would rewrite a function's import(). The page has a #validation-bone; the
    // first copy has none, and must say so rather than use the page's.
    const refused = await page.evaluate(`import('/studio/editor.js').then(({ createEditor }) => {
      const copy = (id) => {
        const host = document.body.appendChild(document.createElement('form'));
        host.id = id + '-host';
        const root = host.appendChild(document.getElementById('editor-panel').cloneNode(true));
        root.id = id;
        return root;
      };
      const lacking = copy('editor-lacking');
      lacking.querySelector('#validation-bone').remove();
      let refused = null;
      try { createEditor({ root: lacking, presets: [] }); } catch (e) { refused = e.message; }
      document.getElementById('editor-lacking-host').remove();
      window.second = createEditor({ root: copy('editor-second'), presets: [] });
      return refused;
    })`);
    expect(refused).toBe('studio: #editor-lacking has no element #validation-bone');
    const second = (id) => page.locator(`#editor-second ${id}`);
    // it opens on the drawing kept, then clears and draws in its own canvas, its own words under it
    expect(await second('#validation').textContent()).toBe('valid: 3 bones, 2 joints');
    await second('#clear').click();
    expect(await second('#validation').textContent()).toBe('draw a torso to start');
    await second('#editor').focus();
    await page.keyboard.press('a');
    expect(await second('#editor-message').textContent()).toBe('added the torso torso, its head on top: A adds a bone at its hips');
    expect(JSON.parse(await second('#json').inputValue()).bones).toHaveLength(1);
    // the page's own editor is as it was
    const mine = (id) => page.locator(`#editor-panel ${id}`);
    expect(await mine('#json').inputValue()).toBe(before.json);
    expect(await mine('#editor-message').textContent()).toBe(before.message);
    expect(await mine('#validation').textContent()).toBe('valid: 3 bones, 2 joints');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('names the run form’s fields in their errors, as the form calls them, and starts nothing while one is wrong', async () => {
    const { page, errors, context } = await withCreature();
    await page.fill('#mutation', '7');
    expect(await page.locator('#options-error').textContent()).toBe('mutation: expected a number in [0, 1], found 7');
    expect(await page.locator('#mutation').getAttribute('aria-invalid')).toBe('true');
    await page.click('#start');
    expect(await page.locator('#stop').isDisabled()).toBe(true);
    await page.fill('#mutation', '0.3');
    expect(await page.locator('#options-error').textContent()).toBe('');
    await page.fill('#population', '1');
    expect(await page.locator('#options-error').textContent()).toBe('population: expected an integer in [2, 100000], found 1');
    await page.fill('#population', '6');
    await page.fill('#elites', '6');
    expect(await page.locator('#options-error').textContent()).toBe('elites: expected fewer elites than the population (6), found 6');
    await page.fill('#elites', '1');
    await page.fill('#generations', '');
    expect(await page.locator('#options-error').textContent()).toBe('generations: enter a number');
    expect(await page.locator('#options-error').textContent()).not.toMatch(/populationSize|mutationRate/);
    // a skeleton that is not valid: start says why, beside start, until it is fixed
    await page.fill('#generations', '3');
    await page.click('#clear');
    await page.click('#start');
    expect(await page.locator('#start-error').textContent()).toBe('the skeleton is not valid yet: draw a torso to start');
    await page.keyboard.press('Control+z');
    await waitText(page, '#validation', 'valid: 3 bones, 2 joints');
    expect(await page.locator('#start-error').textContent()).toBe('');
    expect(errors).toEqual([]);
    await context.close();
  });
});
