/**
 * Flat strips cleared straight into the canvas over (or between) the views,
 * for a figure's overlay(): a colour key along a view's edge, a playhead.
 * Clearing a scissored rectangle costs no geometry and no shader.
 */
import type { WebGLRenderer } from 'three';

/** Fills a rectangle (CSS px from the canvas's top left) with a colour. */
export function fillRect(renderer: WebGLRenderer, canvasHeight: number, x: number, y: number, w: number, h: number, color: number): void {
  renderer.setScissorTest(true);
  renderer.setScissor(x, canvasHeight - y - h, w, h);
  renderer.setViewport(x, canvasHeight - y - h, w, h);
  renderer.setClearColor(color, 1);
  renderer.clear(true, false, false);
  renderer.setScissorTest(false);
}

/** Height in CSS px of the time strip along the bottom edge of a figure. */
export const PLAYHEAD_PX = 4;

/**
 * A thin strip along the bottom of the canvas filled up to t ∈ [0, 1]: time
 * runs even when nothing in the figure moves, and the strip says so.
 */
export function drawPlayhead(renderer: WebGLRenderer, width: number, height: number, t: number, color: number, track: number): void {
  const filled = Math.round(Math.max(0, Math.min(1, t)) * width);
  fillRect(renderer, height, 0, height - PLAYHEAD_PX, width, PLAYHEAD_PX, track);
  if (filled > 0) fillRect(renderer, height, 0, height - PLAYHEAD_PX, filled, PLAYHEAD_PX, color);
}
