import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { offlinePlugin } from './src/build/offline.ts';
import { lessonsPlugin } from './src/build/plugin.ts';

const root = fileURLToPath(new URL('.', import.meta.url));

// base './': the built site works from any sub-path of any static host.
export default defineConfig({
  base: './',
  root,
  publicDir: 'public',
  plugins: [lessonsPlugin(root), offlinePlugin(root)],
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 800,
  },
  // The exercise worker is a module worker (new Worker(url, { type: 'module' })), split into chunks like the page.
  worker: { format: 'es' },
  server: { port: 5173 },
  preview: { port: 4173 },
});
