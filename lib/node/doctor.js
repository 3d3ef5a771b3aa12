// What this machine can do with skelevo, and the exact command that fixes
// what it cannot: `skelevo doctor`. npm ci cannot say it (an optional
// dependency that does not build, such as node-canvas, is dropped without a
// word), so the README's quick start and the first canvas error point here.
// Everything is checked, nothing is changed; the CLI prints the result.
// It speaks to someone using skelevo, in their own project: what each part
// lets them do. What skelevo's own test suite needs (Chromium, a Redis it
// starts) is in docs/contributing.md, and each test that lacks it says so.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { connect } from 'node:net';
import { delimiter, join } from 'node:path';
import { loadEngine, DEFAULT_ENGINE } from './engines/engine-loader.js';
import { loadCanvas } from './render/canvas.js';
import { checkRedisUrl } from './queue/url.js';

/** The oldest Node skelevo runs on (package.json's engines). */
export const NODE_MAJOR = 20;

/**
 * @typedef {object} Check
 * @property {string} name   what is checked
 * @property {boolean} ok
 * @property {boolean} core  whether evolving and replaying need it (doctor fails without it)
 * @property {string} detail what works, or what does not and what that costs
 * @property {string} [fix]  the command that fixes it, when not ok
 */

/** @typedef {{ message?: unknown, cause?: { message?: unknown } }} Thrown  what a catch may hold, read as an Error */

const DEBIAN = () => existsSync('/usr/bin/apt-get');

/**
 * How to install system packages here, as one command.
 * @param {string} debian  the packages' Debian names, space-separated
 * @param {string} brew  their Homebrew names
 */
function install(debian, brew) {
  if (process.platform === 'darwin') return `brew install ${brew}`;
  return DEBIAN() ? `sudo apt-get install -y ${debian}` : `install ${debian.split(' ').join(', ')} with your system's package manager`;
}

function checkNode() {
  const v = process.versions.node;
  const ok = Number(v.split('.')[0]) >= NODE_MAJOR;
  return {
    name: 'node', ok, core: true,
    detail: ok ? `Node ${v} (skelevo needs ${NODE_MAJOR} or later)` : `Node ${v} is older than ${NODE_MAJOR}, which skelevo needs`,
    ...(ok ? {} : { fix: `nvm install ${NODE_MAJOR} (or a Node ${NODE_MAJOR}+ from https://nodejs.org)` }),
  };
}

function checkNpm() {
  const r = spawnSync('npm', ['--version'], { encoding: 'utf8', shell: process.platform === 'win32' });
  const v = r.status === 0 ? r.stdout.trim() : null;
  if (!v) return { name: 'npm', ok: false, core: false, detail: 'npm is not on the PATH: npm ci cannot install skelevo\'s dependencies', fix: 'install the npm that comes with Node (https://nodejs.org)' };
  const major = Number(v.split('.')[0]);
  // npm 11's install-script warnings are answered by the README's allowScripts, not here
  return { name: 'npm', ok: major >= 7, core: false, detail: `npm ${v}`, ...(major >= 7 ? {} : { fix: 'npm install -g npm@10' }) };
}

async function checkPhysics() {
  try {
    const engine = await loadEngine(DEFAULT_ENGINE);
    return { name: 'physics', ok: true, core: true, detail: `${engine.name} ${engine.version} loads: evolve, replay and the studio work` };
  } catch (e) {
    return { name: 'physics', ok: false, core: true, detail: `${DEFAULT_ENGINE} does not load (${String(/** @type {{ message?: unknown } | null} */ (e)?.message ?? e).split('\n')[0]})`, fix: 'npm ci' };
  }
}

