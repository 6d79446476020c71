/**
 * Lesson discovery and page generation: one fold over lessons/<slug>/.
 * Writes index.html (the course home) and lessons/<slug>/index.html and
 * oembed.json; those files are build output (git-ignored), never edited.
 */
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { renderLessonBody, wholeFilePath, type ExerciseText, type RenderContext, type RenderedLesson } from './markdown.ts';
import { exercises } from '../exercises/index.ts';
import { exerciseProgressId } from '../ui/progress.ts';
import { repositoryFiles } from './source.ts';

export interface LessonMeta {
  slug: string;
  title: string;
  summary: string;
  order: number;
  /** Path of lesson.md, for error messages. */
  file: string;
  body: string;
  hasCover: boolean;
  /** Slugs of the lessons to read first (frontmatter `prerequisites: a, b`), checked to exist. */
  prerequisites: string[];
}

/** Where the code lives, from package.json (`repository`, `license`); absent fields link nothing. */
export interface SiteInfo {
  repository?: string;
  license?: string;
  /** The site carries its code, file by file, on the code page (code/). */
  code?: boolean;
}

/** Reading speed for technical prose with math and figures, words a minute (slower than the ~240 of light reading). */
export const WORDS_PER_MINUTE = 180;

/** Minutes to read a lesson of `words` words, rounded up, at least 1. */
export function readingMinutes(words: number): number {
  return Math.max(1, Math.ceil(words / WORDS_PER_MINUTE));
}

/**
 * Reads the repository URL and licence from package.json; COURSE_REPO_URL (set
 * where the site is deployed) names the repository when package.json does not.
 * Only an http(s) repository URL is linked.
 */
export function siteInfo(root: string, repoUrl = process.env.COURSE_REPO_URL): SiteInfo {
  const file = join(root, 'package.json');
  if (!existsSync(file)) return {};
  const pkg = JSON.parse(readFileSync(file, 'utf8')) as { repository?: string | { url?: string }; license?: string };
  const raw = repoUrl || (typeof pkg.repository === 'string' ? pkg.repository : pkg.repository?.url);
  const url = raw?.replace(/^git\+/, '').replace(/\.git$/, '');
  const license = pkg.license && pkg.license !== 'UNLICENSED' ? pkg.license : undefined;
  return { repository: url && /^https?:\/\//.test(url) ? url : undefined, license };
}

export const SITE_TITLE = 'Basic Animation';

/**
 * Strict Content-Security-Policy of every built page: no inline script, no
 * eval, no inline style; no <base> and no form (the site has neither); Trusted
 * Types for every script sink, with one policy (src/ui/offline.ts, which
 * accepts only the site's sw.js). It is a meta tag, so frame-ancestors,
 * sandbox and report-uri would be ignored: a host that wants them sends a header.
 */
export const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
  "require-trusted-types-for 'script'",
  'trusted-types course-sw',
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
      prerequisites: (data.prerequisites ?? '').split(',').map((x) => x.trim()).filter(Boolean),
    });
  }
  for (const l of lessons) {
    for (const p of l.prerequisites) {
      if (p === l.slug || !lessons.some((o) => o.slug === p)) throw new Error(`${l.file}: prerequisite "${p}" is not another lesson's slug`);
    }
  }
  return lessons.sort((a, b) => a.order - b.order || a.slug.localeCompare(b.slug));
}

export const escapeHtml = (s: string) =>
  s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The dev server injects styles inline for hot reload, so only built pages carry the CSP. */
let withCsp = true;

/** Theme colour of the manifest and the browser's toolbar: the header's --panel in site.css. */
export const THEME_COLOR = '#f3f1ea';

