/** What a figure says about its input (src/ui/a11y.ts): touch hint, description, keyboard-edit announcement. */
import { describe, expect, it } from 'vitest';
import { editAnnouncement, inputDescription, touchHint } from '../../src/ui/a11y';
import type { ParamSpec } from '../../src/ui/params';

describe('touchHint', () => {
  it('says which gesture does what, and that a swipe scrolls the page', () => {
    expect(touchHint({ drag: false, orbit: false })).toBe('');
    for (const input of [{ drag: true, orbit: false }, { drag: false, orbit: true }, { drag: true, orbit: true }]) {
      expect(touchHint(input)).toMatch(/scroll the page/);
    }
    expect(touchHint({ drag: false, orbit: true })).toMatch(/sideways/);
    expect(touchHint({ drag: true, orbit: false })).toMatch(/Touch a point/);
  });
});

describe('inputDescription', () => {
  it('says the figure is interactive and lists the keys the scene declared', () => {
    const d = inputDescription({ drag: false, orbit: true, keys: ['Left and right arrows turn the view around.'] });
    expect(d).toMatch(/^Interactive figure\./);
    expect(d).toContain('Left and right arrows turn the view around.');
    expect(inputDescription({ drag: true, orbit: false, keys: [] })).toMatch(/number fields/);
  });
});

describe('editAnnouncement', () => {
  const points: ParamSpec = {
    type: 'points',
    label: 'Keyframes',
    axes: ['time', 'x', 'y'],
    min: [0, -1, -1],
    max: [1, 1, 1],
    step: 0.01,
    minCount: 2,
    maxCount: 6,
    default: [[0, 0, 0], [1, 0, 0]],
  };
  it('names only the points that moved, with a true minus sign', () => {
    const s = editAnnouncement(points, [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [1, -0.25, 0.5]]);
    expect(s).toBe('Keyframes, 2: time 1.00, x −0.25, y 0.50.');
  });
  it('adds the readouts after the edit', () => {
    const range: ParamSpec = { type: 'range', label: 'Angle', min: 0, max: 180, step: 1, default: 0, unit: '°' };
    expect(editAnnouncement(range, 10, 11, [{ label: 'w', value: '0.99' }])).toBe('Angle: 11°. w 0.99.');
  });
  it('says "unchanged" when a key press moved nothing (a point at its limit)', () => {
    expect(editAnnouncement(points, [[0, 0, 0]], [[0, 0, 0]])).toBe('Keyframes, unchanged.');
  });
});
