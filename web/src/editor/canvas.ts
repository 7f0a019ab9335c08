// The detail editor's two canvases: the drawing (editable: draw a contour, move, insert and
// delete points, with snapping) and the θ-instance the core made of it (read-only, with the
// repairs of Fig. 5.6 marked). Both draw the frame of the detail (docs/formats.md "The
// frame"): v0, axis 1, axis 2 at θ, the outward bisector, the building's wedge shaded; the
// contours directed (an arrow per segment) and labelled F01, F02, … as in Fig. 5.4.

import type { Contour, Detail, RepairMark, RuleFailure, SegmentDescriptor } from "../core/core.js";
import type { Vec2 } from "../state/types.js";
import {
  axis2Direction,
  nearestPoint,
  nearestSegment,
  outwardBisector,
  segmentLabel,
  snapPoint,
  type EditorDoc,
  type Snapped,
} from "./doc";

/** World (metres, y up) ↔ canvas CSS pixels. */
export class Frame2d {
  scale = 200;
  ox = 0;
  oy = 0;

  fit(points: Vec2[], width: number, height: number, margin = 40): void {
    let [x0, y0, x1, y1] = [-0.3, -0.3, 0.3, 0.3];
    for (const [x, y] of points) {
      x0 = Math.min(x0, x);
      y0 = Math.min(y0, y);
      x1 = Math.max(x1, x);
      y1 = Math.max(y1, y);
    }
    const pad = 0.08 * Math.max(x1 - x0, y1 - y0);
    [x0, y0, x1, y1] = [x0 - pad, y0 - pad, x1 + pad, y1 + pad];
    this.scale = Math.max(1e-6, Math.min((width - 2 * margin) / (x1 - x0), (height - 2 * margin) / (y1 - y0)));
    this.ox = width / 2 - (this.scale * (x0 + x1)) / 2;
    this.oy = height / 2 + (this.scale * (y0 + y1)) / 2;
  }

  toScreen([x, y]: Vec2): Vec2 {
    return [this.ox + this.scale * x, this.oy - this.scale * y];
  }

  toWorld([u, v]: Vec2): Vec2 {
    return [(u - this.ox) / this.scale, (this.oy - v) / this.scale];
  }
}

const INK = "#222";
const COLOURS = { "=": "#1f5fa8", "|": "#2e7d32", "<": "#555", fixed: "#c62828", generated: "#8e24aa" };

function classColour(s: SegmentDescriptor): string {
  if (s.generated) return COLOURS.generated;
  if (s.fixed_shape !== undefined) return COLOURS.fixed;
  return COLOURS[s.orientation];
}

function prepare(canvas: HTMLCanvasElement): { g: CanvasRenderingContext2D; w: number; h: number } | null {
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  if (w === 0 || h === 0) return null;
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const g = canvas.getContext("2d");
  if (!g) return null;
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.fillStyle = "#fff";
  g.fillRect(0, 0, w, h);
  return { g, w, h };
}

function text(
  g: CanvasRenderingContext2D,
  s: string,
  [x, y]: Vec2,
  colour = INK,
  align: CanvasTextAlign = "center",
  font = "12px system-ui, sans-serif",
): void {
  g.font = font;
  g.textAlign = align;
  g.textBaseline = "middle";
  g.lineJoin = "round";
  g.strokeStyle = "rgba(255,255,255,0.92)";
  g.lineWidth = 4;
  g.strokeText(s, x, y);
  g.fillStyle = colour;
  g.fillText(s, x, y);
}

