// Static guards (docs/ROBUSTNESS.md): no file-derived text ever reaches innerHTML/outerHTML/
// insertAdjacentHTML/document.write in web/src (allow-list: none today), and the built
// index.html carries the Content-Security-Policy (own scripts + 'wasm-unsafe-eval' only).
import assert from 'node:assert/strict';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { test } from 'node:test';
import { DIST, ROOT, ensureBuilt } from './harness.mjs';

/** `file:line` of a use whose right-hand side is a constant string; none are needed yet. */
const ALLOWED = new Set([]);

function sources(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...sources(path));
    else if (/\.(ts|js|mjs|html)$/.test(name)) out.push(path);
  }
  return out;
}

test('web/src never writes HTML from strings', () => {
  const sinks = /\b(innerHTML|outerHTML|insertAdjacentHTML|document\.write|createContextualFragment)\b/;
  const found = [];
  for (const file of sources(join(ROOT, 'web', 'src'))) {
    readFileSync(file, 'utf8')
      .split('\n')
      .forEach((line, i) => {
        const at = `${relative(ROOT, file)}:${i + 1}`;
        if (sinks.test(line) && !ALLOWED.has(at)) found.push(`${at}: ${line.trim()}`);
      });
  }
  assert.deepEqual(found, [], 'use textContent / el() from web/src/ui/dom.ts instead');
});

test('the built index.html sets a CSP: own scripts and wasm only', () => {
  ensureBuilt();
  const html = readFileSync(join(DIST, 'index.html'), 'utf8');
  const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html);
  assert.ok(meta, 'no CSP meta tag in web/dist/index.html');
  const policy = Object.fromEntries(meta[1].split(';').map((d) => d.trim().split(/\s+/)).map(([k, ...v]) => [k, v]));
  assert.deepEqual(policy['script-src'], ["'self'", "'wasm-unsafe-eval'"]);
  assert.deepEqual(policy['default-src'], ["'self'"]);
  assert.deepEqual(policy['object-src'], ["'none'"]);
  // no inline script in the built page (the policy would block it anyway)
  assert.doesNotMatch(html.replace(/<script[^>]*\bsrc=[^>]*><\/script>/g, ''), /<script/);
});
