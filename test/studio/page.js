// Driving the studio page in Chromium as a user does: real mouse drags in
// the editor's world coordinates, reading what the page shows, and the
// canvas's own pixels. The page exposes only where its editor view is
// (window.studio.editorView()), so that a drag can aim at a point in metres.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);

export const VIEWPORTS = { wide: { width: 1520, height: 1000 }, laptop: { width: 1280, height: 720 }, small: { width: 800, height: 600 } };

/**
 * A new page on the studio, with its page errors collected. `advanced`: the
 * Evolve form's advanced settings opened, as a user who sets them does (the
 * page keeps them open across reloads); false leaves the page as it opens.
 */
export async function openPage(browser, studio, viewport = VIEWPORTS.wide, { context, advanced = true } = {}) {
  const ctx = context ?? await browser.newContext({ viewport, deviceScaleFactor: 1, acceptDownloads: true });
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(studio.url);
  await page.waitForFunction(() => window.studio?.ready);
  await openAdvanced(page, advanced);
  return { page, errors, context: ctx };
}

/** Opens (or closes) the Evolve form's advanced settings as a user does, by its summary. */
export async function openAdvanced(page, open = true) {
  if (await page.locator('#advanced').evaluate((d) => /** @type {HTMLDetailsElement} */ (d).open) !== open) await page.click('#advanced > summary');
}

/** Client coordinates of a world point (m) in the editor, as the editor's view now maps it. */
export async function screenOf(page, [x, y]) {
  const { ox, oy, v } = await page.locator('#editor').evaluate((c) => {
    const r = c.getBoundingClientRect();
    return { ox: r.left + c.clientLeft, oy: r.top + c.clientTop, v: window.studio.editorView() };
  });
  return [ox + (x - v.left) * v.scale, oy + v.groundY - y * v.scale];
}

/** A mouse drag in the editor between two world points. */
export async function drag(page, a, b, { steps = 6 } = {}) {
  const from = await screenOf(page, a);
  const to = await screenOf(page, b);
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps });
  await page.mouse.up();
}

/** A mouse drag in the editor by (dx, dy) screen pixels from a world point. */
export async function dragPixels(page, a, [dx, dy], { steps = 4 } = {}) {
  const [x, y] = await screenOf(page, a);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps });
  await page.mouse.up();
}

/** The JSON the editor shows. */
export const shownDoc = async (page) => JSON.parse(await page.locator('#json').inputValue());

/** Waits until an element's text satisfies `test` (a string: equal; a RegExp: matches). */
export async function waitText(page, selector, test, timeout = 30_000) {
  const isRe = test instanceof RegExp;
  await page.waitForFunction(([sel, src, flags, re]) => {
    const t = document.querySelector(sel)?.textContent ?? '';
    return re ? new RegExp(src, flags).test(t) : t === src;
  }, [selector, isRe ? test.source : test, isRe ? test.flags : '', isRe], { timeout });
  return page.locator(selector).textContent();
}

/**
 * Clicks start and waits until the run it started has finished, `tail`
 * matching the rest of its status line; its id. The run shown before may
 * still say "finished" when start is clicked, so only a run not shown
 * before counts.
 * @returns {Promise<string>}
 */
export async function startRun(page, tail = '', timeout = 60_000) {
  const before = await page.evaluate(() => window.studio.run?.id ?? null);
  await page.click('#start');
  await page.waitForFunction((old) => { const id = window.studio.run?.id; return Boolean(id) && id !== old; }, before, { timeout });
  const id = await page.evaluate(() => window.studio.run.id);
  await waitText(page, '#run-status', new RegExp(`^${id}: finished${tail}`), timeout);
  return id;
}

/**
 * Pixels of a canvas within `tolerance` of an RGB colour, as drawn.
 * @returns {Promise<{ count: number, xs: number[], ys: number[] }>}  CSS px of each match (sampled every `every` px)
 */
export function pixelsOf(page, selector, [r, g, b], { tolerance = 40, every = 1, region } = {}) {
  return page.evaluate(([sel, rgb, tol, step, reg]) => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector(sel));
    const k = c.width / c.clientWidth;
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const xs = [];
    const ys = [];
    const [x0, y0, x1, y1] = reg ?? [0, 0, c.clientWidth, c.clientHeight];
    for (let y = Math.max(0, Math.floor(y0)); y < Math.min(c.clientHeight, y1); y += step) {
      for (let x = Math.max(0, Math.floor(x0)); x < Math.min(c.clientWidth, x1); x += step) {
        const i = (Math.floor(y * k) * c.width + Math.floor(x * k)) * 4;
        if (Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) <= tol) { xs.push(x); ys.push(y); }
      }
    }
    return { count: xs.length, xs, ys };
  }, [selector, [r, g, b], tolerance, every, region]);
}

export const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));

/** axe-core's violations on the page, for the given rule tags. */
export async function axeViolations(page, tags) {
  const source = readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');
  await page.evaluate(source);
  return page.evaluate(async (t) => {
    const r = await /** @type {any} */ (window).axe.run(document, { runOnly: { type: 'tag', values: t }, resultTypes: ['violations'] });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5) }));
  }, tags);
}

/** The fitness in a label such as "generation 3: 8413.2 (goal)" or "…: fitness 8413.2". */
export const fitnessIn = (text) => Number(text.replace(/,/g, '').match(/-?\d+\.\d+/g)?.at(-1));
