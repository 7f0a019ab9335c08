// `npm test`: set up what is missing, then run every check in order, each runner
// printing its own summary: rustfmt and prettier (formatting), cargo test, clippy, the
// wasm build (the core must build for wasm32), tsc (strict), vitest, vite build, the
// browser tests, the fuzz smoke. The wasm build runs alongside the others from the start
// (`background`): its output is shown when its turn comes. Ends with one line
// "total: N passed, M failed" over all runners' tests; exits non-zero on any failure.
import { spawn } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, bin, log, runCaptured } from './lib.mjs';
import { setup } from './setup.mjs';

// eslint-disable-next-line no-control-regex
const stripAnsi = (text) => text.replace(/\x1b\[[0-9;]*m/g, '');

/** Counting a runner's own summary lines: returns { passed, failed } or null. */
const counters = {
  cargo(output) {
    let passed = 0;
    let failed = 0;
    for (const m of output.matchAll(/test result: \w+\. (\d+) passed; (\d+) failed/g)) {
      passed += Number(m[1]);
      failed += Number(m[2]);
    }
    return { passed, failed };
  },
  vitest(output) {
    const line = /^\s*Tests\s+(.*)$/m.exec(output)?.[1] ?? '';
    return { passed: Number(/(\d+) passed/.exec(line)?.[1] ?? 0), failed: Number(/(\d+) failed/.exec(line)?.[1] ?? 0) };
  },
  node(output) {
    return { passed: Number(/^# pass (\d+)/m.exec(output)?.[1] ?? 0), failed: Number(/^# fail (\d+)/m.exec(output)?.[1] ?? 0) };
  },
};

/** Start a command now, keeping its output to show later: resolves to { code, output, end }. */
function runBuffered(cmd, args) {
  return new Promise((resolvePromise) => {
    const child = spawn(cmd, args, { cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (chunk) => (output += chunk));
    child.stderr.on('data', (chunk) => (output += chunk));
    child.on('error', (e) => resolvePromise({ code: 127, output: `${output}\n${e.message}`, end: Date.now() }));
    child.on('close', (code, signal) => resolvePromise({ code: code ?? (signal ? 128 : 1), output, end: Date.now() }));
  });
}

const e2eFiles = () =>
  readdirSync(join(ROOT, 'tests', 'e2e'))
    .filter((f) => f.endsWith('.test.mjs'))
    .sort()
    .map((f) => join('tests', 'e2e', f));

const steps = [
  // Formatting first: seconds, and a failure names the file before any build starts.
  { name: 'cargo fmt', cmd: 'cargo', args: ['fmt', '--all', '--', '--check'] },
  { name: 'prettier', cmd: bin('prettier'), args: ['--check', '--cache', 'web/src/**/*.ts', 'web/vite.config.ts'] },
  // No issue numbers in code; no literal tolerance in the core outside its tolerance room
  // but the documented exceptions (scripts/tolerances-allowed.txt).
  { name: 'source check', cmd: process.execPath, args: [join('scripts', 'check-source.mjs')] },
  // `ts`: the TypeScript contract test (crates/wasm/src/contract.rs) fails when
  // web/src/generated differs from the Rust types.
  { name: 'cargo test', cmd: 'cargo', args: ['test', '--workspace', '--no-fail-fast', '--features', 'cornerfold-wasm/ts'], count: counters.cargo },
  // The same features as the tests: cargo then reuses the build scripts and proc-macros
  // the test build compiled (a different feature set rebuilds syn and every derive), and
  // the `ts` derives are linted too.
  { name: 'clippy', cmd: 'cargo', args: ['clippy', '--workspace', '--all-targets', '--features', 'cornerfold-wasm/ts', '--', '-D', 'warnings'] },
  // The native CLI, built once here exactly as vitest and the browser tests ask for it
  // (`cargo run -p cornerfold-cli`, no features), so that their `cargo run` is a freshness
  // check, not a build racing a test's timeout. It cannot reuse the test build's core:
  // there, the dev-dependency cjval and the `ts` feature change the features of serde,
  // memchr, smallvec and num-traits. The fuzz smoke reuses its dependencies.
  { name: 'cli build', cmd: 'cargo', args: ['build', '-p', 'cornerfold-cli'] },
  // Started with the run, beside cargo test: a release wasm32 build takes cargo's locks on
  // target/release and target/wasm32-unknown-unknown, the dev builds on target/debug, so
  // neither waits for the other, and on 2 cores each fills the core the other leaves idle
  // (one crate compiling alone, linking, single-threaded tests).
  { name: 'wasm build', cmd: process.execPath, args: [join('scripts', 'build-wasm.mjs')], background: true },
  { name: 'tsc', cmd: bin('tsc'), args: ['--noEmit', '-p', 'web/tsconfig.json'], needs: ['wasm build'] },
  { name: 'vitest', cmd: bin('vitest'), args: ['run', '--config', 'web/vite.config.ts'], needs: ['wasm build', 'cli build'], count: counters.vitest },
  { name: 'vite build', cmd: bin('vite'), args: ['build', '--config', 'web/vite.config.ts'], needs: ['wasm build'] },
  { name: 'browser tests', cmd: process.execPath, args: () => ['--test', ...e2eFiles()], needs: ['vite build', 'cli build'], count: counters.node },
  // Every fuzz target built (stable cargo, the workspace's dependencies) and replayed over its
  // committed seeds; `npm run fuzz -- --seconds 600` is the long search (docs/ROBUSTNESS.md).
  { name: 'fuzz smoke', cmd: process.execPath, args: [join('scripts', 'fuzz.mjs'), '--smoke'] },
];

async function main() {
  const started = Date.now();
  try {
    setup({ browser: true });
  } catch (e) {
    console.error(`[cornerfold] set-up failed: ${e.message}`);
    process.exit(1);
  }
  const results = new Map();
  const background = new Map(
    steps.filter((s) => s.background).map((s) => [s.name, { t0: Date.now(), run: runBuffered(s.cmd, s.args) }]),
  );
  for (const step of steps) {
    const t0 = background.get(step.name)?.t0 ?? Date.now();
    const blocked = (step.needs ?? []).filter((n) => results.get(n)?.ok !== true);
    if (blocked.length > 0) {
      results.set(step.name, { ok: false, skipped: true, seconds: 0, note: `skipped: ${blocked.join(', ')} failed` });
      continue;
    }
    log(`── ${step.name}`);
    let ok;
    let counts = null;
    let end = null;
    if (step.background) {
      const r = await background.get(step.name).run;
      process.stdout.write(r.output);
      ok = r.code === 0;
      end = r.end;
    } else if (step.fn) {
      try {
        step.fn();
        ok = true;
      } catch (e) {
        console.error(`[cornerfold] ${e.message}`);
        ok = false;
      }
    } else {
      const args = typeof step.args === 'function' ? step.args() : step.args;
      const { code, output } = await runCaptured(step.cmd, args, { env: { ...process.env, CI: process.env.CI ?? 'true' } });
      ok = code === 0;
      if (step.count) counts = step.count(stripAnsi(output));
      // A runner that exits 0 having run nothing has not tested anything.
      if (ok && counts && counts.passed === 0) {
        console.error(`[cornerfold] ${step.name} ran no test`);
        ok = false;
      }
    }
    const note = step.background ? 'alongside the steps before it' : undefined;
    results.set(step.name, { ok, seconds: ((end ?? Date.now()) - t0) / 1000, counts, note });
  }

  let passed = 0;
  let failed = 0;
  console.log('\n[cornerfold] summary');
  for (const [name, r] of results) {
    const tests = r.counts ? `  ${r.counts.passed} passed, ${r.counts.failed} failed` : '';
    const status = r.skipped ? 'SKIP' : r.ok ? ' ok ' : 'FAIL';
    console.log(`  [${status}] ${name.padEnd(14)} ${r.seconds.toFixed(1).padStart(6)} s${tests}${r.note ? `  (${r.note})` : ''}`);
    if (r.counts) {
      passed += r.counts.passed;
      failed += r.counts.failed;
    }
    if (!r.ok && !(r.counts?.failed > 0)) failed += 1; // a failed step without test counts counts once
  }
  const allOk = [...results.values()].every((r) => r.ok);
  console.log(`  total time ${((Date.now() - started) / 1000).toFixed(1)} s`);
  console.log(`total: ${passed} passed, ${failed} failed`);
  process.exit(allOk ? 0 : 1);
}

main();
