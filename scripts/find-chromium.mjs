#!/usr/bin/env node
/**
 * Finds a Chromium that Playwright can drive, installing one if needed:
 *
 *   1. $CHROMIUM_PATH or $PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH
 *   2. Playwright's own downloaded browser (if it exists on disk)
 *   3. a system Chromium / Chrome (/usr/bin/chromium, …)
 *   4. `npx playwright install chromium` (needs the network; time-limited)
 *   5. as root on Debian/Ubuntu: `apt-get install -y chromium`
 *
 * Run directly it prints the path; `node scripts/find-chromium.mjs --check`
 * also opens a page and checks that WebGL2 works (SwiftShader, no GPU).
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { accessSync, closeSync, constants, openSync, readFileSync, readSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

/**
 * Flags for headless software WebGL2 (SwiftShader through ANGLE) and a quiet,
 * offline browser. --disable-gpu-compositing keeps WebGL on SwiftShader but
 * composites the page in software: compositing every frame of a large page
 * through SwiftShader made each page load 3–5× slower on 2 cores.
 */
export const CHROMIUM_ARGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-gpu-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--ignore-gpu-blocklist',
  '--enable-webgl',
  '--disable-gpu-compositing',
];

const SYSTEM_PATHS = ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome', '/usr/bin/google-chrome-stable'];

const log = (msg) => process.stderr.write(`[find-chromium] ${msg}\n`);

