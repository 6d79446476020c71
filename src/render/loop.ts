/**
 * One animation loop for the whole page: the clock ticks, then every stage
 * that asked for a frame renders, in the same requestAnimationFrame. Nothing
 * runs while nothing moves (render on demand).
 */

export type TickListener = (dt: number) => void;

interface Renderable {
  renderNow(): void;
}

const dirty = new Set<Renderable>();
const tickListeners = new Set<TickListener>();
let rafId = 0;
let lastTime = -1;

/** Longest step one frame may take, so a background tab does not jump. */
const MAX_DT = 0.1;

/** Seconds of animation per real second (the time-scale control). */
export const clock = {
  playing: false,
  timeScale: 1,
  /** Listeners told whenever playing or timeScale changes (the transport UI). */
  changed: new Set<() => void>(),

  play(): void {
    if (this.playing) return;
    this.playing = true;
    lastTime = -1;
    schedule();
    notify();
  },
  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    notify();
  },
  setTimeScale(k: number): void {
    this.timeScale = Number.isFinite(k) && k > 0 ? k : 1;
    notify();
  },
  /** Advances by one frame of 1/60 s (times the time scale) while paused. */
  step(seconds = 1 / 60): void {
    for (const l of tickListeners) l(seconds * this.timeScale);
    schedule();
  },
  onTick(l: TickListener): () => void {
    tickListeners.add(l);
    return () => tickListeners.delete(l);
  },
};

function notify(): void {
  for (const l of clock.changed) l();
}

/** Asks for one render of `r` in the next animation frame. */
export function requestRender(r: Renderable): void {
  dirty.add(r);
  schedule();
}

export function cancelRender(r: Renderable): void {
  dirty.delete(r);
}

function schedule(): void {
  if (rafId === 0 && typeof requestAnimationFrame === 'function') rafId = requestAnimationFrame(onFrame);
}

function onFrame(now: number): void {
  rafId = 0;
  if (clock.playing) {
    const dt = lastTime < 0 ? 1 / 60 : Math.min(MAX_DT, (now - lastTime) / 1000);
    lastTime = now;
    const scaled = dt * clock.timeScale;
    for (const l of tickListeners) l(scaled);
  }
  // Iterate a snapshot: a render may request another frame.
  const list = [...dirty];
  dirty.clear();
  for (const r of list) r.renderNow();
  if (clock.playing) schedule();
}

/** Renders everything pending right now (the test hook's frame()). */
export function flushRenders(): void {
  const list = [...dirty];
  dirty.clear();
  for (const r of list) r.renderNow();
}
