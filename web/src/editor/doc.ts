// The detail editor's document: a `Detail` as drawn (points in metres, one descriptor per
// segment), the same shape the core's `readDetailDrawing` returns and its `detailAttributes`,
// `checkDetail`, `detailInstance` and `writeDetail` take. Pure functions that return a new
// document; the commands (commands.ts) keep the before and after for undo.
//
// Frame (docs/formats.md "The frame"): v0 at the origin, axis 1 along +x, axis 2 along
// (cos θ, −sin θ), the outward bisector between the two outward normals.

import type { Contour, Detail, SegmentDescriptor } from "../core/core.js";
import type { Vec2 } from "../state/types.js";

export type EditorDoc = Detail;

export function emptyDoc(name = "my-detail"): EditorDoc {
  return { name, theta_deg: 90, contours: [] };
}

export function cloneDoc(d: EditorDoc): EditorDoc {
  return JSON.parse(JSON.stringify(d)) as EditorDoc;
}

/** Fig. 5.4's labels, F01, F02, … over every segment, contour after contour. */
export function segmentLabel(doc: EditorDoc, contour: number, segment: number): string {
  let n = segment;
  for (let c = 0; c < contour; c++) n += doc.contours[c]?.segments.length ?? 0;
  return `F${String(n + 1).padStart(2, "0")}`;
}

export function axis2Direction(thetaDeg: number): Vec2 {
  const t = (thetaDeg * Math.PI) / 180;
  return [Math.cos(t), -Math.sin(t)];
}

/** Unit direction of the outward half of the bisector line (between the outward normals). */
export function outwardBisector(thetaDeg: number): Vec2 {
  const t = (thetaDeg * Math.PI) / 180;
  const x = -Math.sin(t);
  const y = 1 - Math.cos(t);
  const l = Math.hypot(x, y);
  return [x / l, y / l];
}

function withContour(doc: EditorDoc, c: number, f: (k: Contour) => Contour): EditorDoc {
  const next = cloneDoc(doc);
  const contour = next.contours[c];
  if (!contour) throw new EditError(`contour ${c} does not exist`);
  next.contours[c] = f(contour);
  // Stored instances (Fig. 5.7) have the old point counts: they no longer fit the drawing.
  delete next.instances;
  return next;
}

/** An edit the document cannot take (shown at its place, the document unchanged). */
export class EditError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "EditError";
  }
}

export function movePoint(doc: EditorDoc, c: number, k: number, p: Vec2): EditorDoc {
  return withContour(doc, c, (contour) => {
    if (!contour.points[k]) throw new EditError(`contour ${c} has no point ${k}`);
    contour.points[k] = [p[0], p[1]];
    return contour;
  });
}

/** Split segment `k` of contour `c` at `p`; both halves keep the segment's classes. */
export function insertPoint(doc: EditorDoc, c: number, k: number, p: Vec2): EditorDoc {
  return withContour(doc, c, (contour) => {
    const s = contour.segments[k];
    if (!s) throw new EditError(`contour ${c} has no segment ${k}`);
    contour.points.splice(k + 1, 0, [p[0], p[1]]);
    contour.segments.splice(k + 1, 0, { ...s });
    return contour;
  });
}

/** Remove point `k`: its two segments become one (with the first one's classes); an end
 *  point takes its segment with it. A contour keeps at least 2 points. */
export function deletePoint(doc: EditorDoc, c: number, k: number): EditorDoc {
  return withContour(doc, c, (contour) => {
    const n = contour.points.length;
    if (k < 0 || k >= n) throw new EditError(`contour ${c} has no point ${k}`);
    if (n <= 2) throw new EditError(`contour ${c} would have fewer than 2 points: delete the contour instead`);
    contour.points.splice(k, 1);
    contour.segments.splice(k === 0 ? 0 : k - 1 + (k === n - 1 ? 0 : 1), 1);
    return contour;
  });
}

