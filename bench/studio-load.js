#!/usr/bin/env node
// npm run bench:studio: a studio under 50 concurrent run requests (issue 23).
// Starts `skelevo studio` in a process of its own, measures its idle RSS
// (as started, and again after one warm-up run), then has 50 clients each ask for a run at once; a client answered 503 (the
// studio runs at most --max-runs at once, the cores by default) asks again
// after a second, until all 50 runs have been started and have finished.
// Meanwhile GET / is timed every 100 ms. At the end, RSS is measured again
// once the runs are over. Targets: GET / under 200 ms, RSS back within 20%
// of idle. A bench, not a test: it prints what it measured.
//
//   node bench/studio-load.js [--clients 50] [--generations 15] [--population 20] [--max-runs N]
import { spawn } from 'node:child_process';
import { readFileSync, mkdtempSync } from 'node:fs';
import { tmpdir, availableParallelism, loadavg } from 'node:os';
import { join } from 'node:path';
import { request } from 'node:http';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';

const { values } = parseArgs({
  options: {
    clients: { type: 'string', default: '50' }, generations: { type: 'string', default: '15' },
    population: { type: 'string', default: '20' }, 'max-runs': { type: 'string' },
  },
});
const CLIENTS = Number(values.clients);
const BIN = fileURLToPath(new URL('../bin/skelevo.js', import.meta.url));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const rss = (pid) => Number(/VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))[1]) / 1024;
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(s.length * p))]; };

function call(port, path, { method = 'GET', body } = {}) {
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const req = request({ host: '127.0.0.1', port, path, method, headers: body ? { 'content-type': 'application/json' } : {} }, (res) => {
      let text = '';
      res.on('data', (d) => { text += d; });
      res.on('end', () => resolve({ status: res.statusCode, text, ms: performance.now() - t0 }));
    });
    req.on('error', reject);
    if (body) req.write(JSON.stringify(body));
    req.end();
  });
}

const runsDir = mkdtempSync(join(tmpdir(), 'skelevo-studio-load-'));
const args = [BIN, 'studio', '--port', '0', '--runs', runsDir, ...(values['max-runs'] ? ['--max-runs', values['max-runs']] : [])];
const studio = spawn(process.execPath, args, { stdio: ['ignore', 'pipe', 'inherit'] });
const port = await new Promise((resolve, reject) => {
  let out = '';
  studio.stdout.on('data', (d) => { out += d; const m = /127\.0\.0\.1:(\d+)/.exec(out); if (m) resolve(Number(m[1])); });
  studio.on('exit', (code) => reject(new Error(`studio exited (${code})`)));
});
const pid = studio.pid;
process.stdout.write(`studio-load: ${CLIENTS} clients, mudfish runs of ${values.generations} generations × ${values.population}, on ${availableParallelism()} cores, load average ${loadavg()[0].toFixed(2)}\n`);

// idle: the page loaded once, then left alone
await call(port, '/');
await sleep(3000);
const idleSamples = [];
for (let i = 0; i < 10; i++) { idleSamples.push(rss(pid)); await sleep(200); }
const idle = median(idleSamples);

const skeleton = JSON.parse((await call(port, '/api/presets')).text).find((p) => p.name === 'mudfish').skeleton;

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
process.stdout.write(`  GET / while they ran: ${latencies.length} requests, median ${median(latencies).toFixed(1)} ms, p95 ${p95.toFixed(1)} ms, max ${max.toFixed(1)} ms (target < 200 ms): ${max < 200 ? 'met' : 'missed'}\n`);
process.stdout.write(`  RSS: idle ${idle.toFixed(1)} MiB, peak ${peak.toFixed(1)} MiB, after ${after.toFixed(1)} MiB = ${(100 * back).toFixed(1)}% ${back >= 0 ? 'above' : 'below'} idle (target within 20%): ${Math.abs(back) <= 0.2 ? 'met' : 'missed'}\n`);
process.stdout.write(`  RSS each 2 s after the last run ended: ${settled} MiB; against the idle after one warm-up run (${warm.toFixed(1)} MiB): ${(100 * backWarm).toFixed(1)}% ${backWarm >= 0 ? 'above' : 'below'}\n`);
process.stdout.write(`  load average at the end ${loadavg()[0].toFixed(2)}\n`);
