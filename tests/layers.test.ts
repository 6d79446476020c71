/**
 * The import rules of docs/architecture.md, enforced: core imports only
 * itself, exercises only core and fast-check, render never imports ui, ui
 * never imports lessons, nothing imports build at run time; inside a lesson
 * folder, params ← model ← scenes ← lesson.ts, with no circle.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, posix, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const root = fileURLToPath(new URL('..', import.meta.url));

function files(dir: string): string[] {
  return readdirSync(join(root, dir)).flatMap((name) => {
    const p = join(dir, name);
    return statSync(join(root, p)).isDirectory() ? files(p) : /\.ts$/.test(name) ? [p] : [];
  });
}

function imports(file: string): string[] {
  return importsOf(readFileSync(join(root, file), 'utf8'));
}

/**
 * Every module a source imports: static imports and re-exports (`import … from`, `export … from`,
 * `import 'x'`) and dynamic ones (`import('x')`, which a bundler follows just the same). A dynamic
 * import of a computed name cannot be checked: it is returned as `import(<computed>)`, which no
 * layer allows.
 */
export function importsOf(source: string): string[] {
  const src = source.replace(/\/\*[\s\S]*?\*\/|(^|[^:])\/\/.*$/gm, '$1');
  const literal = /^\s*(['"`])([^'"`$]+)\1\s*[),]/;
  return [
    ...[...src.matchAll(/^\s*(?:import|export)[^'"]*?from\s+['"]([^'"]+)['"]/gm), ...src.matchAll(/^\s*import\s+['"]([^'"]+)['"]/gm)].map((m) => m[1]),
    ...[...src.matchAll(/\bimport\s*\(/g)].map((m) => literal.exec(src.slice(m.index + m[0].length))?.[2] ?? 'import(<computed>)'),
  ];
}

function layerOf(file: string, spec: string): string {
  if (!spec.startsWith('.')) return spec.split('/')[0];
  const target = relative(root, join(root, file, '..', spec));
  const parts = target.split('/');
  return parts[0] === 'src' ? `src/${parts[1]}` : parts[0];
}

const allowed: Record<string, (layer: string) => boolean> = {
  'src/core': (l) => l === 'src/core',
  'src/render': (l) => ['src/core', 'src/render', 'three'].includes(l),
  // src/exercises only as the worker's URL and the protocol's types (checked below): the graders never load with the page.
  'src/ui': (l) => ['src/core', 'src/render', 'src/ui', 'src/exercises', 'three', 'uplot', '@codemirror', '@lezer'].includes(l),
  lessons: (l) => ['src/core', 'src/render', 'src/ui', 'lessons', 'three'].includes(l),
  // The service worker runs in its own global scope: it may use only itself.
  'src/sw': (l) => l === 'src/sw',
  // The graders run in Node (vitest) and in a Worker: the math and fast-check, nothing that draws.
  'src/exercises': (l) => ['src/core', 'src/exercises', 'fast-check', 'sucrase'].includes(l),
};

describe('importsOf', () => {
  it('finds static imports, re-exports, side-effect imports and dynamic imports, and flags a computed one', () => {
    const src = [
      "import { a } from '../core/a';",
      "import type { B } from '../render/b';",
      "export * from './c';",
      "import './d.css';",
      'import {',
      '  e,',
      "} from '../ui/e';",
      "const f = await import('../ui/f');",
      'const g = () => import(/* webpackChunkName: "g" */ "../build/g");',
      "type H = typeof import('../ui/h');",
      'const i = import(`../lessons/${name}/lesson`);',
      "// import('../ui/commented-out')",
    ].join('\n');
    expect(importsOf(src)).toEqual(['../core/a', '../render/b', './c', '../ui/e', './d.css', '../ui/f', '../build/g', '../ui/h', 'import(<computed>)']);
  });
});

describe('layers only import downward', () => {
  for (const [dir, ok] of Object.entries(allowed)) {
    for (const file of files(dir)) {
      it(file, () => {
        const bad = imports(file).filter((spec) => !ok(layerOf(file, spec)));
        expect(bad, `${file} imports ${bad.join(', ')}`).toEqual([]);
      });
    }
  }
  it('src/ui takes from src/exercises only the worker URL and type-only imports (the graders stay out of the page bundle)', () => {
    for (const file of files('src/ui')) {
      const src = readFileSync(join(root, file), 'utf8');
      for (const spec of imports(file).filter((s) => layerOf(file, s) === 'src/exercises')) {
        const typeOnly = new RegExp(`^\\s*import\\s+type\\s[^;]*from\\s+['"]${spec.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}['"]`, 'm').test(src);
        expect(spec.endsWith('?worker&url') || typeOnly, `${file} imports ${spec}`).toBe(true);
      }
    }
  });
  it('src/core and src/exercises use no DOM or browser globals', () => {
    for (const file of [...files('src/core'), ...files('src/exercises')]) {
      const src = readFileSync(join(root, file), 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
      expect(src, file).not.toMatch(/\b(document|window|navigator|requestAnimationFrame|HTMLElement)\b/);
    }
  });
});

/**
 * What is wrong with the imports inside one lesson folder, given its files
 * (name → source): a file other than lesson.ts that imports ./lesson
 * (statically or with import()), and every import cycle among the folder's
 * files (as `a.ts → b.ts → a.ts`). Empty when the folder reads one way.
 */
export function folderProblems(sources: ReadonlyMap<string, string>): string[] {
  const key = (name: string) => name.replace(/\.ts$/, '');
  const edges = new Map<string, string[]>();
  for (const [name, src] of sources) {
    const local = importsOf(src)
      .filter((spec) => spec.startsWith('./') || spec === 'import(<computed>)')
      .map((spec) => (spec === 'import(<computed>)' ? spec : key(posix.normalize(spec))));
    edges.set(key(name), local);
  }
  const problems: string[] = [];
  for (const [from, to] of edges) {
    if (from === 'lesson') continue;
    if (to.includes('lesson')) problems.push(`${from}.ts imports ./lesson`);
    if (to.includes('import(<computed>)')) problems.push(`${from}.ts has an import() of a computed name`);
  }
  // Depth-first search; a grey node met again closes a cycle.
  const state = new Map<string, 'grey' | 'black'>();
  const path: string[] = [];
  const visit = (n: string) => {
    state.set(n, 'grey');
    path.push(n);
    for (const m of edges.get(n) ?? []) {
      if (!edges.has(m)) continue;
      if (state.get(m) === 'grey') problems.push(`cycle: ${[...path.slice(path.indexOf(m)), m].map((x) => `${x}.ts`).join(' → ')}`);
      else if (!state.has(m)) visit(m);
    }
    path.pop();
    state.set(n, 'black');
  };
  for (const n of [...edges.keys()].sort()) if (!state.has(n)) visit(n);
  return problems;
}

describe('folderProblems', () => {
  const folder = (files: Record<string, string>) => folderProblems(new Map(Object.entries(files)));
  it('accepts params ← model ← scenes ← lesson.ts', () => {
    expect(
      folder({
        'params.ts': "import { angleParam } from '../../src/ui/param-builders';",
        'model.ts': "import type { Params } from './params';",
        'scene-a.ts': "import type { Params } from './params.ts';\nimport { f } from './model';",
        'lesson.ts': "import { params } from './params';\nimport { createA } from './scene-a';",
      }),
    ).toEqual([]);
  });
  it('refuses a scene that takes Params from ./lesson, statically or with import()', () => {
    expect(folder({ 'lesson.ts': "import { a } from './scene-a';", 'scene-a.ts': "import type { Params } from './lesson';" })).toEqual([
      'scene-a.ts imports ./lesson',
      'cycle: lesson.ts → scene-a.ts → lesson.ts',
    ]);
    expect(folder({ 'lesson.ts': '', 'model.ts': "const l = await import('./lesson.ts');" })).toEqual(['model.ts imports ./lesson']);
    expect(folder({ 'lesson.ts': '', 'model.ts': 'const l = await import(`./${name}`);' })).toEqual(['model.ts has an import() of a computed name']);
  });
  it('refuses a cycle that does not pass through lesson.ts', () => {
    expect(folder({ 'model.ts': "import { p } from './parts';", 'parts.ts': "import { m } from './model';", 'lesson.ts': '' })).toEqual([
      'cycle: model.ts → parts.ts → model.ts',
    ]);
  });
});

/**
 * The folders whose schema has moved to params.ts (issue 17); a folder not yet
 * moved has no params.ts and is not checked. Once every lesson has one, this
 * covers all of them.
 */
const movedLessons = readdirSync(join(root, 'lessons')).filter((slug) => existsSync(join(root, 'lessons', slug, 'params.ts')));

describe('a lesson folder imports one way (params ← model ← scenes ← lesson.ts)', () => {
  it('checks at least one folder', () => {
    expect(movedLessons.length).toBeGreaterThan(0);
  });
  for (const slug of movedLessons) {
    it(`lessons/${slug}`, () => {
      const dir = join(root, 'lessons', slug);
      const names = readdirSync(dir).filter((n) => /\.ts$/.test(n));
      expect(names).toContain('lesson.ts');
      expect(folderProblems(new Map(names.map((n) => [n, readFileSync(join(dir, n), 'utf8')])))).toEqual([]);
    });
  }
});
