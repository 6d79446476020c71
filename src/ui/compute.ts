/**
 * A figure's computation on demand (FigureDef.compute): a button, a polite
 * status line, a progress bar while it runs, and the result as a real table.
 * The run gets a copy of the parameters of the moment, read through a proxy
 * that records which of them it used; when one of those changes afterwards
 * the table stays, marked out of date, until the reader presses again.
 *
 * The pure parts (copy, comparison, wording, checking a table) are exported
 * for the unit tests; the DOM part is `createCompute`, wired by page.ts.
 */
import { el } from './controls';
import type { ComputeCell, ComputeDef, ComputeTable } from './lesson';
import { displayValue, type Schema } from './params';

/** A copy of the parameters (point lists copied too) whose reads are recorded in `used`. */
export function recordingCopy<P extends object>(values: P, schema: Schema): { params: P; copy: P; used: Set<string> } {
  const copy = {} as Record<string, unknown>;
  for (const [k, v] of Object.entries(values)) copy[k] = Array.isArray(v) ? v.map((row) => (Array.isArray(row) ? [...row] : row)) : v;
  Object.freeze(copy);
  const used = new Set<string>();
  const params = new Proxy(copy, {
    get(target, key) {
      if (typeof key === 'string' && key in schema) used.add(key);
      return target[key as string];
    },
    // A run that spreads the parameters ({ ...p }) has read every one of them.
    ownKeys(target) {
      for (const k of Object.keys(target)) if (k in schema) used.add(k);
      return Reflect.ownKeys(target);
    },
  }) as P;
  return { params, copy: copy as P, used };
}

function same(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => same(x, b[i]));
  return Object.is(a, b);
}

/** The keys of `used`, in schema order, whose value in `current` differs from the one the run saw. */
export function changedKeys(schema: Schema, used: ReadonlySet<string>, seen: Readonly<Record<string, unknown>>, current: Readonly<Record<string, unknown>>): string[] {
  return Object.keys(schema).filter((k) => used.has(k) && !same(seen[k], current[k]));
}

/** The default summary: each parameter the run read, "label value", in schema order. */
export function defaultSummary(schema: Schema, used: ReadonlySet<string>, seen: Readonly<Record<string, unknown>>): string {
  const parts = Object.keys(schema)
    .filter((k) => used.has(k))
    .map((k) => `${schema[k].label} ${displayValue(schema[k], seen[k])}`);
  return parts.length ? parts.join(', ') : 'the parameters of the lesson';
}

export function computedText(summary: string): string {
  return `Computed for ${summary}.`;
}

export function staleText(summary: string, changedLabels: readonly string[]): string {
  const what = changedLabels.length === 1 ? `${changedLabels[0]} has` : changedLabels.length > 1 ? `${changedLabels.slice(0, -1).join(', ')} and ${changedLabels[changedLabels.length - 1]} have` : 'the parameters have';
  return `Computed for ${summary}; ${what} changed since: press the button again.`;
}

/** Throws a clear error unless `t` is a table the page can show (a run's bug shows as a message, never as a broken table). */
export function checkTable(t: unknown): ComputeTable {
  const fail = (why: string): never => {
    throw new TypeError(`the computation gave back no table: ${why}`);
  };
  if (typeof t !== 'object' || t === null) return fail(`got ${t === null ? 'null' : typeof t}`);
  const table = t as ComputeTable;
  if (typeof table.caption !== 'string' || table.caption === '') fail('no caption');
  if (!Array.isArray(table.columns) || table.columns.length < 2 || !table.columns.every((c) => typeof c === 'string')) fail('columns must be two or more strings');
  if (!Array.isArray(table.rows) || table.rows.length === 0) fail('no rows');
  table.rows.forEach((r, i) => {
    if (typeof r?.header !== 'string') fail(`row ${i + 1} has no header`);
    if (!Array.isArray(r.cells) || r.cells.length !== table.columns.length - 1) fail(`row ${i + 1} has ${Array.isArray(r.cells) ? r.cells.length : 'no'} cells for ${table.columns.length - 1} columns`);
    for (const c of r.cells) if (typeof c !== 'string' && typeof (c as ComputeCell)?.text !== 'string') fail(`row ${i + 1} has a cell that is not text`);
  });
  if (table.note !== undefined && typeof table.note !== 'string') fail('the note is not text');
  return table;
}

/** Resolves after the browser has painted (a status set before it shows), or after 100 ms in a hidden tab. */
function afterPaint(): Promise<void> {
  return new Promise((resolve) => {
    let done = false;
    const go = () => {
      if (done) return;
      done = true;
      setTimeout(resolve, 0);
    };
    requestAnimationFrame(go);
    setTimeout(go, 100);
  });
}

export type ComputeState = 'idle' | 'running' | 'done' | 'stale' | 'error';

export interface LiveCompute<P> {
  element: HTMLElement;
  /** Compares the parameters with those the table was computed for, and marks it stale (or fresh again). */
  check(values: Readonly<P>): void;
  /** Presses the button (the test hook and the keyboard both end here). */
  run(): Promise<void>;
}

/**
 * @param values the page's live parameters
 * @param hooks `start` runs as the button is pressed (the page pauses its clocks
 *   there) and gets back the keys the run read, once it has run
 */
