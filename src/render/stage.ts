/**
 * The stage owns a figure's canvas: size and pixel ratio, render on demand,
 * context loss and restore, disposal, and the test readback. Scenes draw;
 * they never touch these concerns.
 *
 * Every stage of a page draws with one WebGL2 context and renderer (SharedGL)
 * and copies its picture into its own 2D canvas. One context per figure cost
 * a context and a compile of the same shaders per figure (software GL: about
 * 70 ms per program, every time), and a browser keeps only about 16 live
 * contexts per page.
 */
import { WebGLRenderer } from 'three';
import { cancelRender, requestRender } from './loop';

/** What a lesson's visualizer implements (figureScene in ./figure builds one). */
export interface Scene<P> {
  /**
   * Parameters changed: rebuild what depends on them (no render here).
   * `changed` names the keys that changed, or is null on the first update.
   * The page calls it only when a key the figure read last time changed.
   */
  update(params: Readonly<P>, changed: ReadonlySet<string> | null): void;
  /** Draw one frame; may use several viewports. */
  render(renderer: WebGLRenderer, width: number, height: number): void;
  /** Compiles the shaders ahead of the first frame, without blocking where the browser allows it. */
  prepare?(renderer: WebGLRenderer): Promise<void>;
  /** Free every GPU resource and listener the scene created. */
  dispose(): void;
  /**
   * Draw with my code: the values of the student's function on the calls the
   * lesson's exercise view asked for (undefined where a call threw), or null
   * to draw only the reference again. `label` names the function.
   */
  student?(values: readonly unknown[] | null, label: string): void;
}

/** Per-figure renderer settings (a GPU pass chain wants its own targets, not the canvas's MSAA). */
export interface StageOptions {
  /** Multisampling of the canvas (default true). */
  antialias?: boolean;
}

export interface SceneContext<P> {
  stage: Stage;
  params: Readonly<P>;
  /** For edits made in the canvas (dragging a keyframe): validated like any other change. */
  setParams(patch: Partial<P>): void;
}

/** Makes a figure's scene; may be async (a mesh or a clip to load): the figure shows a loading state meanwhile. */
export type SceneFactory<P> = (ctx: SceneContext<P>) => Scene<P> | Promise<Scene<P>>;

export class WebGL2Unavailable extends Error {
  constructor() {
    super('WebGL2 is not available in this browser.');
  }
}

/** Device pixel ratio cap: beyond 2 the cost grows and nobody sees the difference. */
const MAX_PIXEL_RATIO = 2;
const TIMING_WINDOW = 120;

export interface StageInfo {
  /** GPU memory of the shared renderer: every live figure's together. */
  memory: { geometries: number; textures: number };
  render: { calls: number; triangles: number; lines: number; points: number };
  programs: number;
  frameMs: { median: number; count: number };
  width: number;
  height: number;
  pixelRatio: number;
  lost: boolean;
}

export interface Snapshot {
  hash: string;
  width: number;
  height: number;
  /** Fraction of pixels that differ from the corner pixel (the background). */
  nonBackground: number;
}

/**
 * What a figure's canvas does with input, declared by enableDrag / enableOrbit
 * (or a scene with keys of its own): the page turns it into the canvas's role,
 * its accessible description and the touch hint.
 */
export interface StageInput {
  /** Handles to drag (a touch on one drags it; elsewhere a swipe scrolls the page). */
  drag: boolean;
  /** A 3D view to orbit (on touch: a sideways drag; a vertical swipe scrolls). */
  orbit: boolean;
  /** Sentences saying which keys do what on the focused canvas. */
  keys: string[];
}

type StageEventMap = HTMLElementEventMap & { webglcontextlost: WebGLContextEvent; webglcontextrestored: WebGLContextEvent };

/** Counts shared by every stage of the page, for the tests' leak checks. */
export const stageStats = { active: 0, mounted: 0, disposed: 0, leakedGeometries: 0, leakedTextures: 0 };

/**
 * The page's WebGL2 context and renderer, one per antialias setting, made by
 * the first stage that needs it and kept for the page's life (its compiled
 * programs serve the next figures and remounts). It is never in the document:
 * a stage renders into the bottom-left corner of its drawing buffer (grown to
 * the largest figure) and copies that corner into the stage's canvas.
 */
