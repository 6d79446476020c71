/**
 * Offline reading: registers the service worker (sw.js at the site root,
 * built by src/build/offline.ts) once the page has loaded. Never throws and
 * never logs: where a worker cannot run (no support, file://, a sandboxed
 * frame, the dev server, a blocked registration) the page is as before.
 */
import { isEmbed } from './embed.ts';

/**
 * The site root, from the manifest link every built page carries (its href is
 * relative to the page, so it works from any sub-path): a lesson at
 * /course/lessons/slerp/ links ../../manifest.webmanifest, the root is /course/.
 */
export function siteRoot(doc: Pick<Document, 'querySelector'>): URL | null {
  const href = doc.querySelector<HTMLLinkElement>('link[rel="manifest"]')?.href;
  return href ? new URL('./', href) : null;
}

/** Whether this page should register the worker: a built page over http(s), not an embed (its host page owns the frame). */
export function offlineWanted(protocol: string, search: string, dev: boolean): boolean {
  return !dev && (protocol === 'https:' || protocol === 'http:') && !isEmbed(search);
}

export function registerOffline(): void {
  try {
    if (!offlineWanted(location.protocol, location.search, import.meta.env.DEV) || !('serviceWorker' in navigator)) return;
    const root = siteRoot(document);
    if (!root) return;
    const go = () => void register(root).catch(() => undefined);
    if (document.readyState === 'complete') go();
    else window.addEventListener('load', go, { once: true });
  } catch {
    // navigator.serviceWorker throws in a sandboxed frame: no offline copy there.
  }
}

async function register(root: URL): Promise<void> {
  const sw = navigator.serviceWorker;
  const first = !sw.controller;
  await sw.register(new URL('sw.js', root), { scope: root.href });
  if (!first) return;
  // This page loaded before the worker controlled it: ask it to keep the page and what it loaded.
  const reg = await sw.ready;
  const resources = performance.getEntriesByType('resource').map((e) => e.name);
  reg.active?.postMessage({ type: 'keep', page: location.href, resources });
}