/** v0, the axes (solid rays where they lie in the building's faces), the outward bisector. */
function drawFrame(g: CanvasRenderingContext2D, f: Frame2d, thetaDeg: number, w: number, h: number): void {
  const reach = (2 * Math.hypot(w, h)) / f.scale;
  const v0 = f.toScreen([0, 0]);
  const a2 = axis2Direction(thetaDeg);
  const b = outwardBisector(thetaDeg);
  // The building's wedge between the axes.
  g.fillStyle = "rgba(120,120,110,0.08)";
  g.beginPath();
  g.moveTo(...v0);
  g.lineTo(...f.toScreen([reach, 0]));
  const steps = 24;
  const t = (thetaDeg * Math.PI) / 180;
  for (let i = 1; i <= steps; i++) {
    const a = (t * i) / steps;
    g.lineTo(...f.toScreen([reach * Math.cos(a), -reach * Math.sin(a)]));
  }
  g.closePath();
  g.fill();
  g.setLineDash([6, 4]);
  g.strokeStyle = "#888";
  g.lineWidth = 1.2;
  for (const d of [[1, 0] as Vec2, a2]) {
    g.beginPath();
    g.moveTo(...v0);
    g.lineTo(...f.toScreen([d[0] * reach, d[1] * reach]));
    g.stroke();
  }
  g.setLineDash([2, 4]);
  g.strokeStyle = "#b07a00";
  g.beginPath();
  g.moveTo(...v0);
  g.lineTo(...f.toScreen([b[0] * reach, b[1] * reach]));
  g.stroke();
  g.setLineDash([]);
  g.fillStyle = INK;
  g.beginPath();
  g.arc(v0[0], v0[1], 3.5, 0, 2 * Math.PI);
  g.fill();
  // v0 named on the side away from both axes (the building's wedge is where layers run).
  const away: Vec2 = [-(1 + a2[0]), -(0 + a2[1])];
  const al = Math.hypot(away[0], away[1]) || 1;
  text(g, "v0", [v0[0] + (16 * away[0]) / al, v0[1] - (16 * away[1]) / al], INK);
  // Axis names where their rays leave the canvas, inside it.
  const p1 = rayExit(v0, [1, 0], w, h, 30);
  text(g, "axis 1", [p1[0] - 8, p1[1] + 12], "#666", "right");
  const p2 = rayExit(v0, [a2[0], -a2[1]], w, h, 24);
  text(g, "axis 2", [p2[0] + 8, p2[1] - 4], "#666", "left");
  const pb = rayExit(v0, [b[0], -b[1]], w, h, 26);
  text(g, "outward bisector", [pb[0] + 6, pb[1] + 4], "#b07a00", pb[0] > w / 2 ? "right" : "left");
}

/** Where the screen ray from `o` along `d` leaves the canvas shrunk by `inset`. */
function rayExit(o: Vec2, d: Vec2, w: number, h: number, inset: number): Vec2 {
  let t = Infinity;
  if (d[0] > 1e-9) t = Math.min(t, (w - inset - o[0]) / d[0]);
  if (d[0] < -1e-9) t = Math.min(t, (inset - o[0]) / d[0]);
  if (d[1] > 1e-9) t = Math.min(t, (h - inset - o[1]) / d[1]);
  if (d[1] < -1e-9) t = Math.min(t, (inset - o[1]) / d[1]);
  t = Math.max(0, Number.isFinite(t) ? t : 0);
  return [o[0] + d[0] * t, o[1] + d[1] * t];
}

/** Label boxes placed so far in one render: a label that would overlap one moves outward. */
export class LabelPlacer {
  private boxes: [number, number, number, number][] = [];

  /** Reserve an area (points, other text) labels should avoid. */
  reserve(x: number, y: number, r: number): void {
    this.boxes.push([x - r, y - r, x + r, y + r]);
  }

  place(g: CanvasRenderingContext2D, s: string, mid: Vec2, n: Vec2, font: string): Vec2 {
    g.font = font;
    const w = g.measureText(s).width / 2 + 2;
    const hh = 8;
    for (const dist of [13, 24, 36, -14, -26, 48, 60]) {
      const p: Vec2 = [mid[0] + n[0] * dist, mid[1] + n[1] * dist];
      const box: [number, number, number, number] = [p[0] - w, p[1] - hh, p[0] + w, p[1] + hh];
      if (!this.boxes.some((b) => box[0] < b[2] && box[2] > b[0] && box[1] < b[3] && box[3] > b[1])) {
        this.boxes.push(box);
        return p;
      }
    }
    const p: Vec2 = [mid[0] + n[0] * 13, mid[1] + n[1] * 13];
    this.boxes.push([p[0] - w, p[1] - hh, p[0] + w, p[1] + hh]);
    return p;
  }
}

