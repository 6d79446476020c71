import { defineConfig } from 'vitest/config';

// Benchmarks run through vitest only to get TypeScript in Node; they assert nothing.
export default defineConfig({
  test: {
    environment: 'node',
    include: ['bench/**/*.bench.ts'],
    testTimeout: 300_000,
    silent: false,
    reporters: ['default'],
  },
});