function isExecutable(path) {
  if (!path) return false;
  try {
    accessSync(path, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

/**
 * The Playwright that runs the tests (@playwright/test), not whatever
 * playwright-core another package hoisted: each version expects its own
 * browser build.
 */
function playwrightApi() {
  const require = createRequire(import.meta.url);
  for (const name of ['@playwright/test', 'playwright', 'playwright-core']) {
    try {
      return require(name);
    } catch {
      /* try the next */
    }
  }
  return null;
}

function playwrightBrowser() {
  try {
    const path = playwrightApi()?.chromium.executablePath();
    return isExecutable(path) ? path : null;
  } catch {
    return null;
  }
}

/**
 * Debian's /usr/bin/chromium is a shell script that adds flags from
 * /etc/chromium.d (among them --enable-gpu-rasterization, which sends every
 * page raster through SwiftShader and makes each load several times slower).
 * Launch the real binary behind it.
 */
const WRAPPED = { '/usr/bin/chromium': '/usr/lib/chromium/chromium', '/usr/bin/chromium-browser': '/usr/lib/chromium-browser/chromium-browser' };

function unwrap(path) {
  const real = WRAPPED[path];
  if (!real || !isExecutable(real)) return path;
  let fd;
  try {
    fd = openSync(path, 'r');
    const head = Buffer.alloc(2);
    readSync(fd, head, 0, 2, 0);
    return head.toString('latin1') === '#!' ? real : path;
  } catch {
    return path;
  } finally {
    if (fd !== undefined) closeSync(fd);
  }
}

function systemBrowser() {
  const p = SYSTEM_PATHS.find(isExecutable);
  return p ? unwrap(p) : null;
}

function isDebianLike() {
  try {
    const os = readFileSync('/etc/os-release', 'utf8');
    return /^(ID|ID_LIKE)=.*\b(debian|ubuntu)\b/m.test(os);
  } catch {
    return false;
  }
}

function run(cmd, args, timeoutMs) {
  log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: ['ignore', 'inherit', 'inherit'], timeout: timeoutMs, env: process.env });
  if (r.error) log(`  failed: ${r.error.message}`);
  else if (r.status !== 0) log(`  exited with ${r.status ?? r.signal}`);
  return !r.error && r.status === 0;
}

/**
 * Looks only (no install): the environment variables, Playwright's browser,
 * the system paths. For playwright.config.ts, which cannot wait for an install.
 * @returns {string | null}
 */
export function findInstalledChromium() {
  for (const name of ['CHROMIUM_PATH', 'PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH']) {
    if (isExecutable(process.env[name])) return process.env[name];
  }
  return playwrightBrowser() ?? systemBrowser();
}

/**
 * @param {{install?: boolean}} [options] install: false only looks, never downloads
 * @returns {Promise<string>} absolute path of a Chromium executable
 */
export async function findChromium({ install = true } = {}) {
  for (const name of ['CHROMIUM_PATH', 'PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH']) {
    const p = process.env[name];
    if (!p) continue;
    if (isExecutable(p)) return p;
    log(`$${name}=${p} is not an executable file; looking elsewhere.`);
  }
  // FIND_CHROMIUM_FORCE_INSTALL=1 runs the install steps even when a browser is there (to test them).
  const found = process.env.FIND_CHROMIUM_FORCE_INSTALL === '1' ? null : (playwrightBrowser() ?? systemBrowser());
  if (found) return found;
  if (!install) throw new Error(noBrowserMessage());

  // Playwright's download: works where its CDN is reachable; time-limited, since offline it may hang.
  // As root on Debian/Ubuntu, --with-deps also installs the libraries its build needs (a bare
  // machine lacks libnss3 & co., and the browser would download fine but not start).
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  const withDeps = root && isDebianLike() ? ['--with-deps'] : [];
  log('No Chromium found; trying `npx playwright install chromium` …');
  if (run('npx', ['--no-install', 'playwright', 'install', ...withDeps, 'chromium'], 300_000)) {
    const p = playwrightBrowser();
    if (p) return p;
  }

  if (root && isDebianLike()) {
    log('Trying the distribution package: apt-get install chromium …');
    process.env.DEBIAN_FRONTEND = 'noninteractive';
    if (run('apt-get', ['update'], 300_000)) {
      // Debian calls it chromium; older Ubuntu chromium-browser (a snap stub in newer ones).
      for (const pkg of ['chromium', 'chromium-browser']) {
        if (run('apt-get', ['install', '-y', '--no-install-recommends', pkg, 'fonts-dejavu-core', 'fonts-liberation'], 600_000)) break;
      }
    }
    const p = systemBrowser();
    if (p) return p;
  }
  throw new Error(noBrowserMessage());
}

function noBrowserMessage() {
  return [
    'No Chromium found for the end-to-end tests. Install one of:',
    '  - Debian/Ubuntu: sudo apt-get install chromium   (gives /usr/bin/chromium)',
    '  - anywhere with network: npx playwright install chromium',
    '  - or point CHROMIUM_PATH at an existing Chromium or Chrome executable.',
  ].join('\n');
}

/** Opens a blank page in the browser and reports whether WebGL2 works, with the renderer string. */
export async function checkWebGL2(executablePath) {
  const api = playwrightApi();
  if (!api) throw new Error('Playwright is not installed (npm ci)');
  const browser = await api.chromium.launch({ executablePath, args: CHROMIUM_ARGS, headless: true });
  try {
    const page = await browser.newPage();
    await page.setContent('<canvas width="8" height="8"></canvas>');
    return await page.evaluate(() => {
      const gl = document.querySelector('canvas').getContext('webgl2');
      if (!gl) return { webgl2: false, renderer: null };
      const ext = gl.getExtension('WEBGL_debug_renderer_info');
      const renderer = ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      return { webgl2: true, renderer: String(renderer) };
    });
  } finally {
    await browser.close();
  }
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  try {
    const path = await findChromium();
    if (process.argv.includes('--check')) {
      let version = '';
      try {
        version = execFileSync(path, ['--version'], { encoding: 'utf8', timeout: 20_000, stdio: ['ignore', 'pipe', 'ignore'] }).trim();
      } catch {
        /* the version is only informative */
      }
      const r = await checkWebGL2(path);
      log(`${path} ${version}: WebGL2 ${r.webgl2 ? `works (${r.renderer})` : 'is NOT available'}`);
      if (!r.webgl2) process.exit(2);
    }
    process.stdout.write(`${path}\n`);
  } catch (e) {
    process.stderr.write(`${e.message}\n`);
    process.exit(1);
  }
}
