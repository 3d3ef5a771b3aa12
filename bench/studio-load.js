#!/usr/bin/env node
// npm run bench:studio: a studio under load, in two parts.
// 1. 50 concurrent run requests: starts `skelevo studio` in a process of its
//    own, measures its idle RSS (as started, and again after one warm-up
//    run), then has 50 clients each ask for a run at once; a client answered
//    503 (the studio runs at most --max-runs at once, the cores by default)
//    asks again after a second, until all 50 runs have been started and have
//    finished.
// 2. 300 clients that never read: a runs folder of 20 runs with long
//    histories (60,000 generations each, about 21 MB of lines, more than the
//    kernel buffers of a loopback socket hold) and one live run; 300
//    connections ask for their event streams and never read a byte, while
//    one client reads the live run's stream to its end, and they are closed
//    after 45 s (longer than the streams' 30 s to take a page). Idle is
//    measured after one warm-up run, whose one-time costs the runs share.
// In both, GET / is timed every 100 ms, and RSS is measured again once it is
// over. Targets: the studio lives, GET / under 200 ms at the 95th
// percentile, RSS back within 20% of idle. A bench, not a test: it prints
// what it measured, and each latency against the idle GET / of the same run.
//
//   node bench/studio-load.js [--clients 50] [--generations 15] [--population 20] [--max-runs N] [--silent 300] [--part 1|2]
import { spawn, spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync, mkdtempSync, cpSync } from 'node:fs';
import { connect } from 'node:net';
import { tmpdir, availableParallelism, loadavg } from 'node:os';
import { join } from 'node:path';
import { request } from 'node:http';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';

const { values } = parseArgs({
  options: {
    clients: { type: 'string', default: '50' }, generations: { type: 'string', default: '15' },
    population: { type: 'string', default: '20' }, 'max-runs': { type: 'string' }, silent: { type: 'string', default: '300' }, part: { type: 'string' },
  },
});
const CLIENTS = Number(values.clients);
const BIN = fileURLToPath(new URL('../bin/skelevo.js', import.meta.url));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const rss = (pid) => Number(/VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))[1]) / 1024;
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(s.length * p))]; };

function call(port, path, { method = 'GET', body } = {}) {
  return new Promise((resolve) => {
    const t0 = performance.now();
    const req = request({ host: '127.0.0.1', port, path, method, headers: body ? { 'content-type': 'application/json' } : {} }, (res) => {
      let text = '';
      res.on('data', (d) => { text += d; });
      res.on('end', () => resolve({ status: res.statusCode, text, ms: performance.now() - t0 }));
    });
    // an answer that never came is counted, not fatal: the bench says how many
    req.on('error', (e) => resolve({ status: 0, text: '', ms: performance.now() - t0, error: `${path}: ${e.code ?? e.message}` }));
    if (body) req.write(JSON.stringify(body));
    req.end();
  });
}

/** Starts `skelevo studio` on a runs folder; resolves with its port and process. */
async function startStudioProcess(runsDir) {
  const args = [BIN, 'studio', '--port', '0', '--runs', runsDir, ...(values['max-runs'] ? ['--max-runs', values['max-runs']] : [])];
  const child = spawn(process.execPath, args, { stdio: ['ignore', 'pipe', 'inherit'] });
  const at = await new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => { out += d; const m = /127\.0\.0\.1:(\d+)/.exec(out); if (m) resolve(Number(m[1])); });
    child.on('exit', (code) => reject(new Error(`studio exited (${code})`)));
  });
  return { child, port: at };
}

const parts = values.part ? [Number(values.part)] : [1, 2];
if (parts.includes(1)) await runRequests();
if (parts.includes(2)) await silentClients();