export class SharedGL {
  readonly canvas = document.createElement('canvas');
  readonly renderer: WebGLRenderer;
  readonly stages = new Set<Stage>();
  lost = false;
  /** Kept from when the context lived (a lost context gives no extensions), for simulateLoss. */
  private loseExt: WEBGL_lose_context | null = null;
  /** Drawing buffer size in CSS px (the renderer's size). */
  private width = 0;
  private height = 0;

  private constructor(readonly antialias: boolean) {
    const gl = this.canvas.getContext('webgl2', { antialias, alpha: false, powerPreference: 'default' });
    if (!gl) throw new WebGL2Unavailable();
    this.renderer = new WebGLRenderer({ canvas: this.canvas, context: gl, antialias });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    this.canvas.addEventListener('webglcontextlost', (e) => {
      // preventDefault tells the browser we will handle a restore.
      e.preventDefault();
      this.lost = true;
      for (const s of this.stages) s.contextLost();
    });
    this.canvas.addEventListener('webglcontextrestored', () => {
      this.lost = false;
      for (const s of this.stages) s.contextRestored();
    });
  }

  private static readonly byAntialias = new Map<boolean, SharedGL>();

  /** The page's context for this setting; @throws WebGL2Unavailable */
  static get(antialias: boolean): SharedGL {
    let gl = SharedGL.byAntialias.get(antialias);
    if (!gl) {
      gl = new SharedGL(antialias);
      SharedGL.byAntialias.set(antialias, gl);
    }
    return gl;
  }

  /** How many WebGL contexts the page's figures hold (the tests check it stays at one per setting). */
  static contexts(): number {
    return SharedGL.byAntialias.size;
  }

  /** The tests' context loss: what the browser does when the GPU resets (WEBGL_lose_context). */
  static simulateLoss(lose: boolean): void {
    for (const gl of SharedGL.byAntialias.values()) {
      gl.loseExt ??= gl.renderer.getContext().getExtension('WEBGL_lose_context');
      if (lose) gl.loseExt?.loseContext();
      else gl.loseExt?.restoreContext();
    }
  }


  /** Grows the drawing buffer to hold a w × h figure (growing only: a resize reallocates it). */
  fit(w: number, h: number): void {
    if (w <= this.width && h <= this.height) return;
    this.width = Math.max(w, this.width);
    this.height = Math.max(h, this.height);
    this.renderer.setSize(this.width, this.height, false);
  }
}

export class Stage {
  readonly canvas: HTMLCanvasElement;
  readonly renderer: WebGLRenderer;
  width = 1;
  height = 1;
  private readonly gl: SharedGL;
  private readonly picture: CanvasRenderingContext2D;
  private scene: Scene<unknown> | null = null;
  private readonly resizeObserver: ResizeObserver;
  private readonly timings = new Float64Array(TIMING_WINDOW);
  private timingCount = 0;
  private readonly cleanups: (() => void)[] = [];
  private readonly resetters: (() => void)[] = [];
  /** Something changed since the last render (the canvas's picture is out of date). */
  private stale = true;
  private disposed = false;
  /** False while the figure is scrolled out of view: renders wait until it is back. */
  private visible = true;
  private missedFrame = false;
  /** The input this canvas takes (see declareInput). */
  readonly input: StageInput = { drag: false, orbit: false, keys: [] };
  /** Set by the page: called when declareInput changes what the canvas takes. */
  onInputChange: ((input: StageInput) => void) | null = null;
  /** Set by the page: says a short message politely to screen readers. */
  onAnnounce: ((message: string) => void) | null = null;
  /** How the last edit on the canvas was made: the page announces keyboard edits only. */
  lastInput: 'key' | 'pointer' | null = null;
  /** performance.now() of that input. */
  lastInputAt = -Infinity;

