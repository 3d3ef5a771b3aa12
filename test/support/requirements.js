// What some tests need beyond `npm ci`: node-canvas (a native addon, so an
// optional dependency that does not build without the cairo headers),
// Debian's Chromium, a Redis server, and for the packed tarball the npm
// registry and tsc (absent after npm ci --omit=dev). On a machine without
// one, the tests that need it skip with one line saying what is missing and
// how to install it. Under CI=true nothing may skip: .ci/run installs everything, so a
// missing requirement there fails its tests instead of hiding them.
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { describe, it } from 'vitest';

const require = createRequire(import.meta.url);

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

const canLoad = (name) => {
  try { require(name); return true; } catch { return false; }
};

/** @type {Record<string, { what: string, present: () => boolean, install: string }>} */
const REQUIREMENTS = {
  canvas: {
    what: 'node-canvas',
    present: () => canLoad('canvas'),
    install: 'sudo apt-get install libcairo2-dev libpango1.0-dev libjpeg-dev libgif-dev librsvg2-dev, then npm ci (skelevo doctor says what else is missing)',
  },
  chromium: {
    what: `Chromium (${CHROMIUM})`,
    present: () => existsSync(CHROMIUM),
    install: 'sudo apt-get install chromium, or set CHROMIUM_PATH',
  },
  registry: {
    what: 'a reachable npm registry',
    // the packed tarball's own dependencies come from it; npm ping is what npm itself would reach
    present: () => spawnSync('npm', ['ping', '--fetch-timeout=5000', '--fetch-retries=0'], { stdio: 'ignore', shell: process.platform === 'win32' }).status === 0,
    install: 'a network connection to the registry that npm config get registry names',
  },
  typescript: {
    what: "TypeScript's tsc (node_modules/typescript, a devDependency)",
    present: () => existsSync(new URL('../../node_modules/typescript/bin/tsc', import.meta.url)),
    install: 'npm ci',
  },
  redis: {
    what: 'a Redis server',
    present: () => Boolean(process.env.SKELEVO_TEST_REDIS_URL) || spawnSync('which', ['redis-server']).status === 0,
    install: 'sudo apt-get install redis-server, or set SKELEVO_TEST_REDIS_URL',
  },
};

const cache = new Map();
const present = (name) => {
  if (!REQUIREMENTS[name]) throw new Error(`unknown test requirement "${name}"`);
  if (!cache.has(name)) cache.set(name, REQUIREMENTS[name].present());
  return cache.get(name);
};

/**
 * Why the named requirements are not met, or null when they all are.
 * @param {string[]} names
 */
export function unmet(names) {
  const missing = names.filter((n) => !present(n)).map((n) => REQUIREMENTS[n]);
  return missing.length ? missing.map((r) => `${r.what} is missing (${r.install})`).join('; ') : null;
}

const reported = new Set();
function skipping(title, why) {
  const line = `skelevo tests: skipping "${title}": ${why}`;
  if (!reported.has(line)) { reported.add(line); process.stderr.write(`${line}\n`); }
}

/**
 * `describe` for tests that need some of canvas, chromium, redis, registry, typescript.
 * @param {string[]} names
 * @param {string} title
 * @param {() => void} body
 */
export function describeWith(names, title, body) {
  const why = unmet(names);
  if (!why) return describe(title, body);
  if (process.env.CI) {
    return describe(title, () => {
      it(`has what it needs (${names.join(', ')})`, () => { throw new Error(`CI must run these tests, but ${why}`); });
    });
  }
  skipping(title, why);
  return describe.skip(title, body);
}

/**
 * `it` for one test that needs some of canvas, chromium, redis, registry, typescript.
 * @param {string[]} names
 * @param {string} title
 * @param {() => unknown} body
 * @param {number} [timeout]
 */
export function itWith(names, title, body, timeout) {
  const why = unmet(names);
  if (!why) return it(title, body, timeout);
  if (process.env.CI) return it(title, () => { throw new Error(`CI must run this test, but ${why}`); });
  skipping(title, why);
  return it.skip(title, body, timeout);
}

// `npm test` sets SKELEVO_TEST_SCOPE=quick: a test marked long (minutes of
// runs, or the same run on 3 thread counts where 1 and 2 make the point)
// is skipped there, and runs under `npm run test:all` and whenever a file is
// run on its own (`npx vitest run test/…`).
const QUICK = process.env.SKELEVO_TEST_SCOPE === 'quick';

/**
 * `it` for a test only `npm run test:all` runs.
 * @param {string} title
 * @param {() => unknown} body
 * @param {number} [timeout]
 */
export function itLong(title, body, timeout) {
  return (QUICK ? it.skip : it)(title, body, timeout);
}

/**
 * `itWith` for a test only `npm run test:all` runs.
 * @param {string[]} names
 * @param {string} title
 * @param {() => unknown} body
 * @param {number} [timeout]
 */
export function itLongWith(names, title, body, timeout) {
  return QUICK ? it.skip(title, body, timeout) : itWith(names, title, body, timeout);
}

/** `it.each` for tests only `npm run test:all` runs. */
export const itLongEach = (table) => (QUICK ? it.skip : it).each(table);