function arrow(g: CanvasRenderingContext2D, a: Vec2, b: Vec2, colour: string): void {
  const m: Vec2 = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const l = Math.hypot(b[0] - a[0], b[1] - a[1]);
  if (l < 18) return;
  const d: Vec2 = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
  const s = 6;
  g.fillStyle = colour;
  g.beginPath();
  g.moveTo(m[0] + d[0] * s, m[1] + d[1] * s);
  g.lineTo(m[0] - d[0] * s - d[1] * s * 0.7, m[1] - d[1] * s + d[0] * s * 0.7);
  g.lineTo(m[0] - d[0] * s + d[1] * s * 0.7, m[1] - d[1] * s - d[0] * s * 0.7);
  g.closePath();
  g.fill();
}

/** One contour: its segments coloured by class, an arrow and a label per segment. */
function drawContour(
  g: CanvasRenderingContext2D,
  f: Frame2d,
  c: Contour,
  label: (k: number) => string,
  opts: { width?: number; points?: boolean; dim?: boolean; labels?: LabelPlacer } = {},
): void {
  const pts = c.points.map((p) => f.toScreen(p));
  const labels = opts.labels ?? new LabelPlacer();
  for (let k = 0; k + 1 < pts.length; k++) {
    const s = c.segments[k];
    const colour = opts.dim ? "#bbb" : s ? classColour(s) : INK;
    g.strokeStyle = colour;
    g.lineWidth = (opts.width ?? 2.2) + (s?.fixed_shape !== undefined ? 1 : 0);
    g.beginPath();
    g.moveTo(...pts[k]!);
    g.lineTo(...pts[k + 1]!);
    g.stroke();
    if (opts.dim) continue;
    arrow(g, pts[k]!, pts[k + 1]!, colour);
    const [a, b] = [pts[k]!, pts[k + 1]!];
    const l = Math.hypot(b[0] - a[0], b[1] - a[1]) || 1;
    // On the right of the direction of travel: outside the building for a contour drawn
    // from the axis-1 end to the axis-2 end.
    const n: Vec2 = [-(b[1] - a[1]) / l, (b[0] - a[0]) / l];
    const font = "bold 12px system-ui, sans-serif";
    text(
      g,
      label(k),
      labels.place(g, label(k), [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], n, font),
      colour,
      "center",
      font,
    );
  }
  if (opts.points) {
    g.fillStyle = "#fff";
    g.strokeStyle = INK;
    g.lineWidth = 1.2;
    for (const p of pts) {
      g.beginPath();
      g.arc(p[0], p[1], 3.2, 0, 2 * Math.PI);
      g.fill();
      g.stroke();
    }
  }
}

function legend(g: CanvasRenderingContext2D, h: number, entries: [string, string][]): void {
  let x = 10;
  const y = h - 12;
  g.font = "11px system-ui, sans-serif";
  for (const [colour, name] of entries) {
    g.fillStyle = colour;
    g.fillRect(x, y - 4, 14, 4);
    text(g, name, [x + 18, y - 2], "#444", "left", "11px system-ui, sans-serif");
    x += 24 + g.measureText(name).width + 10;
  }
}

const CLASS_LEGEND: [string, string][] = [
  [COLOURS["="], "= parallel set 1"],
  [COLOURS["|"], "| parallel set 2"],
  [COLOURS["<"], "< angled"],
  [COLOURS.fixed, "fixed shape"],
];

export type Tool = "select" | "draw";

export interface DrawingHandlers {
  move(contour: number, point: number, to: Vec2): void;
  insert(contour: number, segment: number, at: Vec2): void;
  finishContour(points: Vec2[]): void;
  select(sel: { contour: number; point: number } | null): void;
}

