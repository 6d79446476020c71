/**
 * The renderer of a GPU kit page: a hidden 4 × 4 canvas (the passes draw into
 * render targets and are read back, never shown), pixel ratio 1. Not a page
 * itself: writeKitPages makes pages only of names that start with a letter.
 */
import { WebGLRenderer } from 'three';

export function kitRenderer(): WebGLRenderer {
  const canvas = document.createElement('canvas');
  canvas.width = 4;
  canvas.height = 4;
  canvas.setAttribute('aria-hidden', 'true');
  document.querySelector('main')!.append(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: false });
  renderer.setPixelRatio(1);
  return renderer;
}
