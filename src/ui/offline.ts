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

/**
 * The site's one Trusted Types policy, named in the CSP's `trusted-types`
 * (src/build/pages.ts): the CSP requires Trusted Types for script sinks, and
 * the site uses two, serviceWorker.register (sw.js) and new Worker (the
 * exercise worker, see {@link exerciseWorkerUrl}).
 */
export const TRUSTED_TYPES_POLICY = 'course-sw';

/** What of Trusted Types this file uses (TypeScript's DOM library has no types for it). */
export interface TrustedTypesLike {
  createPolicy(name: string, rules: { createScriptURL(input: string): string }): { createScriptURL(input: string): unknown };
}

/**
 * The policy's rule: `input` must be exactly sw.js at the site root, on the
 * page's own origin; anything else throws, so the policy cannot be used to
 * load another script.
 */
export function checkedWorkerUrl(input: string, root: URL, origin: string): string {
  const expected = new URL('sw.js', root);
  if (expected.origin === origin && input === expected.href) return input;
  if (exerciseWorkers.has(input) && new URL(input).origin === origin) return input;
  throw new TypeError(`${TRUSTED_TYPES_POLICY}: not one of this course's workers: ${input}`);
}

/** The exercise worker's URL (the bundler's, from the page's own build), once the page has named it. */
const exerciseWorkers = new Set<string>();

/** The policy, made once per page (a second createPolicy of the same name is refused by the CSP). */
function policyFor(tt: TrustedTypesLike, root: URL, origin: string) {
  let policy = policies.get(tt);
  if (!policy) {
    policy = tt.createPolicy(TRUSTED_TYPES_POLICY, { createScriptURL: (input) => checkedWorkerUrl(input, root, origin) });
    policies.set(tt, policy);
  }
  return policy;
}

const policies = new WeakMap<TrustedTypesLike, ReturnType<TrustedTypesLike['createPolicy']>>();

/**
 * sw.js at `root` as serviceWorker.register takes it: a TrustedScriptURL made
 * by the policy where the browser has Trusted Types, else (Firefox, Safari)
 * the same checked string.
 */
export function workerScriptUrl(
  root: URL,
  origin: string,
  tt: TrustedTypesLike | undefined = (globalThis as { trustedTypes?: TrustedTypesLike }).trustedTypes,
): string {
  const url = new URL('sw.js', root).href;
  if (!tt) return checkedWorkerUrl(url, root, origin);
  // register() takes a TrustedScriptURL where it takes a string.
  return policyFor(tt, root, origin).createScriptURL(url) as string;
}

/**
 * The exercise worker's script URL as new Worker takes it: `href` is the
 * bundle's own URL of src/exercises/worker.ts (resolved against the page);
 * the policy accepts it and nothing else besides sw.js.
 */
export function exerciseWorkerUrl(
  href: string,
  root: URL,
  origin: string,
  tt: TrustedTypesLike | undefined = (globalThis as { trustedTypes?: TrustedTypesLike }).trustedTypes,
): string {
  exerciseWorkers.add(href);
  if (!tt) return checkedWorkerUrl(href, root, origin);
  return policyFor(tt, root, origin).createScriptURL(href) as string;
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
  await sw.register(workerScriptUrl(root, location.origin), { scope: root.href });
  if (!first) return;
  // This page loaded before the worker controlled it: ask it to keep the page and what it loaded.
  const reg = await sw.ready;
  const resources = performance.getEntriesByType('resource').map((e) => e.name);
  reg.active?.postMessage({ type: 'keep', page: location.href, resources });
}
