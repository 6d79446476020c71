/**
 * "Read the code": the exact source a figure runs, cut out at build time and
 * highlighted with classes only (no inline styles, so the strict CSP holds).
 * A `source:` reference is one of
 *
 *   module.name              export `name` of src/core/<module>.ts
 *   ./file.name              export `name` of <lesson folder>/<file>.ts
 *   path/file.glsl           the whole shader src/render/<path>/file.glsl
 *   path/file.glsl#name      GLSL function `name` of that shader
 *   ./file.glsl[#name]       a shader in the lesson folder
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import hljs from 'highlight.js/lib/core';
import glsl from 'highlight.js/lib/languages/glsl';
import typescript from 'highlight.js/lib/languages/typescript';

hljs.registerLanguage('typescript', typescript);
hljs.registerLanguage('glsl', glsl);

/** Index just past the brace that closes the one at `open`, skipping strings and comments. */
function matchBrace(src: string, open: number): number {
  let depth = 0;
  for (let i = open; i < src.length; i++) {
    const c = src[i];
    if (c === '/' && src[i + 1] === '/') i = src.indexOf('\n', i);
    else if (c === '/' && src[i + 1] === '*') i = src.indexOf('*/', i) + 1;
    else if (c === '"' || c === "'" || c === '`') {
      for (i++; i < src.length && src[i] !== c; i++) if (src[i] === '\\') i++;
    } else if (c === '{') depth++;
    else if (c === '}' && --depth === 0) return i + 1;
    if (i < 0) break;
  }
  return -1;
}

/**
 * Where the block comment opened by `opener` that ends right above `start`
 * begins (only whitespace between), else `start`. The last opener before
 * `start` is the only candidate: a regex anchored at the end would reach
 * back to the file's first comment and take the code in between.
 */
function commentAbove(src: string, start: number, opener: string): number {
  const open = src.lastIndexOf(opener, start - 1);
  if (open < 0) return start;
  const close = src.indexOf('*/', open + opener.length);
  return close >= 0 && close + 2 <= start && src.slice(close + 2, start).trim() === '' ? open : start;
}

/** The text of `export function name` (or `export const name = …;`), with the doc comment above it. */
export function extractExport(src: string, name: string): string | null {
  const decl = new RegExp(`^export (?:async )?(function\\*?|const|class) ${name}\\b`, 'm').exec(src);
  if (!decl) return null;
  const start = commentAbove(src, decl.index, '/**');
  let end: number;
  if (decl[1] === 'const') {
    end = src.indexOf(';\n', decl.index);
    end = end < 0 ? src.length : end + 1;
  } else {
    // The body's brace: the first "{" after the parameter list closes.
    let i = decl.index;
    let paren = 0;
    for (; i < src.length; i++) {
      if (src[i] === '(') paren++;
      else if (src[i] === ')') paren--;
      else if (src[i] === '{' && paren === 0 && (decl[1] === 'class' || src.slice(decl.index, i).includes(')'))) break;
    }
    end = matchBrace(src, i);
  }
  return end < 0 ? null : src.slice(start, end);
}

/**
 * The text of GLSL function `name` (its definition, not a prototype), with
 * the comment lines (// or one /* … *\/ block) right above it.
 */
