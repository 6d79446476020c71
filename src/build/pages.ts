/**
 * Lesson discovery and page generation: one fold over lessons/<slug>/.
 * Writes index.html (the course home) and lessons/<slug>/index.html and
 * oembed.json; those files are build output (git-ignored), never edited.
 */
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { renderLessonBody } from './markdown.ts';

export interface LessonMeta {
  slug: string;
  title: string;
  summary: string;
  order: number;
  /** Path of lesson.md, for error messages. */
  file: string;
  body: string;
  hasCover: boolean;
}

export const SITE_TITLE = 'Basic Animation';

/**
 * Strict Content-Security-Policy of every built page: no inline script, no
 * eval, no inline style. (frame-ancestors cannot be set from a meta tag; a
 * host that wants it sets it as a header.)
 */
export const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'self'",
].join('; ');

/** Parses `---\nkey: value\n---` frontmatter (flat string and number values). */
export function parseFrontmatter(text: string, file: string): { data: Record<string, string>; body: string } {
  const m = /^---\r?\n([\s\S]*?)\r?\n---\r?\n?/.exec(text);
  if (!m) throw new Error(`${file}: must start with frontmatter (--- title, summary, order ---)`);
  const data: Record<string, string> = {};
  for (const line of m[1].split(/\r?\n/)) {
    if (!line.trim() || line.trim().startsWith('#')) continue;
    const kv = /^([a-zA-Z]+):\s*(.*)$/.exec(line);
    if (!kv) throw new Error(`${file}: cannot read frontmatter line "${line}"`);
    data[kv[1]] = kv[2].replace(/^"(.*)"$/, '$1');
  }
  return { data, body: text.slice(m[0].length) };
}

export function discoverLessons(root: string): LessonMeta[] {
  const dir = join(root, 'lessons');
  if (!existsSync(dir)) return [];
  const lessons: LessonMeta[] = [];
  for (const slug of readdirSync(dir).sort()) {
    const file = join(dir, slug, 'lesson.md');
    if (!existsSync(file)) continue;
    if (!/^[a-z][a-z0-9-]*$/.test(slug)) throw new Error(`lessons/${slug}: a slug is lowercase letters, digits and dashes`);
    if (!existsSync(join(dir, slug, 'lesson.ts'))) throw new Error(`lessons/${slug}: has lesson.md but no lesson.ts`);
    const { data, body } = parseFrontmatter(readFileSync(file, 'utf8'), `lessons/${slug}/lesson.md`);
    for (const key of ['title', 'summary', 'order']) {
      if (!data[key]) throw new Error(`lessons/${slug}/lesson.md: frontmatter needs "${key}"`);
    }
    const order = Number(data.order);
    if (!Number.isFinite(order)) throw new Error(`lessons/${slug}/lesson.md: order must be a number`);
    lessons.push({
      slug,
      title: data.title,
      summary: data.summary,
      order,
      file: `lessons/${slug}/lesson.md`,
      body,
      hasCover: existsSync(join(dir, slug, 'cover.svg')),
    });
  }
  return lessons.sort((a, b) => a.order - b.order || a.slug.localeCompare(b.slug));
}

export const escapeHtml = (s: string) =>
  s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The dev server injects styles inline for hot reload, so only built pages carry the CSP. */
let withCsp = true;

