#!/usr/bin/env node
/**
 * Still pictures of every figure in its default state, with its labels:
 * lessons/<slug>/stills/<figure>.jpg. The build shows a still inside its
 * figure when the file exists (readers without JavaScript or WebGL2, and
 * printing a figure that never mounted); without the files the build still
 * works, so a fresh clone needs no browser to build. Run by a developer after
 * changing a figure's default look, against a build of the site:
 *
 *   npm run build && node scripts/stills.mjs [dist] [--only <slug>]
 *
 * Stills are taken at 1280 × 800 (the desktop layout), with reduced motion so
 * no clock runs, and written as JPEG (a tenth of a PNG's size for shaded 3D).
 */
import { mkdirSync, readdirSync, existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { serve } from './serve.mjs';
import { CHROMIUM_ARGS, findChromium } from './find-chromium.mjs';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const args = process.argv.slice(2);
const only = args.includes('--only') ? args[args.indexOf('--only') + 1] : undefined;
const dist = resolve(args.find((a, i) => !a.startsWith('--') && args[i - 1] !== '--only') ?? join(root, 'dist'));
if (!existsSync(join(dist, 'index.html'))) {
  console.error(`No built site in ${dist}: run npm run build first.`);
  process.exit(1);
}

const slugs = readdirSync(join(dist, 'lessons')).filter((s) => existsSync(join(root, 'lessons', s, 'lesson.md')) && (!only || s === only));
const server = await serve({ root: dist, base: '/course/', port: 0 });
const browser = await chromium.launch({ executablePath: await findChromium(), args: CHROMIUM_ARGS });
let failed = 0;
try {
  for (const slug of slugs) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, reducedMotion: 'reduce' });
    page.on('pageerror', (e) => {
      console.error(`${slug}: ${e.message}`);
      failed++;
    });
    await page.goto(`${server.url}lessons/${slug}/`);
    const figures = await page.evaluate(async () => {
      await window.__lesson.ready;
      return window.__lesson.figures;
    });
    const out = join(root, 'lessons', slug, 'stills');
    mkdirSync(out, { recursive: true });
    for (const id of figures) {
      await page.evaluate((f) => window.__lesson.reveal(f), id);
      await page.evaluate(() => window.__lesson.frame());
      const file = join(out, `${id}.jpg`);
      await page.locator(`figure[data-figure="${id}"] [data-stage]`).screenshot({ path: file, type: 'jpeg', quality: 85 });
      console.log(`wrote ${file.slice(root.length + 1)}`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
process.exit(failed ? 1 : 0);
