import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { renderLessonBody, wholeFilePath } from '../../src/build/markdown';
import { extractExport, extractGlslFunction, resolveSource } from '../../src/build/source';

const root = fileURLToPath(new URL('../..', import.meta.url));
const where = 'lessons/slerp/lesson.md:3';

// A lesson folder of its own, so these tests do not follow edits of the real lessons.
const fixture = mkdtempSync(join(tmpdir(), 'source-test-'));
mkdirSync(join(fixture, 'lessons/demo'), { recursive: true });
writeFileSync(join(fixture, 'lessons/demo/model.ts'), '/** Header. */\nconst x = 1;\n\n/** Twice t. */\nexport function twice(t: number): number {\n  return 2 * t * x;\n}\n');
mkdirSync(join(fixture, 'src/render/gpu'), { recursive: true });
writeFileSync(join(fixture, 'src/render/gpu/taa.frag.glsl'), readFileSync(join(root, 'src/render/gpu/taa.frag.glsl')));
writeFileSync(join(fixture, 'lessons/demo/wave.frag.glsl'), '// Wave.\nfloat wave(float t) {\n  return sin(t);\n}\n');

describe('extractExport', () => {
  it('takes only the doc comment right above, not the code between earlier comments', () => {
    const src = '/** File header. */\nconst hidden = 1;\n\n/** Doc of f. */\nexport function f() {}\n\nexport function g() {}\n';
    expect(extractExport(src, 'f')).toBe('/** Doc of f. */\nexport function f() {}');
    // g has no comment of its own: f's doc must not be taken for it.
    expect(extractExport(src, 'g')).toBe('export function g() {}');
  });
  it('cuts a function of a real core module without the module header', () => {
    const code = extractExport(readFileSync(`${root}src/core/slerp.ts`, 'utf8'), 'slerpBranch')!;
    expect(code.startsWith('/**')).toBe(true);
    expect(code.match(/^export function/gm)).toHaveLength(1);
  });
});

describe('extractGlslFunction', () => {
  const src = [
    '// header',
    'uniform float a;',
    'float helper(float x); // prototype',
    '',
    '// Squares x.',
    '// Two lines.',
    'highp float square(float x) {',
    '  return x * x; /* } */',
    '}',
    '/* Block doc. */',
    'vec4 other(ivec2 p, out vec4 lo) {',
    '  lo = vec4(helper(1.0));',
    '  return lo;',
    '}',
    'float helper(float x) { return x; }',
  ].join('\n');
  it('cuts a definition with the // lines right above it', () => {
    expect(extractGlslFunction(src, 'square')).toBe('// Squares x.\n// Two lines.\nhighp float square(float x) {\n  return x * x; /* } */\n}');
  });
  it('takes a block comment right above, and skips prototypes', () => {
    expect(extractGlslFunction(src, 'other')).toBe('/* Block doc. */\nvec4 other(ivec2 p, out vec4 lo) {\n  lo = vec4(helper(1.0));\n  return lo;\n}');
    expect(extractGlslFunction(src, 'helper')).toBe('float helper(float x) { return x; }');
  });
  it('returns null for a missing function and for a call that is not a definition', () => {
    expect(extractGlslFunction(src, 'nope')).toBeNull();
    expect(extractGlslFunction('void main() { f(1.0); }', 'f')).toBeNull();
  });
});

