#!/usr/bin/env node
// Source hygiene, a step of `npm test` (well under a second):
// - no issue number in code, tests or the text users see (comments say what and why);
// - no literal tolerance in the core outside crates/core/src/tolerance.rs (its scaling
//   rule and named constants), except the documented exceptions listed with their reason
//   in scripts/tolerances-allowed.txt. Unit tests (`#[cfg(test)]` onwards, tests.rs,
//   *_tests.rs) compare with their own tolerances and are not looked at.
// Prints every finding as file:line and exits non-zero when there is one.
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { ROOT } from "./lib.mjs";

const walk = (dir, keep) =>
  readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (name === "node_modules" || name === "target" || name === "pkg") return [];
    return statSync(path).isDirectory() ? walk(path, keep) : keep(name) ? [path] : [];
  });

const findings = [];

// Issue numbers: the same files the brief's grep reads.
const issue = /[Ii]ssues? #?[0-9]+/;
const codeFiles = ["crates", "web/src", "scripts", "tests"].flatMap((d) =>
  walk(join(ROOT, d), (n) => /\.(rs|ts|mjs)$/.test(n)),
);
for (const file of codeFiles) {
  readFileSync(file, "utf8")
    .split("\n")
    .forEach((line, i) => {
      if (issue.test(line)) findings.push(`${relative(ROOT, file)}:${i + 1}: names an issue number: ${line.trim()}`);
    });
}

// Literal tolerances in the core's non-test code.
const allowed = readFileSync(join(ROOT, "scripts", "tolerances-allowed.txt"), "utf8")
  .split("\n")
  .filter((l) => l.trim() && !l.startsWith("#"))
  .map((l) => {
    const [path, code, why] = l.split(" | ").map((s) => s.trim());
    return { path, code, why, used: 0 };
  });
const literal = /\b\d+(?:\.\d+)?e-\d+\b|\b0\.000\d*\b/g;
const core = join(ROOT, "crates", "core", "src");
for (const file of walk(core, (n) => n.endsWith(".rs") && n !== "tests.rs" && !n.endsWith("_tests.rs"))) {
  const path = relative(ROOT, file);
  if (path === "crates/core/src/tolerance.rs") continue;
  const text = readFileSync(file, "utf8").split("#[cfg(test)]")[0];
  text.split("\n").forEach((line, i) => {
    const code = line.replace(/"(\\.|[^"\\])*"/g, '""').split("//")[0];
    for (const m of code.matchAll(literal)) {
      const entry = allowed.find((a) => a.path === path && line.includes(a.code) && a.code.includes(m[0]));
      if (entry) entry.used += 1;
      else findings.push(`${path}:${i + 1}: literal tolerance ${m[0]} (name it in tolerance.rs, or list it in scripts/tolerances-allowed.txt with why): ${line.trim()}`);
    }
  });
}
for (const a of allowed) {
  if (a.used === 0) findings.push(`scripts/tolerances-allowed.txt: allows "${a.code}" in ${a.path}, which is not there any more`);
}

for (const f of findings) console.error(f);
console.log(`check-source: ${findings.length} finding(s); ${allowed.length} documented tolerance exceptions`);
process.exit(findings.length === 0 ? 0 : 1);