/** The drawing: the document at its own θ, editable. */
export class DrawingCanvas {
  readonly frame = new Frame2d();
  tool: Tool = "select";
  doc: EditorDoc | null = null;
  failures: RuleFailure[] = [];
  selected: { contour: number; point: number } | null = null;
  /** The polyline being drawn (draw tool). */
  pending: Vec2[] = [];
  private hover: Snapped | null = null;
  private drag: { contour: number; point: number; at: Vec2 } | null = null;
  private fitted = false;
  private queued = false;
  grid = 0.05;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private handlers: DrawingHandlers,
  ) {
    canvas.addEventListener("pointerdown", (e) => this.down(e));
    canvas.addEventListener("pointermove", (e) => this.moveTo(e));
    canvas.addEventListener("pointerup", (e) => this.up(e));
    canvas.addEventListener("dblclick", (e) => this.dbl(e));
    new ResizeObserver(() => this.refit()).observe(canvas);
  }

  show(doc: EditorDoc, failures: RuleFailure[], refit = false): void {
    this.doc = doc;
    this.failures = failures;
    if (refit || !this.fitted) this.refit();
    else this.requestRender();
  }

  refit(): void {
    const pts = this.doc?.contours.flatMap((c) => c.points) ?? [];
    this.frame.fit(
      pts.length
        ? pts
        : [
            [-1, -1],
            [1, 1],
          ],
      this.canvas.clientWidth,
      this.canvas.clientHeight,
    );
    this.fitted = this.canvas.clientWidth > 0;
    this.requestRender();
  }

  setTool(tool: Tool): void {
    this.tool = tool;
    this.pending = [];
    this.hover = null;
    this.canvas.dataset["tool"] = tool;
    this.requestRender();
  }

  requestRender(): void {
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      this.render();
    });
  }

  private world(e: PointerEvent | MouseEvent): Vec2 {
    const r = this.canvas.getBoundingClientRect();
    return this.frame.toWorld([e.clientX - r.left, e.clientY - r.top]);
  }

  private tolerance(px = 9): number {
    return px / this.frame.scale;
  }

  private snap(p: Vec2, previous: Vec2 | null): Snapped {
    return snapPoint(p, {
      thetaDeg: this.doc?.theta_deg ?? 90,
      tolerance: this.tolerance(),
      grid: this.grid,
      previous,
    });
  }

  private down(e: PointerEvent): void {
    if (!this.doc) return;
    const p = this.world(e);
    if (this.tool === "draw") {
      const s = this.snap(p, this.pending.at(-1) ?? null);
      const last = this.pending.at(-1);
      // A click on the last point again ends the contour.
      if (last && Math.hypot(s.point[0] - last[0], s.point[1] - last[1]) < this.tolerance(4)) {
        this.finish();
        return;
      }
      this.pending.push(s.point);
      this.requestRender();
      return;
    }
    const hit = nearestPoint(this.doc, p, this.tolerance());
    this.handlers.select(hit);
    if (hit) {
      this.drag = { ...hit, at: this.doc.contours[hit.contour]!.points[hit.point]! };
      this.canvas.setPointerCapture(e.pointerId);
    }
  }

  private moveTo(e: PointerEvent): void {
    if (!this.doc) return;
    const p = this.world(e);
    if (this.tool === "draw") {
      this.hover = this.snap(p, this.pending.at(-1) ?? null);
      this.requestRender();
    } else if (this.drag) {
      const c = this.doc.contours[this.drag.contour]!;
      // Parallels through the neighbour before the point (the segment comes out = or |).
      const prev = c.points[this.drag.point - 1] ?? c.points[this.drag.point + 1] ?? null;
      this.hover = this.snap(p, prev);
      this.drag.at = this.hover.point;
      this.requestRender();
    }
  }

  private up(e: PointerEvent): void {
    if (this.drag) {
      const d = this.drag;
      this.drag = null;
      this.hover = null;
      this.canvas.releasePointerCapture(e.pointerId);
      const from = this.doc?.contours[d.contour]?.points[d.point];
      if (from && (from[0] !== d.at[0] || from[1] !== d.at[1])) this.handlers.move(d.contour, d.point, d.at);
      else this.requestRender();
    }
  }

  private dbl(e: MouseEvent): void {
    if (!this.doc || this.tool !== "select") return;
    const p = this.world(e);
    if (nearestPoint(this.doc, p, this.tolerance())) return;
    const s = nearestSegment(this.doc, p, this.tolerance());
    if (s) this.handlers.insert(s.contour, s.segment, s.point);
  }

  /** End the polyline being drawn (at least 2 points). */
  finish(): void {
    const pts = this.pending;
    this.pending = [];
    this.hover = null;
    if (pts.length >= 2) this.handlers.finishContour(pts);
    this.requestRender();
  }

  cancel(): void {
    this.pending = [];
    this.hover = null;
    this.requestRender();
  }

  render(): void {
    const c = prepare(this.canvas);
    if (!c || !this.doc) return;
    const { g, w, h } = c;
    const doc = this.doc;
    drawGrid(g, this.frame, w, h, this.grid);
    drawFrame(g, this.frame, doc.theta_deg, w, h);
    const labels = new LabelPlacer();
    const shownContours = doc.contours.map((contour, ci) =>
      this.drag && this.drag.contour === ci
        ? { ...contour, points: contour.points.map((p, k) => (k === this.drag!.point ? this.drag!.at : p)) }
        : contour,
    );
    for (const c of shownContours) for (const p of c.points) labels.reserve(...this.frame.toScreen(p), 4);
    labels.reserve(...this.frame.toScreen([0, 0]), 6);
    for (const f of this.failures) if (f.point) labels.reserve(...this.frame.toScreen(f.point), 14);
    shownContours.forEach((shown, ci) => {
      drawContour(g, this.frame, shown, (k) => segmentLabel(doc, ci, k), {
        points: true,
        width: ci === 0 ? 2.6 : 1.8,
        labels,
      });
      const end = this.frame.toScreen(shown.points[0]!);
      text(
        g,
        shown.name ?? (ci === 0 ? "envelope" : `contour ${ci}`),
        [end[0] + 8, end[1]],
        "#666",
        "left",
        "italic 11px system-ui, sans-serif",
      );
    });
    if (this.selected) {
      const p = doc.contours[this.selected.contour]?.points[this.selected.point];
      if (p) {
        const s = this.frame.toScreen(p);
        g.strokeStyle = "#ff7f0e";
        g.lineWidth = 2.5;
        g.beginPath();
        g.arc(s[0], s[1], 8, 0, 2 * Math.PI);
        g.stroke();
      }
    }
    // Rule failures where they are.
    this.failures.forEach((f, i) => {
      if (!f.point) return;
      const s = this.frame.toScreen(f.point);
      g.strokeStyle = "#b00020";
      g.fillStyle = "rgba(176,0,32,0.12)";
      g.lineWidth = 2;
      g.beginPath();
      g.arc(s[0], s[1], 11, 0, 2 * Math.PI);
      g.fill();
      g.stroke();
      text(g, `${i + 1}`, [s[0] + 15, s[1] - 13], "#b00020", "left", "bold 12px system-ui, sans-serif");
    });
    if (this.tool === "draw") {
      const pts = [...this.pending, ...(this.hover ? [this.hover.point] : [])].map((p) => this.frame.toScreen(p));
      g.strokeStyle = "#ff7f0e";
      g.lineWidth = 2;
      g.setLineDash([5, 3]);
      g.beginPath();
      pts.forEach((p, i) => (i ? g.lineTo(...p) : g.moveTo(...p)));
      g.stroke();
      g.setLineDash([]);
      for (const p of pts) {
        g.fillStyle = "#ff7f0e";
        g.beginPath();
        g.arc(p[0], p[1], 3, 0, 2 * Math.PI);
        g.fill();
      }
    }
    if (this.hover && this.hover.to.length) {
      const s = this.frame.toScreen(this.hover.point);
      text(
        g,
        `snap: ${this.hover.to.join(" × ")}`,
        [s[0] + 12, s[1] + 14],
        "#ff7f0e",
        "left",
        "11px system-ui, sans-serif",
      );
    }
    text(g, `drawing at θ = ${fmt(doc.theta_deg)}°`, [10, 14], "#444", "left", "bold 12px system-ui, sans-serif");
    if (doc.contours.length === 0 && this.tool !== "draw")
      text(
        g,
        "No contour yet: press “Draw contour”, then click from the axis-1 end to the axis-2 end",
        [w / 2, h / 2 - 60],
        "#666",
      );
    legend(g, h, CLASS_LEGEND);
  }
}

