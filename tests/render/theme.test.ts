import { describe, expect, it } from 'vitest';
import { contrast, css, darkPalette, lightPalette, palette, theme } from '../../src/render/theme';

const keys = Object.keys(lightPalette) as (keyof typeof lightPalette)[];
/** Colours that are backgrounds of a view (the scenes draw the other colours on them). */
const panels = ['panel', 'chartPanel', 'tintVermillion', 'tintGreen', 'tintBlue'] as const;
const faint = ['grid', 'faintGreen', 'faintBlue', 'plotGrid'] as const;
const drawn = ['ink', 'muted', 'axis', 'blue', 'orange', 'green', 'vermillion', 'purple', 'sky', 'yellow'] as const;

describe('figure themes', () => {
  it('the dark palette names the same colours as the light one', () => {
    expect(Object.keys(darkPalette).sort()).toEqual([...keys].sort());
  });
  it('every colour keeps at least its light-theme contrast against the dark background (the grid stays faint)', () => {
    for (const k of keys) {
      const light = contrast(lightPalette[k], lightPalette.background);
      const dark = contrast(darkPalette[k], darkPalette.background);
      if (k === 'grid') expect(dark, k).toBeGreaterThan(1.1), expect(dark, k).toBeLessThan(2);
      else expect(dark, k).toBeGreaterThanOrEqual(light);
    }
    expect(contrast(darkPalette.ink, darkPalette.background)).toBeGreaterThanOrEqual(7);
  });
  it('faint strokes and the plot grid stay faint in both themes', () => {
    for (const p of [lightPalette, darkPalette])
      for (const k of faint) expect(contrast(p[k], p.background), k).toBeLessThan(2);
  });
  it('panels stay backgrounds: barely set apart from the background, and everything drawn on them keeps its contrast', () => {
    for (const bg of panels) {
      for (const p of [lightPalette, darkPalette]) expect(contrast(p[bg], p.background), bg).toBeLessThan(1.25);
      for (const k of drawn) {
        const light = contrast(lightPalette[k], lightPalette[bg]);
        const dark = contrast(darkPalette[k], darkPalette[bg]);
        // Ink may lose a little on a dark panel but stays above AAA text contrast.
        expect(dark, `${k} on ${bg}`).toBeGreaterThanOrEqual(k === 'ink' ? Math.min(light, 7) : light);
      }
    }
  });
  it('contrast follows WCAG: black on white is 21, a colour on itself 1, symmetric', () => {
    expect(contrast(0x000000, 0xffffff)).toBeCloseTo(21, 6);
    expect(contrast(0x777777, 0x777777)).toBe(1);
    expect(contrast(0x0072b2, 0xffffff)).toBeCloseTo(contrast(0xffffff, 0x0072b2), 12);
    expect(contrast(0x0072b2, 0xffffff)).toBeCloseTo(5.2, 1);
  });
  it('Node (no window) gets the light theme', () => {
    expect(theme).toBe('light');
    expect(palette).toBe(lightPalette);
    expect(css(palette.blue)).toBe('#0072b2');
  });
});
