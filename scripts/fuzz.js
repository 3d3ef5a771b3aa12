#!/usr/bin/env node
// npm run fuzz: generated documents of each kind skelevo reads (skeleton,
// elite, config, checkpoint, studio run options, a run directory's files),
// each answered by the code that reads it for real, and what it accepts run on
// the engine (test/support/fuzz-documents.js). A kind passes with 0 crashes
// (an error that is not skelevo's one line), 0 answers that are not one
// readable line, 0 traps of the engine and 0 hangs: each kind runs on worker
// threads (as many at once as the machine has cores), watched from here; a
// document that takes longer than --hang-ms is reported as a hang, one that
// traps the engine as a trap, and the kind's run goes on without it on a
// fresh thread.
//
//   node scripts/fuzz.js [--runs 1000000] [--kinds skeleton,elite,...] [--seed 1] [--hang-ms 10000]
//   --runs: documents in all, shared out evenly between the kinds
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { availableParallelism } from 'node:os';
import { parseArgs } from 'node:util';
import { fileURLToPath } from 'node:url';
import { KINDS, baseDocuments, answerContext, fuzzKind, regenerate, emptyTally, addTally } from '../test/support/fuzz-documents.js';

if (isMainThread) {
  const { values } = parseArgs({
    options: { runs: { type: 'string', default: '1000000' }, kinds: { type: 'string', default: KINDS.join(',') }, seed: { type: 'string', default: '1' }, 'hang-ms': { type: 'string', default: '10000' } },
  });
  const seed = Number(values.seed);
  const hangMs = Number(values['hang-ms']);
  const kinds = values.kinds.split(',');
  for (const k of kinds) if (!KINDS.includes(k)) throw new Error(`unknown kind "${k}" (kinds: ${KINDS.join(', ')})`);
  const runs = Math.ceil(Number(values.runs) / kinds.length);
  process.stdout.write(`fuzz: ${runs * kinds.length} documents, ${runs} of each of ${kinds.join(', ')}, seed ${seed}, ${availableParallelism()} kinds at once; a document taking over ${hangMs} ms is a hang\n`);
  process.stdout.write('kind          documents  accepted   refused  crashes  not one line  traps  hangs   p99 ms   max ms    total s\n');
  let failed = false;
  const bases = await baseDocuments();
  const t0 = performance.now();
  const report = (kind, result, seconds) => {
    const t = result.tally;
    const ms = t.ms.sort((a, b) => a - b);
    const p99 = ms[Math.floor(ms.length * 0.99)] ?? 0;
    process.stdout.write(`${kind.padEnd(12)} ${String(t.documents + t.crashes.length + t.traps.length).padStart(10)}${String(t.accepted).padStart(10)}${String(t.refused).padStart(10)}`
      + `${String(t.crashes.length).padStart(9)}${String(t.bad.length).padStart(14)}${String(t.traps.length).padStart(7)}${String(result.hangs.length).padStart(7)}${p99.toFixed(1).padStart(9)}${t.maxMs.toFixed(1).padStart(9)}`
      + `${seconds.toFixed(1).padStart(11)}\n`);
    for (const c of t.crashes.slice(0, 5)) process.stdout.write(`  crash at document ${c.i}: ${c.error}\n    ${c.text}\n`);
    for (const c of t.traps.slice(0, 5)) process.stdout.write(`  trap at document ${c.i}: ${c.error}\n    ${c.text}\n`);
    for (const b of t.bad.slice(0, 5)) process.stdout.write(`  not one line at document ${b.i} (${b.problem}): ${b.line}\n`);
    for (const h of result.hangs) process.stdout.write(`  hang at document ${h.i}: ${h.text.slice(0, 300)}\n`);
    failed ||= t.crashes.length > 0 || t.bad.length > 0 || t.traps.length > 0 || result.hangs.length > 0;
  };
  // each kind on a thread of its own, as many at once as there are cores
  const queue = [...kinds];
  await Promise.all(Array.from({ length: Math.min(availableParallelism(), kinds.length) }, async () => {
    for (let kind = queue.shift(); kind; kind = queue.shift()) {
      const started = performance.now();
      const result = await runKind(kind, runs, seed, hangMs, bases[kind]);
      report(kind, result, (performance.now() - started) / 1000);
    }
  }));
  const seconds = (performance.now() - t0) / 1000;
  process.stdout.write(`${runs * kinds.length} documents in ${seconds.toFixed(0)} s (${((runs * kinds.length) / seconds).toFixed(0)} a second)\n`);
  process.stdout.write(failed ? 'FAILED\n' : 'passed: no crash, no trap, no stack trace, no hang; every answer one line\n');
  process.exitCode = failed ? 1 : 0;
} else {
  // one chunk's tally at a time, so that a hang or a trap loses nothing but its own document
  const { kind, runs, seed, from, progress } = workerData;
  const all = await baseDocuments();
  const bases = all[kind];
  const context = answerContext(all);
  const at = new Int32Array(progress);
  for (let start = from; start < runs; start += 1000) {
    const tally = fuzzKind({ kind, bases, context, from: start, to: Math.min(runs, start + 1000), seed, each: (i) => { Atomics.store(at, 0, i); } });
    parentPort.postMessage(tally);
    if (tally.stoppedAt !== undefined) {
      parentPort.postMessage({ trapped: tally.stoppedAt });
      process.exit(0);
    }
  }
  parentPort.postMessage('done');
}

/**
 * Runs one kind on a worker thread; on a hang, reports the document, and
 * goes on from the next one on a fresh thread.
 */
async function runKind(kind, runs, seed, hangMs, bases) {
  const hangs = [];
  const total = emptyTally(kind);
  let from = 0;
  while (from < runs) {
    const progress = new SharedArrayBuffer(4);
    const at = new Int32Array(progress);
    Atomics.store(at, 0, from);
    const worker = new Worker(fileURLToPath(import.meta.url), { workerData: { kind, runs, seed, from, progress } });
    const hang = await new Promise((resolve, reject) => {
      let last = -1;
      let since = performance.now();
      const watch = setInterval(() => {
        const i = Atomics.load(at, 0);
        if (i !== last) { last = i; since = performance.now(); return; }
        if (performance.now() - since > hangMs) { clearInterval(watch); worker.terminate(); resolve(i); }
      }, 200);
      worker.on('message', (m) => {
        if (m === 'done') { clearInterval(watch); resolve(null); } else if (m.trapped !== undefined) { clearInterval(watch); resolve({ trapped: m.trapped }); } else addTally(total, m);
      });
      worker.once('error', (e) => { clearInterval(watch); reject(e); });
    });
    await worker.terminate();
    if (hang === null) break;
    // a trap is counted in the tally; the next document goes on a fresh thread, with a sound engine
    if (typeof hang === 'object') { from = hang.trapped + 1; continue; }
    hangs.push({ i: hang, text: regenerate(bases, seed, hang) });
    from = hang + 1;
  }
  return { tally: total, hangs };
}
