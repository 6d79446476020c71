#!/usr/bin/env node
/**
 * `npm run test:e2e`: the end-to-end run in one command.
 *
 *   1. find (or install) a Chromium           scripts/find-chromium.mjs
 *   2. build the site                          vite build → dist/ (relative base)
 *   3. serve dist/ under /course/ on a free localhost port   scripts/serve.mjs
 *   4. npx playwright test                     with E2E_BASE_URL and CHROMIUM_PATH set
 *
 * Exits with Playwright's exit code. Extra arguments go to Playwright, e.g.
 * `npm run test:e2e -- e2e/generic.spec.ts -g interpolation`.
 * E2E_SKIP_BUILD=1 (or --no-build) reuses an existing dist/.
 */
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { checkWebGL2, findChromium } from './find-chromium.mjs';
import { serve } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
process.chdir(root);

const args = process.argv.slice(2);
const skipBuild = process.env.E2E_SKIP_BUILD === '1' || args.includes('--no-build');
const playwrightArgs = args.filter((a) => a !== '--no-build');
const t0 = Date.now();
const elapsed = () => `${((Date.now() - t0) / 1000).toFixed(1)} s`;
const section = (title) => process.stdout.write(`\n=== ${title} (${elapsed()}) ===\n`);

section('e2e: Chromium');
let chromium;
try {
  chromium = await findChromium();
} catch (e) {
  process.stderr.write(`${e.message}\n`);
  process.exit(1);
}
const gl = await checkWebGL2(chromium).catch((e) => ({ webgl2: false, renderer: `launch failed: ${e.message}` }));
process.stdout.write(`${chromium}\nWebGL2: ${gl.webgl2 ? gl.renderer : `NOT AVAILABLE (${gl.renderer ?? 'getContext returned null'})`}\n`);
if (!gl.webgl2) {
  process.stderr.write('The figures need WebGL2; this Chromium gives none even with SwiftShader. See scripts/find-chromium.mjs.\n');
  process.exit(1);
}

if (skipBuild && existsSync(join(root, 'dist', 'index.html'))) {
  section('e2e: build skipped (reusing dist/)');
} else {
  section('e2e: vite build');
  const { build } = await import('vite');
  try {
    await build({ root, logLevel: 'warn' });
  } catch (e) {
    process.stderr.write(`vite build failed: ${e.message ?? e}\n`);
    process.exit(1);
  }
}

section('e2e: serve dist/ under /course/');
const server = await serve({ root: join(root, 'dist'), base: '/course/', port: 0 });
process.stdout.write(`${server.url}\n`);

section('e2e: playwright test');
const child = spawn('npx', ['playwright', 'test', ...playwrightArgs], {
  stdio: 'inherit',
  env: { ...process.env, E2E_BASE_URL: server.url, CHROMIUM_PATH: chromium },
});
const forward = (sig) => () => child.kill(sig);
process.on('SIGINT', forward('SIGINT'));
process.on('SIGTERM', forward('SIGTERM'));
const code = await new Promise((r) => child.on('close', (c, signal) => r(c ?? (signal ? 1 : 0))));
await server.close();
section(`e2e: done, exit code ${code}`);
process.exit(code);
