/**
 * The lesson page: reads the state from the URL, mounts each figure's stage,
 * scene, controls and plots into the placeholders the build wrote, keeps the
 * URL in step, and exposes the test hook window.__lesson.
 */
import { autoplayTooSlow, Clock, clock as pageClock, flushRenders, onFrameCost } from '../render/loop';
import { SharedGL, Stage, stageStats, WebGL2Unavailable, type Scene, type Snapshot, type StageInfo, type StageInput } from '../render/stage';
import { createCompute, type LiveCompute } from './compute';
import { createControl, el, setControlInactive, type Control } from './controls';
import { embedFrameHeight, embedSnippet, embedValues, isEmbed, postHeightToParent } from './embed';
import type { ClockDef, FigureDef, LessonDef, Readout } from './lesson';
import { createPlot, type LivePlot } from './plots';
import { editAnnouncement, inputDescription, touchHint } from './a11y';
import { coerce, defaults, parseQuery, toQuery, type ParamValues, type Schema, unknownFigureNotice } from './params';
import { enhanceQuestions } from './questions';
import type { ExercisesApi, GradeHookResult } from './exercises';

/** The URL is rewritten at most this often (also while a figure plays). */
const URL_INTERVAL_MS = 250;
/** A figure mounts (canvas, scene, shaders) when it comes this close to the viewport. */
const MOUNT_MARGIN = '75% 0px';
/**
 * Live stages the page keeps at most (they share one WebGL context, but each
 * scene holds GPU memory): past it, figures far from the viewport unmount and
 * mount again when they return.
 */
const MAX_LIVE_STAGES = 8;

/** A clock and the range parameter it advances. */
interface ClockBinding {
  clock: Clock;
  param: string;
  duration: number;
  loop: boolean;
}

interface MountedFigure<P> {
  id: string;
  def: FigureDef<P>;
  root: HTMLElement;
  stageHost: HTMLElement;
  stage: Stage | null;
  scene: Scene<P> | null;
  plots: LivePlot<P>[];
  readouts: HTMLElement | null;
  /** The figure's computation on demand (button, status, table), if it has one. */
  compute: LiveCompute<P> | null;
  status: HTMLElement;
  /** Screen-reader only: what a keyboard edit on the canvas did (the one live region that speaks on edits). */
  announcer: HTMLElement;
  /** Shown on touch screens: which gesture does what on this canvas. */
  hint: HTMLElement;
  /** The canvas's accessible description (its title, what it shows, what it takes). */
  describer: HTMLElement;
  /** The clock its transport drives, if it shows one. */
  binding: ClockBinding | null;
  /** Parameter keys the figure read since its last update: a change of any other key skips it. */
  used: Set<string>;
  /** The parameters as the figure sees them: reads are recorded in `used`. */
  view: P;
  /** Near the viewport (mount), and on screen (render). */
  near: boolean;
  onScreen: boolean;
  /** Resolves when the figure has its scene (assets loaded, shaders compiled) and has drawn. */
  mounting: Promise<void> | null;
  /** Bumped on every unmount, so a slow async mount that finishes late is dropped. */
  generation: number;
  /** Draw with my code: the student's values the scene draws (kept across a remount). */
  student: { values: readonly unknown[]; label: string } | null;
}

export interface LessonHook {
  id: string;
  readonly params: Record<string, unknown>;
  schema: Schema;
  figures: string[];
  setParam(name: string, value: unknown): unknown;
  /** Resolves when every figure near the viewport has mounted, loaded its assets and drawn. */
  ready: Promise<void>;
  /** Scrolls figure `id` (or every figure in turn) into view; resolves once each has mounted and drawn. */
  reveal(id?: string): Promise<void>;
  /** Which figures have a live stage now. */
  mounted(): string[];
  /** Mounted figures that read `name` in their last update (the only ones a change of it can redraw). */
  readers(name: string): string[];
  frame(): Promise<void>;
  /** Renders and hashes the figures (all mounted ones, or those named). */
  snapshot(ids?: string[]): Record<string, Snapshot>;
  /** `contexts`: the WebGL contexts the figures hold (all of them share one). */
  info(): { figures: Record<string, StageInfo>; stats: typeof stageStats; playing: boolean; webgl2: boolean; contexts: number };
  remount(): Promise<void>;
  /** Loses (true) or restores (false) the figures' WebGL context, as a GPU reset would. */
  loseContext(lose: boolean): void;
  /** The page's exercises, in page order, each with the figure that shows it (if any). */
  exercises: { id: string; signature: string; figure: string | null }[];
  /** Grades a source text for exercise `id` exactly as Check my code would (the editor keeps what it holds). */
  grade(id: string, source: string): Promise<GradeHookResult>;
  /**
   * What each figure's definition promises, for tests that must find it on the page (a missing
   * transport or compute box fails instead of skipping): the clock its transport drives, a
   * computation, its plots and readouts; once mounted, the input its canvas takes.
   */
  declared(): Record<string, FigureDeclared>;
}

export interface FigureDeclared {
  controls: string[];
  /** The clock parameter its transport bar drives, or null when it shows none. */
  clock: string | null;
  compute: boolean;
  plots: number;
  readouts: boolean;
  /** null until the figure mounts. */
  input: StageInput | null;
}

