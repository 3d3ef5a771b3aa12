// skelevo doctor: what this machine can do, and the command that fixes each
// thing it cannot. Run as a user runs it, in a project of their own, on this
// machine as it is and with node-canvas, a browser opener and Redis taken
// away (doctor-redis.test.js, in npm run test:all, starts a Redis for it to
// find). It speaks of what a user can do, never of skelevo's own tests.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import { unmet } from '../support/requirements.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const HIDE_CANVAS = fileURLToPath(new URL('../fixtures/hide-canvas.js', import.meta.url));
const NAMES = ['node', 'npm', 'physics', 'node-canvas', 'browser', 'redis'];
/** What only skelevo's maintainers meet: its test suite, its CI variables, an install warning the README's allowScripts answers. */
const MAINTAINERS = /test:all|npm test\b|the tests|browser tests|CHROMIUM_PATH|SKELEVO_TEST|msgpackr/i;

function doctor(args = [], { env = process.env, node = [], cwd } = {}) {
  const r = spawnSync(process.execPath, [...node, BIN, 'doctor', ...args], { encoding: 'utf8', env, cwd });
  return { code: r.status, out: r.stdout, err: r.stderr };
}
/** The status word of each check, by name. */
const statuses = (out) => Object.fromEntries([...out.matchAll(/^(ok|missing|FAIL)\s+(\S+)\s/gm)].map((m) => [m[2], m[1]]));

describe('skelevo doctor', () => {
  it('checks Node, npm, the physics, node-canvas, a browser and Redis, each on one line, and exits 0 when the core works', () => {
    const r = doctor();
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    expect(Object.keys(statuses(r.out))).toEqual(NAMES);
    expect(statuses(r.out)).toMatchObject({ node: 'ok', physics: 'ok' });
    expect(r.out).toMatch(new RegExp(`^ok +node +Node ${process.versions.node.replace(/\./g, '\\.')} \\(skelevo needs 20 or later\\)$`, 'm'));
    expect(r.out.trim().split('\n').at(-1)).toMatch(/^skelevo works here/);
    // what this machine has, as the test suite sees it
    if (!unmet(['canvas'])) expect(statuses(r.out)['node-canvas']).toBe('ok');
  });

  it("speaks to a user in a project of their own: what each part lets them do, nothing of skelevo's own tests", () => {
    const project = mkdtempSync(join(tmpdir(), 'skelevo-doctor-'));
    try {
      writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'mine', version: '1.0.0', type: 'commonjs' }));
      const found = doctor([], { cwd: project });
      const env = { ...process.env, PATH: dirname(process.execPath) === '/usr/bin' ? '/nonexistent' : dirname(process.execPath) };
      const missing = doctor(['--queue', 'redis://127.0.0.1:1'], { cwd: project, env, node: ['--import', HIDE_CANVAS] });
      for (const r of [found, missing]) {
        expect(r.code).toBe(0);
        expect(r.out).not.toMatch(MAINTAINERS);
      }
      // the browser line says what a user does with one, found or not
      const browserLine = (out) => /^\S+ +browser +(.+)$/m.exec(out)?.[1];
      // (this machine's: with an xdg-open or without one)
      expect(browserLine(found.out)).toMatch(/(skelevo studio --open opens the studio in it|skelevo studio prints its address).*; a page of your own can replay elites too/);
      expect(browserLine(missing.out)).toMatch(/^no xdg-open to start a browser: skelevo studio prints its address for you to open in any browser/);
      expect(missing.out).toMatch(/^missing redis +no Redis at 127\.0\.0\.1:1 and no redis-server: only evolve --queue and skelevo worker need one/m);
      expect(found.out).toMatch(/^ok +npm +npm \d+\.\d+\.\d+$/m);
    } finally {
      rmSync(project, { recursive: true, force: true });
    }
  });

  it('names what is missing and the exact command that fixes it, and still exits 0: the core works without them', () => {
    // node-canvas hidden, and a PATH with node alone (no npm, no xdg-open, no redis-server)
    const env = { ...process.env, PATH: dirname(process.execPath) === '/usr/bin' ? '/nonexistent' : dirname(process.execPath) };
    const r = doctor(['--queue', 'redis://127.0.0.1:1'], { env, node: ['--import', HIDE_CANVAS] });
    expect(r.code).toBe(0);
    expect(statuses(r.out)).toMatchObject({ node: 'ok', physics: 'ok', 'node-canvas': 'missing', browser: 'missing', redis: 'missing' });
    const fixOf = (name) => new RegExp(`^missing ${name} .*\\n +fix: (.+)$`, 'm').exec(r.out)?.[1];
    expect(fixOf('node-canvas')).toMatch(/libcairo2-dev libpango1\.0-dev libjpeg-dev libgif-dev librsvg2-dev.* && npm ci$/);
    expect(fixOf('browser')).toMatch(/xdg-utils$/);
    expect(fixOf('redis')).toMatch(/redis-server|redis/);
    expect(r.out).toMatch(/does not load, so render, plot and the archive images do not work/);
    expect(r.out.trim().split('\n').at(-1)).toMatch(/^skelevo works here \(without .*node-canvas, browser, redis\)$/);
  });
});