  /**
   * @param host element the canvas fills (its CSS size decides the canvas size)
   * @param label accessible name of the canvas
   * @param onStatus shows or clears a notice about the figure (context lost, …)
   * @throws WebGL2Unavailable when the browser gives no WebGL2 context
   */
  constructor(
    readonly host: HTMLElement,
    label: string,
    private readonly onStatus: (message: string | null) => void,
    options: StageOptions = {},
  ) {
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', label);
    canvas.tabIndex = 0;
    this.gl = SharedGL.get(options.antialias ?? true);
    const picture = canvas.getContext('2d', { alpha: false });
    if (!picture) throw new WebGL2Unavailable();
    this.picture = picture;
    this.canvas = canvas;
    this.renderer = this.gl.renderer;
    host.appendChild(canvas);
    this.gl.stages.add(this);
    if (this.gl.lost) this.contextLost();
    // Capture phase: recorded before any scene's own handler edits a parameter.
    const note = (how: 'key' | 'pointer') => {
      this.lastInput = how;
      this.lastInputAt = performance.now();
    };
    this.listen(canvas, 'keydown', () => note('key'), { capture: true });
    this.listen(canvas, 'pointerdown', () => note('pointer'), { capture: true });
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(host);
    this.resize();
    stageStats.active++;
    stageStats.mounted++;
  }

  /** True while the page's context is lost: nothing renders until it is restored. */
  get lost(): boolean {
    return this.gl.lost;
  }

  /** Called by SharedGL. */
  contextLost(): void {
    this.onStatus('The graphics context was lost (the GPU was reset or is busy). The figure will come back by itself.');
  }

  /** Called by SharedGL: the context is back, with every GPU resource to upload again (three.js does). */
  contextRestored(): void {
    this.onStatus(null);
    this.invalidate();
  }

  /** Adds a listener removed automatically on dispose. */
  listen<K extends keyof StageEventMap>(
    target: HTMLElement | Window,
    type: K,
    handler: (e: StageEventMap[K]) => void,
    options?: AddEventListenerOptions,
  ): void {
    target.addEventListener(type, handler as EventListener, options);
    this.cleanups.push(() => target.removeEventListener(type, handler as EventListener, options));
  }

  /**
   * Declares input the canvas takes (kit gestures call it; a scene with keys
   * of its own adds a sentence such as "Keys 1 to 4 pick a key."): the page
   * makes the canvas an interactive control and describes it.
   */
  declareInput(patch: Partial<Pick<StageInput, 'drag' | 'orbit'>> & { keys?: string }): void {
    if (patch.drag) this.input.drag = true;
    if (patch.orbit) this.input.orbit = true;
    if (patch.keys && !this.input.keys.includes(patch.keys)) this.input.keys.push(patch.keys);
    this.onInputChange?.(this.input);
  }

  /** Registers what Reset must undo beyond the parameters (a 3D view's camera); kit gestures call it. */
  onReset(restore: () => void): void {
    this.resetters.push(restore);
  }

  /** The page's Reset: every view back where it started, then a redraw. */
  resetView(): void {
    for (const r of this.resetters) r();
    this.invalidate();
  }

  /** A polite screen-reader message (after a keyboard edit); silent unless the page listens. */
  announce(message: string): void {
    this.onAnnounce?.(message);
  }

  setScene(scene: Scene<unknown>): void {
    this.scene = scene;
    this.invalidate();
  }

  /** Asks for a render in the next animation frame (coalesced). */
  invalidate(): void {
    this.stale = true;
    if (this.disposed) return;
    if (this.visible) requestRender(this);
    else this.missedFrame = true;
  }

  /** The page tells the stage whether its figure is on screen; an off-screen figure does not render. */
  setVisible(visible: boolean): void {
    if (visible === this.visible) return;
    this.visible = visible;
    if (visible && this.missedFrame) {
      this.missedFrame = false;
      this.invalidate();
    }
  }

  private resize(): void {
    const w = Math.max(1, Math.round(this.host.clientWidth));
    const h = Math.max(1, Math.round(this.host.clientHeight));
    if (w === this.width && h === this.height) return;
    this.width = w;
    this.height = h;
    // The drawing buffer size three.js's setSize would give a canvas of its own.
    const pr = this.renderer.getPixelRatio();
    this.canvas.width = Math.floor(w * pr);
    this.canvas.height = Math.floor(h * pr);
    this.invalidate();
  }

