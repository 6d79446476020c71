/**
 * The stage owns one canvas and its WebGL2 renderer: size and pixel ratio,
 * render on demand, context loss and restore, disposal, and the test readback.
 * Scenes draw; they never touch these concerns.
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

export class Stage {
  readonly canvas: HTMLCanvasElement;
  readonly renderer: WebGLRenderer;
  width = 1;
  height = 1;
  lost = false;
  private scene: Scene<unknown> | null = null;
  private readonly resizeObserver: ResizeObserver;
  private readonly timings = new Float64Array(TIMING_WINDOW);
  private timingCount = 0;
  private readonly cleanups: (() => void)[] = [];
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
    const antialias = options.antialias ?? true;
    const gl = canvas.getContext('webgl2', { antialias, alpha: false, powerPreference: 'default' });
    if (!gl) throw new WebGL2Unavailable();
    this.canvas = canvas;
    host.appendChild(canvas);
    this.renderer = new WebGLRenderer({ canvas, context: gl, antialias });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    this.listen(canvas, 'webglcontextlost', (e) => {
      // preventDefault tells the browser we will handle a restore.
      e.preventDefault();
      this.lost = true;
      this.onStatus('The graphics context was lost (the GPU was reset or is busy). The figure will come back by itself.');
    });
    this.listen(canvas, 'webglcontextrestored', () => {
      this.lost = false;
      this.onStatus(null);
      this.invalidate();
    });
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
    this.renderer.setSize(w, h, false);
    this.invalidate();
  }

  /** Renders one frame now. Called by the loop; the tests call it through the hook. */
  renderNow(): void {
    if (this.lost || this.disposed || !this.scene) return;
    const t0 = performance.now();
    this.scene.render(this.renderer, this.width, this.height);
    this.timings[this.timingCount % TIMING_WINDOW] = performance.now() - t0;
    this.timingCount++;
  }

  /** Renders, then reads the pixels back and hashes them (FNV-1a). */
  snapshot(): Snapshot {
    this.renderNow();
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let hash = 0x811c9dc5;
    let differ = 0;
    const r0 = px[0], g0 = px[1], b0 = px[2];
    for (let i = 0; i < px.length; i += 4) {
      hash = Math.imul(hash ^ px[i], 16777619);
      hash = Math.imul(hash ^ px[i + 1], 16777619);
      hash = Math.imul(hash ^ px[i + 2], 16777619);
      if (px[i] !== r0 || px[i + 1] !== g0 || px[i + 2] !== b0) differ++;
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

  /** Disposes the scene, checks that its GPU memory went back to zero, and frees the context. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    cancelRender(this);
    this.resizeObserver.disconnect();
    this.scene?.dispose();
    this.scene = null;
    const mem = this.renderer.info.memory;
    stageStats.leakedGeometries += mem.geometries;
    stageStats.leakedTextures += mem.textures;
    for (const c of this.cleanups.splice(0)) c();
    this.renderer.dispose();
    // Without this the browser keeps the context until garbage collection and
    // warns "Too many active WebGL contexts" after a few remounts.
    this.renderer.forceContextLoss();
    this.canvas.remove();
    stageStats.active--;
    stageStats.disposed++;
  }
}
