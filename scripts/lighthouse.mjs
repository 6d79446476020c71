#!/usr/bin/env node
/**
 * Lighthouse scores of the home page and every lesson page, desktop and
 * mobile presets, with software GL, served gzipped from dist/ under /course/
 * as a static host would. Not part of `npm test` or CI (minutes per page).
 *
 *   npm run build && node scripts/lighthouse.mjs [--only slug,slug]
 *
 * Lighthouse is not a dependency of the project (it is large): install it
 * anywhere, e.g. `npm i --prefix /tmp/lh lighthouse@12.2.3`, and point
 * LIGHTHOUSE_DIR at that folder (default /tmp/lh).
 */
import { readdirSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { CHROMIUM_ARGS, findInstalledChromium } from './find-chromium.mjs';
import { serve } from './serve.mjs';

const lhDir = resolve(process.env.LIGHTHOUSE_DIR ?? '/tmp/lh');
const require = createRequire(join(lhDir, 'package.json'));
let lighthouse, chromeLauncher, desktopConfig;
try {
  lighthouse = (await import(pathToFileURL(require.resolve('lighthouse')).href)).default;
  chromeLauncher = await import(pathToFileURL(require.resolve('chrome-launcher')).href);
  desktopConfig = (await import(pathToFileURL(join(lhDir, 'node_modules/lighthouse/core/config/desktop-config.js')).href)).default;
} catch (e) {
  process.stderr.write(`Lighthouse not found under ${lhDir} (${e.message}).\nInstall it with: npm i --prefix ${lhDir} lighthouse@12.2.3\n`);
  process.exit(1);
}

const dist = resolve(process.env.DIST ?? 'dist');
if (!existsSync(join(dist, 'index.html'))) {
  process.stderr.write('No dist/: run `npm run build` first.\n');
  process.exit(1);
}
const onlyArg = process.argv.indexOf('--only');
const only = onlyArg > 0 ? process.argv[onlyArg + 1].split(',') : null;
const pages = [{ name: 'home', path: '' }, ...readdirSync(join(dist, 'lessons')).filter((s) => !only || only.includes(s)).map((s) => ({ name: s, path: `lessons/${s}/` }))];

const server = await serve({ root: dist, base: '/course/', port: 0, gzip: true });
const chrome = await chromeLauncher.launch({
  chromePath: findInstalledChromium() ?? undefined,
  chromeFlags: ['--headless=new', ...CHROMIUM_ARGS.filter((f) => f !== '--disable-gpu-compositing')],
});
const rows = [];
try {
  for (const p of pages) {
    for (const [preset, config] of [['desktop', desktopConfig], ['mobile', undefined]]) {
      const result = await lighthouse(`${server.url}${p.path}`, { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility', 'best-practices'] }, config);
      const c = result.lhr.categories;
      const a = result.lhr.audits;
      const score = (k) => Math.round((c[k]?.score ?? 0) * 100);
      const row = {
        page: p.name,
        preset,
        performance: score('performance'),
        accessibility: score('accessibility'),
        'best-practices': score('best-practices'),
        'TBT ms': Math.round(a['total-blocking-time']?.numericValue ?? 0),
        'LCP s': ((a['largest-contentful-paint']?.numericValue ?? 0) / 1000).toFixed(1),
        CLS: (a['cumulative-layout-shift']?.numericValue ?? 0).toFixed(3),
      };
      rows.push(row);
      process.stdout.write(`${Object.values(row).join('\t')}\n`);
      const failing = Object.values(a).filter((x) => x.score !== null && x.score < 1 && ['accessibility', 'best-practices'].some((k) => c[k]?.auditRefs.some((r) => r.id === x.id && r.weight > 0)));
      for (const f of failing) process.stdout.write(`    ${f.id}: ${f.title}\n`);
    }
  }
} finally {
  await chrome.kill();
  await server.close();
}
const cols = Object.keys(rows[0] ?? {});
process.stdout.write(`\n| ${cols.join(' | ')} |\n| ${cols.map(() => '---').join(' | ')} |\n`);
for (const r of rows) process.stdout.write(`| ${cols.map((k) => r[k]).join(' | ')} |\n`);