function head(title: string, description: string, extra = ''): string {
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
${withCsp ? `<meta http-equiv="Content-Security-Policy" content="${CSP}">` : ''}
<title>${escapeHtml(title)}</title>
<meta name="description" content="${escapeHtml(description)}">
<link rel="icon" href="data:,">
<link rel="stylesheet" href="/src/ui/site.css">
${extra}</head>`;
}

function header(homeHref: string): string {
  return `<a class="skip-link" href="#main">Skip to the content</a>
<header class="site-header"><a class="site-title" href="${homeHref}">${SITE_TITLE}</a>
<span class="site-tagline">how computer animation works, with the real algorithms</span></header>`;
}

const footer = `<footer class="site-footer"><p>Basic Animation is an open-source course. Every figure runs the tested code it shows; every state is a link you can share.</p></footer>`;

export function homePage(lessons: LessonMeta[]): string {
  const cards = lessons
    .map(
      (l, i) => `<li class="lesson-card">
<a href="./lessons/${l.slug}/">
${l.hasCover ? `<img src="/lessons/${l.slug}/cover.svg" alt="" width="320" height="180">` : ''}
<span class="lesson-number">Lesson ${i + 1}</span>
<span class="lesson-card-title">${escapeHtml(l.title)}</span>
</a>
<p>${escapeHtml(l.summary)}</p>
</li>`,
    )
    .join('\n');
  return `${head(SITE_TITLE, 'An interactive course on how computer animation works.')}
<body class="home">
${header('./')}
<main id="main">
<h1>${SITE_TITLE}</h1>
<p class="intro">Animation is numbers that change over time. Each lesson here is one idea from a first course in computer animation,
with a figure you can play with, the math typeset next to it, and the exact, tested code that computes every frame.
Drag, scrub, and break things on purpose: every state is a link you can share, and every figure can be embedded in your own course page.</p>
<h2>Lessons</h2>
<ol class="lesson-list">
${cards}
</ol>
</main>
${footer}
</body>
</html>
`;
}

export function lessonPage(lesson: LessonMeta, lessons: LessonMeta[], root: string): { html: string; figures: string[] } {
  const rendered = renderLessonBody(lesson.body, { root, file: lesson.file });
  if (/\sstyle="/.test(rendered.html)) {
    throw new Error(`${lesson.file}: the rendered prose has an inline style attribute, which the CSP blocks`);
  }
  const i = lessons.indexOf(lesson);
  const prev = lessons[i - 1];
  const next = lessons[i + 1];
  const pager = `<nav class="pager" aria-label="Previous and next lesson">
${prev ? `<a rel="prev" href="../${prev.slug}/"><span>Previous</span> ${escapeHtml(prev.title)}</a>` : '<span></span>'}
${next ? `<a rel="next" href="../${next.slug}/"><span>Next</span> ${escapeHtml(next.title)}</a>` : '<span></span>'}
</nav>`;
  const html = `${head(
    `${lesson.title} · ${SITE_TITLE}`,
    lesson.summary,
    `<link vite-ignore rel="alternate" type="application/json+oembed" href="./oembed.json" title="${escapeHtml(lesson.title)}">\n`,
  )}
<body class="lesson-page">
${header('../../')}
<main id="main" class="lesson" data-lesson="${lesson.slug}" data-figures="${rendered.figures.join(' ')}">
<article>
<p class="lesson-number">Lesson ${i + 1} of ${lessons.length}</p>
<h1>${escapeHtml(lesson.title)}</h1>
<p class="lesson-summary">${escapeHtml(lesson.summary)}</p>
<div class="notices" data-notices role="status" aria-live="polite"></div>
${rendered.html}
</article>
${pager}
</main>
${footer}
<script type="module">
import lesson from './lesson.ts';
import { mountLessonPage } from '/src/ui/page.ts';
mountLessonPage(lesson);
</script>
</body>
</html>
`;
  return { html, figures: rendered.figures };
}

/** oEmbed (type "rich"): the iframe snippet of the lesson's first figure. */
export function oembed(lesson: LessonMeta, courseUrl: string): string {
  const src = `${courseUrl.replace(/\/?$/, '/')}lessons/${lesson.slug}/?embed=1`;
  return JSON.stringify(
    {
      version: '1.0',
      type: 'rich',
      provider_name: SITE_TITLE,
      title: lesson.title,
      width: 720,
      height: 560,
      html: `<iframe title="${escapeHtml(lesson.title)}" src="${escapeHtml(src)}" width="720" height="560" loading="lazy" allow="fullscreen"></iframe>`,
    },
    null,
    2,
  );
}

/** Writes every generated page; returns the HTML entry files for the build. */
export function writePages(
  root: string,
  courseUrl: string,
  csp = true,
): { inputs: Record<string, string>; lessons: LessonMeta[] } {
  withCsp = csp;
  const lessons = discoverLessons(root);
  const inputs: Record<string, string> = { home: join(root, 'index.html') };
  writeFileSync(inputs.home, homePage(lessons));
  for (const l of lessons) {
    const { html } = lessonPage(l, lessons, root);
    const file = join(root, 'lessons', l.slug, 'index.html');
    writeFileSync(file, html);
    writeFileSync(join(root, 'lessons', l.slug, 'oembed.json'), oembed(l, courseUrl));
    inputs[`lessons/${l.slug}`] = file;
  }
  return { inputs, lessons };
}

/**
 * Kit test pages: e2e/kit/<name>.ts becomes e2e/kit/<name>.html, a bare page
 * under the same CSP as a lesson that runs the entry (render-layer code driven
 * by an e2e spec through a hook such as window.__kit). Built only when
 * COURSE_KIT_PAGES=1, so the published site never carries them.
 */
export function writeKitPages(root: string, csp = true): Record<string, string> {
  withCsp = csp;
  const dir = join(root, 'e2e', 'kit');
  const inputs: Record<string, string> = {};
  if (!existsSync(dir)) return inputs;
  for (const entry of readdirSync(dir).sort()) {
    const m = /^([a-z][a-z0-9-]*)\.ts$/.exec(entry);
    if (!m) continue;
    const file = join(dir, `${m[1]}.html`);
    writeFileSync(
      file,
      `${head(`Kit test: ${m[1]} · ${SITE_TITLE}`, `Test page of the figure kit: ${m[1]}`)}
<body class="kit-page">
<main id="main" data-kit="${m[1]}"><h1>Kit test: ${escapeHtml(m[1])}</h1></main>
<script type="module" src="./${entry}"></script>
</body>
</html>
`,
    );
    inputs[`e2e/kit/${m[1]}`] = file;
  }
  return inputs;
}
