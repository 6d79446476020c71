/**
 * The build's half of offline reading: bundles src/sw/sw.ts to sw.js at the
 * site root (so its scope is the whole site, from any sub-path) and names its
 * cache after a hash of everything else the build wrote, so a new build gets a
 * new cache and the old one is deleted. Build only: the dev server has no worker.
 */
import { createHash } from 'node:crypto';
import { join } from 'node:path';
import type { Plugin } from 'vite';

export const SW_FILE = 'sw.js';
const PLACEHOLDER = '__BUILD_VERSION__';

export function offlinePlugin(root: string): Plugin {
  return {
    name: 'basic-animation-offline',
    apply: 'build',
    buildStart() {
      this.emitFile({ type: 'chunk', id: join(root, 'src/sw/sw.ts'), fileName: SW_FILE });
    },
    generateBundle(_, bundle) {
      const sw = bundle[SW_FILE];
      if (sw?.type !== 'chunk' || !sw.code.includes(PLACEHOLDER)) this.error(`${SW_FILE}: the worker's cache version placeholder is missing`);
      const hash = createHash('sha256');
      for (const name of Object.keys(bundle).sort()) {
        if (name === SW_FILE) continue;
        const out = bundle[name];
        hash.update(name).update(out.type === 'chunk' ? out.code : out.source);
      }
      sw.code = sw.code.replaceAll(PLACEHOLDER, hash.digest('hex').slice(0, 12));
    },
  };
}
