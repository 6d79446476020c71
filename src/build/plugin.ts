/**
 * The vite plugin that turns lessons/<slug>/ folders into pages: it writes
 * the generated HTML before vite reads its inputs, regenerates on edits in
 * dev, puts the CSP on built pages, and emits the oEmbed documents (each
 * lesson's oembed.json and one per figure, lessons/<slug>/oembed/<figure>.json)
 * and the whole files that listings are cut from (source/<path>.txt).
 */
import { existsSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import type { Plugin } from 'vite';
import { writeKitPages, writePages } from './pages.ts';

export function lessonsPlugin(root: string): Plugin {
  const courseUrl = process.env.COURSE_URL;
  let oembeds: Record<string, string> = {};
  let sources: Record<string, string> = {};
  let csp = true;
  return {
    name: 'basic-animation-lessons',
    config(_, env) {
      csp = env.command === 'build';
      const generated = writePages(root, courseUrl, csp);
      oembeds = generated.oembeds;
      sources = generated.sources;
      if (csp && !courseUrl && !process.env.VITEST) console.warn('COURSE_URL is not set: the oEmbed documents carry relative iframe URLs, which embedding sites cannot use.');
      // Kit test pages (e2e/kit/*.ts) only for the e2e build, never for the published site.
      const kit = process.env.COURSE_KIT_PAGES === '1' ? writeKitPages(root, csp) : {};
      return { build: { rollupOptions: { input: { ...generated.inputs, ...kit } } } };
    },
    configureServer(server) {
      const regenerate = (file: string) => {
        const rel = relative(root, file);
        // What `source:` listings read: lesson prose and files, core modules, shaders.
        if (!/^lessons\/[^/]+\/[^/]+\.(md|ts|glsl)$/.test(rel) && !/^src\/core\/.+\.ts$/.test(rel) && !/^src\/render\/.+\.glsl$/.test(rel)) return;
        try {
          ({ oembeds, sources } = writePages(root, courseUrl, csp));
          server.ws.send({ type: 'full-reload' });
        } catch (e) {
          server.config.logger.error((e as Error).message);
        }
      };
      server.watcher.on('change', regenerate);
      server.watcher.on('add', regenerate);
      // What the build emits as assets, served the same way in dev: the whole files of the listings, the licence.
      server.middlewares.use((req, res, next) => {
        const path = decodeURIComponent(new URL(req.url ?? '/', 'http://dev').pathname).replace(/^\/+/, '');
        const license = join(root, 'LICENSE');
        const text = path in sources ? readFileSync(join(root, path.slice('source/'.length, -'.txt'.length)), 'utf8') : path === 'LICENSE.txt' && existsSync(license) ? readFileSync(license, 'utf8') : null;
        if (text === null) return next();
        res.setHeader('content-type', 'text/plain; charset=utf-8');
        res.end(text);
      });
    },
    generateBundle() {
      // The oEmbed documents, and the whole files that "Read the code" listings are cut from.
      for (const [fileName, source] of Object.entries({ ...oembeds, ...sources })) {
        this.emitFile({ type: 'asset', fileName, source });
      }
      // The footer links the licence; the site carries its text, wherever it is hosted.
      const license = join(root, 'LICENSE');
      if (existsSync(license)) this.emitFile({ type: 'asset', fileName: 'LICENSE.txt', source: readFileSync(license, 'utf8') });
    },
  };
}
