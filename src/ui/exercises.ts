/**
 * Exercises on the lesson page: the student writes the lesson's function in
 * an editor (loaded when they open the exercise), Check my code grades it in
 * a worker against the exercise's properties, a failure shows its smallest
 * counterexample (and, where the lesson can, that case in the figure), and
 * Draw with my code lets the student's function drive the figure.
 *
 * Student code never runs on the page: each check gets a fresh worker
 * (src/exercises/worker.ts), terminated when it overruns. The page keeps the
 * code in localStorage per exercise and counts a pass in the lesson's progress.
 */
import workerHref from '../exercises/worker?worker&url';
import type { CallValue, Reply, Report, Request } from '../exercises/protocol';
import type { Editor } from './editor';
import type { ExerciseView } from './lesson';
import { exerciseWorkerUrl, siteRoot } from './offline';
import { browserStorage, exerciseProgressId, pageRoot, saveAnswer, type StorageLike } from './progress';

/** How long a check or a figure's calls may take before the worker is stopped. */
export const TIME_LIMIT_MS = 2000;

/** What `window.__lesson.grade` resolves to: the report, as the button would show it. */
export interface GradeHookResult {
  passed: boolean;
  checks: number;
  property?: string;
  counterexample?: Report['counterexample'];
  error?: string;
  line?: number;
  properties?: string[];
}

export interface ExerciseHost<P> {
  lesson: string;
  main: HTMLElement;
  views: Readonly<Record<string, ExerciseView<P>>>;
  params(): Readonly<P>;
  setParams(patch: Partial<P>): void;
  reveal(figure: string): Promise<void>;
  /** Gives the figure the student's values (null: draw only the reference). */
  drawStudent(figure: string, values: readonly unknown[] | null, label: string): void;
  /** Called after every parameter change. */
  onChange(listener: () => void): void;
  storage?: StorageLike | null;
}

export interface ExercisesApi {
  /** `figure`: the figure that shows the exercise (Show in the figure, Draw with my code), if any. */
  list: { id: string; signature: string; figure: string | null }[];
  grade(id: string, source: string): Promise<GradeHookResult>;
}

/** A request without its job number (the sandbox numbers them). */
type Outgoing = Request extends infer R ? (R extends Request ? Omit<R, 'job'> : never) : never;

/** A worker with its private port: requests go out and replies come back only over the port. */
class Sandbox {
  readonly ready: Promise<boolean>;
  private readonly worker: Worker;
  private readonly port: MessagePort;
  private readonly waiting = new Map<number, (r: Reply | 'timeout' | Error) => void>();
  private job = 0;
  private broken: Error | null = null;

  constructor(url: string) {
    this.worker = new Worker(url, { type: 'module', name: 'exercise checker' });
    const channel = new MessageChannel();
    this.port = channel.port1;
    this.ready = new Promise<boolean>((resolve, reject) => {
      this.port.onmessage = (e: MessageEvent<Reply>) => {
        const r = e.data;
        if (r.type === 'ready') resolve(r.canBuild);
        else this.waiting.get(r.job)?.(r);
      };
      this.worker.onerror = (e) => {
        e.preventDefault();
        this.broken = new Error(e.message || 'the checker could not start');
        reject(this.broken);
        for (const done of this.waiting.values()) done(this.broken);
      };
    });
    this.ready.catch(() => undefined);
    this.worker.postMessage({ type: 'init', port: channel.port2 }, [channel.port2]);
  }

  /** Sends a request; 'timeout' when no reply comes within `ms` (the worker is then terminated). */
  async request(req: Outgoing, ms = TIME_LIMIT_MS): Promise<Reply | 'timeout' | Error> {
    if (this.broken) return this.broken;
    const job = ++this.job;
    return new Promise((resolve) => {
      const timer = setTimeout(() => {
        this.terminate();
        resolve('timeout');
      }, ms);
      this.waiting.set(job, (r) => {
        clearTimeout(timer);
        this.waiting.delete(job);
        resolve(r);
      });
      this.port.postMessage({ ...req, job } as Request);
    });
  }

  terminate(): void {
    this.worker.terminate();
    this.port.close();
  }
}