export function extractGlslFunction(src: string, name: string): string | null {
  const decl = new RegExp(`^[ \\t]*(?:(?:highp|mediump|lowp)[ \\t]+)?[A-Za-z_]\\w*[ \\t]+${name}[ \\t]*\\(`, 'gm');
  for (let m = decl.exec(src); m; m = decl.exec(src)) {
    // Skip to the end of the parameter list; a prototype ends in ";", a definition has "{".
    let i = m.index + m[0].length;
    for (let paren = 1; i < src.length && paren > 0; i++) {
      if (src[i] === '(') paren++;
      else if (src[i] === ')') paren--;
    }
    const rest = /^\s*([{;])/.exec(src.slice(i));
    if (!rest || rest[1] === ';') continue;
    const end = matchBrace(src, i + rest[0].length - 1);
    if (end < 0) return null;
    let start = commentAbove(src, m.index, '/*');
    if (start === m.index) {
      // A run of // lines right above.
      const lines = /(?:^|\n)((?:[ \t]*\/\/[^\n]*\n)+)$/.exec(src.slice(0, m.index));
      if (lines) start = m.index - lines[1].length;
    }
    return src.slice(start, end);
  }
  return null;
}

export interface SourceListing {
  /** What the listing's summary names: the function, or the file for a whole shader. */
  name: string;
  /** Path from the repository root. */
  file: string;
  language: 'typescript' | 'glsl';
  /** Highlighted HTML (hljs classes only). */
  html: string;
}

function readSource(root: string, file: string, ref: string, where: string): string {
  try {
    return readFileSync(join(root, file), 'utf8');
  } catch {
    throw new Error(`${where}: source "${ref}": there is no ${file}`);
  }
}

/**
 * Resolves one `source:` reference (syntax in the header) to its listing.
 * @param lessonDir folder of the lesson, from the root (e.g. "lessons/slerp"), for "./" references
 * @param where file:line for error messages
 */
export function resolveSource(root: string, ref: string, lessonDir: string, where: string): SourceListing {
  const local = ref.startsWith('./');
  const body = local ? ref.slice(2) : ref;
  if (body.includes('..') || body.startsWith('/')) throw new Error(`${where}: source "${ref}" must not leave its folder`);
  const shader = /^([\w./-]+\.glsl)(?:#(\w+))?$/.exec(body);
  if (shader) {
    const file = local ? `${lessonDir}/${shader[1]}` : `src/render/${shader[1]}`;
    const src = readSource(root, file, ref, where);
    const name = shader[2];
    const code = name ? extractGlslFunction(src, name) : src.trimEnd();
    if (code === null) throw new Error(`${where}: source "${ref}": ${file} has no GLSL function "${name}"`);
    return { name: name ?? shader[1].split('/').pop()!, file, language: 'glsl', html: hljs.highlight(code, { language: 'glsl' }).value };
  }
  const ts = /^([\w-]+(?:\/[\w-]+)*)\.(\w+)$/.exec(body);
  if (!ts || (!local && ts[1].includes('/'))) {
    throw new Error(
      `${where}: source "${ref}" must be module.function (src/core), ./file.function (the lesson folder), ` +
        `or path/file.glsl[#function] (src/render)`,
    );
  }
  if (!local) return { name: ts[2], language: 'typescript', ...coreSource(root, ts[1], ts[2], where) };
  const file = `${lessonDir}/${ts[1]}.ts`;
  const code = extractExport(readSource(root, file, ref, where), ts[2]);
  if (!code) throw new Error(`${where}: source "${ref}": ${file} has no "export function ${ts[2]}" (or const, class)`);
  return { name: ts[2], file, language: 'typescript', html: hljs.highlight(code, { language: 'typescript' }).value };
}

export function coreSource(root: string, module: string, name: string, where: string): { file: string; html: string } {
  const file = `src/core/${module}.ts`;
  let src: string;
  try {
    src = readFileSync(join(root, file), 'utf8');
  } catch {
    throw new Error(`${where}: source "${module}.${name}": there is no ${file}`);
  }
  const code = extractExport(src, name);
  if (!code) throw new Error(`${where}: source "${module}.${name}": ${file} has no "export function ${name}"`);
  return { file, html: hljs.highlight(code, { language: 'typescript' }).value };
}

/** Folders and top-level files of the repository that the site carries whole, as text (the code page lists them). */
const CODE_DIRS = ['src', 'lessons', 'tests', 'e2e', 'bench', 'scripts', 'docs', 'public', '.ci'];
const CODE_TOP = ['README.md', 'package.json', 'tsconfig.json', 'vite.config.ts', 'vitest.config.ts', 'playwright.config.ts', 'LICENSE'];
const CODE_TEXT = /\.(ts|mjs|js|md|glsl|css|json|webmanifest|svg)$|^run$/;
/** Build output kept in the tree (git-ignored): generated pages, oEmbed documents, stills. */
const GENERATED = /^lessons\/[^/]+\/(index\.html|oembed\.json|oembed\/|stills\/)|^e2e\/kit\/[^/]+\.html$|(^|\/)node_modules\//;

/**
 * Every text file of the course's code, sorted (paths from the root): what
 * the code page lists, so a copy of the site shows where its code lives
 * even when it is hosted without a link to the repository.
 */
export function repositoryFiles(root: string): string[] {
  const out: string[] = CODE_TOP.filter((f) => {
    try {
      return statSync(join(root, f)).isFile();
    } catch {
      return false;
    }
  });
  const walk = (dir: string) => {
    let entries: string[];
    try {
      entries = readdirSync(join(root, dir));
    } catch {
      return;
    }
    for (const e of entries.sort()) {
      const rel = `${dir}/${e}`;
      if (GENERATED.test(rel) || GENERATED.test(`${rel}/`)) continue;
      const st = statSync(join(root, rel));
      if (st.isDirectory()) walk(rel);
      else if (CODE_TEXT.test(e)) out.push(rel);
    }
  };
  for (const d of CODE_DIRS) walk(d);
  return out.sort();
}
