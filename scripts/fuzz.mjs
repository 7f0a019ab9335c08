#!/usr/bin/env node
// Bounded fuzz runs (docs/ROBUSTNESS.md): each cargo-fuzz target in fuzz/ for --seconds N (default 60),
// on the committed seeds (fuzz/seeds/<target>) plus a working corpus (fuzz/corpus/<target>,
// not committed). Installs cargo-fuzz if missing. Exits non-zero if any target crashes;
// crashing inputs land in fuzz/artifacts/<target>/ — turn each into a named regression test.
//
// --smoke (what `npm test` runs): every target built in one stable cargo invocation, then
// each run once over its committed seeds only (libFuzzer -runs=0: no new inputs, nothing
// written), so a target that no longer builds or a seed that crashes again fails the
// tests in seconds; needs neither cargo-fuzz nor nightly. The search stays `npm run fuzz`.
//
//   node scripts/fuzz.mjs [--seconds 60] [--only obj,config] [--smoke]
//   npm run fuzz -- --seconds 600
import { spawnSync } from "node:child_process";
import { copyFileSync, existsSync, mkdirSync, readdirSync, statSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const fuzzDir = join(root, "fuzz");
const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] !== undefined ? args[i + 1] : dflt;
};
const seconds = Number(opt("seconds", "60"));
if (!Number.isFinite(seconds) || seconds <= 0) {
  console.error("--seconds must be a positive number");
  process.exit(2);
}
const all = readdirSync(join(fuzzDir, "fuzz_targets"))
  .filter((f) => f.endsWith(".rs"))
  .map((f) => f.slice(0, -3))
  .sort();
const only = opt("only", "");
const targets = only ? only.split(",").filter((t) => all.includes(t)) : all;

const smoke = args.includes("--smoke");

// fuzz/ is its own workspace and its Cargo.lock is not committed: resolved afresh, it would
// take whatever versions the registry has today, and the smoke would rebuild every
// dependency instead of reusing the workspace's. Starting from the workspace's lock (when
// it is missing or older) pins the shared crates to the same versions; cargo adds the
// fuzz-only ones.
const rootLock = join(root, "Cargo.lock");
const fuzzLock = join(fuzzDir, "Cargo.lock");
if (!existsSync(fuzzLock) || statSync(fuzzLock).mtimeMs < statSync(rootLock).mtimeMs) {
  copyFileSync(rootLock, fuzzLock);
}
if (smoke) process.exit(runSmoke());

/**
 * Build every target in one cargo invocation and replay each one's committed seeds. Built
 * with the stable toolchain into the workspace's own target dir, with the workspace's dev
 * profile (.cargo/config.toml, which cargo reads in fuzz/ too) and the same dependency
 * features as `cargo build -p cornerfold-cli`, so the dependencies are the ones the CLI
 * build of `npm test` already compiled; no cargo-fuzz, no nightly and no coverage
 * instrumentation, which a replay does not need (the long runs below build their own,
 * instrumented, release targets). The binaries land in target/debug/<target>.
 */
function runSmoke() {
  const target = join(root, "target");
  const build = spawnSync(
    "nice",
    [
      "cargo", "build", "--bins",
      ...(only ? targets.flatMap((t) => ["--bin", t]) : []),
    ],
    { cwd: fuzzDir, stdio: "inherit", env: { ...process.env, CARGO_TARGET_DIR: target } },
  );
  if (build.status !== 0) return build.status ?? 1;
  let failed = 0;
  for (const t of targets) {
    const seeds = join(fuzzDir, "seeds", t);
    const n = readdirSync(seeds).length;
    // -runs=0: the seeds only, no new inputs, nothing written
    const run = spawnSync(join(target, "debug", t), ["-runs=0", "-rss_limit_mb=2048", "-timeout=10", seeds], {
      encoding: "utf8",
    });
    const ok = run.status === 0;
    if (!ok) {
      failed += 1;
      process.stderr.write((run.stderr ?? String(run.error ?? "")).split("\n").slice(-25).join("\n") + "\n");
    }
    console.log(`fuzz smoke ${t}: ${n} seeds, ${ok ? "no crash" : "CRASH"}`);
  }
  return failed === 0 ? 0 : 1;
}

const have = spawnSync("cargo", ["+nightly", "fuzz", "--version"], { stdio: "ignore" });
if (have.status !== 0) {
  console.log("installing cargo-fuzz (cargo install cargo-fuzz) …");
  let inst = spawnSync("cargo", ["install", "cargo-fuzz", "--locked"], { stdio: "inherit" });
  // As for wasm-bindgen-cli (scripts/setup.mjs): a locked dependency may be missing from the
  // registry; the same version resolved afresh installs.
  if (inst.status !== 0) inst = spawnSync("cargo", ["install", "cargo-fuzz"], { stdio: "inherit" });
  if (inst.status !== 0) process.exit(inst.status ?? 1);
}

const results = [];
for (const t of targets) {
  const corpus = join(fuzzDir, "corpus", t);
  mkdirSync(corpus, { recursive: true });
  console.log(`\n== fuzz ${t} for ${seconds} s`);
  const run = spawnSync(
    "nice",
    [
      "cargo", "+nightly", "fuzz", "run", t, corpus, join(fuzzDir, "seeds", t), "--",
      `-max_total_time=${seconds}`, "-max_len=65536", "-rss_limit_mb=2048", "-timeout=10", "-print_final_stats=1",
    ],
    { cwd: fuzzDir, stdio: ["ignore", "inherit", "pipe"], encoding: "utf8" },
  );
  const err = run.stderr ?? "";
  process.stderr.write(err.split("\n").slice(-25).join("\n") + "\n");
  const stat = (k) => (err.match(new RegExp(`stat::${k}:\\s+(\\d+)`)) ?? [])[1] ?? "?";
  const cov = (err.match(/cov: (\d+) ft: (\d+)/g) ?? []).pop() ?? "cov: ?";
  results.push({ target: t, ok: run.status === 0, runs: stat("number_of_executed_units"), cov });
}
console.log("\n| target | result | runs | coverage |\n|---|---|---:|---|");
for (const r of results) console.log(`| ${r.target} | ${r.ok ? "no crash" : "CRASH (see fuzz/artifacts)"} | ${r.runs} | ${r.cov} |`);
process.exit(results.every((r) => r.ok) ? 0 : 1);
