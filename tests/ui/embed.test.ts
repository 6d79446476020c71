/** Embed query handling (src/ui/embed.ts) in Node; the page's embed layout and frameResize stay in e2e. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { embedSnippet, FRAME_RESIZE_SUBJECT, isEmbed } from '../../src/ui/embed';
import { FC_PARAMS, SEED } from '../helpers/tolerance';

describe('isEmbed', () => {
  it('is on for embed=1 and embed=true only, the first embed key deciding', () => {
    for (const q of ['?embed=1', '?embed=true', 'embed=1', '?figure=x&embed=1', '?embed=1&embed=0']) expect(isEmbed(q), q).toBe(true);
    for (const q of ['', '?', '?embed', '?embed=', '?embed=0', '?embed=TRUE', '?embed=yes', '?embed=1 ', '?Embed=1', '?embed=0&embed=1', '?embed%3D1', '#embed=1']) {
      expect(isEmbed(q), q).toBe(false);
    }
    expect(isEmbed('?embed=%31')).toBe(true);
  });
  it(`agrees with "the first embed value is 1 or true" on any string (seed ${SEED})`, () => {
    const part = fc.oneof(fc.constantFrom('embed=1', 'embed=true', 'embed=0', 'embed=', 'embed', 'figure=x', '&', '=', '%', 'embed=%31'), fc.string({ maxLength: 12 }));
    fc.assert(
      fc.property(fc.array(part, { maxLength: 6 }), (parts) => {
        const q = `?${parts.join('&')}`;
        const first = new URLSearchParams(q).getAll('embed')[0];
        expect(isEmbed(q)).toBe(first === '1' || first === 'true');
      }),
      { ...FC_PARAMS, numRuns: 1000 },
    );
  });
});

describe('embedSnippet', () => {
  it('escapes the title and the address, so any text stays inside its attribute', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 40 }), fc.string({ maxLength: 40 }), fc.integer({ min: 0, max: 5000 }), (title, src, h) => {
        const html = embedSnippet(title, src, h);
        // Exactly the attributes we wrote: no quote or tag escapes from a value.
        expect(html.match(/"/g)?.length).toBe(14);
        expect(html.match(/</g)?.length).toBe(2);
        expect(html).toMatch(/^<iframe title="[^"<]*" src="[^"<]*" width="100%" height="\d+" style="border:0" loading="lazy" allow="fullscreen"><\/iframe>$/);
        const unescape = (s: string) => s.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&amp;/g, '&');
        expect(unescape(/title="([^"]*)"/.exec(html)![1])).toBe(title);
        expect(unescape(/src="([^"]*)"/.exec(html)![1])).toBe(src);
      }),
      FC_PARAMS,
    );
    expect(embedSnippet('A', 'u', 480.6)).toContain('height="481"');
  });
  it('posts the subject Canvas LMS listens for', () => {
    expect(FRAME_RESIZE_SUBJECT).toBe('lti.frameResize');
  });
});
