/**
 * The fitted embed layout's pure parts (src/ui/embed.ts): the snippet's
 * height, the state an embed records while a clock plays, and the agreement
 * of the layout's constants with site.css. The layout itself is checked in
 * e2e/generic.spec.ts's embed test (an 800 × 500 frame).
 */
import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EMBED_MAX_HEIGHT,
  EMBED_MIN_HEIGHT,
  EMBED_SIDE_BY_SIDE_PX,
  EMBED_SIDE_PX,
  embedFrameHeight,
  embedSnippet,
  embedValues,
} from '../../src/ui/embed';
import { defaults, parseQuery, toQuery, type Schema } from '../../src/ui/params';
import { FC_PARAMS } from '../helpers/tolerance';

describe('embedFrameHeight', () => {
  it('stays in [min, max] for any width, and is the minimum for widths that are not lengths', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: false }), (w) => {
        const h = embedFrameHeight(w);
        expect(Number.isInteger(h)).toBe(true);
        expect(h).toBeGreaterThanOrEqual(EMBED_MIN_HEIGHT);
        expect(h).toBeLessThanOrEqual(EMBED_MAX_HEIGHT);
      }),
      FC_PARAMS,
    );
    for (const w of [NaN, Infinity, -Infinity, 0, -5]) expect(embedFrameHeight(w), String(w)).toBe(EMBED_MIN_HEIGHT);
  });
  it('gives a wide frame the picture at 16:10 beside a 20rem column: 1200 px → 555 px, not the page figure height', () => {
    // (1200 − 2·16 − 12 − 320) / 1.6 + 2·16 = 554.5
    expect(embedFrameHeight(1200)).toBe(555);
    // An 800 px column: the picture is shorter than the minimum, so the controls get the minimum.
    expect(embedFrameHeight(800)).toBe(EMBED_MIN_HEIGHT);
    // Past the maximum, the frame stops growing (a laptop screen is about 720 px).
    expect(embedFrameHeight(2400)).toBe(EMBED_MAX_HEIGHT);
  });
  it('grows with the width within each layout', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 3000 }), fc.integer({ min: 0, max: 500 }), (w, dw) => {
        const sameLayout = w >= EMBED_SIDE_BY_SIDE_PX === w + dw >= EMBED_SIDE_BY_SIDE_PX;
        if (sameLayout) expect(embedFrameHeight(w + dw)).toBeGreaterThanOrEqual(embedFrameHeight(w));
      }),
      FC_PARAMS,
    );
  });
  it('stacks a phone-width frame: picture then a band of controls (390 px → 561 px)', () => {
    // min(358, 360) · 0.75 + 260 + 32 = 560.5
    expect(embedFrameHeight(390)).toBe(561);
  });
  it('goes into the snippet rounded', () => {
    expect(embedSnippet('A', 'u', embedFrameHeight(1200))).toContain('height="555"');
  });
});

describe('site.css agrees with the embed constants', () => {
  const css = readFileSync(new URL('../../src/ui/site.css', import.meta.url), 'utf8');
  it('switches to side by side at EMBED_SIDE_BY_SIDE_PX, with an EMBED_SIDE_PX column', () => {
    const m = /@media \(min-width: ([\d.]+)rem\) \{\s*html\.embed \.figure-body \{[^}]*grid-template-columns: minmax\(0, 1fr\) ([\d.]+)rem/.exec(css);
    expect(m, 'the side-by-side html.embed block').not.toBeNull();
    expect(Number(m![1]) * 16).toBe(EMBED_SIDE_BY_SIDE_PX);
    expect(Number(m![2]) * 16).toBe(EMBED_SIDE_PX);
  });
  it('lets the browser pan a figure vertically (a swipe on a figure scrolls the page)', () => {
    const rules = [...css.matchAll(/\.figure-stage canvas \{[^}]*touch-action: ([^;]+);/g)].map((r) => r[1]);
    expect(rules.at(-1)).toMatch(/pan-y/);
  });
});

describe('embedValues: the state an embed snippet records', () => {
  const schema = {
    t: { type: 'range', label: 't', min: 0, max: 1, step: 0.01, default: 0 },
    angle: { type: 'range', label: 'angle', min: 0, max: 180, step: 1, default: 90 },
  } as const satisfies Schema;
  const d = defaults(schema);

  it('leaves out the time of a playing clock, keeps every other value', () => {
    const values = { t: 0.37, angle: 45 };
    const q = toQuery(schema, embedValues(values, d, ['t']));
    expect(q).toBe('angle=45');
    expect(parseQuery(schema, `?${q}`).values).toEqual({ t: 0, angle: 45 });
    // The page's own state is not touched.
    expect(values).toEqual({ t: 0.37, angle: 45 });
  });
  it('keeps the time of a paused clock (the instructor chose that frame)', () => {
    expect(toQuery(schema, embedValues({ t: 0.37, angle: 45 }, d, []))).toBe('t=0.37&angle=45');
  });
  it('ignores a clock parameter the schema does not have', () => {
    expect(embedValues({ t: 0.5, angle: 10 }, d, ['nope'])).toEqual({ t: 0.5, angle: 10 });
  });
});