declare global {
  interface Window {
    __lesson?: LessonHook;
  }
}

/**
 * Display math wider than the column scrolls; a scroll region must be reachable by keyboard,
 * and data-more names the side that has more (site.css fades that edge: a phone shows no scrollbar).
 */
function makeWideMathFocusable(root: ParentNode): void {
  const showMore = (d: HTMLElement) => {
    const left = d.scrollLeft > 1, right = d.scrollLeft + d.clientWidth < d.scrollWidth - 1;
    const more = left && right ? 'both' : left ? 'left' : right ? 'right' : '';
    if ((d.dataset.more ?? '') !== more) d.dataset.more = more;
  };
  const onScroll = (e: Event) => showMore(e.currentTarget as HTMLElement);
  const update = () => {
    for (const d of root.querySelectorAll<HTMLElement>('.math-display')) {
      if (d.scrollWidth > d.clientWidth + 1) {
        d.tabIndex = 0;
        d.setAttribute('role', 'group');
        d.setAttribute('aria-label', 'Equation (scrolls sideways)');
        d.addEventListener('scroll', onScroll, { passive: true });
        showMore(d);
      } else if (d.hasAttribute('tabindex')) {
        d.removeAttribute('tabindex');
        d.removeAttribute('role');
        d.removeAttribute('aria-label');
        d.removeEventListener('scroll', onScroll);
        delete d.dataset.more;
      }
    }
  };
  update();
  window.addEventListener('resize', update);
}

/** A keyboard edit is announced this long after the last key, so a held arrow key does not chatter. */
const ANNOUNCE_DELAY_MS = 400;
/** An edit within this long of a key press on the canvas counts as made with the keyboard. */
const KEY_EDIT_WINDOW_MS = 1000;

const nextFrame = () => new Promise<void>((r) => requestAnimationFrame(() => r()));

