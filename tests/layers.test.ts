/**
 * The import rules of docs/architecture.md, enforced: core imports only
 * itself, render never imports ui, ui never imports lessons, nothing imports
 * build at run time.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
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
  const src = readFileSync(join(root, file), 'utf8');
  return [...src.matchAll(/^\s*(?:import|export)[^'"]*?from\s+['"]([^'"]+)['"]/gm), ...src.matchAll(/^\s*import\s+['"]([^'"]+)['"]/gm)].map(
    (m) => m[1],
  );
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
  'src/ui': (l) => ['src/core', 'src/render', 'src/ui', 'three', 'uplot'].includes(l),
  lessons: (l) => ['src/core', 'src/render', 'src/ui', 'lessons', 'three'].includes(l),
  // The service worker runs in its own global scope: it may use only itself.
  'src/sw': (l) => l === 'src/sw',
};

describe('layers only import downward', () => {
  for (const [dir, ok] of Object.entries(allowed)) {
    for (const file of files(dir)) {
      it(file, () => {
        const bad = imports(file).filter((spec) => !ok(layerOf(file, spec)));
        expect(bad, `${file} imports ${bad.join(', ')}`).toEqual([]);
      });
    }
  }
  it('src/core uses no DOM or browser globals', () => {
    for (const file of files('src/core')) {
      const src = readFileSync(join(root, file), 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
      expect(src, file).not.toMatch(/\b(document|window|navigator|requestAnimationFrame|HTMLElement)\b/);
    }
  });
});