export function addContour(doc: EditorDoc, contour: Contour): EditorDoc {
  if (contour.points.length < 2) throw new EditError("a contour needs at least 2 points");
  if (contour.segments.length !== contour.points.length - 1) throw new EditError("one descriptor per segment");
  const next = cloneDoc(doc);
  next.contours.push(JSON.parse(JSON.stringify(contour)) as Contour);
  delete next.instances;
  return next;
}

export function deleteContour(doc: EditorDoc, c: number): EditorDoc {
  if (!doc.contours[c]) throw new EditError(`contour ${c} does not exist`);
  const next = cloneDoc(doc);
  next.contours.splice(c, 1);
  delete next.instances;
  return next;
}

/** Classes of one segment (Table 5.2): a field set to `undefined` is removed. */
export type ClassPatch = { [K in keyof SegmentDescriptor]?: SegmentDescriptor[K] | undefined };

export function setClasses(doc: EditorDoc, c: number, k: number, patch: ClassPatch): EditorDoc {
  const next = cloneDoc(doc);
  const s = next.contours[c]?.segments[k];
  if (!s) throw new EditError(`contour ${c} has no segment ${k}`);
  for (const [key, v] of Object.entries(patch) as [keyof SegmentDescriptor, unknown][]) {
    if (v === undefined) delete (s as unknown as Record<string, unknown>)[key];
    else (s as unknown as Record<string, unknown>)[key] = v;
  }
  if (s.fixed_shape === undefined) delete s.fixed_axis;
  return next;
}

export function renameDoc(doc: EditorDoc, name: string): EditorDoc {
  const trimmed = name.trim();
  if (!trimmed) throw new EditError("a detail needs a name");
  return { ...cloneDoc(doc), name: trimmed };
}

/** Is the attribute intentional (kept by the templates, Table 5.2) or incidental? */
export interface AttributeClasses {
  /** A1: parallel to axis 1 (`=`), or the angle of a fixed shape fixed to axis 1. */
  angleAxis1: boolean;
  angleAxis2: boolean;
  /** The distance to its axis (a parallel set's, or a fixed shape's pose). */
  distance: boolean;
  /** L: only a fixed shape keeps its lengths (it moves as one unit, §5.3). */
  length: boolean;
}

export function attributeClasses(s: SegmentDescriptor): AttributeClasses {
  const fixed = s.fixed_shape !== undefined ? (s.fixed_axis ?? 1) : null;
  return {
    angleAxis1: s.orientation === "=" || fixed === 1,
    angleAxis2: s.orientation === "|" || fixed === 2,
    distance: s.orientation !== "<" || fixed !== null,
    length: fixed !== null,
  };
}

// ---- snapping (drawing) ---------------------------------------------------------------

export interface SnapOptions {
  thetaDeg: number;
  /** Snap distance in metres (the canvas turns pixels into metres). */
  tolerance: number;
  /** Grid spacing in metres (0 = no grid). */
  grid: number;
  /** The previous point of the polyline being drawn (parallels run through it). */
  previous?: Vec2 | null;
}

export interface Snapped {
  point: Vec2;
  /** What it snapped to, for the canvas to say ("axis 1", "∥ axis 2", "grid", …). */
  to: string[];
}

function projectOnLine(p: Vec2, base: Vec2, dir: Vec2): Vec2 {
  const t = (p[0] - base[0]) * dir[0] + (p[1] - base[1]) * dir[1];
  return [base[0] + dir[0] * t, base[1] + dir[1] * t];
}

function dist(a: Vec2, b: Vec2): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
}

function intersect(p: Vec2, u: Vec2, q: Vec2, v: Vec2): Vec2 | null {
  const den = u[0] * v[1] - u[1] * v[0];
  if (Math.abs(den) < 1e-12) return null;
  const t = ((q[0] - p[0]) * v[1] - (q[1] - p[1]) * v[0]) / den;
  return [p[0] + u[0] * t, p[1] + u[1] * t];
}

