/**
 * End-to-end tests: headless Chromium with software WebGL2 (SwiftShader),
 * against the built site served under a sub-path. `npm run test:e2e`
 * (scripts/e2e.mjs) builds, serves and sets E2E_BASE_URL and CHROMIUM_PATH;
 * a bare `npx playwright test` serves an existing dist/ itself.
 */
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findInstalledChromium } from './scripts/find-chromium.mjs';

const FALLBACK_PORT = 4327;
const baseURL = process.env.E2E_BASE_URL ?? `http://127.0.0.1:${FALLBACK_PORT}/course/`;
const executablePath = findInstalledChromium() ?? undefined;
/** E2E_TIMEOUT_SCALE=3 on a slow or shared machine: every timeout grows, the tests stay the same. */
const scale = Number(process.env.E2E_TIMEOUT_SCALE) > 0 ? Number(process.env.E2E_TIMEOUT_SCALE) : 1;

export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  fullyParallel: true,
  // Three on 2 cores: tests also wait (animation frames, the URL throttle), and a third worker fills those
  // waits (measured: 205 s with 2, 169 s with 3, 177 s with 4 for the whole run).
  workers: 3,
  // Software GL on a busy machine: one retry on CI for pixel timing, none locally.
  retries: process.env.CI ? 1 : 0,
  // The list as tests run; at the end, the e2e seconds per lesson (the CI budget is per lesson).
  reporter: [['list'], ['./e2e/timing-reporter.ts']],
  // SwiftShader is slow; tests that load dozens of pages ask for a multiple of this.
  timeout: 60_000 * scale,
  expect: { timeout: 10_000 * scale },
  forbidOnly: Boolean(process.env.CI),
  outputDir: 'test-results',
  use: {
    baseURL,
    browserName: 'chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    // Figures start paused, so pixels are deterministic.
    reducedMotion: 'reduce',
    // No offline worker (src/sw) in fresh contexts: it would cost every test an install; e2e/offline.spec.ts allows it.
    serviceWorkers: 'block',
    launchOptions: { executablePath, args: [...CHROMIUM_ARGS] },
    trace: 'off',
    screenshot: 'only-on-failure',
  },
  webServer: process.env.E2E_BASE_URL
    ? undefined
    : {
        command: `node scripts/serve.mjs dist --base /course/ --port ${FALLBACK_PORT}`,
        url: baseURL,
        reuseExistingServer: true,
        timeout: 20_000,
      },
});
