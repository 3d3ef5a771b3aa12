// skelevo doctor: what this machine can do, and the command that fixes each
// thing it cannot. Run as a user runs it, on this machine as it is and with
// node-canvas, Chromium and Redis taken away (doctor-redis.test.js, in
// npm run test:all, starts a Redis for it to find).
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { unmet } from '../support/requirements.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const HIDE_CANVAS = fileURLToPath(new URL('../fixtures/hide-canvas.js', import.meta.url));
const NAMES = ['node', 'npm', 'physics', 'node-canvas', 'chromium', 'redis'];

function doctor(args = [], { env = process.env, node = [] } = {}) {
  const r = spawnSync(process.execPath, [...node, BIN, 'doctor', ...args], { encoding: 'utf8', env });
  return { code: r.status, out: r.stdout, err: r.stderr };
}
/** The status word of each check, by name. */
const statuses = (out) => Object.fromEntries([...out.matchAll(/^(ok|missing|FAIL)\s+(\S+)\s/gm)].map((m) => [m[2], m[1]]));

describe('skelevo doctor', () => {
  it('checks Node, npm, the physics, node-canvas, Chromium and Redis, each on one line, and exits 0 when the core works', () => {
    const r = doctor();
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    expect(Object.keys(statuses(r.out))).toEqual(NAMES);
    expect(statuses(r.out)).toMatchObject({ node: 'ok', physics: 'ok' });
    expect(r.out).toMatch(new RegExp(`^ok +node +Node ${process.versions.node.replace(/\./g, '\\.')} \\(skelevo needs 20 or later\\)$`, 'm'));
    expect(r.out.trim().split('\n').at(-1)).toMatch(/^skelevo works here/);
    // what this machine has, as the test suite sees it
    if (!unmet(['canvas'])) expect(statuses(r.out)['node-canvas']).toBe('ok');
    if (!unmet(['chromium'])) expect(statuses(r.out).chromium).toBe('ok');
  });

  it('names what is missing and the exact command that fixes it, and still exits 0: the core works without them', () => {
    // node-canvas hidden, no Chromium, and a PATH with node alone (no npm, no redis-server)
    const env = { ...process.env, CHROMIUM_PATH: '/nonexistent/chromium', PATH: dirname(process.execPath) === '/usr/bin' ? '/nonexistent' : dirname(process.execPath) };
    delete env.SKELEVO_TEST_REDIS_URL;
    const r = doctor(['--queue', 'redis://127.0.0.1:1'], { env, node: ['--import', HIDE_CANVAS] });
    expect(r.code).toBe(0);
    expect(statuses(r.out)).toMatchObject({ node: 'ok', physics: 'ok', 'node-canvas': 'missing', chromium: 'missing', redis: 'missing' });
    const fixOf = (name) => new RegExp(`^missing ${name} .*\\n +fix: (.+)$`, 'm').exec(r.out)?.[1];
    expect(fixOf('node-canvas')).toMatch(/libcairo2-dev libpango1\.0-dev libjpeg-dev libgif-dev librsvg2-dev.* && npm ci$/);
    expect(fixOf('chromium')).toBe('set CHROMIUM_PATH to a Chromium or Chrome executable');
    expect(fixOf('redis')).toMatch(/redis-server|redis/);
    expect(r.out).toMatch(/does not load, so render, plot and the archive images do not work/);
    expect(r.out.trim().split('\n').at(-1)).toMatch(/^skelevo works here \(without .*node-canvas, chromium, redis\)$/);
  });
});