function drawGrid(g: CanvasRenderingContext2D, f: Frame2d, w: number, h: number, step: number): void {
  if (step <= 0 || step * f.scale < 8) return;
  const [x0, y1] = f.toWorld([0, 0]);
  const [x1, y0] = f.toWorld([w, h]);
  g.strokeStyle = "#f0f0ea";
  g.lineWidth = 1;
  g.beginPath();
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    const [u] = f.toScreen([x, 0]);
    g.moveTo(u, 0);
    g.lineTo(u, h);
  }
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    const [, v] = f.toScreen([0, y]);
    g.moveTo(0, v);
    g.lineTo(w, v);
  }
  g.stroke();
}

export function fmt(x: number, digits = 1): string {
  return Number.isInteger(x) ? String(x) : x.toFixed(digits);
}

const REPAIR_TEXT: Record<RepairMark["kind"], [string, string]> = {
  lengthened: ["T", "free end lengthened to T"],
  eliminated: ["T", "shorter than T: eliminated"],
  chamfered: ["α", "angle below α: chamfered"],
};

/** The θ-instance: the instance before repair faint and dashed, the repaired one in its
 *  classes' colours, each repair ringed with the threshold that made it (T or α). */
export class InstanceCanvas {
  readonly frame = new Frame2d();
  private queued = false;
  private state: {
    instance: Detail;
    unrepaired: Detail;
    repairs: RepairMark[];
    labels: (c: number, s: SegmentDescriptor, k: number) => string;
  } | null = null;
  private error: string | null = null;
  private theta = 90;

