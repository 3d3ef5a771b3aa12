#!/usr/bin/env node
// Long-run soak (not in CI): 100,000 evaluations in one process, printing
// the JS heap, RSS and the engine's native memory every 10,000, to show
// that nothing grows. Usage: node bench/soak.js [--evaluations N] [--preset NAME] [--engine NAME]
import { parseArgs } from 'node:util';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { loadPreset, loadEngine, simulate, randomChromosome, createRandom } from '../lib/internals.js';

const { values } = parseArgs({ options: {
  evaluations: { type: 'string', default: '100000' },
  preset: { type: 'string', default: 'spider' },
  engine: { type: 'string', default: 'box2d-wasm' },
} });
setFlagsFromString('--expose-gc');
const gc = runInNewContext('gc');
const N = Number(values.evaluations);
const model = loadPreset(values.preset);
const engine = await loadEngine(values.engine);
const r = createRandom(99);
const mb = (b) => (b / 1048576).toFixed(1).padStart(7);
console.log(`soak: ${N} evaluations of ${values.preset} on ${engine.name}, memory after a forced GC every ${N / 10}`);
console.log('evaluations    heap MB     RSS MB  native MB  native heap top   steps');
let steps = 0;
const t0 = performance.now();
for (let i = 1; i <= N; i++) {
  steps += simulate(engine, model, randomChromosome(model.joints.length, r)).steps;
  if (i % (N / 10) === 0 || i === 1) {
    gc();
    const m = process.memoryUsage();
    const native = engine.memory?.();
    console.log(`${String(i).padStart(11)} ${mb(m.heapUsed)}    ${mb(m.rss)}    ${native ? mb(native.nativeBytes) : '      -'}  ${native?.heapTop ?? '-'}`.padEnd(62) + `${steps}`);
  }
}
console.log(`${((performance.now() - t0) / 1000).toFixed(0)} s`);
