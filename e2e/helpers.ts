/**
 * Shared pieces of the end-to-end suites: the `test` fixture that fails a
 * test on any console error, uncaught error, CSP violation or alert(); the
 * test hook (window.__lesson) driven from Node; schema checks; a seeded RNG.
 *
 * Per-lesson specs import { test, expect, openLesson, … } from './helpers'.
 */
import { test as base, expect, type BrowserContext, type Page } from '@playwright/test';

export { expect };

// ---------------------------------------------------------------------------
// Schema types, as the page's window.__lesson.schema serializes them.

export type ParamSpec =
  | { type: 'range'; label: string; min: number; max: number; step: number; default: number; unit?: string }
  | { type: 'select'; label: string; options: Record<string, string>; default: string }
  | { type: 'checkbox'; label: string; default: boolean }
  | {
      type: 'points';
      label: string;
      axes: string[];
      min: number[];
      max: number[];
      step: number;
      minCount: number;
      maxCount: number;
      default: number[][];
      sortedAxis?: number;
    };
export type Schema = Record<string, ParamSpec>;
export type Params = Record<string, unknown>;

export interface Snap {
  hash: string;
  width: number;
  height: number;
  nonBackground: number;
}

/** Tolerance for comparing parameter values read back from the page. */
export const EPS_PARAM = 1e-9;

// ---------------------------------------------------------------------------
// The guard: everything a page must never do, collected from every page and
// frame of the test's context.

export interface Problem {
  kind: 'console.error' | 'pageerror' | 'csp' | 'alert';
  text: string;
  url: string;
}

export class Guard {
  readonly problems: Problem[] = [];
  /** Every console message of every type, for checks on warnings. */
  readonly messages: { type: string; text: string; url: string }[] = [];
  /** Set by a test that checks problems itself (or expects some). */
  disabled = false;

  async attach(context: BrowserContext): Promise<void> {
    context.on('console', (msg) => {
      const url = msg.location()?.url || msg.page()?.url() || '';
      this.messages.push({ type: msg.type(), text: msg.text(), url });
      if (msg.type() === 'error') this.problems.push({ kind: 'console.error', text: msg.text(), url });
    });
    context.on('weberror', (e) => {
      const err = e.error();
      this.problems.push({ kind: 'pageerror', text: err.stack || err.message, url: e.page()?.url() ?? '' });
    });
    await context.exposeBinding('__e2eReport', ({ frame }, kind: string, text: string) => {
      this.problems.push({ kind: kind === 'csp' ? 'csp' : 'alert', text: String(text), url: frame.url() });
    });
    await context.addInitScript(() => {
      const w = window as unknown as { __e2eReport?: (k: string, t: string) => void } & Record<string, unknown>;
      const report = (kind: string, text: string) => {
        try {
          void w.__e2eReport?.(kind, text);
        } catch {
          /* the binding is gone while the page unloads */
        }
      };
      window.addEventListener(
        'securitypolicyviolation',
        (e) => report('csp', `${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`),
        true,
      );
      for (const name of ['alert', 'confirm', 'prompt'] as const) {
        w[name] = (m?: unknown) => {
          report('alert', `${name}(${String(m)})`);
          return null;
        };
      }
    });
  }

  /** A position in the problem list, to ask what happened after it. */
  mark(): number {
    return this.problems.length;
  }

  since(mark: number): Problem[] {
    return this.problems.slice(mark);
  }

  format(list: Problem[] = this.problems): string {
    return list.map((p) => `  [${p.kind}] ${p.text}\n      at ${p.url}`).join('\n');
  }

  expectClean(what = 'the page'): void {
    expect(this.problems, `${what}: console errors, uncaught errors, CSP violations or alerts:\n${this.format()}`).toEqual([]);
  }
}

/** `test` with an automatic guard: a test fails on any problem its pages had. */
export const test = base.extend<{ guard: Guard }>({
  guard: [
    async ({ context }, use) => {
      const guard = new Guard();
      await guard.attach(context);
      await use(guard);
      if (!guard.disabled) guard.expectClean('after the test');
    },
    { auto: true },
  ],
});

// ---------------------------------------------------------------------------
// The test hook.

// window.__lesson is typed by the platform (src/ui/page.ts, LessonHook); importing
// the type keeps this suite in step when the hook changes.
export type { LessonHook } from '../src/ui/page';

/** Set by scripts/e2e.mjs on a busy machine (see playwright.config.ts). */
export const TIMEOUT_SCALE = Number(process.env.E2E_TIMEOUT_SCALE) > 0 ? Number(process.env.E2E_TIMEOUT_SCALE) : 1;

