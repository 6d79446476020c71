/**
 * "Read the code": the exact source of a core function, with its JSDoc, cut
 * out of src/core/<module>.ts at build time and highlighted with classes
 * only (no inline styles, so the strict CSP holds).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import hljs from 'highlight.js/lib/core';
import typescript from 'highlight.js/lib/languages/typescript';

hljs.registerLanguage('typescript', typescript);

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

/** The text of `export function name` (or `export const name = …;`), with the doc comment above it. */
export function extractExport(src: string, name: string): string | null {
  const decl = new RegExp(`^export (?:async )?(function\\*?|const|class) ${name}\\b`, 'm').exec(src);
  if (!decl) return null;
  let start = decl.index;
  // Take the JSDoc block that ends right above the declaration.
  const before = src.slice(0, start);
  const doc = /\/\*\*[\s\S]*?\*\/\s*$/.exec(before);
  if (doc) start = doc.index;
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
