// Real HTTP requests to a studio under test, and the documents they post.
import { request } from 'node:http';
import { validateSkeleton } from '../../lib/creature/skeleton.js';
import { randomChromosome } from '../../lib/controllers/open-loop/chromosome.js';
import { createRandom } from '../../lib/support/random.js';
import { resolveConfig } from '../../lib/run/config.js';
import { createEliteDocument } from '../../lib/run/elite.js';

/** One request; resolves with the whole reply. */
export function call(port, path, { method = 'GET', body, headers = {} } = {}) {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, method, headers: { ...(body !== undefined ? { 'content-type': 'application/json' } : {}), ...headers } }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => {
        const raw = Buffer.concat(chunks);
        const text = raw.toString('utf8');
        resolve({ status: res.statusCode, type: res.headers['content-type'], headers: res.headers, raw, text, json: () => JSON.parse(text) });
      });
    });
    req.on('error', reject);
    if (body !== undefined) req.write(typeof body === 'string' || Buffer.isBuffer(body) ? body : JSON.stringify(body));
    req.end();
  });
}

/**
 * A request's status, type and first chunk of body, then hangs up: for an
 * event stream, which would not end.
 */
export function peek(port, path, { headers = {} } = {}) {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, headers }, (res) => {
      res.once('data', (c) => { req.destroy(); resolve({ status: res.statusCode, type: res.headers['content-type'], text: String(c) }); });
    });
    req.on('error', reject);
    req.end();
  });
}

/**
 * Reads a run's event stream until an event of type `until`, then hangs up.
 * @returns {Promise<{ id: number, type: string, data: any }[]>}
 */
export function readEvents(port, id, { headers = {}, until = 'done' } = {}) {
  return new Promise((resolve, reject) => {
    let rest = '';
    const events = [];
    // each block as it completes: a long history is many megabytes of them
    const take = (text) => {
      rest += text;
      const blocks = rest.split('\n\n');
      rest = blocks.pop();
      for (const block of blocks.filter(Boolean)) {
        const f = Object.fromEntries(block.split('\n').map((l) => [l.slice(0, l.indexOf(':')), l.slice(l.indexOf(':') + 2)]));
        events.push({ id: f.id, type: f.event, data: JSON.parse(f.data) });
      }
    };
    const req = request({ host: '127.0.0.1', port, path: `/api/runs/${id}/events`, headers }, (res) => {
      if (res.statusCode !== 200) { reject(new Error(`events: HTTP ${res.statusCode}`)); res.resume(); return; }
      res.setEncoding('utf8');
      res.on('data', (c) => {
        const had = events.length;
        take(c);
        if (events.slice(had).some((e) => e.type === until)) { req.destroy(); resolve(events); }
      });
      // a stream that ends without that event: everything it sent
      res.on('end', () => resolve(events));
    });
    req.on('error', (e) => (e.code === 'ECONNRESET' ? resolve(events) : reject(e)));
    req.end();
  });
}

/**
 * A skeleton of `bones` thin bones in a chain, high up in a world without
 * gravity, so that its head never reaches the ground: every simulation of it
 * runs its full maxSteps.
 */
export function chainSkeleton(bones) {
  const list = [{ id: 'torso', from: [0, 50], to: [0.2, 50], width: 0.05 }];
  for (let i = 1; i < bones; i++) list.push({ id: `b${i}`, parent: list[i - 1].id, from: [-(i - 1) * 0.1, 50], to: [-i * 0.1, 50], width: 0.05 });
  return { version: 1, name: `chain${bones}`, head: { radius: 0.05 }, bones: list, goal: { distance: 1000 }, world: { gravity: [0, 0] } };
}

/**
 * An elite document of a random individual (its recorded fitness is made
 * up, so a replay reports that it differs).
 * @param {object} engine  a loaded engine (its name and version are recorded)
 */
export function eliteOf(skeleton, config, engine, seed = 3) {
  const model = validateSkeleton(skeleton);
  const fitness = { total: 0, distance: 0, backtrack: 0, headContact: 0, time: 0 };
  return createEliteDocument({
    model, config: resolveConfig(config), engine,
    elite: { chromosome: randomChromosome(model.joints.length, createRandom(seed)), fitness, goalReached: false, steps: 0, generation: 0 },
  });
}
