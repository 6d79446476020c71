/**
 * Embed mode (?embed=1): the figure and its controls only, and its height
 * posted to the parent page as the message Canvas LMS and others listen for.
 */

export const FRAME_RESIZE_SUBJECT = 'lti.frameResize';

export function isEmbed(search: string): boolean {
  const v = new URLSearchParams(search).get('embed');
  return v === '1' || v === 'true';
}

/** Posts {subject: 'lti.frameResize', height} whenever the document height changes. */
export function postHeightToParent(): () => void {
  if (window.parent === window) return () => {};
  let last = -1;
  const post = () => {
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    // An object, never HTML; the parent decides what to do with it.
    window.parent.postMessage({ subject: FRAME_RESIZE_SUBJECT, height }, '*');
  };
  const ro = new ResizeObserver(post);
  ro.observe(document.documentElement);
  post();
  return () => ro.disconnect();
}

/** The iframe snippet an instructor pastes into a course page. */
export function embedSnippet(title: string, src: string, height: number): string {
  const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
  return `<iframe title="${esc(title)}" src="${esc(src)}" width="100%" height="${Math.round(height)}" style="border:0" loading="lazy" allow="fullscreen"></iframe>`;
}

/**
 * Frame width (CSS px) from which the embed layout puts the picture and the
 * controls side by side; site.css's `html.embed` block uses the same width
 * (40rem), and tests/ui/embed.test.ts checks the two agree.
 */
export const EMBED_SIDE_BY_SIDE_PX = 640;
/** Width of the controls column of the side-by-side embed (site.css: 20rem). */
export const EMBED_SIDE_PX = 320;
/** The snippet's height stays in this range: enough for a few controls, less than a laptop screen. */
export const EMBED_MIN_HEIGHT = 480;
export const EMBED_MAX_HEIGHT = 720;

/**
 * The iframe height (CSS px) for the embed layout at a frame `width`: the
 * picture at its 16:10 shape plus the page's padding, or stacked above a
 * band of controls on a narrow frame; clamped to [EMBED_MIN_HEIGHT,
 * EMBED_MAX_HEIGHT]. The layout fits whatever height the frame gets (the
 * controls scroll beside or under the picture), so this is a good default,
 * not a requirement. Non-finite or negative widths give the minimum.
 */
export function embedFrameHeight(width: number): number {
  if (!Number.isFinite(width) || width <= 0) return EMBED_MIN_HEIGHT;
  const padding = 16;
  const gap = 12;
  const h =
    width >= EMBED_SIDE_BY_SIDE_PX
      ? (width - 2 * padding - gap - EMBED_SIDE_PX) / 1.6 + 2 * padding
      : Math.min(width - 2 * padding, 360) * 0.75 + 260 + 2 * padding;
  return Math.round(Math.min(EMBED_MAX_HEIGHT, Math.max(EMBED_MIN_HEIGHT, h)));
}

/**
 * The values an embed snippet records: those of `values`, except that each
 * parameter a playing clock advances is put back to its default (toQuery
 * leaves defaults out), so the embed starts playing instead of freezing the
 * frame the instructor happened to copy. A paused clock's time is kept.
 */
export function embedValues<V extends Record<string, unknown>>(
  values: V,
  defaults: Readonly<Record<string, unknown>>,
  playingClockParams: readonly string[],
): V {
  const out = { ...values } as Record<string, unknown>;
  for (const k of playingClockParams) if (k in out && k in defaults) out[k] = defaults[k];
  return out as V;
}