describe('source references', () => {
  it('module.fn reads src/core', () => {
    const s = resolveSource(root, 'slerp.slerpBranch', 'lessons/slerp', where);
    expect(s).toMatchObject({ name: 'slerpBranch', file: 'src/core/slerp.ts', language: 'typescript' });
  });
  it('./file.fn reads the lesson folder', () => {
    const s = resolveSource(fixture, './model.twice', 'lessons/demo', where);
    expect(s).toMatchObject({ name: 'twice', file: 'lessons/demo/model.ts', language: 'typescript' });
    expect(s.html).toContain('hljs-keyword');
    expect(s.html).toContain('Twice t.');
    expect(s.html).not.toContain('Header.');
    const g = resolveSource(fixture, './wave.frag.glsl#wave', 'lessons/demo', where);
    expect(g).toMatchObject({ name: 'wave', file: 'lessons/demo/wave.frag.glsl', language: 'glsl' });
  });
  it('path/file.glsl shows the whole shader, #name one function, highlighted as GLSL', () => {
    const whole = resolveSource(root, 'gpu/taa.frag.glsl', 'lessons/slerp', where);
    const file = readFileSync(`${root}src/render/gpu/taa.frag.glsl`, 'utf8');
    expect(whole).toMatchObject({ name: 'taa.frag.glsl', file: 'src/render/gpu/taa.frag.glsl', language: 'glsl' });
    expect(whole.html.replace(/<[^>]+>/g, '')).toContain('void main()');
    expect(whole.html).toContain('hljs-type');
    const fn = resolveSource(root, 'gpu/taa.frag.glsl#taaResolve', 'lessons/slerp', where);
    expect(fn.name).toBe('taaResolve');
    const text = fn.html.replace(/<[^>]+>/g, '');
    expect(text).toContain('vec4 taaResolve(ivec2 p)');
    expect(text).not.toContain('void main');
    expect(file).toContain('vec4 taaResolve(ivec2 p)');
  });
  it('errors say what was not found, and where', () => {
    expect(() => resolveSource(root, 'nomodule.f', 'lessons/slerp', where)).toThrow(/lesson\.md:3.*there is no src\/core\/nomodule\.ts/);
    expect(() => resolveSource(fixture, './model.nope', 'lessons/demo', where)).toThrow(/lessons\/demo\/model\.ts has no "export function nope"/);
    expect(() => resolveSource(fixture, './nofile.f', 'lessons/demo', where)).toThrow(/there is no lessons\/demo\/nofile\.ts/);
    expect(() => resolveSource(root, 'gpu/taa.frag.glsl#nope', 'lessons/slerp', where)).toThrow(/src\/render\/gpu\/taa\.frag\.glsl has no GLSL function "nope"/);
    expect(() => resolveSource(root, 'gpu/none.glsl', 'lessons/slerp', where)).toThrow(/there is no src\/render\/gpu\/none\.glsl/);
    expect(() => resolveSource(root, 'lessons/slerp/model.f', 'lessons/slerp', where)).toThrow(/must be module\.function.*\.\/file\.function/);
    expect(() => resolveSource(root, './../quaternions/model.f', 'lessons/slerp', where)).toThrow(/must not leave its folder/);
    expect(() => resolveSource(root, 'justaname', 'lessons/slerp', where)).toThrow(/must be module\.function/);
  });
  it('a figure lists a shader with class-only highlighting (the CSP holds)', () => {
    const { html } = renderLessonBody('::: figure taa\nCaption.\nsource: gpu/taa.frag.glsl#taaResolve, ./model.twice\n:::\n', {
      root: fixture,
      file: 'lessons/demo/lesson.md',
    });
    expect(html).toContain('class="hljs language-glsl"');
    expect(html).toContain('<span class="source-file">src/render/gpu/taa.frag.glsl</span>');
    expect(html).toContain('<span class="source-file">lessons/demo/model.ts</span>');
    expect(html).not.toMatch(/\sstyle="/);
  });
  it('a listing shows the named function and links the whole file, which the build carries', () => {
    const { html, sourceFiles } = renderLessonBody('::: figure f\nCaption.\nsource: ./model.twice\n:::\n', { root: fixture, file: 'lessons/demo/lesson.md' });
    const code = /<pre><code[^>]*>([\s\S]*?)<\/code><\/pre>/.exec(html)![1].replace(/<[^>]+>/g, '');
    expect(code.startsWith('/** Twice t. */')).toBe(true);
    expect(code).not.toContain('Header');
    expect(html).toContain(`<a href="../../${wholeFilePath('lessons/demo/model.ts')}">Open the whole file, lessons/demo/model.ts</a>`);
    expect(sourceFiles).toEqual(['lessons/demo/model.ts']);
  });
});