/** Waits until the page's hook exists and its first frame is drawn. */
export async function waitForLesson(page: Page, timeoutMs = 20_000 * TIMEOUT_SCALE): Promise<void> {
  await page.evaluate(async (timeout) => {
    const t0 = performance.now();
    while (!window.__lesson) {
      if (performance.now() - t0 > timeout) throw new Error('window.__lesson never appeared (the lesson module did not run)');
      await new Promise((r) => setTimeout(r, 10));
    }
    await window.__lesson.ready;
  }, timeoutMs);
}

/** Opens a lesson URL (relative to the base URL) and waits for the hook. */
export async function openLesson(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await waitForLesson(page);
}

export async function hashes(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => {
    const out: Record<string, string> = {};
    for (const [id, s] of Object.entries(window.__lesson!.snapshot())) out[id] = s.hash;
    return out;
  });
}

export async function snapshots(page: Page): Promise<Record<string, Snap>> {
  return page.evaluate(() => window.__lesson!.snapshot() as Record<string, Snap>);
}

export async function params(page: Page): Promise<Params> {
  return page.evaluate(() => window.__lesson!.params as Params);
}

export async function schemaOf(page: Page): Promise<Schema> {
  return page.evaluate(() => JSON.parse(JSON.stringify(window.__lesson!.schema)) as Schema);
}

/** Renders every figure now and waits one animation frame. */
export async function frame(page: Page): Promise<void> {
  await page.evaluate(() => window.__lesson!.frame());
}

// ---------------------------------------------------------------------------
// Values and the schema.

export function decimals(step: number): number {
  let d = 0;
  while (d < 10 && Math.abs(Math.round(step * 10 ** d) - step * 10 ** d) > 1e-9) d++;
  return d;
}

export function onStep(x: number, min: number, step: number): boolean {
  const k = (x - min) / step;
  return Math.abs(k - Math.round(k)) < 1e-6;
}

/** Why a value is not valid for its spec, or null when it is. */
export function invalidReason(spec: ParamSpec, v: unknown): string | null {
  switch (spec.type) {
    case 'range':
      if (typeof v !== 'number' || !Number.isFinite(v)) return `not a finite number: ${JSON.stringify(v)}`;
      if (v < spec.min - EPS_PARAM || v > spec.max + EPS_PARAM) return `${v} outside [${spec.min}, ${spec.max}]`;
      if (!onStep(v, spec.min, spec.step)) return `${v} not on the step ${spec.step}`;
      return null;
    case 'select':
      return typeof v === 'string' && Object.prototype.hasOwnProperty.call(spec.options, v) ? null : `not an option: ${JSON.stringify(v)}`;
    case 'checkbox':
      return typeof v === 'boolean' ? null : `not a boolean: ${JSON.stringify(v)}`;
    case 'points': {
      if (!Array.isArray(v)) return `not a list: ${JSON.stringify(v)}`;
      if (v.length < spec.minCount || v.length > spec.maxCount) return `${v.length} points, not ${spec.minCount}–${spec.maxCount}`;
      for (let i = 0; i < v.length; i++) {
        const p = v[i] as unknown;
        if (!Array.isArray(p) || p.length !== spec.axes.length) return `point ${i} is not ${spec.axes.length} numbers`;
        for (let d = 0; d < p.length; d++) {
          const c = p[d] as unknown;
          if (typeof c !== 'number' || !Number.isFinite(c)) return `point ${i} axis ${d} not finite: ${JSON.stringify(c)}`;
          if (c < spec.min[d] - EPS_PARAM || c > spec.max[d] + EPS_PARAM) return `point ${i} axis ${d} = ${c} outside [${spec.min[d]}, ${spec.max[d]}]`;
        }
        if (spec.sortedAxis !== undefined && i > 0 && (p[spec.sortedAxis] as number) < ((v[i - 1] as number[])[spec.sortedAxis] as number)) {
          return `point ${i} out of order on axis ${spec.sortedAxis}`;
        }
      }
      return null;
    }
  }
}

export function invalidParams(schema: Schema, values: Params): string[] {
  const out: string[] = [];
  for (const [k, spec] of Object.entries(schema)) {
    const why = invalidReason(spec, values[k]);
    if (why) out.push(`${k}: ${why}`);
  }
  for (const k of Object.keys(values)) if (!(k in schema)) out.push(`${k}: not in the schema`);
  return out;
}

export function sameValue(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) <= EPS_PARAM * Math.max(1, Math.abs(a));
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => sameValue(x, b[i]));
  return a === b;
}

// ---------------------------------------------------------------------------
// Seeded randomness (mulberry32): the seed is in the test name, so a failure reproduces.

export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A stable 32-bit seed from a string (FNV-1a), e.g. per lesson. */
export function seedOf(s: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 16777619);
  return h >>> 0;
}

export function pick<T>(r: () => number, list: readonly T[]): T {
  return list[Math.floor(r() * list.length)];
}
