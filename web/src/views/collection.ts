// Pure geometry and bookkeeping for the 2d view of a face's feature collection (§7):
// which collection a step shows, where the base line and joints are, the fit transform,
// the descriptor text and colour of a feature. No DOM here, so vitest checks it.

import type { CornerSkeleton, Feature, FeatureCollection, Step, StepLog, Vec2, Vec3 } from "../state/types";

/** The collection of `face` after `k` steps of `log` (k = 0: the initial one). */
export function collectionAt(log: StepLog, k: number, face: number): FeatureCollection | null {
  for (let j = Math.min(k, log.steps.length) - 1; j >= 0; j--) {
    const s = log.steps[j]!;
    if (s.face === face) return s.after;
  }
  return log.initial.find((c) => c.face === face) ?? log.initial[face] ?? null;
}

/** The step shown as "just done" at position k (null at k = 0). */
export function stepDone(log: StepLog, k: number): Step | null {
  return k > 0 ? (log.steps[Math.min(k, log.steps.length) - 1] ?? null) : null;
}

/** The step that comes next at position k (its features are the active ones). */
export function stepNext(log: StepLog, k: number): Step | null {
  return log.steps[k] ?? null;
}

/** The face the views should show at position k: the next step's, else the last done. */
export function faceForStep(log: StepLog, k: number): number | null {
  return stepNext(log, k)?.face ?? stepDone(log, k)?.face ?? null;
}

function len3(a: Vec3): number {
  return Math.hypot(a[0], a[1], a[2]);
}

/** Half the face angle λ/2 of face i (between edge i and edge i+1). */
export function halfFaceAngle(sk: CornerSkeleton, face: number): number {
  const n = sk.edges.length;
  const a = sk.edges[face % n]!;
  const b = sk.edges[(face + 1) % n]!;
  const cross: Vec3 = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return 0.5 * Math.atan2(len3(cross), dot);
}

/**
 * Half the base line length of a collection. From the skeleton when known
 * (a/2 = s·sin(λ/2), docs/ALGORITHM.md "Frames"); else from the first vertex and the left
 * joint line through (−a/2, 0).
 */
export function halfBase(c: FeatureCollection, sk: CornerSkeleton | null): number {
  if (sk && sk.edges.length > c.face) return c.s * Math.sin(halfFaceAngle(sk, c.face));
  const v = c.vertices[0];
  const j = c.left_joint;
  if (!v || Math.abs(j[1]) < 1e-12) return 0;
  return -(v[0] - (j[0] * v[1]) / j[1]);
}

export interface Bounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/** What the view must show: the polyline, the base line, a little below it. */
export function collectionBounds(c: FeatureCollection, half: number): Bounds {
  const xs = [-half, half, ...c.vertices.map((v) => v[0])];
  const ys = [0, ...c.vertices.map((v) => v[1])];
  const b = { minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys) };
  // Room for the annotations beside the features: more at the sides than above.
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY, 1e-3);
  return {
    minX: b.minX - 0.22 * size,
    maxX: b.maxX + 0.22 * size,
    minY: b.minY - 0.1 * size,
    maxY: b.maxY + 0.15 * size,
  };
}

/** World (x right, y up, metres) ↔ screen (CSS pixels, y down). */
export interface ViewTransform {
  scale: number;
  /** Screen position of world origin. */
  ox: number;
  oy: number;
}

export function fitTransform(b: Bounds, width: number, height: number, margin = 24): ViewTransform {
  const w = Math.max(b.maxX - b.minX, 1e-9);
  const h = Math.max(b.maxY - b.minY, 1e-9);
  const scale = Math.min((width - 2 * margin) / w, (height - 2 * margin) / h);
  const cx = (b.minX + b.maxX) / 2;
  const cy = (b.minY + b.maxY) / 2;
  return { scale, ox: width / 2 - cx * scale, oy: height / 2 + cy * scale };
}

export function toScreen(t: ViewTransform, p: Vec2): Vec2 {
  return [t.ox + p[0] * t.scale, t.oy - p[1] * t.scale];
}

export function toWorld(t: ViewTransform, q: Vec2): Vec2 {
  return [(q[0] - t.ox) / t.scale, (t.oy - q[1]) / t.scale];
}

/** Zoom by `factor` keeping the world point under screen point `q` fixed. */
export function zoomAt(t: ViewTransform, q: Vec2, factor: number): ViewTransform {
  const w = toWorld(t, q);
  const scale = t.scale * factor;
  return { scale, ox: q[0] - w[0] * scale, oy: q[1] + w[1] * scale };
}

/** The descriptor in the thesis' notation (§6.3, Fig. 7.6): `<`, `= jC f1`, `| g a`… */
export function descriptorText(f: Feature): string {
  const d = f.descriptor;
  const parts: string[] = [d.orientation];
  if (d.joint_continuity) parts.push("jC");
  if (d.fixed_shape !== undefined) parts.push(`f${d.fixed_shape}`);
  if (d.parent !== undefined) parts.push(`p${d.parent}`);
  if (d.child !== undefined) parts.push(`k${d.child}`);
  if (d.generated) parts.push("g");
  if (d.active) parts.push("a");
  return parts.join(" ");
}

/** A number as the annotation shows it: "Inf" for infinite (as Fig. 9.25), "—" when not computed. */
export function figure(v: number | null | undefined, infiniteWhenNull = false): string {
  if (v === undefined) return "—";
  if (v === null) return infiniteWhenNull ? "Inf" : "—";
  if (!Number.isFinite(v)) return "Inf";
  return Math.abs(v) >= 100 ? v.toFixed(1) : v.toFixed(3).replace(/\.?0+$/, "") || "0";
}

/** Annotation of Fig. 9.25 (§9.3): descriptor, preservation score, contraction length
 *  ("Inf" where infinite, the figure's notation) and reach (the ids of the features whose
 *  length the contraction changes, §9.3.1). "—" where the collection is not annotated
 *  (the composition's collections). */
export function annotation(f: Feature): string {
  const reach = f.reach === undefined ? "—" : `{${f.reach.join(",")}}`;
  return `${descriptorText(f)}  ${figure(f.preservation_score, true)}  cl ${figure(f.contraction_length, true)}  reach ${reach}`;
}

/** Colour by descriptor: generated features grey, else by orientation class (a fixed
 *  shape is drawn as a brown band under its features, view2d). */
export function featureColour(f: Feature): string {
  const d = f.descriptor;
  if (d.generated) return "#7f7f7f";
  switch (d.orientation) {
    case "=":
      return "#1f5fa8";
    case "|":
      return "#6a3d9a";
    default:
      return "#2a9d3a";
  }
}

export const POTENTIAL_STYLE: Record<string, { colour: string; width: number; label: string }> = {
  hbp: { colour: "#d62728", width: 2, label: "HBP hole building" },
  ofp: { colour: "#9467bd", width: 2, label: "OFP overflow" },
  ilp: { colour: "#1f77b4", width: 4, label: "ILP integrity loss" },
};

/** The score field of §7.1.2 at normalised (x, y) ∈ [0,1]²: x from the medial axis, y from the base line. */
export function scoreField(field: string, x: number, y: number): number {
  switch (field) {
    case "x2+y2":
      return x * x + y * y;
    case "xy2":
      return x * y * y;
    case "x":
      return x;
    default:
      return x + y * y;
  }
}