/**
 * Snap a drawn point: to the structural axes (lines through v0), to the parallels of the
 * axes through the previous point (so a segment comes out exactly `=` or `|`), and to the
 * grid. Two line snaps at once give their intersection; otherwise the nearest line wins,
 * and the grid applies along it (or freely when no line is near).
 */
export function snapPoint(p: Vec2, o: SnapOptions): Snapped {
  const a2 = axis2Direction(o.thetaDeg);
  const lines: { base: Vec2; dir: Vec2; name: string }[] = [
    { base: [0, 0], dir: [1, 0], name: "axis 1" },
    { base: [0, 0], dir: a2, name: "axis 2" },
  ];
  if (o.previous) {
    lines.push({ base: o.previous, dir: [1, 0], name: "∥ axis 1" }, { base: o.previous, dir: a2, name: "∥ axis 2" });
  }
  const near = lines
    .map((l) => ({ ...l, d: dist(p, projectOnLine(p, l.base, l.dir)) }))
    .filter((l) => l.d <= o.tolerance)
    .sort((x, y) => x.d - y.d);
  const gridded = (q: Vec2): Vec2 =>
    o.grid > 0 ? [Math.round(q[0] / o.grid) * o.grid, Math.round(q[1] / o.grid) * o.grid] : q;
  if (near.length >= 2) {
    for (let i = 1; i < near.length; i++) {
      const x = intersect(near[0]!.base, near[0]!.dir, near[i]!.base, near[i]!.dir);
      if (x && dist(x, p) <= 2 * o.tolerance) return { point: x, to: [near[0]!.name, near[i]!.name] };
    }
  }
  if (near.length >= 1) {
    const l = near[0]!;
    let q = projectOnLine(p, l.base, l.dir);
    if (o.grid > 0) {
      // Along the line to the grid step measured from its base.
      const t = (q[0] - l.base[0]) * l.dir[0] + (q[1] - l.base[1]) * l.dir[1];
      const tg = Math.round(t / o.grid) * o.grid;
      q = [l.base[0] + l.dir[0] * tg, l.base[1] + l.dir[1] * tg];
    }
    return { point: q, to: [l.name] };
  }
  if (o.grid > 0) {
    const g = gridded(p);
    if (dist(g, p) <= o.tolerance) return { point: g, to: ["grid"] };
  }
  return { point: p, to: [] };
}

/** The segment of any contour nearest to `p` within `tolerance` (for inserting a point). */
export function nearestSegment(
  doc: EditorDoc,
  p: Vec2,
  tolerance: number,
): { contour: number; segment: number; point: Vec2 } | null {
  let best: { contour: number; segment: number; point: Vec2; d: number } | null = null;
  doc.contours.forEach((c, ci) => {
    for (let k = 0; k + 1 < c.points.length; k++) {
      const a = c.points[k]!;
      const b = c.points[k + 1]!;
      const d: Vec2 = [b[0] - a[0], b[1] - a[1]];
      const l2 = d[0] * d[0] + d[1] * d[1];
      if (l2 === 0) continue;
      const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2));
      const q: Vec2 = [a[0] + d[0] * t, a[1] + d[1] * t];
      const dd = dist(p, q);
      if (dd <= tolerance && (!best || dd < best.d)) best = { contour: ci, segment: k, point: q, d: dd };
    }
  });
  if (!best) return null;
  const { contour, segment, point } = best;
  return { contour, segment, point };
}

export function nearestPoint(doc: EditorDoc, p: Vec2, tolerance: number): { contour: number; point: number } | null {
  let best: { contour: number; point: number; d: number } | null = null;
  doc.contours.forEach((c, ci) =>
    c.points.forEach((q, k) => {
      const d = dist(p, q);
      if (d <= tolerance && (!best || d < best.d)) best = { contour: ci, point: k, d };
    }),
  );
  if (!best) return null;
  const { contour, point } = best;
  return { contour, point };
}