const DID_NOT_RETURN = `Your function did not return within ${TIME_LIMIT_MS / 1000} s (an endless loop?). The check was stopped; the page is fine.`;
const CANNOT_BUILD =
  "This site's host does not let the exercise worker build functions from text (its Content-Security-Policy header lacks 'unsafe-eval'), so your code cannot be checked here. The rest of the lesson works.";

/** The page's workers: a warm one for the next check (each check uses a fresh one) and one for the figure's calls. */
class Checker {
  private spare: Sandbox | null = null;
  private drawer: Sandbox | null = null;
  private readonly url: string;

  constructor() {
    const root = siteRoot(document) ?? new URL('./', location.href);
    this.url = exerciseWorkerUrl(new URL(workerHref, document.baseURI).href, root, location.origin);
  }

  /** Starts a worker ahead of the first check (when an exercise comes near, or opens). */
  warm(): void {
    this.spare ??= new Sandbox(this.url);
  }

  async grade(id: string, source: string): Promise<GradeHookResult> {
    const box = this.spare ?? new Sandbox(this.url);
    this.spare = null;
    try {
      let canBuild: boolean;
      try {
        canBuild = await box.ready;
      } catch (e) {
        return { passed: false, checks: 0, error: `The checker could not start (${(e as Error).message}). Are you offline on a page not visited before?` };
      }
      if (!canBuild) return { passed: false, checks: 0, error: CANNOT_BUILD };
      const r = await box.request({ type: 'grade', id, source });
      if (r === 'timeout') return { passed: false, checks: 0, error: DID_NOT_RETURN };
      if (r instanceof Error) return { passed: false, checks: 0, error: `The checker stopped (${r.message}).` };
      if (r.type === 'failed') return { passed: false, checks: 0, error: r.error, line: r.line };
      if (r.type !== 'graded') return { passed: false, checks: 0, error: 'The checker gave no grade.' };
      const { passed, checks, property, counterexample, error, line, properties } = r.report;
      return { passed, checks, property, counterexample, error, line, properties };
    } finally {
      box.terminate();
      this.warm();
    }
  }

  /** The student's function on each argument tuple, for the figure. */
  async call(id: string, source: string, calls: unknown[][]): Promise<{ values: CallValue[] } | { error: string; line?: number }> {
    this.drawer ??= new Sandbox(this.url);
    const box = this.drawer;
    try {
      if (!(await box.ready)) return { error: CANNOT_BUILD };
    } catch (e) {
      this.drawer = null;
      return { error: `The checker could not start (${(e as Error).message}).` };
    }
    const r = await box.request({ type: 'call', id, source, calls });
    if (r === 'timeout' || r instanceof Error) {
      this.drawer = null;
      return { error: r === 'timeout' ? DID_NOT_RETURN : `The checker stopped (${r.message}).` };
    }
    if (r.type === 'called') return { values: r.values };
    if (r.type === 'failed') return { error: r.error, line: r.line };
    return { error: 'The checker gave no values.' };
  }
}

