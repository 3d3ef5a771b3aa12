#!/usr/bin/env node
// Renders docs/terrain.md's terrain and task GIFs into docs/media/ from elites
// that `npm run bench:terrain` wrote (SKELEVO_BENCH_ELITES=DIR), so that the
// pictures are of the very elites the tables measure. Each elite is replayed
// and checked against its recorded fitness before it is drawn.
// Usage: node scripts/terrain-media.js DIR name=elite-file.json ...
//   e.g. node scripts/terrain-media.js /tmp/elites terrain-human-stairs=human-stairs-distance-s1-seed1.json
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadEngine, prepareReplay, renderGif } from '../lib/index.js';

const [dir, ...pairs] = process.argv.slice(2);
if (!dir || pairs.length === 0) {
  console.error('usage: node scripts/terrain-media.js DIR name=elite.json ...');
  process.exit(2);
}
const OUT = fileURLToPath(new URL('../docs/media/', import.meta.url));
const engine = await loadEngine('box2d-wasm');
for (const pair of pairs) {
  const [name, file] = pair.split('=');
  const doc = JSON.parse(readFileSync(join(dir, file), 'utf8'));
  const gif = join(OUT, `${name}.gif`);
  const r = await renderGif(prepareReplay(doc, engine), gif, { width: 400, height: 225, fps: 20, holdEnd: 1 });
  console.log(`${gif}: ${r.frames} frames, ${(r.bytes / 1024).toFixed(0)} KiB, from ${file}, fitness ${doc.fitness.total.toFixed(1)}, goal ${doc.goalReached ? 'reached' : 'not reached'}`);
}