/** `root`: the site root relative to the page ('./' for the home page), where the manifest lives. */
function head(title: string, description: string, extra = '', root = './'): string {
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
${withCsp ? `<meta http-equiv="Content-Security-Policy" content="${CSP}">` : ''}
<title>${escapeHtml(title)}</title>
<meta name="description" content="${escapeHtml(description)}">
<link rel="icon" href="data:,">
<link vite-ignore rel="manifest" href="${root}manifest.webmanifest">
<meta name="theme-color" content="${THEME_COLOR}">
<link rel="stylesheet" href="/src/ui/site.css">
${extra}</head>`;
}

/**
 * The header: the course title and a menu of every lesson (a <details>, so it
 * opens without JavaScript). `current` marks the lesson being read.
 */
function header(homeHref: string, lessons: LessonMeta[], current?: LessonMeta): string {
  const items = lessons
    .map(
      (l, i) =>
        `<li><a href="${homeHref}lessons/${l.slug}/"${l === current ? ' aria-current="page"' : ''}>${i + 1}. ${escapeHtml(l.title)}</a></li>`,
    )
    .join('');
  const menu = lessons.length
    ? `<nav class="site-menu" aria-label="Lessons"><details><summary>Lessons</summary><ol>${items}</ol></details></nav>`
    : '';
  return `<a class="skip-link" href="#main">Skip to the content</a>
<header class="site-header"><a class="site-title" href="${homeHref}">${SITE_TITLE}</a>
<span class="site-tagline">how computer animation works, with the real algorithms</span>${menu}</header>`;
}

/** `root`: the site root relative to the page, where the build puts LICENSE.txt. */
export function footer(site: SiteInfo, root = './'): string {
  const links = [
    site.code ? `<a href="${root}code/">The code, file by file</a>` : '',
    site.repository ? `<a href="${escapeHtml(site.repository)}">The source code</a>` : '',
    site.license ? `Licence: <a href="${root}LICENSE.txt">${escapeHtml(site.license)}</a>` : '',
  ].filter(Boolean);
  return `<footer class="site-footer"><p>Basic Animation is an open-source course. Every figure runs the tested code it shows; every state is a link you can share.</p>${
    links.length ? `\n<p class="site-source">${links.join(' · ')}</p>` : ''
  }</footer>`;
}

/** An exercise's text for its `::: exercise <id>` block (src/exercises is its one source). */
export function exerciseText(id: string): ExerciseText | undefined {
  const e = exercises.find((x) => x.id === id);
  return e && { name: e.signature.name, params: e.signature.params, task: e.task, starter: e.starter };
}

/** How the site renders a lesson's prose (tests render fragments without the exercises). */
export const renderContext = (root: string, file: string): RenderContext => ({ root, file, exercise: exerciseText });

/** What the home page's cards show of each lesson, taken from its rendered prose. */
export interface LessonFacts {
  minutes: number;
  questions: number;
  /** The questions' stable ids: the card counts only the answers kept for questions the lesson still asks. */
  questionIds: string[];
}

export function lessonFacts(r: RenderedLesson): LessonFacts {
  // A passed exercise counts on the card beside the answers (progress.ts keeps both under these ids).
  return { minutes: readingMinutes(r.words), questions: r.questions, questionIds: [...r.questionIds, ...r.exercises.map(exerciseProgressId)] };
}

export function homePage(lessons: LessonMeta[], facts: Map<string, LessonFacts> = new Map(), site: SiteInfo = {}): string {
  const titleOf = (slug: string) => lessons.find((l) => l.slug === slug)?.title ?? slug;
  const cards = lessons
    .map((l, i) => {
      const f = facts.get(l.slug);
      const meta = [
        f ? `<span class="card-time">${f.minutes} min read</span>` : '',
        f?.questions ? `<span class="card-questions">${f.questions} question${f.questions === 1 ? '' : 's'}</span>` : '',
      ].filter(Boolean);
      const before = l.prerequisites.length
        ? // Text, not links: each card holds one link, its lesson's.
          `<p class="card-prereq">Read first: ${l.prerequisites.map((p) => escapeHtml(titleOf(p))).join(', ')}</p>`
        : '';
      return `<li class="lesson-card">
<a href="./lessons/${l.slug}/">
${l.hasCover ? `<img src="/lessons/${l.slug}/cover.svg" alt="" width="320" height="180">` : ''}
<span class="lesson-number">Lesson ${i + 1}</span>
<span class="lesson-card-title">${escapeHtml(l.title)}</span>
</a>
<p>${escapeHtml(l.summary)}</p>
${meta.length ? `<p class="card-meta">${meta.join(' · ')}</p>` : ''}
${before}
<p class="card-progress" data-progress="${l.slug}" data-questions="${f?.questionIds.join(' ') ?? ''}" hidden></p>
</li>`;
    })
    .join('\n');
  return `${head(SITE_TITLE, 'An interactive course on how computer animation works.')}
<body class="home">
${header('./', lessons)}
<main id="main">
<h1>${SITE_TITLE}</h1>
<p class="intro">Animation is numbers that change over time. Each lesson here is one idea from a first course in computer animation,
with a figure you can play with, the math typeset next to it, and the exact, tested code that computes every frame.
Drag, scrub, and break things on purpose: every state is a link you can share, and every figure can be embedded in your own course page.</p>
<h2>Lessons</h2>
<ol class="lesson-list">
${cards}
</ol>
<p class="progress-clear-all" hidden><button type="button" data-clear-progress>Forget my answers in every lesson</button></p>
</main>
${footer(site)}
<script type="module">
import { showProgressOnCards } from '/src/ui/progress.ts';
import { registerOffline } from '/src/ui/offline.ts';
showProgressOnCards(document);
registerOffline();
</script>
</body>
</html>
`;
}

export function lessonPage(
  lesson: LessonMeta,
  lessons: LessonMeta[],
  root: string,
  rendered: RenderedLesson = renderLessonBody(lesson.body, renderContext(root, lesson.file)),
  site: SiteInfo = {},
): { html: string; figures: string[] } {
  if (/\sstyle="/.test(rendered.html)) {
    throw new Error(`${lesson.file}: the rendered prose has an inline style attribute, which the CSP blocks`);
  }
  const i = lessons.indexOf(lesson);
  const prev = lessons[i - 1];
  const next = lessons[i + 1];
  const pager = `<nav class="pager" aria-label="Previous and next lesson">
${prev ? `<a rel="prev" href="../${prev.slug}/"><span>Previous</span> ${escapeHtml(prev.title)}</a>` : '<span></span>'}
${next ? `<a rel="next" href="../${next.slug}/"><span>Next</span> ${escapeHtml(next.title)}</a>` : `<a class="pager-home" href="../../"><span>Next</span> All lessons (the course home)</a>`}
</nav>`;
  const toc = rendered.headings.length
    ? `<nav class="toc" aria-label="Contents"><p class="toc-title">On this page</p><ol>${rendered.headings
        .map((h) => `<li><a href="#${h.id}">${h.text}</a></li>`)
        .join('')}</ol></nav>`
    : '';
  const minutes = readingMinutes(rendered.words);
  const prereq = lesson.prerequisites.length
    ? ` · Read first: ${lesson.prerequisites
        .map((p) => `<a href="../${p}/">${escapeHtml(lessons.find((l) => l.slug === p)!.title)}</a>`)
        .join(', ')}`
    : '';
  const html = `${head(
    `${lesson.title} · ${SITE_TITLE}`,
    lesson.summary,
    // The first link is what oEmbed consumers read (the first figure); one more per figure, for tools that list them.
    `<link vite-ignore rel="alternate" type="application/json+oembed" href="./oembed.json" title="${escapeHtml(lesson.title)}">\n` +
      rendered.figures
        .map((f) => `<link vite-ignore rel="alternate" type="application/json+oembed" href="./oembed/${f}.json" title="${escapeHtml(lesson.title)}: figure ${f}">\n`)
        .join(''),
    '../../',
  )}
<body class="lesson-page">
${header('../../', lessons, lesson)}
<main id="main" class="lesson" data-lesson="${lesson.slug}" data-figures="${rendered.figures.join(' ')}">
<article>
<p class="lesson-number">Lesson ${i + 1} of ${lessons.length}</p>
<h1>${escapeHtml(lesson.title)}</h1>
<p class="lesson-summary">${escapeHtml(lesson.summary)}</p>
<p class="lesson-meta">${minutes} min read${rendered.questions ? ` · ${rendered.questions} question${rendered.questions === 1 ? '' : 's'}` : ''}${prereq}</p>
<p class="lesson-progress" data-lesson-progress hidden></p>
${toc}
<div class="notices" data-notices role="status" aria-live="polite"></div>
${rendered.html}
</article>
${pager}
</main>
${footer(site, '../../')}
<script type="module">
import lesson from './lesson.ts';
import { mountLessonPage } from '/src/ui/page.ts';
import { preparePrint } from '/src/ui/print.ts';
import { registerOffline } from '/src/ui/offline.ts';
mountLessonPage(lesson);
preparePrint(document);
registerOffline();
</script>
</body>
</html>
`;
  return { html, figures: rendered.figures };
}

/** Size of the frame an oEmbed consumer gets: the embed layout fits it (figure and controls side by side). */
export const OEMBED_WIDTH = 800;
export const OEMBED_HEIGHT = 500;

/**
 * The course's absolute base URL from COURSE_URL, ending in "/"; undefined when
 * unset (oEmbed documents then carry root-relative-free relative URLs, which
 * only work on the course's own pages). A value that is not an absolute
 * http(s) URL fails the build with a message, rather than shipping bad embeds.
 */
export function courseBase(courseUrl: string | undefined): string | undefined {
  if (courseUrl === undefined || courseUrl === '') return undefined;
  let u: URL;
  try {
    u = new URL(courseUrl);
  } catch {
    throw new Error(`COURSE_URL="${courseUrl}" is not an absolute URL (write it as https://your.host/course/)`);
  }
  if (u.protocol !== 'https:' && u.protocol !== 'http:') throw new Error(`COURSE_URL="${courseUrl}" must start with https:// or http://`);
  return u.href.replace(/[?#].*$/, '').replace(/\/?$/, '/');
}

/** Where a figure's oEmbed document is written, from the course root. */
export const oembedPath = (slug: string, figure: string) => `lessons/${slug}/oembed/${figure}.json`;

/**
 * oEmbed (type "rich") of one figure: its embed iframe (`?embed=1&figure=<id>`,
 * the figure's default state), absolute when the course URL is known.
 */
export function oembed(lesson: LessonMeta, figure: string, base: string | undefined, relativeRoot = '../../../'): string {
  // Without a base, relative to the document itself (lessons/<slug>/oembed/<figure>.json by default).
  const page = `${base ?? relativeRoot}lessons/${lesson.slug}/`;
  const src = `${page}?embed=1&figure=${figure}`;
  const title = `${lesson.title}: figure “${figure}”`;
  return JSON.stringify(
    {
      version: '1.0',
      type: 'rich',
      provider_name: SITE_TITLE,
      ...(base ? { provider_url: base } : {}),
      title,
      width: OEMBED_WIDTH,
      height: OEMBED_HEIGHT,
      html: `<iframe title="${escapeHtml(title)}" src="${escapeHtml(src)}" width="${OEMBED_WIDTH}" height="${OEMBED_HEIGHT}" loading="lazy" allow="fullscreen"></iframe>`,
      // Not in the oEmbed spec (extra fields are allowed): which figure, and the page it comes from.
      figure,
      lesson_url: `${page}#figure-${figure}`,
    },
    null,
    2,
  );
}

/** Top folders of the code page, in the order of the layers, with what each holds. */
const CODE_SECTIONS: [string, string][] = [
  ['src/core', 'the math: pure functions in Node, each with its tests in tests/core'],
  ['src/render', 'WebGL2 through three.js: the stage, the clocks, the figure kit, GPU passes'],
  ['src/ui', 'the page: parameter schema, controls, URL state, embeds, plots, questions'],
  ['src/build', 'the build: lesson pages, Markdown and math, listings'],
  ['src/sw', 'the offline service worker'],
  ['lessons', 'one folder per lesson: prose, schema, scenes'],
  ['tests', 'unit tests (vitest, Node)'],
  ['e2e', 'browser tests (Playwright, headless Chromium)'],
  ['bench', 'benchmarks against peers in the same run'],
  ['', 'everything else: scripts, docs, configuration'],
];

/**
 * The code page (code/index.html): every file of the course's code, linked to
 * its whole text as the site carries it (source/<path>.txt), grouped by layer.
 */
export function codePage(files: string[], lessons: LessonMeta[], site: SiteInfo): string {
  const sectionOf = (f: string) => CODE_SECTIONS.findIndex(([dir]) => dir === '' || f.startsWith(`${dir}/`));
  const sections = CODE_SECTIONS.map(([dir, what], i) => {
    const items = files.filter((f) => sectionOf(f) === i);
    if (!items.length) return '';
    const title = dir ? `<code>${escapeHtml(dir)}/</code>: ${escapeHtml(what)}` : escapeHtml(what[0].toUpperCase() + what.slice(1));
    const list = items.map((f) => `<li><a href="../${escapeHtml(wholeFilePath(f))}">${escapeHtml(dir ? f.slice(dir.length + 1) : f)}</a></li>`).join('\n');
    return `<h2>${title}</h2>\n<ul class="code-files">\n${list}\n</ul>`;
  }).join('\n');
  const repo = site.repository ? ` The repository, with its history, is at <a href="${escapeHtml(site.repository)}">${escapeHtml(site.repository)}</a>.` : '';
  return `${head(`The code · ${SITE_TITLE}`, 'Every file of the course: the math, the figures, the pages and the tests.', '', '../')}
<body class="code-page">
${header('../', lessons)}
<main id="main">
<h1>The code</h1>
<p class="intro">Every file this copy of the course was built from, as plain text: ${files.length} files.
A lesson uses the page, the page the renderer, the renderer the math, never the other way round;
<a href="../${escapeHtml(wholeFilePath('docs/architecture.md'))}">docs/architecture.md</a> tells how the pieces fit.${repo}</p>
${sections}
</main>
${footer(site, '../')}
</body>
</html>
`;
}

/**
 * Writes every generated page and each lesson's oembed.json (the dev server
 * serves them from the tree); returns the HTML entry files for the build and
 * every oEmbed document by its output path (the plugin emits them, so the
 * per-figure ones never land in the source tree).
 */
export function writePages(
  root: string,
  courseUrl: string | undefined,
  csp = true,
): { inputs: Record<string, string>; lessons: LessonMeta[]; oembeds: Record<string, string>; sources: Record<string, string> } {
  withCsp = csp;
  const base = courseBase(courseUrl);
  const files = repositoryFiles(root);
  const site: SiteInfo = { ...siteInfo(root), code: files.length > 0 };
  const lessons = discoverLessons(root);
  const inputs: Record<string, string> = { home: join(root, 'index.html') };
  const facts = new Map<string, LessonFacts>();
  const oembeds: Record<string, string> = {};
  const sources: Record<string, string> = {};
  for (const l of lessons) {
    const rendered = renderLessonBody(l.body, renderContext(root, l.file));
    facts.set(l.slug, lessonFacts(rendered));
    for (const f of rendered.sourceFiles) sources[wholeFilePath(f)] = readFileSync(join(root, f), 'utf8');
    const { html, figures } = lessonPage(l, lessons, root, rendered, site);
    const file = join(root, 'lessons', l.slug, 'index.html');
    writeFileSync(file, html);
    // oembed.json (linked from the page's head) is the first figure's; each figure has its own under oembed/.
    if (figures.length) {
      const first = oembed(l, figures[0], base, '../../');
      writeFileSync(join(root, 'lessons', l.slug, 'oembed.json'), first);
      oembeds[`lessons/${l.slug}/oembed.json`] = first;
    }
    for (const f of figures) oembeds[oembedPath(l.slug, f)] = oembed(l, f, base);
    inputs[`lessons/${l.slug}`] = file;
  }
  writeFileSync(inputs.home, homePage(lessons, facts, site));
  if (site.code) {
    for (const f of files) sources[wholeFilePath(f)] ??= readFileSync(join(root, f), 'utf8');
    mkdirSync(join(root, 'code'), { recursive: true });
    inputs.code = join(root, 'code', 'index.html');
    writeFileSync(inputs.code, codePage(files, lessons, site));
  }
  return { inputs, lessons, oembeds, sources };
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
      `${head(`Kit test: ${m[1]} · ${SITE_TITLE}`, `Test page of the figure kit: ${m[1]}`, '', '../../')}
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
