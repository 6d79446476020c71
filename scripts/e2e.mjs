#!/usr/bin/env node
/**
 * `npm run test:e2e`: the end-to-end run in one command.
 *
 *   1. find (or install) a Chromium           scripts/find-chromium.mjs
 *   2. build the site                          vite build (relative base), see below
 *   3. serve it under /course/ on a free localhost port      scripts/serve.mjs
 *   4. npx playwright test                     with E2E_BASE_URL and CHROMIUM_PATH set
 *
 * Exits with Playwright's exit code. Extra arguments go to Playwright, e.g.
 * `npm run test:e2e -- e2e/generic.spec.ts -g interpolation`.
 *
 * The build goes to a fresh temporary folder of its own (removed afterwards),
 * not dist/: a `vite build` or another e2e run on the same checkout while the
 * tests run would otherwise swap the files being served mid-run. Set
 * E2E_OUT_DIR to build into (and keep) a fixed folder instead; with it,
 * E2E_SKIP_BUILD=1 (or --no-build) reuses that folder's last build.
 */
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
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

const fixedOut = process.env.E2E_OUT_DIR ? resolve(root, process.env.E2E_OUT_DIR) : null;
const outDir = fixedOut ?? mkdtempSync(join(tmpdir(), 'course-e2e-'));
const cleanup = () => {
  if (!fixedOut) rmSync(outDir, { recursive: true, force: true });
};
if (skipBuild && fixedOut && existsSync(join(outDir, 'index.html'))) {
  section(`e2e: build skipped (reusing ${outDir})`);
} else {
  section(`e2e: vite build → ${outDir}`);
  // The e2e build also emits the kit test pages (e2e/kit/*.ts); the published site never does.
  process.env.COURSE_KIT_PAGES = '1';
  const { build } = await import('vite');
  try {
    await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  } catch (e) {
    process.stderr.write(`vite build failed: ${e.message ?? e}\n`);
    cleanup();
    process.exit(1);
  }
}

section(`e2e: serve ${outDir} under /course/`);
const server = await serve({ root: outDir, base: '/course/', port: 0 });
process.stdout.write(`${server.url}\n`);

section('e2e: playwright test');
// On a machine shared with other jobs, software GL slows down with it: scale
// the timeouts (not the tests) by how oversubscribed the cores are.
const env = { ...process.env, E2E_BASE_URL: server.url, CHROMIUM_PATH: chromium };
if (!env.E2E_TIMEOUT_SCALE) {
  const busy = loadavg()[0] / Math.max(1, cpus().length);
  if (busy > 1.5) {
    env.E2E_TIMEOUT_SCALE = String(Math.min(4, Math.ceil(busy)));
    process.stdout.write(`machine busy (load ${loadavg()[0].toFixed(1)} on ${cpus().length} cores): timeouts ×${env.E2E_TIMEOUT_SCALE}\n`);
  }
}
const child = spawn('npx', ['playwright', 'test', ...playwrightArgs], { stdio: 'inherit', env });
const forward = (sig) => () => child.kill(sig);
process.on('SIGINT', forward('SIGINT'));
process.on('SIGTERM', forward('SIGTERM'));
const code = await new Promise((r) => child.on('close', (c, signal) => r(c ?? (signal ? 1 : 0))));
await server.close();
cleanup();
section(`e2e: done, exit code ${code}`);
process.exit(code);