async function runRequests() {
const runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-load-'));
const { child: studio, port } = await startStudioProcess(runsDir);
const pid = studio.pid;
process.stdout.write(`studio-load, part 1: ${CLIENTS} clients, mudfish runs of ${values.generations} generations × ${values.population}, on ${availableParallelism()} cores, load average ${loadavg()[0].toFixed(2)}\n`);

// idle: the page loaded once, then left alone
await call(port, '/');
await sleep(3000);
const idleSamples = [];
for (let i = 0; i < 10; i++) { idleSamples.push(rss(pid)); await sleep(200); }
const idle = median(idleSamples);

const skeleton = JSON.parse((await call(port, '/api/presets')).text).find((p) => p.name === 'mudfish').skeleton;
const baseline = [];
for (let i = 0; i < 20; i++) baseline.push((await call(port, '/')).ms);

/** Starts one run and waits for its end; resolves with its state, or null when refused with a 503. */
async function oneRun(options) {
  const r = await call(port, '/api/runs', { method: 'POST', body: { skeleton, options } });
  if (r.status === 503) return null;
  if (r.status !== 200) throw new Error(`run request answered ${r.status}: ${r.text}`);
  const { id } = JSON.parse(r.text);
  for (;;) {
    const s = JSON.parse((await call(port, `/api/runs/${encodeURIComponent(id)}`)).text);
    if (!s.live) return s.state;
    await sleep(250);
  }
}

// warm idle: after one run, whose one-time costs (code compiled, the main
// thread's engine grown to its worlds) the 50 then share
await oneRun({ seed: 1000, generations: Number(values.generations), populationSize: Number(values.population) });
await sleep(5000);
const warmSamples = [];
for (let i = 0; i < 10; i++) { warmSamples.push(rss(pid)); await sleep(200); }
const warm = median(warmSamples);
const latencies = [];
let peak = idle;
let probing = true;
const prober = (async () => {
  while (probing) {
    latencies.push((await call(port, '/')).ms);
    peak = Math.max(peak, rss(pid));
    await sleep(100);
  }
})();

let refusals = 0;
let firstRound = 0;
const t0 = performance.now();
const client = async (k) => {
  for (let attempt = 0; ; attempt++) {
    const state = await oneRun({ seed: k + 1, generations: Number(values.generations), populationSize: Number(values.population) });
    if (state) {
      if (attempt === 0) firstRound += 1;
      return state;
    }
    refusals += 1;
    await sleep(1000);
  }
};
const states = await Promise.all(Array.from({ length: CLIENTS }, (_, k) => client(k)));
const seconds = (performance.now() - t0) / 1000;
probing = false;
await prober;

// after: the runs are over; the studio lets its pool's threads go. RSS is
// sampled for a while, since freed memory goes back to the system lazily.
const afterSamples = [];
for (let i = 0; i < 50; i++) { afterSamples.push(rss(pid)); await sleep(200); }
const after = median(afterSamples.slice(-10));
const settled = afterSamples.map((m) => m.toFixed(0)).filter((_, i) => i % 10 === 9).join(', ');
studio.kill('SIGINT');
await new Promise((r) => studio.on('exit', r));

const finished = states.filter((s) => s === 'finished').length;
const p95 = pct(latencies, 0.95);
const max = Math.max(...latencies);
const back = (after - idle) / idle;
const backWarm = (after - warm) / warm;
process.stdout.write(`  runs: ${finished} of ${CLIENTS} finished in ${seconds.toFixed(1)} s; ${firstRound} started at the first request, ${refusals} requests answered 503 (then asked again)\n`);
process.stdout.write(`  GET / while they ran: ${latencies.length} requests, median ${median(latencies).toFixed(1)} ms, p95 ${p95.toFixed(1)} ms (${(p95 / median(baseline)).toFixed(1)}× the idle median of ${median(baseline).toFixed(1)} ms), max ${max.toFixed(1)} ms (target: p95 < 200 ms): ${p95 < 200 ? 'met' : 'missed'}\n`);
process.stdout.write(`  RSS: idle ${idle.toFixed(1)} MiB, peak ${peak.toFixed(1)} MiB, after ${after.toFixed(1)} MiB = ${(100 * back).toFixed(1)}% ${back >= 0 ? 'above' : 'below'} idle (target within 20%): ${Math.abs(back) <= 0.2 ? 'met' : 'missed'}\n`);
process.stdout.write(`  RSS each 2 s after the last run ended: ${settled} MiB; against the idle after one warm-up run (${warm.toFixed(1)} MiB): ${(100 * backWarm).toFixed(1)}% ${backWarm >= 0 ? 'above' : 'below'}\n`);
process.stdout.write(`  load average at the end ${loadavg()[0].toFixed(2)}\n`);
}

