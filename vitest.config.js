import { defineConfig } from 'vitest/config';

// Two commands, one suite:
// - `npm test` runs the project "quick": every test that needs no browser and
//   no Redis, with the physics on small budgets. A contributor runs it before
//   every commit; it takes a few minutes on a 2-core machine.
// - `npm run test:all` runs every project: also the browser tests (Chromium),
//   the Redis queue, the packed tarball installed into an empty project, and
//   the long runs (determinism across thread counts, SIGKILL and resume, the
//   limits at scale, tsc over the whole tree). .ci/run runs it.
// A test that takes minutes goes in a file named *.long.test.js beside the
// quick ones of its module; a slow test among quick ones is marked with
// itLong (test/support/requirements.js), which npm test skips.
const BROWSER = [
  'test/core-browser.test.js',
  'test/adapters/box2d-wasm-browser.test.js',
  'test/render/spritesheet-browser.test.js',
  'test/studio/static-site.test.js',
  'test/studio/static-evaluator.test.js',
  'test/studio/static-gif.test.js',
  'test/studio/static-archive.test.js',
  'test/studio/{archive-page,body-page,browser,core-in-page,editor-page,elite-menu,elsewhere-page,goal-page,evolve-form-page,layout,no-canvas,open-run,page-engine,population-page,replay-page,runs-page,server-down,timelapse-page,elite-history-page,spread-page,watch-page,replay-in-page,static-watch}.test.js',
];
const REDIS = ['test/node/queue/queue.test.js', 'test/node/queue/worker-start.test.js', 'test/cli/doctor-redis.test.js'];
const LONG = [
  'test/**/*.long.test.js',
  'test/package.test.js', // npm pack, then npm install into an empty project
  'test/determinism.test.js', // a 15-generation run on 1, 2 and 8 threads, against committed hashes
  'test/types.test.js', // tsc over lib/, adapters/ and bin/ (also: npm run typecheck)
  'test/validation-cost.test.js', // documents at the limits: 200,000-point polylines, 8 MiB configs
  'test/adapters/planck.test.js', // the conformance suite on planck, 10,000 create/destroy cycles among it
];

export default defineConfig({
  test: {
    // Physics-heavy integration tests (short evolutions, the CLI end to end)
    // take seconds each on a 2-core machine.
    testTimeout: 120_000,
    hookTimeout: 60_000,
    projects: [
      { extends: true, test: { name: 'quick', include: ['test/**/*.test.js'], exclude: [...BROWSER, ...REDIS, ...LONG] } },
      { extends: true, test: { name: 'browser', include: BROWSER } },
      { extends: true, test: { name: 'redis', include: REDIS } },
      { extends: true, test: { name: 'long', include: LONG } },
    ],
  },
});
