// Idempotent set-up of a fresh machine: the wasm32 rustup target, the pinned
// wasm-bindgen CLI, npm packages, and (for the browser tests) Debian's chromium.
// Fast and quiet when everything is already there. Run: node scripts/setup.mjs [--browser]
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { ROOT, log, mtime, probe, run } from './lib.mjs';

/** Must equal the `=` pin of the wasm-bindgen crate in crates/wasm/Cargo.toml. */
export const WASM_BINDGEN_VERSION = '0.2.130';
export const CHROMIUM = '/usr/bin/chromium';

function ensureRustTarget() {
  const installed = probe('rustup', ['target', 'list', '--installed']);
  if (installed === null) {
    if (probe('cargo', ['--version']) === null) throw new Error('cargo not found: install Rust (rustup) first');
    log('rustup not found; assuming the wasm32-unknown-unknown target is available');
    return;
  }
  if (installed.split('\n').includes('wasm32-unknown-unknown')) return;
  log('adding the rustup target wasm32-unknown-unknown');
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
}

function ensureWasmBindgen() {
  const found = probe('wasm-bindgen', ['--version']);
  if (found === `wasm-bindgen ${WASM_BINDGEN_VERSION}`) return;
  log(`installing wasm-bindgen-cli ${WASM_BINDGEN_VERSION} (found: ${found ?? 'none'}; takes a few minutes)`);
  const args = ['install', 'wasm-bindgen-cli', '--version', WASM_BINDGEN_VERSION];
  try {
    run('cargo', [...args, '--locked']);
  } catch (e) {
    // A locked dependency can vanish from the registry (webpki-roots 1.0.11 did);
    // the same version then still builds with freshly resolved dependencies.
    log(`--locked install failed (${e.message}); retrying without --locked`);
    run('cargo', args);
  }
}

function ensureNodeModules() {
  const lock = join(ROOT, 'package-lock.json');
  const stamp = join(ROOT, 'node_modules', '.package-lock.json');
  if (!existsSync(lock)) {
    log('no package-lock.json: npm install');
    run('npm', ['install', '--no-audit', '--no-fund']);
    return;
  }
  if (existsSync(stamp) && mtime(stamp) >= mtime(lock)) return;
  log(existsSync(stamp) ? 'node_modules older than package-lock.json: npm ci' : 'node_modules missing: npm ci');
  run('npm', ['ci', '--no-audit', '--no-fund'], { env: { ...process.env, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' } });
}

function ensureChromium() {
  if (existsSync(CHROMIUM)) return;
  if (typeof process.getuid !== 'function' || process.getuid() !== 0) {
    throw new Error(`${CHROMIUM} is missing and we are not root: run "sudo apt-get install -y chromium"`);
  }
  log(`${CHROMIUM} missing: installing Debian's chromium`);
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  run('apt-get', ['update'], { env });
  run('apt-get', ['install', '-y', '--no-install-recommends', 'chromium'], { env });
}

/** Everything `npm start` needs; with `browser`, also what the browser tests need. */
export function setup({ browser = false } = {}) {
  const started = Date.now();
  ensureRustTarget();
  ensureWasmBindgen();
  ensureNodeModules();
  if (browser) ensureChromium();
  log(`set-up ok (${Date.now() - started} ms)`);
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  try {
    setup({ browser: process.argv.includes('--browser') });
  } catch (e) {
    console.error(`[cornerfold] set-up failed: ${e.message}`);
    process.exit(1);
  }
}
