// Small helpers shared by the orchestration scripts (setup, build-wasm, start, test).
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root (scripts/ lives directly below it). */
export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');

export function log(message) {
  console.log(`[cornerfold] ${message}`);
}

/** Run a command to completion, output straight to ours; throws on a non-zero exit. */
export function run(cmd, args, options = {}) {
  log(`$ ${[cmd, ...args].join(' ')}`);
  const r = spawnSync(cmd, args, { cwd: ROOT, stdio: 'inherit', ...options });
  if (r.error) throw new Error(`${cmd}: ${r.error.message}`);
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${r.status ?? r.signal}`);
}

/** Run a command quietly and return its trimmed stdout, or null when it cannot run or fails. */
export function probe(cmd, args) {
  const r = spawnSync(cmd, args, { cwd: ROOT, encoding: 'utf8' });
  if (r.error || r.status !== 0) return null;
  return r.stdout.trim();
}

/**
 * Run a command, copying its output to ours while also keeping it (so runners'
 * summaries can be counted). Resolves to { code, output }.
 */
export function runCaptured(cmd, args, options = {}) {
  log(`$ ${[cmd, ...args].join(' ')}`);
  return new Promise((resolvePromise) => {
    const child = spawn(cmd, args, { cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'], ...options });
    let output = '';
    child.stdout.on('data', (chunk) => {
      output += chunk;
      process.stdout.write(chunk);
    });
    child.stderr.on('data', (chunk) => {
      output += chunk;
      process.stderr.write(chunk);
    });
    child.on('error', (e) => resolvePromise({ code: 127, output: `${output}\n${e.message}` }));
    child.on('close', (code, signal) => resolvePromise({ code: code ?? (signal ? 128 : 1), output }));
  });
}

/** Newest modification time (ms) of the files below `path` (or of `path` itself). */
export function newestMtime(path, skip = () => false) {
  if (!existsSync(path)) return 0;
  const st = statSync(path);
  if (!st.isDirectory()) return st.mtimeMs;
  let newest = 0;
  for (const entry of readdirSync(path)) {
    const child = join(path, entry);
    if (skip(child)) continue;
    newest = Math.max(newest, newestMtime(child, skip));
  }
  return newest;
}

export function mtime(path) {
  return existsSync(path) ? statSync(path).mtimeMs : 0;
}

/** The local binary of an npm package (node_modules/.bin). */
export function bin(name) {
  return join(ROOT, 'node_modules', '.bin', name);
}