/** Opens a request for a run's event stream on a socket that never reads; resolves with its status once the head has come, or null. */
function neverReads(port, id, sockets) {
  const socket = connect(port, '127.0.0.1');
  sockets.push(socket);
  socket.on('error', () => {});
  socket.write(`GET /api/runs/${id}/events HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\n\r\n`);
  // the head is read, and then nothing: the socket is paused for good
  return new Promise((resolve) => {
    socket.once('data', (d) => { socket.pause(); resolve(Number(/^HTTP\/1\.1 (\d+)/.exec(String(d))?.[1] ?? 0)); });
    socket.once('close', () => resolve(null));
  });
}

/** The studio's established connections on its port, and what their send buffers hold (Linux: /proc/net/tcp). */
function openConnections(port) {
  const hex = port.toString(16).toUpperCase().padStart(4, '0');
  let open = 0;
  let unsent = 0;
  for (const line of readFileSync('/proc/net/tcp', 'utf8').split('\n').slice(1)) {
    const f = line.trim().split(/\s+/);
    if (f.length < 5 || !f[1].endsWith(`:${hex}`) || f[3] !== '01') continue;
    open += 1;
    unsent += parseInt(f[4].split(':')[0], 16);
  }
  return { open, unsent };
}

async function silentClients() {
  const SILENT = Number(values.silent);
  const HISTORY = 60_000;
  const runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-silent-'));
  // 20 runs on disk, each with a history of 60,000 generations (about 21 MB of lines)
  const made = spawnSync(process.execPath, [BIN, 'evolve', '--preset', 'mudfish', '--generations', '1', '--population', '4', '--workers', '1', '--quiet', '--out', join(runsDir, 'long-0')]);
  if (made.status !== 0) throw new Error(`could not make a run: ${made.stderr}`);
  const first = JSON.parse(readFileSync(join(runsDir, 'long-0', 'generations.jsonl'), 'utf8'));
  writeFileSync(join(runsDir, 'long-0', 'generations.jsonl'), Array.from({ length: HISTORY }, (_, g) => `${JSON.stringify({ ...first, generation: g })}\n`).join(''));
  const config = JSON.parse(readFileSync(join(runsDir, 'long-0', 'config.json'), 'utf8'));
  writeFileSync(join(runsDir, 'long-0', 'config.json'), JSON.stringify({ ...config, config: { ...config.config, generations: HISTORY } }));
  for (let i = 1; i < 20; i++) cpSync(join(runsDir, 'long-0'), join(runsDir, `long-${i}`), { recursive: true });
  const { child: studio, port } = await startStudioProcess(runsDir);
  const pid = studio.pid;
  process.stdout.write(`studio-load, part 2: ${SILENT} clients that never read the event streams of 20 runs of ${HISTORY} generations and one live run, one client reading, on ${availableParallelism()} cores, load average ${loadavg()[0].toFixed(2)}\n`);
  await call(port, '/');
  await call(port, '/api/runs');
  const skeleton = JSON.parse((await call(port, '/api/presets')).text).find((p) => p.name === 'mudfish').skeleton;
  const start = async () => JSON.parse((await call(port, '/api/runs', { method: 'POST', body: { skeleton, options: { generations: 60, populationSize: 10 } } })).text);
  // the warm-up run: code compiled, the pool's threads started once and let go
  const warm = await start();
  while (JSON.parse((await call(port, `/api/runs/${warm.id}`)).text).live) await sleep(250);
  await sleep(5000);
  const idleSamples = [];
  for (let i = 0; i < 10; i++) { idleSamples.push(rss(pid)); await sleep(200); }
  const idle = median(idleSamples);
  const baseline = [];
  for (let i = 0; i < 20; i++) baseline.push((await call(port, '/')).ms);

  const live = await start();
  const latencies = [];
  let peak = idle;
  let probing = true;
  let answered = 0;
  const failures = [];
  const prober = (async () => {
    while (probing) {
      const r = await call(port, '/');
      latencies.push(r.ms);
      if (r.status === 200) answered += 1;
      else failures.push(r.error ?? r.status);
      peak = Math.max(peak, rss(pid));
      await sleep(100);
    }
  })();
  // the one that reads: the live run's stream to its end
  const reading = new Promise((resolve) => {
    let text = '';
    const req = request({ host: '127.0.0.1', port, path: `/api/runs/${live.id}/events` }, (res) => {
      res.setEncoding('utf8');
      res.on('data', (c) => { text += c; if (/event: (done|failed)/.test(text)) { req.destroy(); resolve((text.match(/event: generation/g) ?? []).length); } });
    });
    req.on('error', () => resolve((text.match(/event: generation/g) ?? []).length));
    req.end();
  });
  const sockets = [];
  const ids = [...Array.from({ length: 20 }, (_, i) => `long-${i}`), live.id];
  const t0 = performance.now();
  const heads = await Promise.all(Array.from({ length: SILENT }, (_, k) => neverReads(port, ids[k % ids.length], sockets)));
  const served = heads.filter((h) => h === 200).length;
  const refused = heads.filter((h) => h === 503).length;
  await sleep(5000);
  const held = openConnections(port);
  await sleep(40_000);
  const stillHeld = openConnections(port);
  const generations = await reading;
  for (const s of sockets) s.destroy();
  probing = false;
  await prober;
  const afterSamples = [];
  for (let i = 0; i < 50; i++) { afterSamples.push(rss(pid)); await sleep(200); }
  const after = median(afterSamples.slice(-10));
  studio.kill('SIGINT');
  await new Promise((r) => studio.on('exit', r));
  const p95 = pct(latencies, 0.95);
  const back = (after - idle) / idle;
  process.stdout.write(`  streams: ${served} served, ${refused} answered 503 (at most 8 a run, 64 in all); connections the studio held open 5 s in: ${held.open} (${(held.unsent / 2 ** 20).toFixed(0)} MiB in the kernel's send buffers), `
    + `45 s in: ${stillHeld.open} (the rest dropped for not taking a page in 30 s); the reading client got ${generations} of the live run's 60 generations; ${((performance.now() - t0) / 1000).toFixed(0)} s\n`);
  if (failures.length) process.stdout.write(`  GET / not answered 200: ${failures.slice(0, 5).join(', ')}\n`);
  process.stdout.write(`  GET / meanwhile: ${answered} of ${latencies.length} answered 200, median ${median(latencies).toFixed(1)} ms, p95 ${p95.toFixed(1)} ms (${(p95 / median(baseline)).toFixed(1)}× the idle median of ${median(baseline).toFixed(1)} ms), max ${Math.max(...latencies).toFixed(1)} ms (target: p95 < 200 ms): ${p95 < 200 ? 'met' : 'missed'}\n`);
  process.stdout.write(`  RSS: idle ${idle.toFixed(1)} MiB, peak ${peak.toFixed(1)} MiB, after they closed ${after.toFixed(1)} MiB = ${(100 * back).toFixed(1)}% ${back >= 0 ? 'above' : 'below'} idle (target within 20%): ${Math.abs(back) <= 0.2 ? 'met' : 'missed'}\n`);
  process.stdout.write(`  load average at the end ${loadavg()[0].toFixed(2)}\n`);
}
