// Pure helpers on corner configurations: normalising, comparing, assigning details.
// The core validates; these only keep the page's copy well-formed.

import {
  CORNER_FORMAT,
  type AssignRef,
  type CornerConfig,
  type DetailKey,
  type DetailSource,
  type Params,
} from "./types";

export const DEFAULT_PARAMS: Params = { T: 0.01, alpha_deg: 20, score_field: "x+y2", cap: "extend" };

/** A deep copy (configurations are plain JSON). */
export function cloneConfig(c: CornerConfig): CornerConfig {
  return JSON.parse(JSON.stringify(c)) as CornerConfig;
}

/** Fill defaulted params so two equal configurations serialise equally. */
export function normaliseConfig(raw: unknown): CornerConfig {
  const c = raw as CornerConfig;
  const params = { ...DEFAULT_PARAMS, ...(c.params ?? {}) };
  const out: CornerConfig = {
    format: c.format,
    skeleton: c.skeleton,
    details: c.details,
    assign: c.assign,
    params,
  };
  if (typeof c.step === "number") out.step = c.step;
  return out;
}

/** JSON with object keys sorted: the form compared and hashed (key order is not meaning). */
export function canonicalJson(value: unknown): string {
  return JSON.stringify(sortKeys(value));
}

function sortKeys(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(sortKeys);
  if (v && typeof v === "object") {
    const o = v as Record<string, unknown>;
    const out: Record<string, unknown> = {};
    for (const k of Object.keys(o).sort()) out[k] = sortKeys(o[k]);
    return out;
  }
  return v;
}

/** The configuration without the UI's current step (what a solve depends on). */
export function solveKey(c: CornerConfig): string {
  const { step: _step, ...rest } = c;
  return canonicalJson(rest);
}

/** Quick shape check before anything is sent to the core; returns a message or null. */
export function shapeProblem(raw: unknown): string | null {
  if (!raw || typeof raw !== "object" || Array.isArray(raw)) return "not a JSON object";
  const c = raw as Partial<CornerConfig>;
  if (c.format !== CORNER_FORMAT)
    return `format: expected "${CORNER_FORMAT}", found ${JSON.stringify(c.format ?? null)}`;
  if (!c.skeleton || !Array.isArray(c.skeleton.edges)) return "skeleton: missing edges";
  if (!Array.isArray(c.details)) return "details: missing";
  if (!Array.isArray(c.assign)) return "assign: missing";
  if (c.step !== undefined && c.step !== null && (!Number.isInteger(c.step) || c.step < 0))
    return "step: not a non-negative integer";
  return null;
}

/** The name a detail source goes by (`library:NAME` → NAME, embedded → its `name`). */
export function sourceName(src: DetailSource): string {
  if (typeof src === "string") return src.startsWith("library:") ? src.slice(8) : src;
  const n = src["name"];
  return typeof n === "string" ? n : "(unnamed detail)";
}

/** Index into `details` that an assignment entry refers to, or -1. */
export function resolveAssign(c: CornerConfig, a: AssignRef): number {
  const key: DetailKey = typeof a === "object" ? a.detail : a;
  if (typeof key === "number") return key < c.details.length ? key : -1;
  const name = key.startsWith("library:") ? key.slice(8) : key;
  return c.details.findIndex((d) => d === key || d === `library:${name}` || sourceName(d) === name);
}

export function isMirrored(a: AssignRef): boolean {
  return typeof a === "object" && a.mirror === true;
}

/** The same detail source (library references by name, embedded ones by content). */
function sameSource(a: DetailSource, b: DetailSource): boolean {
  if (typeof a === "string" || typeof b === "string") return a === b;
  return canonicalJson(a) === canonicalJson(b);
}

/**
 * Assign `source` to `edge`, keeping its mirror flag; details no edge uses any more are
 * dropped and indices rewritten, so a shared link carries nothing it does not need.
 */
export function assignDetail(c: CornerConfig, edge: number, source: DetailSource): CornerConfig {
  const next = cloneConfig(c);
  const indices = next.assign.map((a) => resolveAssign(next, a));
  const mirrors = next.assign.map(isMirrored);
  let idx = next.details.findIndex((d) => sameSource(d, source));
  if (idx < 0) {
    next.details.push(JSON.parse(JSON.stringify(source)) as DetailSource);
    idx = next.details.length - 1;
  }
  indices[edge] = idx;
  const used = [...new Set(indices.filter((i) => i >= 0))].sort((x, y) => x - y);
  const remap = new Map(used.map((old, i) => [old, i]));
  next.details = used.map((i) => next.details[i]!);
  next.assign = indices.map((i, e) => {
    const r = remap.get(i) ?? 0;
    return mirrors[e] ? { detail: r, mirror: true } : r;
  });
  return next;
}

/** Toggle the mirror flag of an edge's assignment (docs/formats.md). */
export function setMirror(c: CornerConfig, edge: number, mirror: boolean): CornerConfig {
  const next = cloneConfig(c);
  const idx = resolveAssign(next, next.assign[edge]!);
  next.assign[edge] = mirror ? { detail: idx, mirror: true } : idx;
  return next;
}
