/**
 * What the service worker (src/sw/sw.ts) does with a request, as pure
 * functions of URLs, so Node tests cover them: which requests it handles and
 * how, the cache's key for a request, its cache names, and the page it shows
 * for a lesson never read on this device.
 */

/** How a request is answered: a page (network first), a hashed build asset (cache first), anything else of the site (network first). */
export type Route = 'page' | 'asset' | 'other';

/** Every cache this site makes starts with this, so an update deletes only its own old ones. */
export const CACHE_PREFIX = 'basic-animation-';

export const cacheName = (version: string): string => `${CACHE_PREFIX}${version}`;

/** A cache of an older build of this site (not another app's cache on the same origin). */
export const isOldCache = (name: string, current: string): boolean => name.startsWith(CACHE_PREFIX) && name !== current;

/** Vite's output names: assets/[<folder>/]<name>-<8-character hash>.<ext>; their bytes never change. */
const HASHED = /^assets\/(?:[^/]+\/)*[^/]+-[A-Za-z0-9_-]{8}\.[A-Za-z0-9]+$/;

/**
 * The route of a request, or null for one the worker leaves to the browser:
 * not a GET, another origin, outside the site (scope), or the worker itself
 * (the browser checks it for updates on its own).
 */
export function route(method: string, mode: string, url: URL, scope: URL): Route | null {
  if (method !== 'GET' || url.origin !== scope.origin || !url.pathname.startsWith(scope.pathname)) return null;
  const path = url.pathname.slice(scope.pathname.length);
  if (path === 'sw.js') return null;
  if (mode === 'navigate') return 'page';
  return HASHED.test(path) ? 'asset' : 'other';
}

/**
 * The cache key of a request: a page without its query and fragment (the
 * query is the figures' state, read by the page's script, and one copy serves
 * every state); anything else without its fragment.
 */
export function cacheKey(url: URL, r: Route): string {
  const key = new URL(url.href);
  key.hash = '';
  if (r === 'page') key.search = '';
  return key.href;
}

/**
 * The page for a lesson never opened on this device, while offline: plain
 * HTML with no script, style or image, under a CSP stricter than the site's, with a link home.
 */
export const OFFLINE_CSP = "default-src 'none'; base-uri 'none'; form-action 'none'";

export function offlinePage(home: string): string {
  const href = home.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="${OFFLINE_CSP}">
<title>Offline · Basic Animation</title>
</head>
<body>
<main>
<h1>You are offline</h1>
<p>This page has not been opened on this device yet, so it is not saved for reading offline.
The lessons you have read are; <a href="${href}">the course home</a> lists them all.</p>
</main>
</body>
</html>
`;
}