  constructor(readonly canvas: HTMLCanvasElement) {
    new ResizeObserver(() => this.requestRender()).observe(canvas);
  }

  show(theta: number, state: InstanceCanvas["state"], error: string | null): void {
    this.theta = theta;
    this.state = state;
    this.error = error;
    this.requestRender();
  }

  requestRender(): void {
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      this.render();
    });
  }

  render(): void {
    const c = prepare(this.canvas);
    if (!c) return;
    const { g, w, h } = c;
    const st = this.state;
    const pts = st ? [...st.instance.contours, ...st.unrepaired.contours].flatMap((k) => k.points) : [];
    this.frame.fit(
      pts.length
        ? pts
        : [
            [-1, -1],
            [1, 1],
          ],
      w,
      h,
    );
    drawFrame(g, this.frame, this.theta, w, h);
    text(g, `instance at θ = ${fmt(this.theta)}°`, [10, 14], "#444", "left", "bold 12px system-ui, sans-serif");
    if (!st) {
      text(g, this.error ?? "", [w / 2, h / 2 - 60], "#b00020");
      return;
    }
    for (const contour of st.unrepaired.contours) {
      g.setLineDash([4, 3]);
      drawContour(g, this.frame, contour, () => "", { dim: true, width: 1.2 });
      g.setLineDash([]);
    }
    const labels = new LabelPlacer();
    for (const c of st.instance.contours) for (const p of c.points) labels.reserve(...this.frame.toScreen(p), 4);
    labels.reserve(...this.frame.toScreen([0, 0]), 6);
    for (const r of st.repairs) labels.reserve(...this.frame.toScreen(r.point), 13);
    st.instance.contours.forEach((contour, ci) =>
      drawContour(g, this.frame, contour, (k) => st.labels(ci, contour.segments[k]!, k), {
        width: ci === 0 ? 2.6 : 1.8,
        labels,
      }),
    );
    const v0 = this.frame.toScreen([0, 0]);
    st.repairs.forEach((r) => {
      const s = this.frame.toScreen(r.point);
      const [sym, kind] = REPAIR_TEXT[r.kind];
      const seg =
        r.kind === "eliminated"
          ? st.labels(r.contour, { orientation: "<", significant: false, origin: r.segment }, r.segment)
          : null;
      const what = seg ? `${seg}: ${kind}` : kind;
      g.strokeStyle = "#ff7f0e";
      g.lineWidth = 2.5;
      g.beginPath();
      g.arc(s[0], s[1], 12, 0, 2 * Math.PI);
      g.stroke();
      text(g, sym, [s[0], s[1]], "#e65100", "center", "bold 13px system-ui, sans-serif");
      // The note goes on the side away from v0 (the frame's labels are there).
      const d: Vec2 = [s[0] - v0[0], s[1] - v0[1]];
      const dl = Math.hypot(d[0], d[1]) || 1;
      text(
        g,
        what,
        [s[0] + (d[0] / dl) * 18, s[1] + (d[1] / dl) * 18 - 6],
        "#e65100",
        d[0] < 0 ? "right" : "left",
        "11px system-ui, sans-serif",
      );
    });
    text(
      g,
      st.repairs.length ? `${st.repairs.length} repair(s) of Fig. 5.6 (T, α)` : "no repair needed (T, α)",
      [10, 32],
      st.repairs.length ? "#e65100" : "#666",
      "left",
      "11px system-ui, sans-serif",
    );
    legend(g, h, [...CLASS_LEGEND, [COLOURS.generated, "generated"], ["#bbb", "before repair"]]);
  }
}