/** A value as the student wrote it: numbers to 6 significant digits, arrays in brackets. */
export function formatValue(v: unknown, depth = 0): string {
  if (typeof v === 'number') {
    if (Number.isNaN(v)) return 'NaN';
    if (!Number.isFinite(v)) return v > 0 ? 'Infinity' : '−Infinity';
    if (Object.is(v, -0)) return '−0';
    if (v === 0) return '0';
    const s = Math.abs(v) >= 1e-4 && Math.abs(v) < 1e7 ? String(Number(v.toPrecision(6))) : v.toPrecision(4);
    return s.replace('-', '−');
  }
  if (Array.isArray(v)) {
    if (depth > 3) return '[…]';
    const shown = v.slice(0, 24).map((x) => formatValue(x, depth + 1));
    return `[${shown.join(', ')}${v.length > 24 ? `, … (${v.length} in all)` : ''}]`;
  }
  if (v === undefined) return 'undefined';
  if (typeof v === 'string') return v;
  try {
    return JSON.stringify(v) ?? String(v);
  } catch {
    return String(v);
  }
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

const codeKey = (root: string, lesson: string, id: string) => `basic-animation:exercise:${root}:${lesson}:${id}`;

function readCode(storage: StorageLike | null, key: string): string | null {
  try {
    return storage?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

function writeCode(storage: StorageLike | null, key: string, text: string | null): void {
  try {
    if (text === null) storage?.removeItem(key);
    else storage?.setItem(key, text);
  } catch {
    // Storage full or blocked: the code stays in the editor for this visit.
  }
}

/** Every `section.exercise` of the page gets its editor button, checker and figure links. */
export function mountExercises<P>(host: ExerciseHost<P>): ExercisesApi {
  const sections = [...host.main.querySelectorAll<HTMLElement>('section.exercise[data-exercise]')];
  const storage = host.storage === undefined ? browserStorage() : host.storage;
  const root = pageRoot();
  const progressIds = [
    ...[...host.main.querySelectorAll<HTMLElement>('section.question[data-question]')].map((q) => q.dataset.question!),
    ...sections.map((s) => exerciseProgressId(s.dataset.exercise!)),
  ];
  let checker: Checker | null = null;
  const getChecker = () => (checker ??= new Checker());

  // Start a worker once an exercise comes near: the first check is then quick, and the worker is
  // in the offline copy of a visited lesson.
  const nearby = new IntersectionObserver(
    (entries) => {
      if (entries.some((e) => e.isIntersecting)) {
        getChecker().warm();
        nearby.disconnect();
      }
    },
    { rootMargin: '100% 0px' },
  );
  for (const s of sections) nearby.observe(s);

  for (const section of sections) mountOne(section);

  function mountOne(section: HTMLElement) {
    const id = section.dataset.exercise!;
    const name = section.dataset.name!;
    const signature = `${name}(${section.dataset.params ?? ''})`;
    const view = host.views[id];
    const key = codeKey(root, host.lesson, id);
    const starter = section.querySelector<HTMLElement>('.exercise-starter code')?.textContent ?? '';
    section.querySelector('.exercise-needs-js')?.remove();

    const app = el('div', { class: 'exercise-app' });
    const open = el('button', { type: 'button', class: 'exercise-open', 'aria-expanded': 'false' });
    const setOpenLabel = () => {
      if (open.getAttribute('aria-expanded') === 'true') open.textContent = 'Hide the editor';
      else open.textContent = readCode(storage, key) !== null ? `Go on with your ${name}` : `Write ${name} yourself`;
    };
    setOpenLabel();
    const work = el('div', { class: 'exercise-work', id: `exercise-${id}-work`, hidden: '' });
    open.setAttribute('aria-controls', work.id);
    const keysHint = el('p', { class: 'exercise-keys', id: `exercise-${id}-keys` }, 'Tab indents. To leave the editor, press Escape, then Tab.');
    const editorHost = el('div', { class: 'exercise-editor' });
    const actions = el('div', { class: 'exercise-actions' });
    const check = el('button', { type: 'button', class: 'exercise-check' }, 'Check my code');
    const draw = view?.calls ? el('button', { type: 'button', class: 'exercise-draw', 'aria-pressed': 'false' }, 'Draw with my code') : null;
    const reset = el('button', { type: 'button', class: 'exercise-reset' }, 'Reset to the starter');
    actions.append(check, ...(draw ? [draw] : []), reset);
    const confirmBox = el('p', { class: 'exercise-confirm', hidden: '' });
    const confirmYes = el('button', { type: 'button' }, 'Yes, replace my code');
    const confirmNo = el('button', { type: 'button' }, 'Keep my code');
    confirmBox.append('Replace your code with the starter? Your code will be lost. ', confirmYes, ' ', confirmNo);
    const result = el('div', { class: 'exercise-result', role: 'status', 'aria-live': 'polite' });
    const drawStatus = el('p', { class: 'exercise-draw-status', role: 'status', 'aria-live': 'polite' });
    work.append(keysHint, editorHost, actions, confirmBox, result, drawStatus);
    app.append(open, work);
    section.querySelector('.exercise-starter')!.after(app);
    const solution = section.querySelector<HTMLDetailsElement>('.exercise-solution');

    let editor: Editor | null = null;
    let loading: Promise<Editor | null> | null = null;
    let saveTimer = 0;
    const source = () => editor?.text() ?? readCode(storage, key) ?? starter;

    const loadEditor = () =>
      (loading ??= import('./editor')
        .then(({ createEditor }) => {
          section.querySelector('.exercise-starter')?.setAttribute('hidden', '');
          editor = createEditor(editorHost, readCode(storage, key) ?? starter, {
            label: `Your ${signature}`,
            describedBy: keysHint.id,
            onChange(text) {
              clearTimeout(saveTimer);
              saveTimer = window.setTimeout(() => writeCode(storage, key, text === starter ? null : text), 300);
              if (drawing) scheduleDraw();
            },
          });
          return editor;
        })
        .catch((e: unknown) => {
          loading = null;
          result.textContent = `The editor could not be loaded (${(e as Error).message ?? e}). Are you offline on a page whose exercise was never opened?`;
          return null;
        }));

    open.addEventListener('click', async () => {
      const opening = work.hidden;
      work.hidden = !opening;
      open.setAttribute('aria-expanded', String(opening));
      setOpenLabel();
      if (!opening) return;
      getChecker().warm();
      result.textContent = editor ? '' : 'Loading the editor…';
      const e = await loadEditor();
      if (e && result.textContent === 'Loading the editor…') result.textContent = '';
      e?.focus();
    });

    reset.addEventListener('click', () => {
      confirmBox.hidden = false;
      confirmNo.focus();
    });
    confirmNo.addEventListener('click', () => {
      confirmBox.hidden = true;
      reset.focus();
    });
    confirmYes.addEventListener('click', () => {
      confirmBox.hidden = true;
      editor?.setText(starter);
      clearTimeout(saveTimer);
      writeCode(storage, key, null);
      result.textContent = 'Your code was replaced by the starter.';
      editor?.focus();
    });

    let checking = false;
    check.addEventListener('click', async () => {
      if (checking) return;
      checking = true;
      check.disabled = true;
      result.replaceChildren(el('p', {}, 'Checking…'));
      clearTimeout(saveTimer);
      const text = source();
      writeCode(storage, key, text === starter ? null : text);
      setOpenLabel();
      try {
        const r = await getChecker().grade(id, text);
        showReport(r);
        if (r.passed) {
          saveAnswer(storage, root, host.lesson, progressIds, exerciseProgressId(id), { right: true, value: 'passed' });
          host.main.dispatchEvent(new CustomEvent('progresschange'));
        }
      } finally {
        checking = false;
        check.disabled = false;
      }
    });

    function showReport(r: GradeHookResult) {
      section.dataset.state = r.passed ? 'passed' : 'failed';
      const out: Node[] = [];
      if (r.passed) {
        out.push(el('p', { class: 'exercise-passed' }, `All ${r.checks} checks passed. Your ${name} ${r.properties && r.properties.length ? 'has every property checked:' : 'passed.'}`));
        if (r.properties?.length) {
          const ul = el('ul');
          for (const p of r.properties) ul.append(el('li', {}, p));
          out.push(ul);
        }
      } else if (!r.counterexample) {
        out.push(el('p', { class: 'exercise-failed' }, r.error ?? 'Not passed.'));
        if (r.line) out.push(lineButton(r.line));
      } else {
        const c = r.counterexample;
        out.push(el('p', { class: 'exercise-failed' }, `Not yet: ${c.message}.`));
        out.push(el('p', {}, `The property that failed: ${r.property}.`));
        const dl = el('dl', { class: 'exercise-case' });
        const params = (section.dataset.params ?? '').split(',').map((s) => s.trim());
        c.input.forEach((v, i) => dl.append(el('dt', {}, params[i] ?? `argument ${i + 1}`), el('dd', {}, formatValue(v))));
        dl.append(el('dt', {}, 'expected'), el('dd', {}, formatValue(c.expected)));
        dl.append(el('dt', {}, `your ${name}`), el('dd', {}, r.error ? `threw ${r.error}` : formatValue(c.actual)));
        out.push(el('p', {}, 'The smallest case found:'), dl);
        if (r.line) out.push(lineButton(r.line));
        const buttons = el('p', { class: 'exercise-more' });
        if (view?.show) {
          const show = el('button', { type: 'button', class: 'exercise-show' }, 'Show in the figure');
          show.addEventListener('click', () => void showInFigure(c.input));
          buttons.append(show, ' ');
        }
        if (solution) {
          const sol = el('button', { type: 'button', class: 'exercise-solution-open' }, 'Show a solution');
          sol.addEventListener('click', () => {
            solution.hidden = false;
            solution.open = true;
            solution.querySelector('summary')?.focus();
          });
          buttons.append(sol);
        }
        if (buttons.childNodes.length) out.push(buttons);
      }
      result.replaceChildren(...out);
    }

    function lineButton(line: number) {
      const b = el('button', { type: 'button', class: 'exercise-line' }, `Go to line ${line}`);
      b.addEventListener('click', async () => {
        const e = editor ?? (await openEditor());
        e?.goToLine(line);
        e?.focus();
      });
      return b;
    }

    async function openEditor() {
      if (work.hidden) open.click();
      return loadEditor();
    }

    async function showInFigure(input: unknown[]) {
      if (!view?.show) return;
      const patch = view.show(input, host.params());
      if (typeof patch === 'string') {
        // The figure cannot hold this case: say why, and where it can draw the student's function on
        // its own case, do that (nothing the reader set changes).
        drawNote = patch;
        drawStatus.textContent = patch;
        if (view.calls) await setDrawing(true);
        return;
      }
      drawNote = '';
      host.setParams(patch);
      await host.reveal(view.figure);
      if (view.calls) await setDrawing(true);
      else drawStatus.textContent = 'The figure shows this case; the values above are yours and the reference’s.';
    }

    // Draw with my code: the figure asks the student's function for its values on every change.
    /** Why the figure could not show the last counterexample, said before what it draws instead. */
    let drawNote = '';
    let drawing = false;
    let drawPending = false;
    let drawBusy = false;
    async function setDrawing(on: boolean) {
      if (!draw || !view) return;
      drawing = on;
      draw.setAttribute('aria-pressed', String(on));
      if (!on) {
        host.drawStudent(view.figure, null, name);
        drawStatus.textContent = 'The figure draws the reference again.';
        return;
      }
      await host.reveal(view.figure);
      scheduleDraw();
    }
    function scheduleDraw() {
      drawPending = true;
      if (!drawBusy) void drawNow();
    }
    async function drawNow() {
      if (!view?.calls) return;
      drawBusy = true;
      while (drawPending && drawing) {
        drawPending = false;
        const calls = view.calls(host.params());
        const r = await getChecker().call(id, source(), calls);
        if (!drawing) break;
        if ('error' in r) {
          drawStatus.textContent = `Your code cannot draw: ${r.error}${r.line ? ` (line ${r.line})` : ''}.`;
          host.drawStudent(view.figure, null, name);
          if (r.error === DID_NOT_RETURN) void setDrawing(false);
          continue;
        }
        const failed = r.values.find((v): v is { error: string; line?: number } => 'error' in v);
        host.drawStudent(view.figure, r.values.map((v) => ('value' in v ? v.value : undefined)), name);
        const said = failed
          ? `The figure draws your ${name} where it returned a value; it threw ${failed.error}${failed.line ? ` (line ${failed.line})` : ''} for some inputs.`
          : `The figure draws your ${name}, with the reference faint beside it.`;
        drawStatus.textContent = drawNote ? `${drawNote} ${said.replace('The figure draws', 'It draws')}` : said;
      }
      drawBusy = false;
    }
    draw?.addEventListener('click', () => {
      drawNote = '';
      void setDrawing(!drawing);
    });
    host.onChange(() => {
      if (drawing) scheduleDraw();
    });
  }

  return {
    list: sections.map((s) => ({ id: s.dataset.exercise!, signature: `${s.dataset.name}(${s.dataset.params ?? ''})`, figure: host.views[s.dataset.exercise!]?.figure ?? null })),
    grade: (id, source) => {
      if (!sections.some((s) => s.dataset.exercise === id)) return Promise.resolve({ passed: false, checks: 0, error: `This lesson has no exercise "${id}".` });
      return getChecker().grade(id, source);
    },
  };
}
