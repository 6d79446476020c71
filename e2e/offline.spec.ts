/**
 * Offline reading (src/sw/sw.ts, src/ui/offline.ts): a lesson read once, and
 * the home page, load and work with the network gone; a lesson never read
 * shows the worker's offline page; a deploy keeps what was read. The only
 * spec that lets the worker run (playwright.config.ts blocks it everywhere else).
 */
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from '@playwright/test';
import { expect, frame, openLesson, reveal, test, waitForLesson } from './helpers';
import { lessons } from './lessons';
import { exerciseSources } from './exercises/index';

test.use({ serviceWorkers: 'allow' });

/** Waits until a worker controls the page and its cache holds the page and every same-origin resource it loaded. */
async function keptOffline(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const t0 = performance.now();
    let missing: string[] = [];
    while (performance.now() - t0 < 10_000) {
      if (navigator.serviceWorker.controller) {
        const urls = [location.origin + location.pathname, ...performance.getEntriesByType('resource').map((e) => e.name)];
        const own = urls.filter((u) => new URL(u).origin === location.origin);
        missing = (await Promise.all(own.map(async (u) => ((await caches.match(u)) ? '' : u)))).filter(Boolean);
        if (!missing.length) return;
      }
      await new Promise((r) => setTimeout(r, 50));
    }
    throw new Error(`not kept for offline reading: ${navigator.serviceWorker.controller ? missing.join(', ') : 'no worker controls the page'}`);
  });
}

test('the service worker serves a visited lesson offline', async ({ page, context }) => {
  const [read, unread] = lessons;
  // The first visit loads before the worker controls it; the worker keeps what the page reports.
  // Its query is state: the copy kept without it serves the plain URL offline.
  await openLesson(page, `${read.path}?embed=0`, { reveal: false });
  await keptOffline(page);
  await page.goto('./');
  await keptOffline(page);
  // The browser's own reading of the manifest (under manifest-src, from the page's link).
  const app = await (await context.newCDPSession(page)).send('Page.getAppManifest');
  expect(app.errors).toEqual([]);
  expect(JSON.parse(app.data ?? '{}')).toMatchObject({ start_url: './', scope: './', display: 'standalone' });

  await context.setOffline(true);
  await openLesson(page, read.path, { reveal: false });
  await reveal(page, read.figures[0]);
  const snap = await page.evaluate((id) => window.__lesson!.snapshot([id])[id], read.figures[0]);
  expect(snap.hash).not.toBe('');
  expect(snap.nonBackground).toBeGreaterThan(0.01);
  // A control still drives its figure: a slider moved by an input event changes the parameter and the pixels.
  const slider = page.locator(`figure[data-figure="${read.figures[0]}"] input[type="range"][data-param]`).first();
  const key = (await slider.getAttribute('data-param'))!;
  const before = await page.evaluate((k) => window.__lesson!.params[k], key);
  await slider.evaluate((el: HTMLInputElement) => {
    el.value = el.value === el.max ? el.min : el.max;
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await expect.poll(() => page.evaluate((k) => window.__lesson!.params[k], key)).not.toBe(before);
  await frame(page);
  expect(await page.evaluate((id) => window.__lesson!.snapshot([id])[id].hash, read.figures[0])).not.toBe(snap.hash);

  await page.goto('./');
  await expect(page.locator('.lesson-card')).toHaveCount(lessons.length);
  await page.goto(unread.path);
  await expect(page.getByRole('heading', { name: 'You are offline' })).toBeVisible();
  await expect(page.getByRole('link', { name: 'the course home' })).toHaveAttribute('href', new URL('../../', page.url()).href);
});

/**
 * A host of its own (a fresh origin, so no other test's worker or cache is seen) in front of
 * the test server, that deploys a new build when asked: from then on its sw.js names another
 * build, as every deploy's worker does (the bytes differ, so the browser installs it).
 */
async function deployableHost(upstream: URL) {
  let swEdit: ((code: string) => string) | null = null;
  const server = createServer(async (req, res) => {
    try {
      const up = await fetch(new URL(req.url ?? '/', upstream), { redirect: 'manual' });
      let body = Buffer.from(await up.arrayBuffer());
      if (swEdit && new URL(req.url ?? '/', upstream).pathname.endsWith('/sw.js')) body = Buffer.from(swEdit(body.toString('utf8')));
      const headers: Record<string, string> = {};
      for (const k of ['content-type', 'cache-control', 'location']) if (up.headers.has(k)) headers[k] = up.headers.get(k)!;
      res.writeHead(up.status, headers).end(body);
    } catch {
      res.writeHead(502).end();
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  return {
    url: new URL(upstream.pathname, `http://127.0.0.1:${(server.address() as AddressInfo).port}`),
    deploy: (edit: (code: string) => string) => void (swEdit = edit),
    close: () =>
      new Promise<void>((r) => {
        server.closeAllConnections();
        server.close(() => r());
      }),
  };
}

test('a visited lesson grades its exercise offline', async ({ page, context }) => {
  const slerp = lessons.find((l) => l.slug === 'slerp')!;
  const answer = exerciseSources.find((s) => s.id === 'slerp')!.answer;
  await openLesson(page, slerp.path, { reveal: false });
  await keptOffline(page);
  // Controlled now: the exercise worker's script (and what it imports) goes through the worker's cache.
  await page.reload();
  await waitForLesson(page);
  expect(await page.evaluate((src) => window.__lesson!.grade('slerp', src), answer)).toMatchObject({ passed: true });
  await keptOffline(page);

  await context.setOffline(true);
  await page.reload();
  await waitForLesson(page);
  const r = await page.evaluate((src) => window.__lesson!.grade('slerp', src), answer);
  expect(r, JSON.stringify(r)).toMatchObject({ passed: true });
  const wrong = await page.evaluate((src) => window.__lesson!.grade('slerp', src), exerciseSources.find((s) => s.id === 'slerp')!.wrong.source);
  expect(wrong.passed).toBe(false);
  expect(wrong.counterexample).toBeTruthy();
});

test('a deploy keeps the lessons read offline', async ({ page, context, baseURL }) => {
  const [read] = lessons;
  const host = await deployableHost(new URL(baseURL!));
  try {
    const lessonUrl = new URL(read.path, host.url).href;
    await openLesson(page, lessonUrl, { reveal: false });
    await keptOffline(page);
    const cacheNames = () => page.evaluate(() => caches.keys());
    const [before] = await cacheNames();
    // The build's version is the cache name's last 12 hex digits; the deploy's worker names another.
    const version = /[0-9a-f]{12}$/.exec(before)![0];
    host.deploy((code) => {
      if (!code.includes(version)) throw new Error(`sw.js does not hold the build version ${version}`);
      return code.replaceAll(version, version === 'f'.repeat(12) ? 'e'.repeat(12) : 'f'.repeat(12));
    });
    // Online once, on another page: the browser finds the new worker, which activates and deletes the old cache.
    await page.goto(host.url.href);
    await expect.poll(async () => (await cacheNames()).includes(before)).toBe(false);
    await context.setOffline(true);
    await page.goto(lessonUrl);
    await expect(page.locator('h1')).toHaveText(read.title);
    // With its scripts: the figures start.
    await waitForLesson(page);
  } finally {
    await context.setOffline(false);
    await host.close();
  }
});
