import { defineConfig } from 'vitest/config';

// Unit tests run in Node: src/core must never need a DOM.
export default defineConfig({
  test: {
    environment: 'node',
    include: ['tests/**/*.test.ts'],
  },
});
