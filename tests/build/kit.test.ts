import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { CSP, writeKitPages } from '../../src/build/pages';
import { lessonsPlugin } from '../../src/build/plugin';

function fixture(): string {
  const root = mkdtempSync(join(tmpdir(), 'kit-test-'));
  mkdirSync(join(root, 'e2e/kit'), { recursive: true });
  writeFileSync(join(root, 'e2e/kit/demo.ts'), 'export {};\n');
  writeFileSync(join(root, 'e2e/kit/helpers.d.ts'), '');
  writeFileSync(join(root, 'e2e/kit/Bad_Name.ts'), '');
  return root;
}

const inputsOf = (root: string) => {
  const config = lessonsPlugin(root).config as (c: object, env: { command: string; mode: string }) => { build: { rollupOptions: { input: Record<string, string> } } };
  return config({}, { command: 'build', mode: 'production' }).build.rollupOptions.input;
};

describe('kit test pages', () => {
  const saved = process.env.COURSE_KIT_PAGES;
  afterEach(() => {
    if (saved === undefined) delete process.env.COURSE_KIT_PAGES;
    else process.env.COURSE_KIT_PAGES = saved;
  });
  it('writes one page per e2e/kit/<name>.ts, under the lesson CSP, running the entry as an external module', () => {
    const root = fixture();
    const inputs = writeKitPages(root);
    expect(Object.keys(inputs)).toEqual(['e2e/kit/demo']);
    const html = readFileSync(inputs['e2e/kit/demo'], 'utf8');
    expect(html).toContain(`content="${CSP}"`);
    expect(html).toContain('<script type="module" src="./demo.ts"></script>');
    expect(html).not.toMatch(/\sstyle="|<style/);
  });
  it('is part of the build only with COURSE_KIT_PAGES=1', () => {
    const root = fixture();
    delete process.env.COURSE_KIT_PAGES;
    expect(Object.keys(inputsOf(root))).toEqual(['home', 'code']);
    process.env.COURSE_KIT_PAGES = '1';
    expect(Object.keys(inputsOf(root))).toEqual(['home', 'code', 'e2e/kit/demo']);
  });
});
