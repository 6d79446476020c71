import { FloatType, HalfFloatType, UnsignedByteType, type WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { createTarget, precisionOf, renderablePrecisions, targetSupport } from '../../../src/render/gpu/targets';

/** Only `extensions.has` is read: a renderer with just these extensions. */
const rendererWith = (...names: string[]) => ({ extensions: { has: (n: string) => names.includes(n) } }) as unknown as WebGLRenderer;

describe('render target precision', () => {
  it('offers float and half with EXT_color_buffer_float, half alone with the half extension, else bytes', () => {
    expect(renderablePrecisions(rendererWith('EXT_color_buffer_float'))).toEqual(['float', 'half', 'byte']);
    expect(renderablePrecisions(rendererWith('EXT_color_buffer_half_float'))).toEqual(['half', 'byte']);
    expect(renderablePrecisions(rendererWith())).toEqual(['byte']);
  });
  it('gives what was asked when it can, with no notice', () => {
    expect(targetSupport(rendererWith('EXT_color_buffer_float'), 'float')).toEqual({ wanted: 'float', precision: 'float', fallback: null });
    expect(targetSupport(rendererWith('EXT_color_buffer_float'), 'half').precision).toBe('half');
    expect(targetSupport(rendererWith(), 'byte').fallback).toBeNull();
  });
  it('falls back one step at a time and says what is lost', () => {
    const half = targetSupport(rendererWith('EXT_color_buffer_half_float'), 'float');
    expect(half.precision).toBe('half');
    expect(half.fallback).toMatch(/EXT_color_buffer_float.*16-bit float/);
    const byte = targetSupport(rendererWith(), 'float');
    expect(byte.precision).toBe('byte');
    expect(byte.fallback).toMatch(/8-bit.*clamped to \[0, 1\]/);
  });
  it('makes texel-exact targets of the asked type, never smaller than 1×1', () => {
    for (const [p, type] of [
      ['float', FloatType],
      ['half', HalfFloatType],
      ['byte', UnsignedByteType],
    ] as const) {
      const t = createTarget(0, 3, p, true);
      expect([t.width, t.height, t.texture.type, precisionOf(t), t.texture.generateMipmaps, t.depthBuffer]).toEqual([1, 3, type, p, false, true]);
      t.dispose();
    }
  });
});
