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