export function mountLessonPage<S extends Schema>(lesson: LessonDef<S>): void {
  // The transport notes of each clock, and the watch on playback that started by itself (see below).
  const slowNotes = new Map<ClockBinding, HTMLElement[]>();
  let stopAutoplayGuard: (() => void) | null = null;
  const endAutoplayGuard = () => {
    stopAutoplayGuard?.();
    stopAutoplayGuard = null;
  };
  type P = ParamValues<S>;
  const main = document.querySelector<HTMLElement>('main.lesson');
  if (!main) throw new Error('mountLessonPage: the page has no <main class="lesson">');
  const schema = lesson.params;
  const embed = isEmbed(location.search);
  const query = new URLSearchParams(location.search);
  const { values: initial, notices } = parseQuery(schema, location.search);
  const values = initial as P;
  const noticeBox = main.querySelector<HTMLElement>('[data-notices]')!;
  let webgl2 = true;

  const notify = (message: string) => {
    const item = el('p', { class: 'notice' });
    item.append(el('span', {}, message));
    const close = el('button', { type: 'button', class: 'notice-close', 'aria-label': 'Dismiss this notice' }, '×');
    close.addEventListener('click', () => item.remove());
    item.append(close);
    noticeBox.append(item);
    while (noticeBox.childElementCount > 6) noticeBox.firstElementChild?.remove();
  };

  // Which figures this page shows: all of them, or in embed mode the one asked for.
  const placeholders = [...main.querySelectorAll<HTMLElement>('figure[data-figure]')];
  for (const p of placeholders) {
    if (!lesson.figures[p.dataset.figure!]) console.error(`Lesson ${lesson.id}: lesson.md has figure "${p.dataset.figure}" but lesson.ts does not define it.`);
  }
  for (const id of Object.keys(lesson.figures)) {
    if (!placeholders.some((p) => p.dataset.figure === id)) console.error(`Lesson ${lesson.id}: figure "${id}" has no "::: figure ${id}" in lesson.md.`);
  }
  let shown = placeholders.filter((p) => lesson.figures[p.dataset.figure!]);
  if (embed) {
    const wanted = query.get('figure');
    const match = shown.find((p) => p.dataset.figure === wanted);
    if (wanted !== null && !match) notify(unknownFigureNotice(wanted));
    shown = [match ?? shown[0]].filter(Boolean);
    document.documentElement.classList.add('embed');
    for (const p of placeholders) if (!shown.includes(p)) p.remove();
    // Only the figure stays: move it and the notices out of the article.
    const article = main.querySelector('article');
    main.replaceChildren(noticeBox, ...shown);
    article?.remove();
  }

  const bindClock = (c: Clock, def: ClockDef<string>): ClockBinding => {
    const spec = schema[def.param];
    if (spec?.type !== 'range') throw new Error(`Lesson ${lesson.id}: clock parameter "${def.param}" must be a range.`);
    return { clock: c, param: def.param, duration: def.duration, loop: def.loop ?? true };
  };
  const lessonBinding = lesson.clock ? bindClock(pageClock, lesson.clock) : null;

  // Controls: a parameter listed by several figures gets one control in each, kept in step.
  const controls = new Map<string, Control[]>();
  const figures: MountedFigure<P>[] = [];
  for (const root of shown) {
    const id = root.dataset.figure!;
    const def = lesson.figures[id];
    const stageHost = root.querySelector<HTMLElement>('[data-stage]')!;
    const side = root.querySelector<HTMLElement>('[data-side]')!;
    const status = el('p', { class: 'figure-status', role: 'status', 'aria-live': 'polite' });
    stageHost.after(status);
    const hint = el('p', { class: 'figure-touch-hint', hidden: '' });
    status.after(hint);
    const announcer = el('p', { class: 'sr-only', role: 'status', 'aria-live': 'polite', 'data-announce': '' });
    const describer = el('p', { class: 'sr-only', id: `figure-about-${id}`, hidden: '' });
    hint.after(announcer, describer);
    const panel = el('div', { class: 'controls', role: 'group', 'aria-label': `Controls: ${def.title}` });
    const binding = def.clock ? bindClock(new Clock(), def.clock) : lessonBinding && def.controls.includes(lessonBinding.param) ? lessonBinding : null;
    if (binding) panel.append(transport(binding, id));
    for (const name of def.controls) {
      const spec = schema[name];
      if (!spec) {
        console.error(`Lesson ${lesson.id}: figure "${id}" lists unknown parameter "${name}".`);
        continue;
      }
      const c = createControl(name, spec, values[name], (v) => setParam(name, v, 'control'));
      controls.set(name, [...(controls.get(name) ?? []), c]);
      panel.append(c.element);
    }
    panel.append(toolbar(def, id));
    side.append(panel);
    // Under the controls, outside .controls: print hides the controls but shows a computed table.
    const compute = def.compute ? createCompute(def.compute, schema, id, values, { start: pauseClocksForCompute }) : null;
    if (compute) side.append(compute.element);
    let readouts: HTMLElement | null = null;
    if (def.readouts) {
      // Not a live region: it would chatter while the clock plays; keyboard edits are announced instead.
      readouts = el('dl', { class: 'readouts' });
      side.prepend(readouts);
    }
    const used = new Set<string>();
    const view = new Proxy(values, {
      get(target, key) {
        if (typeof key === 'string') used.add(key);
        return (target as Record<string | symbol, unknown>)[key];
      },
    }) as P;
    if (embed) {
      // The fitted embed layout: caption and code listings scroll with the controls, beside the picture.
      const caption = root.querySelector(':scope > figcaption');
      if (caption) side.append(caption);
      for (const src of root.querySelectorAll(':scope > .source-view')) side.append(src);
    }
    figures.push({ id, def, root, stageHost, stage: null, scene: null, plots: [], readouts, compute, status, announcer, hint, describer, binding, used, view, near: false, onScreen: false, mounting: null, generation: 0, student: null });
  }

  function transport(binding: ClockBinding, figureId: string): HTMLElement {
    const { clock, param } = binding;
    const bar = el('div', { class: 'transport', role: 'group', 'aria-label': 'Playback', 'data-clock': param });
    const play = el('button', { type: 'button', class: 'transport-play', 'aria-pressed': 'false' }, 'Play');
    const step = el('button', { type: 'button' }, 'Step');
    const rewind = el('button', { type: 'button' }, 'Rewind');
    // One speed slider per figure: ids stay unique on the page.
    const speedId = `speed-${figureId}`;
    const speedWrap = el('div', { class: 'control control-range transport-speed' });
    const speed = el('input', { type: 'range', id: speedId, min: '0.1', max: '3', step: '0.1', value: String(clock.timeScale) });
    const speedOut = el('output', { for: speedId, 'aria-hidden': 'true' });
    const sync = () => {
      play.textContent = clock.playing ? 'Pause' : 'Play';
      play.setAttribute('aria-pressed', String(clock.playing));
      speed.value = String(clock.timeScale);
      speedOut.textContent = `${clock.timeScale.toFixed(1)}×`;
      speed.setAttribute('aria-valuetext', `${clock.timeScale.toFixed(1)} times`);
    };
    clock.changed.add(sync);
    sync();
    // Shown when playback that started by itself stopped because its frames were slow here.
    const note = el('p', { class: 'transport-note', role: 'status' });
    note.hidden = true;
    slowNotes.set(binding, [...(slowNotes.get(binding) ?? []), note]);
    play.addEventListener('click', () => {
      endAutoplayGuard();
      note.hidden = true;
      if (clock.playing) clock.pause();
      else clock.play();
    });
    step.addEventListener('click', () => {
      endAutoplayGuard();
      clock.pause();
      clock.step();
    });
    rewind.addEventListener('click', () => {
      const spec = schema[param];
      if (spec.type === 'range') setParam(param, spec.min, 'control');
    });
    speed.addEventListener('input', () => clock.setTimeScale(Number(speed.value)));
    speedWrap.append(el('label', { for: speedId }, 'Speed'), speed, speedOut);
    bar.append(play, step, rewind, speedWrap, note);
    return bar;
  }

  /**
   * A computation measures one moment: the playing clocks pause while it runs;
   * those whose parameter it did not read play on afterwards.
   */
  function pauseClocksForCompute(): (used: ReadonlySet<string>) => void {
    const paused = [...bindings].filter((b) => b.clock.playing);
    for (const b of paused) b.clock.pause();
    return (used) => {
      for (const b of paused) if (!used.has(b.param)) b.clock.play();
    };
  }

  function toolbar(def: FigureDef<P>, id: string): HTMLElement {
    const bar = el('div', { class: 'figure-toolbar' });
    const reset = el('button', { type: 'button' }, 'Reset');
    reset.addEventListener('click', () => {
      const d = defaults(schema) as Record<string, unknown>;
      for (const k of Object.keys(schema)) setParam(k, d[k], 'reset');
      for (const f of figures) f.stage?.resetView();
    });
    bar.append(reset);
    const copyStatus = el('span', { class: 'copy-status', role: 'status', 'aria-live': 'polite' });
    const link = el('button', { type: 'button' }, 'Copy link');
    link.addEventListener('click', () => copyText(currentUrl(false, id), copyStatus, 'Link copied.'));
    bar.append(link);
    if (embed) {
      const open = el('a', { href: currentUrl(false, id), target: '_blank', rel: 'noopener' }, 'Open the lesson');
      open.addEventListener('focus', () => open.setAttribute('href', currentUrl(false, id)));
      open.addEventListener('mouseenter', () => open.setAttribute('href', currentUrl(false, id)));
      bar.append(open);
    } else {
      const embedButton = el('button', { type: 'button', 'aria-expanded': 'false' }, 'Embed');
      const box = el('div', { class: 'embed-box', hidden: '' });
      const areaId = `embed-code-${id}`;
      const area = el('textarea', { id: areaId, readonly: '', rows: '4', spellcheck: 'false' });
      const copy = el('button', { type: 'button' }, 'Copy the code');
      box.append(el('label', { for: areaId }, `Paste this into a course page to embed “${def.title}”:`), area, copy);
      embedButton.addEventListener('click', () => {
        const open = box.hidden;
        box.hidden = !open;
        embedButton.setAttribute('aria-expanded', String(open));
        const fig = figures.find((f) => f.id === id);
        // Sized for the fitted embed layout at this figure's width (about the column an LMS page gives it).
        area.value = embedSnippet(def.title, currentUrl(true, id), embedFrameHeight(fig?.root.getBoundingClientRect().width ?? 800));
        if (open) area.select();
      });
      copy.addEventListener('click', () => copyText(area.value, copyStatus, 'Embed code copied.'));
      bar.append(embedButton, box);
    }
    bar.append(copyStatus);
    return bar;
  }

  function currentUrl(asEmbed: boolean, figure: string): string {
    const extra: Record<string, string> = asEmbed ? { embed: '1', figure } : {};
    // An embed of a playing figure starts playing: its clock's time is left out.
    const playing = asEmbed ? [...bindings].filter((b) => b.clock.playing).map((b) => b.param) : [];
    const q = toQuery(schema, embedValues(values, defaults(schema), playing) as P, extra);
    const url = new URL(location.href);
    url.search = q;
    url.hash = asEmbed ? '' : `figure-${figure}`;
    return url.toString();
  }

  async function copyText(text: string, status: HTMLElement, done: string) {
    try {
      await navigator.clipboard.writeText(text);
      status.textContent = done;
    } catch {
      // No clipboard permission (an iframe, plain http): show the text to copy by hand.
      status.textContent = `Copy this: ${text}`;
    }
  }

  // URL state, debounced so dragging a slider does not flood the history API.
  let urlTimer = 0;
  const writeUrl = () => {
    const extra: Record<string, string> = {};
    for (const k of ['embed', 'figure']) {
      const v = query.get(k);
      if (v !== null) extra[k] = v;
    }
    const q = toQuery(schema, values, extra);
    const url = `${location.pathname}${q ? `?${q}` : ''}${location.hash}`;
    if (url !== `${location.pathname}${location.search}${location.hash}`) history.replaceState(history.state, '', url);
  };
  // Throttled, not debounced: a clock ticking every frame must not keep postponing an edit. The
  // first edit after a quiet spell is written at once (a click shows in the address bar at once);
  // a stream of edits (a drag, a playing clock) is written at most every URL_INTERVAL_MS.
  let lastUrlWrite = -Infinity;
  const flushUrl = () => {
    urlTimer = 0;
    lastUrlWrite = performance.now();
    writeUrl();
  };
  // A reader's edit is throttled against the reader's own last edit, not against a playing clock's
  // writes: it goes out at once, before the figures redraw (a heavy redraw would hold a timer back).
  let lastEditWrite = -Infinity;
  const scheduleUrl = (edit = false) => {
    const now = performance.now();
    if (edit && now - lastEditWrite >= URL_INTERVAL_MS) {
      lastEditWrite = now;
      if (urlTimer) window.clearTimeout(urlTimer);
      flushUrl();
      return;
    }
    if (urlTimer) return;
    const wait = URL_INTERVAL_MS - (now - lastUrlWrite);
    if (wait <= 0) flushUrl();
    else urlTimer = window.setTimeout(flushUrl, wait);
  };

  /** The one way any value changes: validated, shown, rendered, written to the URL. */
  function setParam(name: string, raw: unknown, source: 'control' | 'hook' | 'scene' | 'reset' | 'clock'): unknown {
    const spec = schema[name];
    if (!spec) {
      notify(`There is no setting called ${JSON.stringify(String(name).slice(0, 40))}.`);
      return undefined;
    }
    const { value, notice } = coerce(name, spec, raw);
    // A control or a drag in the canvas shows its own clamped or snapped value: a notice per drag step
    // would pile up (and, above the figure, push the page down under the finger).
    if (notice && source !== 'control' && source !== 'scene') notify(notice);
    (values as Record<string, unknown>)[name] = value;
    // A control shows its own edit already; a clamped or snapped edit is shown back.
    for (const c of controls.get(name) ?? []) c.set(value);
    scheduleUrl(source !== 'clock');
    refresh(name, isClockParam(name));
    for (const l of changeListeners) l();
    return value;
  }
  const changeListeners: (() => void)[] = [];

  const isClockParam = (name: string) => figures.some((f) => f.binding?.param === name) || lessonBinding?.param === name;

  /** While a clock plays, readouts (DOM text) refresh at most this often (on pause they catch up). */
  const READOUT_INTERVAL_MS = 100;
  let lastReadouts = 0;

  const changedSets = new Map<string, ReadonlySet<string>>();
  const changedSet = (name: string) => {
    let set = changedSets.get(name);
    if (!set) changedSets.set(name, (set = new Set([name])));
    return set;
  };

  /** Brings the figures that use `name` up to date (all figures when name is null). */
  function refresh(name: string | null, onlyClock: boolean) {
    const now = performance.now();
    // Throttled only while a clock plays: a time the reader sets by hand shows its readouts at once.
    const playing = Boolean(lessonBinding?.clock.playing) || figures.some((f) => f.binding?.clock.playing);
    const readouts = !onlyClock || !playing || now - lastReadouts >= READOUT_INTERVAL_MS;
    if (readouts) lastReadouts = now;
    const changed = name === null ? null : changedSet(name);
    for (const f of figures) {
      // A figure whose last update and render did not read the key cannot look different.
      if (name !== null && f.used.size > 0 && !f.used.has(name)) continue;
      updateFigure(f, changed, !onlyClock, readouts);
    }
    // A computed table goes out of date when a parameter it read changes, whichever figure shows that parameter.
    for (const f of figures) f.compute?.check(values);
    if (!onlyClock) showActiveRows();
  }

  function updateFigure(f: MountedFigure<P>, changed: ReadonlySet<string> | null, fullPlots: boolean, readouts: boolean) {
    f.used.clear();
    f.scene?.update(f.view, changed);
    f.stage?.invalidate();
    for (const p of f.plots) p.update(f.view, fullPlots, changed);
    if (readouts && f.readouts && f.def.readouts) writeReadouts(f.readouts, f.def.readouts(f.view));
  }

  /** Rewrites readout text in place; nodes are made only when the list changes length. */
  function writeReadouts(dl: HTMLElement, items: Readout[]) {
    if (dl.childElementCount !== items.length) {
      dl.replaceChildren(...items.map(() => {
        const wrap = el('div', { class: 'readout' });
        wrap.append(el('dt'), el('dd'));
        return wrap;
      }));
    }
    items.forEach((it, i) => {
      const wrap = dl.children[i] as HTMLElement;
      const [dt, dd] = wrap.children as unknown as [HTMLElement, HTMLElement];
      if (dt.textContent !== it.label) dt.textContent = it.label;
      if (dd.textContent !== it.value) dd.textContent = it.value;
      wrap.classList.toggle('emphasis', Boolean(it.emphasis));
      wrap.toggleAttribute('data-measured', Boolean(it.measured));
    });
  }

  /** What each inactive control last showed as its reason (absent: active). */
  const inactiveShown = new Map<string, string>();

  /**
   * Hides the rows of point lists that the current state does not use (e.g.
   * attractors above the degree), and disables the controls that do nothing
   * in it (with the reason).
   */
  function showActiveRows() {
    const inactive = new Map<string, string>();
    for (const f of figures) {
      const rows = f.def.activeRows?.(values);
      if (rows) for (const [name, mask] of Object.entries(rows)) for (const c of controls.get(name) ?? []) c.setActive?.(mask as boolean[]);
      const off = f.def.inactive?.(values);
      if (off) for (const [name, reason] of Object.entries(off)) if (typeof reason === 'string') inactive.set(name, reason);
    }
    for (const name of new Set([...inactive.keys(), ...inactiveShown.keys()])) {
      const reason = inactive.get(name) ?? null;
      if ((inactiveShown.get(name) ?? null) === reason) continue;
      for (const c of controls.get(name) ?? []) setControlInactive(c, reason);
      if (reason === null) inactiveShown.delete(name);
      else inactiveShown.set(name, reason);
    }
  }

  // Each clock advances its parameter while it plays; on pause, the readouts catch up.
  const bindings = new Set<ClockBinding>([...(lessonBinding ? [lessonBinding] : []), ...figures.flatMap((f) => (f.binding ? [f.binding] : []))]);
  for (const b of bindings) {
    const { clock, param, duration, loop } = b;
    const spec = schema[param] as { min: number; max: number };
    clock.changed.add(() => {
      if (clock.playing) return;
      for (const f of figures) if (f.readouts && f.def.readouts) writeReadouts(f.readouts, f.def.readouts(f.view));
    });
    clock.onTick((dt) => {
      let v = (values[param] as number) + (dt * (spec.max - spec.min)) / duration;
      if (v > spec.max) {
        if (loop) v = spec.min + ((v - spec.min) % (spec.max - spec.min));
        else {
          v = spec.max;
          clock.pause();
        }
      }
      (values as Record<string, unknown>)[param] = v;
      for (const c of controls.get(param) ?? []) c.set(Number(v.toFixed(6)));
      refresh(param, true);
      scheduleUrl();
    });
  }

  /** Shows the WebGL2 fallback in every figure that has none yet (the first failed mount decides for the page). */
  function showFallbacks() {
    webgl2 = false;
    for (const f of figures) {
      if (f.root.classList.contains('figure-no-webgl')) continue;
      f.stageHost.replaceChildren(
        el(
          'p',
          { class: 'figure-fallback' },
          `This figure needs WebGL2, which this browser does not provide (or has turned off). ` +
            `The text of the lesson is all here. What the figure shows: ${f.def.description}`,
        ),
      );
      f.root.classList.add('figure-no-webgl');
      mountPlots(f);
    }
  }

  /** Plots and readouts work without WebGL: they are 2D. */
  function mountPlots(f: MountedFigure<P>) {
    if (f.plots.length === 0 && f.def.plots) {
      const side = f.root.querySelector<HTMLElement>('[data-side]')!;
      const box = el('div', { class: 'plots' });
      for (const def of f.def.plots) {
        const p = createPlot<P>(def, f.view);
        f.plots.push(p);
        box.append(p.element);
      }
      side.append(box);
    }
    if (f.readouts && f.def.readouts) writeReadouts(f.readouts, f.def.readouts(f.view));
  }

  /**
   * Mounts figures one at a time with a yield to the page between them, so
   * that no single task compiles every figure's shaders (software GL has no
   * parallel shader compilation: KHR_parallel_shader_compile is missing there).
   */
  let mountQueue: Promise<void> = Promise.resolve();
  const yieldToPage = () => new Promise<void>((r) => setTimeout(r, 0));
  function mountFigure(f: MountedFigure<P>): Promise<void> {
    if (f.mounting) return f.mounting;
    const generation = f.generation;
    const run = mountQueue.then(yieldToPage).then(() => (f.generation === generation ? mountNow(f) : undefined));
    mountQueue = run.catch(() => undefined);
    f.mounting = run;
    return run;
  }

  /** Creates the figure's stage and scene (maybe async), compiles its shaders, draws once. */
  function mountNow(f: MountedFigure<P>): Promise<void> | undefined {
    if (!webgl2) return;
    const generation = f.generation;
    f.stageHost.querySelector('.figure-placeholder')?.remove();
    let stage: Stage;
    try {
      stage = new Stage(
        f.stageHost,
        `${f.def.title}. ${f.def.description}`,
        (m) => {
          f.status.textContent = m ?? '';
          f.root.classList.toggle('figure-lost', m !== null);
        },
        f.def.stage,
      );
    } catch (e) {
      if (!(e instanceof WebGL2Unavailable)) throw e;
      showFallbacks();
      return;
    }
    f.stage = stage;
    stage.onInputChange = (input) => describeCanvas(f, input);
    stage.onAnnounce = (m) => announceLater(f, m);
    describeCanvas(f, stage.input);
    stage.setVisible(f.onScreen || embed);
    mountPlots(f);
    f.root.classList.add('figure-loading');
    f.status.textContent = 'Loading the figure…';
    const ctx = {
      stage,
      params: f.view,
      setParams: (patch: Partial<P>) => {
        const byKey = stage.lastInput === 'key' && performance.now() - stage.lastInputAt < KEY_EDIT_WINDOW_MS;
        for (const [k, v] of Object.entries(patch)) {
          const before = (values as Record<string, unknown>)[k];
          const after = setParam(k, v, 'scene');
          if (byKey && schema[k]) announceLater(f, editAnnouncement(schema[k], before, after, f.def.readouts?.(values) ?? []));
        }
      },
    };
    return (async () => {
      let scene: Scene<P>;
      try {
        scene = await f.def.scene(ctx);
        await scene.prepare?.(stage.renderer);
      } catch (e) {
        if (f.generation !== generation) return;
        console.error(e);
        // No half-built figure: free the stage and say what went wrong where the figure was.
        stage.dispose();
        f.stage = null;
        f.root.classList.remove('figure-loading');
        f.status.textContent = `This figure could not be loaded (${(e as Error).message ?? e}). The text of the lesson is all here.`;
        f.stageHost.replaceChildren(el('p', { class: 'figure-fallback' }, `What the figure shows: ${f.def.description}`));
        return;
      }
      if (f.generation !== generation) {
        // Unmounted while loading: this scene was never shown.
        scene.dispose();
        return;
      }
      f.scene = scene;
      // A canvas that takes no input is a picture, not a tab stop.
      if (!stage.input.drag && !stage.input.orbit && stage.input.keys.length === 0) stage.canvas.tabIndex = -1;
      f.root.classList.remove('figure-loading');
      if (f.status.textContent === 'Loading the figure…') f.status.textContent = '';
      f.used.clear();
      scene.update(f.view, null);
      if (f.student) scene.student?.(f.student.values, f.student.label);
      stage.setScene(scene as Scene<unknown>);
      stage.renderNow();
    })();
  }

  /** Makes an interactive canvas a described control, and shows the touch hint. */
  function describeCanvas(f: MountedFigure<P>, input: StageInput) {
    const canvas = f.stage?.canvas;
    if (!canvas) return;
    const interactive = input.drag || input.orbit || input.keys.length > 0;
    f.hint.textContent = touchHint(input);
    f.hint.hidden = f.hint.textContent === '';
    if (!interactive) return;
    // role=application: a screen reader passes the arrow keys to the figure instead of reading on.
    canvas.setAttribute('role', 'application');
    canvas.setAttribute('aria-roledescription', 'interactive figure');
    canvas.setAttribute('aria-label', f.def.title);
    f.describer.textContent = `${f.def.description} ${inputDescription(input)}`;
    canvas.setAttribute('aria-describedby', f.describer.id);
  }

  /** Announces `message` once the keys have rested (a held arrow key gives one message, not one per step). */
  const announceTimers = new Map<MountedFigure<P>, number>();
  function announceLater(f: MountedFigure<P>, message: string) {
    clearTimeout(announceTimers.get(f));
    announceTimers.set(
      f,
      window.setTimeout(() => {
        announceTimers.delete(f);
        f.announcer.textContent = message;
      }, ANNOUNCE_DELAY_MS),
    );
  }

  function unmountFigure(f: MountedFigure<P>) {
    f.generation++;
    f.mounting = null;
    f.stage?.dispose();
    f.stage = null;
    f.scene = null;
    f.used.clear();
  }

  const liveCount = () => figures.filter((f) => f.stage).length;

  /** Unmounts figures far from the viewport while more stages live than the budget allows. */
  function trimStages() {
    for (const f of figures) {
      if (liveCount() <= MAX_LIVE_STAGES) return;
      if (f.stage && !f.near) unmountFigure(f);
    }
  }

  // Mount near the viewport; render only on screen (a figure off screen keeps its state, draws when back).
  const nearObserver = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        const f = figures.find((x) => x.root === e.target);
        if (!f) continue;
        f.near = e.isIntersecting;
        if (f.near) void mountFigure(f);
      }
      trimStages();
    },
    { rootMargin: MOUNT_MARGIN },
  );
  const screenObserver = new IntersectionObserver((entries) => {
    for (const e of entries) {
      const f = figures.find((x) => x.stageHost === e.target);
      if (!f) continue;
      f.onScreen = e.isIntersecting;
      f.stage?.setVisible(f.onScreen);
    }
  });

  // Readouts are text: every figure shows them from the start, mounted or not (plots wait for the mount).
  for (const f of figures) if (f.readouts && f.def.readouts) writeReadouts(f.readouts, f.def.readouts(f.view));

  // Figures near the first screen mount at once (the observers answer a frame later).
  const firstScreen = window.innerHeight * 1.75;
  for (const f of figures) {
    const r = f.root.getBoundingClientRect();
    f.onScreen = r.bottom > 0 && r.top < window.innerHeight;
    f.near = embed || (r.bottom > -firstScreen && r.top < firstScreen);
    if (f.near) void mountFigure(f);
    nearObserver.observe(f.root);
    screenObserver.observe(f.stageHost);
  }
  showActiveRows();
  for (const n of notices) notify(n.message);
  enhanceQuestions(main);
  // Exercises stay in the lesson; an embed shows its one figure only. Their runtime (src/ui/exercises.ts)
  // is a chunk of its own, loaded when an exercise comes near the viewport or the hook grades: it is no
  // part of the page's first JavaScript.
  const exerciseSections = embed ? [] : [...main.querySelectorAll<HTMLElement>('section.exercise[data-exercise]')];
  const exerciseList = exerciseSections.map((s) => ({
    id: s.dataset.exercise!,
    signature: `${s.dataset.name}(${s.dataset.params ?? ''})`,
    figure: lesson.exercises?.[s.dataset.exercise!]?.figure ?? null,
  }));
  let exercisesRuntime: Promise<ExercisesApi> | null = null;
  const loadExercises = () =>
    (exercisesRuntime ??= import('./exercises').then(({ mountExercises }) =>
      mountExercises<P>({
        lesson: lesson.id,
        main,
        views: lesson.exercises ?? {},
        params: () => values,
        setParams: (patch) => {
          // A counterexample is one moment: the clock that would move it on stops.
          for (const b of bindings) if (b.param in patch && b.clock.playing) b.clock.pause();
          for (const [k, v] of Object.entries(patch)) setParam(k, v, 'scene');
        },
        reveal: (id) => reveal(id),
        drawStudent(id, vals, label) {
          const f = figures.find((g) => g.id === id);
          if (!f) return;
          f.student = vals ? { values: vals, label } : null;
          f.scene?.student?.(vals, label);
          f.stage?.invalidate();
        },
        onChange: (l) => changeListeners.push(l),
      }),
    ));
  if (exerciseSections.length > 0) {
    const approach = new IntersectionObserver(
      (entries) => {
        if (!entries.some((e) => e.isIntersecting)) return;
        approach.disconnect();
        loadExercises().catch((e: unknown) => {
          for (const s of exerciseSections) {
            const note = s.querySelector('.exercise-needs-js');
            if (note) note.textContent = `The exercise could not be loaded (${(e as Error).message ?? e}). Are you offline on a page not read before?`;
          }
        });
      },
      { rootMargin: '150% 0px' },
    );
    for (const s of exerciseSections) approach.observe(s);
  }
  const gradeExercise = (id: string, source: string): Promise<GradeHookResult> => {
    if (embed) return Promise.resolve({ passed: false, checks: 0, error: 'An embedded figure has no exercises.' });
    return loadExercises().then((api) => api.grade(id, source));
  };
  makeWideMathFocusable(main);
  if (embed) postHeightToParent();

  // Print: a still image of each mounted figure replaces its canvas.
  window.addEventListener('beforeprint', () => {
    for (const f of figures) {
      if (!f.stage) continue;
      let img = f.root.querySelector<HTMLImageElement>('img.print-still');
      if (!img) {
        img = el('img', { class: 'print-still', alt: f.def.description });
        f.stageHost.after(img);
      }
      img.src = f.stage.toDataURL();
    }
  });

  // Start playing unless the reader prefers less motion or the URL pinned the time.
  const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
  const autoplayed: ClockBinding[] = [];
  for (const b of bindings) {
    if (reduced || query.has(b.param) || !webgl2) continue;
    b.clock.play();
    autoplayed.push(b);
  }
  // Playback nobody asked for must not make the page slow to answer: if its first frames cost more
  // than the budget on this device (software GL, a phone), it stops and says so; Play starts it again.
  if (autoplayed.length) {
    const costs: number[] = [];
    stopAutoplayGuard = onFrameCost((ms) => {
      costs.push(ms);
      const slow = autoplayTooSlow(costs);
      if (slow === null) return;
      endAutoplayGuard();
      if (!slow) return;
      const median = [...costs].sort((a, b) => a - b)[costs.length >> 1];
      for (const b of autoplayed) {
        if (!b.clock.playing) continue;
        b.clock.pause();
        for (const note of slowNotes.get(b) ?? []) {
          note.textContent = `Paused: each frame took about ${Math.round(median)} ms on this device, which would make the page slow to respond. Press Play to watch it anyway.`;
          note.hidden = false;
        }
      }
    });
  }

  const mountedNow = () => Promise.all(figures.filter((f) => f.mounting).map((f) => f.mounting));
  const ready = nextFrame()
    .then(mountedNow)
    .then(() => {
      flushRenders();
    });

  async function reveal(id?: string) {
    const list = id === undefined ? figures : figures.filter((f) => f.id === id);
    if (id !== undefined && list.length === 0) throw new Error(`reveal: no figure ${JSON.stringify(id)}`);
    for (const f of list) {
      f.root.scrollIntoView({ block: 'center', behavior: 'instant' });
      f.near = true;
      f.onScreen = true;
      await mountFigure(f);
      f.stage?.setVisible(true);
    }
    await nextFrame();
    flushRenders();
  }

  window.__lesson = {
    id: lesson.id,
    get params() {
      return JSON.parse(JSON.stringify(values));
    },
    schema,
    figures: figures.map((f) => f.id),
    setParam: (name, value) => setParam(name, value, 'hook'),
    ready,
    reveal,
    mounted: () => figures.filter((f) => f.stage).map((f) => f.id),
    readers: (name) => figures.filter((f) => f.stage && (f.used.size === 0 || f.used.has(name))).map((f) => f.id),
    async frame() {
      await mountedNow();
      // What is pending renders now (figures a change reached); the rest did not change.
      flushRenders();
      await nextFrame();
    },
    snapshot(ids?: string[]) {
      const out: Record<string, Snapshot> = {};
      for (const f of figures) if (f.stage && f.scene && (!ids || ids.includes(f.id))) out[f.id] = f.stage.snapshot();
      return out;
    },
    info() {
      const out: Record<string, StageInfo> = {};
      for (const f of figures) if (f.stage) out[f.id] = f.stage.info();
      return { figures: out, stats: { ...stageStats }, playing: [...bindings].some((b) => b.clock.playing), webgl2, contexts: SharedGL.contexts() };
    },
    loseContext: (lose) => SharedGL.simulateLoss(lose),
    exercises: exerciseList,
    grade: gradeExercise,
    declared() {
      const out: Record<string, FigureDeclared> = {};
      for (const f of figures) {
        const input = f.stage ? { ...f.stage.input, keys: [...f.stage.input.keys] } : null;
        out[f.id] = { controls: [...f.def.controls], clock: f.binding?.param ?? null, compute: !!f.def.compute, plots: f.def.plots?.length ?? 0, readouts: !!f.def.readouts, input };
      }
      return out;
    },
    async remount() {
      for (const f of figures) unmountFigure(f);
      await nextFrame();
      await Promise.all(figures.map((f) => mountFigure(f)));
      await nextFrame();
      flushRenders();
    },
  };
}
