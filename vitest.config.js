import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.js'],
    // Physics-heavy integration tests (short evolutions, the CLI end to end)
    // take seconds each on a 2-core machine.
    testTimeout: 120_000,
    hookTimeout: 60_000,
  },
});