async function checkCanvas() {
  try {
    await loadCanvas();
    return { name: 'node-canvas', ok: true, core: false, detail: 'loads: render, plot and the archive images work' };
  } catch (e) {
    return {
      name: 'node-canvas', ok: false, core: false,
      detail: `does not load, so render, plot and the archive images do not work (${String(/** @type {Thrown} */ (e)?.cause?.message ?? /** @type {Thrown} */ (e).message).split('\n')[0]})`,
      fix: `${install('build-essential libcairo2-dev libpango1.0-dev libjpeg-dev libgif-dev librsvg2-dev', 'pkg-config cairo pango libpng jpeg giflib librsvg')} && npm ci`,
    };
  }
}

/**
 * Whether `command` is an executable on env.PATH.
 * @param {string} command
 * @param {NodeJS.ProcessEnv} env
 */
function onPath(command, env) {
  return (env.PATH ?? '').split(delimiter).some((dir) => dir && existsSync(join(dir, command)));
}

/**
 * Whether `skelevo studio --open` can start the default browser: with
 * xdg-open on Linux and the BSDs (macOS's `open` and Windows' `start` are
 * always there), as bin/commands/studio.js starts it.
 * @param {NodeJS.ProcessEnv} env
 */
function checkBrowser(env) {
  const inPage = 'a page of your own can replay elites too (skelevo/adapters/box2d-wasm-browser: docs/library.md)';
  const opener = process.platform === 'darwin' ? 'open' : process.platform === 'win32' ? 'start' : 'xdg-open';
  if (opener !== 'xdg-open' || onPath(opener, env)) {
    return { name: 'browser', ok: true, core: false, detail: `${opener} starts your default browser: skelevo studio --open opens the studio in it; ${inPage}` };
  }
  return {
    name: 'browser', ok: false, core: false,
    detail: `no xdg-open to start a browser: skelevo studio prints its address for you to open in any browser, and --open cannot start one; ${inPage}`,
    fix: install('xdg-utils', 'xdg-utils'),
  };
}

/**
 * Whether a Redis server answers PING at host:port within `timeout` ms.
 * @param {string} host
 * @param {number} port
 * @returns {Promise<boolean>}
 */
function pings(host, port, timeout = 1000) {
  return new Promise((resolve) => {
    const socket = connect({ host, port });
    /** @param {boolean} ok */
    const done = (ok) => { socket.destroy(); resolve(ok); };
    socket.setTimeout(timeout, () => done(false));
    socket.on('error', () => done(false));
    socket.on('connect', () => socket.write('PING\r\n'));
    socket.on('data', (d) => done(d.toString().startsWith('+PONG')));
  });
}

/**
 * @param {string} [url]  the Redis to try (default redis://127.0.0.1:6379; SKELEVO_TEST_REDIS_URL is the tests' own, not read here)
 */
async function checkRedis(url) {
  const target = checkRedisUrl(url ?? 'redis://127.0.0.1:6379');
  const where = `${target.hostname}:${target.port || 6379}`;
  if (await pings(target.hostname, Number(target.port || 6379))) {
    return { name: 'redis', ok: true, core: false, detail: `a Redis answers at ${where}: evolve --queue and skelevo worker work` };
  }
  const installed = spawnSync('redis-server', ['--version'], { encoding: 'utf8' }).status === 0;
  if (installed) {
    return {
      name: 'redis', ok: true, core: false,
      detail: `redis-server is installed, but nothing answers at ${where}: start it (redis-server) to evolve --queue with skelevo worker`,
    };
  }
  return {
    name: 'redis', ok: false, core: false,
    detail: `no Redis at ${where} and no redis-server: only evolve --queue and skelevo worker need one, to spread evaluations over machines`,
    fix: install('redis-server', 'redis'),
  };
}

/**
 * Every check, in the order the CLI prints them.
 * @param {{ env?: NodeJS.ProcessEnv, redisUrl?: string }} [options]
 * @returns {Promise<{ checks: Check[], ok: boolean }>}  ok: every core check passed
 */
export async function checkEnvironment({ env = process.env, redisUrl } = {}) {
  const checks = [checkNode(), checkNpm(), await checkPhysics(), await checkCanvas(), checkBrowser(env), await checkRedis(redisUrl)];
  return { checks, ok: checks.every((c) => c.ok || !c.core) };
}
