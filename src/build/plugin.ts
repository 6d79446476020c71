/**
 * The vite plugin that turns lessons/<slug>/ folders into pages: it writes
 * the generated HTML before vite reads its inputs, regenerates on edits in
 * dev, puts the CSP on built pages, and emits each lesson's oembed.json.
 */
import { readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import type { Plugin } from 'vite';
import { writePages } from './pages.ts';

export function lessonsPlugin(root: string): Plugin {
  const courseUrl = process.env.COURSE_URL ?? '../../';
  let lessons: ReturnType<typeof writePages>['lessons'] = [];
  let csp = true;
  return {
    name: 'basic-animation-lessons',
    config(_, env) {
      csp = env.command === 'build';
      const generated = writePages(root, courseUrl, csp);
      lessons = generated.lessons;
      return { build: { rollupOptions: { input: generated.inputs } } };
    },
    configureServer(server) {
      const regenerate = (file: string) => {
        const rel = relative(root, file);
        if (!/^lessons\/[^/]+\/lesson\.md$/.test(rel) && !/^src\/core\/.+\.ts$/.test(rel)) return;
        try {
          lessons = writePages(root, courseUrl, csp).lessons;
          server.ws.send({ type: 'full-reload' });
        } catch (e) {
          server.config.logger.error((e as Error).message);
        }
      };
      server.watcher.on('change', regenerate);
      server.watcher.on('add', regenerate);
    },
    generateBundle() {
      for (const l of lessons) {
        const fileName = `lessons/${l.slug}/oembed.json`;
        this.emitFile({ type: 'asset', fileName, source: readFileSync(join(root, fileName), 'utf8') });
      }
    },
  };
}
