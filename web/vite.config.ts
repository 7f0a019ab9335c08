// Vite: the app lives in web/ (index.html, src/), static files in public/ at the repo
// root (built-in library details, favicon), the build in web/dist.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const root = fileURLToPath(new URL('.', import.meta.url));
const publicDir = fileURLToPath(new URL('../public', import.meta.url));

export default defineConfig({
  root,
  publicDir,
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js alone is ~600 kB minified; the app is loaded once and cached.
    chunkSizeWarningLimit: 1000,
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173, fs: { allow: ['..'] } },
  preview: { host: '127.0.0.1' },
  test: {
    root,
    include: ['src/**/*.test.ts'],
    environment: 'node',
  },
});