  /** Renders one frame now. Called by the loop; the tests call it through the hook. */
  renderNow(): void {
    if (this.lost || this.disposed || !this.scene) return;
    const t0 = performance.now();
    this.draw();
    this.picture.drawImage(this.gl.canvas, 0, this.gl.canvas.height - this.canvas.height, this.canvas.width, this.canvas.height, 0, 0, this.canvas.width, this.canvas.height);
    this.stale = false;
    this.timings[this.timingCount % TIMING_WINDOW] = performance.now() - t0;
    this.timingCount++;
  }

  /** Renders the scene into the bottom-left w × h corner of the shared buffer, as into a canvas of that size. */
  private draw(): void {
    const r = this.renderer;
    this.gl.fit(this.width, this.height);
    r.setRenderTarget(null);
    r.setScissorTest(false);
    r.setViewport(0, 0, this.width, this.height);
    r.setScissor(0, 0, this.width, this.height);
    this.scene!.render(r, this.width, this.height);
  }

  /** The picture the canvas shows (rendered first if something changed), hashed (FNV-1a). */
  snapshot(): Snapshot {
    if (this.stale) this.renderNow();
    const w = this.canvas.width;
    const h = this.canvas.height;
    // The canvas holds exactly the rendered pixels; nothing while the context is lost.
    const px = this.lost || !this.scene ? new Uint8ClampedArray(w * h * 4) : this.picture.getImageData(0, 0, w, h).data;
    let hash = 0x811c9dc5;
    let differ = 0;
    // Bottom row first, the order readPixels gives, so hashes stay those of earlier builds;
    // its first pixel is the background corner.
    const bottom = (h - 1) * w * 4;
    const r0 = px[bottom], g0 = px[bottom + 1], b0 = px[bottom + 2];
    for (let row = h - 1; row >= 0; row--) {
      for (let i = row * w * 4, end = i + w * 4; i < end; i += 4) {
        hash = Math.imul(hash ^ px[i], 16777619);
        hash = Math.imul(hash ^ px[i + 1], 16777619);
        hash = Math.imul(hash ^ px[i + 2], 16777619);
        if (px[i] !== r0 || px[i + 1] !== g0 || px[i + 2] !== b0) differ++;
      }
    }
    return { hash: (hash >>> 0).toString(16), width: w, height: h, nonBackground: differ / (w * h) };
  }

  /** A still image of the figure (print stylesheet, home page pictures). */
  toDataURL(): string {
    this.renderNow();
    return this.canvas.toDataURL('image/png');
  }

  info(): StageInfo {
    const n = Math.min(this.timingCount, TIMING_WINDOW);
    const sorted = Array.from(this.timings.subarray(0, n)).sort((a, b) => a - b);
    const i = this.renderer.info;
    return {
      memory: { geometries: i.memory.geometries, textures: i.memory.textures },
      render: { calls: i.render.calls, triangles: i.render.triangles, lines: i.render.lines, points: i.render.points },
      programs: i.programs?.length ?? 0,
      frameMs: { median: n ? sorted[n >> 1] : 0, count: this.timingCount },
      width: this.width,
      height: this.height,
      pixelRatio: this.renderer.getPixelRatio(),
      lost: this.lost,
    };
  }

  /**
   * Disposes the scene and frees the canvas. The context stays for the next
   * figure; when no stage uses it any more its GPU memory must be back to zero.
   */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    cancelRender(this);
    this.resizeObserver.disconnect();
    this.scene?.dispose();
    this.scene = null;
    this.gl.stages.delete(this);
    if (this.gl.stages.size === 0) {
      const mem = this.renderer.info.memory;
      stageStats.leakedGeometries += mem.geometries;
      stageStats.leakedTextures += mem.textures;
    }
    for (const c of this.cleanups.splice(0)) c();
    // Free the picture's memory now rather than at garbage collection.
    this.canvas.width = this.canvas.height = 0;
    this.canvas.remove();
    stageStats.active--;
    stageStats.disposed++;
  }
}
