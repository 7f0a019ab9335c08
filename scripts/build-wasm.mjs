// Build the core for the browser: cargo (wasm32, release) + wasm-bindgen --target web
// into web/pkg (gitignored). Skipped when no input is newer than the output, so a
// second run is instant. Run: node scripts/build-wasm.mjs [--force]
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, log, mtime, newestMtime, run } from './lib.mjs';

export const PKG_DIR = join(ROOT, 'web', 'pkg');
export const WASM_OUT = join(PKG_DIR, 'cornerfold_wasm_bg.wasm');
const CARGO_WASM = join(ROOT, 'target', 'wasm32-unknown-unknown', 'release', 'cornerfold_wasm.wasm');

/** Newest mtime of everything the wasm is built from. */
function newestInput() {
  const skipTarget = (p) => p.endsWith('/target') || p.endsWith('/node_modules');
  return Math.max(
    newestMtime(join(ROOT, 'crates'), skipTarget),
    newestMtime(join(ROOT, 'public', 'library')),
    mtime(join(ROOT, 'Cargo.toml')),
    mtime(join(ROOT, 'Cargo.lock')),
    mtime(join(ROOT, 'scripts', 'build-wasm.mjs')),
  );
}

export function buildWasm({ force = false } = {}) {
  if (!force && mtime(WASM_OUT) > newestInput()) {
    log('wasm up to date (web/pkg)');
    return;
  }
  const started = Date.now();
  run('cargo', ['build', '--target', 'wasm32-unknown-unknown', '--release', '-p', 'cornerfold-wasm']);
  run('wasm-bindgen', ['--target', 'web', '--out-dir', PKG_DIR, CARGO_WASM]);
  log(`wasm built in ${((Date.now() - started) / 1000).toFixed(1)} s`);
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  try {
    buildWasm({ force: process.argv.includes('--force') });
  } catch (e) {
    console.error(`[cornerfold] wasm build failed: ${e.message}`);
    process.exit(1);
  }
}
