// Vite: the app lives in web/ (index.html, src/), static files in public/ at the repo
// root (built-in library details, favicon), the build in web/dist.
import { fileURLToPath } from "node:url";
import { defineConfig } from "vitest/config";
import type { Plugin } from "vite";

// Content-Security-Policy (issue 7): only the app's own scripts, plus compiling the WASM
// core ('wasm-unsafe-eval'); no inline scripts, no eval, nothing from elsewhere. Set as a
// header by the dev and preview servers and as a <meta> tag in the built index.html (a
// static host may send no headers). tests/e2e/harness.mjs serves the same policy.
const CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self' blob:",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
].join("; ");
// The dev server's hot reload talks over a websocket.
const DEV_CSP = CSP.replace("connect-src 'self'", "connect-src 'self' ws://127.0.0.1:* ws://localhost:*");

const cspPlugin: Plugin = {
  name: "cornerfold-csp",
  transformIndexHtml: {
    order: "post",
    handler: (html, ctx) =>
      ctx.server
        ? html
        : html.replace("<head>", `<head>\n    <meta http-equiv="Content-Security-Policy" content="${CSP}" />`),
  },
};

const root = fileURLToPath(new URL(".", import.meta.url));
const publicDir = fileURLToPath(new URL("../public", import.meta.url));

export default defineConfig({
  root,
  publicDir,
  plugins: [cspPlugin],
  base: "./",
  build: {
    outDir: "dist",
    emptyOutDir: true,
    target: "es2022",
    // three.js alone is ~600 kB minified; the app is loaded once and cached.
    chunkSizeWarningLimit: 1000,
  },
  worker: { format: "es" },
  server: { host: "127.0.0.1", port: 5173, fs: { allow: [".."] }, headers: { "Content-Security-Policy": DEV_CSP } },
  preview: { host: "127.0.0.1", headers: { "Content-Security-Policy": CSP } },
  test: {
    root,
    include: ["src/**/*.test.ts"],
    environment: "node",
  },
});
