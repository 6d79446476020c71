/**
 * Shared pieces of the end-to-end suites: the `test` fixture that fails a
 * test on any console error, uncaught error, CSP violation or alert(); the
 * test hook (window.__lesson) driven from Node; schema checks; a seeded RNG.
 *
 * Per-lesson specs import { test, expect, openLesson, … } from './helpers'.
 */
import { test as base, expect, type BrowserContext, type Page } from '@playwright/test';
import type { Params, Schema } from './schema';

export { expect };
// Schema types, value checks and seeded randomness live in e2e/schema.ts (no
// Playwright there), so Node unit tests reuse them.
export * from './schema';

export interface Snap {
  hash: string;
  width: number;
  height: number;
  nonBackground: number;
}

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

/**
 * Opens a lesson page and waits for it; by default also scrolls every figure
 * into view so all of them have mounted. `reveal: false` keeps only the
 * figures near the first screen (what a reader gets on load): cheaper, for
 * tests that read the state rather than every figure's pixels.
 */
export async function openLesson(page: Page, url: string, { reveal: all = true }: { reveal?: boolean } = {}): Promise<void> {
  // A test with two pages: the one in the background gets a few animation frames a second (measured:
  // 280 ms per frame against 25 ms in front), and every frame-bound wait on it crawls.
  if (page.context().pages().length > 1) await page.bringToFront();
  await page.goto(url);
  await waitForLesson(page);
  if (all) await reveal(page);
}

/** Scrolls figure id (or every figure in turn) into view; resolves once it has mounted and drawn. */
export async function reveal(page: Page, id?: string): Promise<void> {
  // Optional call: a build from before lazy mounting has no reveal, and every figure is mounted there.
  await page.evaluate((figure) => window.__lesson?.reveal?.(figure), id);
}

/**
 * Pixel hashes of every figure (mounting any that a lazy page has not yet),
 * or of the figures named (each snapshot renders its figure once).
 */
export async function hashes(page: Page, ids?: string[]): Promise<Record<string, string>> {
  await revealAll(page, ids);
  return page.evaluate((only) => {
    const out: Record<string, string> = {};
    for (const [id, s] of Object.entries(window.__lesson!.snapshot(only))) out[id] = s.hash;
    return out;
  }, ids);
}

export async function snapshots(page: Page): Promise<Record<string, Snap>> {
  await revealAll(page);
  return page.evaluate(() => window.__lesson!.snapshot() as Record<string, Snap>);
}

/** Mounts every figure (or those named) not mounted yet; when all are, it costs one round trip. */
async function revealAll(page: Page, ids?: string[]): Promise<void> {
  await page.evaluate(async (only) => {
    const l = window.__lesson;
    if (!l?.mounted) return;
    const live = l.mounted();
    const missing = (only ?? l.figures).filter((id) => l.figures.includes(id) && !live.includes(id));
    if (missing.length === l.figures.length && !only) await l.reveal();
    else for (const id of missing) await l.reveal(id);
  }, ids);
}

export async function params(page: Page): Promise<Params> {
  return page.evaluate(() => window.__lesson!.params as Params);
}

export async function schemaOf(page: Page): Promise<Schema> {
  return page.evaluate(() => JSON.parse(JSON.stringify(window.__lesson!.schema)) as Schema);
}

/**
 * Sets every parameter back to its default through the hook and redraws: a
 * test that reuses a page opened without a query starts each check from the
 * state a fresh load would give.
 */
export async function resetToDefaults(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const hook = window.__lesson!;
    for (const [k, spec] of Object.entries(hook.schema)) hook.setParam(k, spec.default);
    await hook.frame();
  });
}

/** Renders every figure now and waits one animation frame. */
export async function frame(page: Page): Promise<void> {
  await page.evaluate(() => window.__lesson!.frame());
}


/**
 * The text of the one readout of `figure` whose label contains `label`, or
 * matches it when a RegExp; fails unless exactly one matches. Trimmed unless
 * `trim` is false (a matrix readout's columns start with spaces).
 */
export async function readout(page: Page, figure: string, label: string | RegExp, trim = true): Promise<string> {
  const item = page.locator(`figure[data-figure="${figure}"] .readout`).filter({ has: page.locator('dt', { hasText: label }) });
  await expect(item, `${figure}: readout "${label}"`).toHaveCount(1);
  const text = (await item.locator('dd').textContent()) ?? '';
  return trim ? text.trim() : text;
}

/** Sets parameters through the test hook, then renders and waits a frame. */
export async function setParams(page: Page, values: Record<string, unknown>): Promise<void> {
  await page.evaluate((v) => {
    for (const [k, x] of Object.entries(v)) window.__lesson!.setParam(k, x);
  }, values);
  await frame(page);
}

/** The number at the start of a readout, read with its true minus sign. */
export const num = (s: string): number => Number.parseFloat(s.replace('−', '-'));
