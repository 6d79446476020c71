/**
 * The lesson contract. A lesson's lesson.ts exports `defineLesson({...})`:
 * its parameter schema, its figures (each a scene factory and the controls it
 * shows) and its plots. The prose lives in lesson.md; each `::: figure id`
 * placeholder there is filled with the figure of the same id.
 */
import type { SceneFactory, StageOptions } from '../render/stage';
import type { ParamValues, Schema } from './params';

export interface PlotSeries {
  label: string;
  /** CSS colour. */
  color: string;
  dash?: boolean;
}

export interface PlotData {
  x: ArrayLike<number>;
  /** One array per series, same length as x. */
  y: ArrayLike<number>[];
}

/** A live plot of quantities against time or a parameter, synced with the scene. */
export interface PlotDef<P> {
  id: string;
  title: string;
  x: { label: string; unit?: string };
  y: { label: string; unit?: string };
  series: PlotSeries[];
  /** Called whenever the parameters change. */
  data(params: Readonly<P>): PlotData;
  /** Where the cursor stands on the x axis (e.g. the current t). */
  cursor?(params: Readonly<P>): number;
  /** One sentence summarising what the plot shows now (part of its text alternative). */
  summary?(params: Readonly<P>, data: PlotData): string;
}

/**
 * A clock: the range parameter that Play advances, and how many seconds one
 * sweep from min to max takes at speed 1 (looping unless loop is false).
 */
export interface ClockDef<K extends string> {
  param: K;
  duration: number;
  loop?: boolean;
}

/**
 * One live readout. `measured`: a timing taken on this device, which varies
 * from run to run while nothing changed (checks that compare readouts leave it out).
 */
export interface Readout {
  label: string;
  value: string;
  emphasis?: boolean;
  measured?: boolean;
}

/** One cell of a computed table; `emphasis` marks it (e.g. the best value of its column). */
export interface ComputeCell {
  text: string;
  emphasis?: boolean;
}

/** What a figure's computation gives back: a small table, shown under the figure's controls. */
export interface ComputeTable {
  caption: string;
  /** Column headings; the first heads the column of row headers, so there is one more than each row's cells. */
  columns: string[];
  rows: { header: string; cells: (string | ComputeCell)[]; emphasis?: boolean }[];
  /** A sentence under the table: what was measured against what, how to read it. */
  note?: string;
}

/**
 * A computation too heavy to run on every change (or on page load): a button
 * runs it on the parameters of the moment and shows its table. It is not part
 * of the state: nothing of it goes into the URL. The page records which
 * parameters `run` read and marks the table stale when one of them changes.
 */
export interface ComputeDef<P> {
  /** The button's text, e.g. "Compute the PSNR table". */
  label: string;
  /**
   * Runs on a copy of the parameters taken when the button was pressed. A long
   * run should call `progress(done, of)` now and then and await it: the page
   * updates its progress bar and lets the browser paint and take input.
   */
  run(params: Readonly<P>, progress: (done: number, of: number) => Promise<void>): ComputeTable | Promise<ComputeTable>;
  /** The parameters it used, said shortly ("α = 0.10, t = 2.50 s"); the default lists each parameter read with its label. */
  summary?(params: Readonly<P>): string;
}

export interface FigureDef<P> {
  /** Accessible name of the canvas, also the embed iframe's title. */
  title: string;
  /** What the figure shows, for screen readers and when WebGL2 is missing. */
  description: string;
  /** Parameters whose controls sit under this figure (a parameter under several figures gets a synced control in each). */
  controls: readonly (keyof P & string)[];
  scene: SceneFactory<P>;
  /** Renderer settings of this figure's canvas (e.g. antialias off for a GPU pass chain). */
  stage?: StageOptions;
  /**
   * This figure's own clock, with its own Play button, when its time is not
   * the lesson's (a simulation next to a curve). Figures without one that
   * show the lesson's clock parameter share the lesson's clock.
   */
  clock?: ClockDef<keyof P & string>;
  plots?: readonly PlotDef<P>[];
  /** Rows of point-list controls in use now (false hides a row), e.g. attractors up to the degree. */
  activeRows?(params: Readonly<P>): Partial<Record<keyof P & string, readonly boolean[]>>;
  /**
   * Controls that do nothing in the current state, each with the reason (e.g.
   * the number of jitter positions while jitter is off): shown disabled with
   * the reason beside them, their value kept.
   */
  inactive?(params: Readonly<P>): Partial<Record<keyof P & string, string>>;
  /** Live readouts shown beside the controls (e.g. "degrees of freedom: 2"). */
  readouts?(params: Readonly<P>): Readout[];
  /** A button that computes a table on demand (see ComputeDef). */
  compute?: ComputeDef<P>;
}

/**
 * How a lesson's figure shows an exercise (src/exercises, by id): which
 * figure, how a counterexample becomes that figure's parameters, and which
 * calls of the student's function it draws (Draw with my code).
 */
export interface ExerciseView<P> {
  figure: string;
  /**
   * The parameters that put a counterexample's case (the arguments, in the
   * signature's order) in the figure, or a sentence saying why it cannot.
   */
  show?(input: readonly unknown[], params: Readonly<P>): Partial<P> | string;
  /**
   * The argument tuples whose results the figure draws with the student's
   * function, for these parameters. The scene's `student(values)` gets the
   * results in the same order (undefined where the call threw).
   */
  calls?(params: Readonly<P>): unknown[][];
}

export interface LessonDef<S extends Schema> {
  /** The folder name, which is also the URL slug. */
  id: string;
  params: S;
  /**
   * The parameter that Play advances (a range), and how many seconds one
   * sweep from min to max takes at time scale 1.
   */
  clock?: ClockDef<keyof S & string>;
  figures: Readonly<Record<string, FigureDef<ParamValues<S>>>>;
  /** The lesson's exercises (the `::: exercise <id>` blocks of lesson.md), by id: how its figures show them. */
  exercises?: Readonly<Record<string, ExerciseView<ParamValues<S>>>>;
}

/** Identity at run time; gives the lesson file full type inference. */
export function defineLesson<S extends Schema>(lesson: LessonDef<S>): LessonDef<S> {
  return lesson;
}

/**
 * A plot against the lesson's time t (x axis "time t", its cursor at the
 * current t): the common case, so a lesson writes only what it plots.
 */
export function plotOverTime<P extends { t: number }>(def: Omit<PlotDef<P>, 'x' | 'cursor'> & { xLabel?: string }): PlotDef<P> {
  const { xLabel = 'time t', ...rest } = def;
  return { ...rest, x: { label: xLabel }, cursor: (p) => p.t };
}