export function createCompute<P extends object>(
  def: ComputeDef<P>,
  schema: Schema,
  figureId: string,
  values: P,
  hooks: { start?: () => (used: ReadonlySet<string>) => void } = {},
): LiveCompute<P> {
  // A plain box, not a labelled section: two figures with the same label would make two same-named landmarks.
  const box = el('div', { class: 'compute', 'data-compute-state': 'idle' });
  const button = el('button', { type: 'button', class: 'compute-button', 'aria-describedby': `compute-status-${figureId}` }, def.label);
  const status = el('p', { class: 'compute-status', id: `compute-status-${figureId}`, role: 'status', 'aria-live': 'polite' });
  const bar = el('progress', { class: 'compute-progress', max: '1', value: '0', 'aria-label': `Progress: ${def.label}`, hidden: '' });
  const result = el('div', { class: 'compute-result' });
  box.append(button, bar, status, result);

  let state: ComputeState = 'idle';
  let seen: Record<string, unknown> | null = null;
  let used: ReadonlySet<string> = new Set();
  let summary = '';
  let tableCaption: HTMLElement | null = null;

  const setState = (s: ComputeState) => {
    state = s;
    box.dataset.computeState = s;
  };
  const say = (text: string) => {
    if (status.textContent !== text) status.textContent = text;
  };

  function check(current: Readonly<P>) {
    if (!seen || (state !== 'done' && state !== 'stale')) return;
    const changed = changedKeys(schema, used, seen, current as Record<string, unknown>);
    setState(changed.length ? 'stale' : 'done');
    say(changed.length ? staleText(summary, changed.map((k) => schema[k].label)) : computedText(summary));
    markStale(changed.length > 0);
  }

  function markStale(stale: boolean) {
    tableCaption?.classList.toggle('compute-stale', stale);
    const mark = tableCaption?.querySelector('.compute-stale-mark');
    if (mark) mark.textContent = stale ? ' (out of date)' : '';
  }

  function show(table: ComputeTable) {
    const wrap = el('div', { class: 'compute-table' });
    const t = el('table');
    const caption = el('caption', {}, table.caption);
    caption.append(el('span', { class: 'compute-stale-mark' }));
    const headRow = el('tr');
    for (const c of table.columns) headRow.append(el('th', { scope: 'col' }, c));
    const head = el('thead');
    head.append(headRow);
    const body = el('tbody');
    for (const r of table.rows) {
      const tr = el('tr', r.emphasis ? { class: 'emphasis' } : {});
      tr.append(el('th', { scope: 'row' }, r.header));
      for (const c of r.cells) {
        const cell = typeof c === 'string' ? { text: c } : c;
        const td = el('td', cell.emphasis ? { class: 'emphasis' } : {});
        // <strong>: the emphasis is in the markup too, not only in the colour.
        if (cell.emphasis) td.append(el('strong', {}, cell.text));
        else td.textContent = cell.text;
        tr.append(td);
      }
      body.append(tr);
    }
    t.append(caption, head, body);
    wrap.append(t);
    const parts: HTMLElement[] = [wrap];
    if (table.note) parts.push(el('p', { class: 'compute-note' }, table.note));
    result.replaceChildren(...parts);
    tableCaption = caption;
    box.classList.add('has-result');
    scrollable(wrap);
  }

  async function run() {
    if (state === 'running') return;
    const resume = hooks.start?.();
    const rec = recordingCopy(values, schema);
    // aria-disabled, not disabled: a disabled button drops the keyboard focus to the page.
    button.setAttribute('aria-disabled', 'true');
    setState('running');
    say('Computing…');
    bar.value = 0;
    bar.hidden = false;
    let table: ComputeTable | null = null;
    let error: unknown = null;
    try {
      await afterPaint();
      const progress = async (done: number, of: number) => {
        bar.value = of > 0 ? Math.min(1, Math.max(0, done / of)) : 0;
        await new Promise((r) => setTimeout(r, 0));
      };
      table = checkTable(await def.run(rec.params, progress));
    } catch (e) {
      error = e;
    }
    bar.hidden = true;
    button.removeAttribute('aria-disabled');
    resume?.(rec.used);
    if (table) {
      seen = rec.copy as Record<string, unknown>;
      used = new Set(rec.used);
      box.dataset.used = [...used].join(' ');
      try {
        summary = def.summary ? def.summary(rec.copy) : defaultSummary(schema, used, seen);
      } catch {
        summary = defaultSummary(schema, used, seen);
      }
      show(table);
      setState('done');
      check(values);
    } else {
      setState('error');
      const message = error instanceof Error ? error.message : String(error);
      console.warn(`Figure ${figureId}: the computation failed`, error);
      const kept = seen ? ' The table below is from the last computation that succeeded.' : '';
      say(`The computation failed: ${message}.${kept}`);
      if (seen) markStale(changedKeys(schema, used, seen, values as Record<string, unknown>).length > 0);
    }
  }

  button.addEventListener('click', () => void run());
  return { element: box, check, run };
}

/** A table wider than its box scrolls inside it; a scroll region must then be reachable by keyboard. */
function scrollable(wrap: HTMLElement) {
  const update = () => {
    if (!wrap.isConnected) {
      window.removeEventListener('resize', update);
      return;
    }
    const wide = wrap.scrollWidth > wrap.clientWidth + 1;
    if (wide) {
      wrap.tabIndex = 0;
      wrap.setAttribute('role', 'group');
      wrap.setAttribute('aria-label', 'Table (scrolls sideways)');
    } else {
      wrap.removeAttribute('tabindex');
      wrap.removeAttribute('role');
      wrap.removeAttribute('aria-label');
    }
  };
  update();
  window.addEventListener('resize', update);
}
