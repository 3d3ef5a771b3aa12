// The studio page validates edits itself, with skelevo/core imported from
// the studio server: the server serves exactly the core's modules (never
// lib/node/), and in Chromium the editor shows the library's exact messages
// while /api/validate is unreachable and never asked.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startStudio } from '../../lib/node/studio/server.js';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { moduleGraph } from '../support/module-graph.js';
import { describeWith } from '../support/requirements.js';
import { launchChromium } from '../support/browser.js';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const HUMAN = JSON.parse(readFileSync(join(ROOT, 'fixtures', 'human.json'), 'utf8'));

let studio;
beforeAll(async () => {
  studio = await startStudio({ port: 0, runsDir: mkdtempSync(join(tmpdir(), 'skelevo-studio-core-')) });
}, 60_000);
afterAll(async () => { await studio?.close(); });

describe('the studio server and skelevo/core', () => {
  it('serves every module lib/core.js reaches, as JavaScript', async () => {
    const files = Object.keys(moduleGraph(join(ROOT, 'lib', 'core.js')));
    expect(files.length).toBeGreaterThan(10);
    for (const f of files) {
      const path = `/${relative(ROOT, f)}`;
      const res = await fetch(new URL(path, studio.url));
      expect(res.status, path).toBe(200);
      expect(res.headers.get('content-type'), path).toMatch(/^text\/javascript/);
      expect(await res.text(), path).toBe(readFileSync(f, 'utf8'));
    }
  });

  it.each(['/lib/node/studio/server.js', '/lib/node/files.js', '/lib/index.js', '/lib/internals.js', '/lib/../package.json', '/lib/%2e%2e/package.json',
    '/lib/generated/../node/run.js', '/lib/', '/lib/render'])('never serves %s', async (path) => {
    const res = await fetch(new URL(path, studio.url));
    expect(res.status).toBe(404);
  });
});

describeWith(['chromium'], 'studio page validation', () => {
  let browser;
  let page;
  const problems = [];
  const asked = [];
  beforeAll(async () => {
    browser = await launchChromium();
    page = await browser.newPage({ viewport: { width: 1520, height: 1100 } });
    page.on('pageerror', (e) => problems.push(e.message));
    // The server's validation is out of reach: whatever the page shows, it worked out itself.
    await page.route('**/api/validate', (route) => { asked.push(route.request().url()); return route.abort(); });
    await page.goto(studio.url);
    await page.waitForFunction(() => window.studio?.ready);
  }, 60_000);
  afterAll(async () => { await browser?.close(); });

  const shows = (text) => page.waitForFunction((t) => document.getElementById('validation').textContent === t, text, { timeout: 5000 });

  it('validates a preset, a semantic error and a schema error in the page, with the library’s exact messages', async () => {
    await page.selectOption('#preset', 'human');
    const m = validateSkeleton(HUMAN);
    await shows(`valid: ${m.bones.length} bones, ${m.joints.length} joints`);

    const unknownParent = structuredClone(HUMAN);
    unknownParent.bones[1].parent = 'shin';
    await page.fill('#json', JSON.stringify(unknownParent));
    await shows('skeleton: bones[1].parent: unknown bone "shin"');

    const misspelt = structuredClone(HUMAN);
    misspelt.bones[0].widht = misspelt.bones[0].width;
    delete misspelt.bones[0].width;
    await page.fill('#json', JSON.stringify(misspelt));
    await shows('skeleton: bones[0].widht: unknown field (did you mean "width"?)');

    expect(asked).toEqual([]);
    expect(problems).toEqual([]);
  });
});
