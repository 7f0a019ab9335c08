// The 2d view of one face's feature collection (§7, drawn as the thesis' prototype does,
// §9.3 / Fig. 9.25): base line dashed blue, joints orange, features coloured by
// descriptor, the active feature (the next to contract) framed orange with its contraction
// length dotted, the annotation per feature, potentials with a key, an optional heat map
// of the score field. Hi-DPI canvas; wheel zooms at the cursor, drag pans, double-click fits.

import type { Store } from "../state/store";
import type { FeatureCollection, Step, Vec2 } from "../state/types";
import {
  annotation,
  collectionAt,
  collectionBounds,
  featureColour,
  fitTransform,
  halfBase,
  POTENTIAL_STYLE,
  scoreField,
  stepNext,
  toScreen,
  zoomAt,
  type ViewTransform,
} from "./collection";

const BASE_BLUE = "#1f77b4";
const JOINT_ORANGE = "#ff7f0e";

export class View2d {
  private ctx: CanvasRenderingContext2D;
  private transform: ViewTransform | null = null;
  /** Reset the fit when the face or the configuration changes, not on every step. */
  private fitKey = "";
  private drag: { x: number; y: number } | null = null;
  private frame = 0;
  /** The user zoomed or panned: keep their view while stepping. */
  private userView = false;
  /** The feature labels of the last render (Fig. 9.25), for the browser tests' probe. */
  labels: string[] = [];

  constructor(
    readonly canvas: HTMLCanvasElement,
    private store: Store,
  ) {
    const ctx = canvas.getContext("2d");
    if (!ctx) throw new Error("2d canvas not available");
    this.ctx = ctx;
    const s = store.signals;
    for (const sig of [s.solved, s.stepChanged, s.faceChanged, s.layersChanged, s.solveFailed, s.configChanged]) {
      sig.add(() => this.requestRender());
    }
    new ResizeObserver(() => this.requestRender()).observe(canvas);
    canvas.addEventListener("wheel", (e) => this.onWheel(e), { passive: false });
    canvas.addEventListener("pointerdown", (e) => {
      this.drag = { x: e.clientX, y: e.clientY };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointermove", (e) => this.onDrag(e));
    canvas.addEventListener("pointerup", () => (this.drag = null));
    canvas.addEventListener("dblclick", () => this.fit());
  }

  /** Fit the collection shown now (the button, double-click). */
  fit(): void {
    this.userView = false;
    this.requestRender();
  }

  requestRender(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  private onWheel(e: WheelEvent): void {
    if (!this.transform) return;
    e.preventDefault();
    const r = this.canvas.getBoundingClientRect();
    this.transform = zoomAt(this.transform, [e.clientX - r.left, e.clientY - r.top], Math.exp(-e.deltaY * 0.0015));
    this.userView = true;
    this.requestRender();
  }

  private onDrag(e: PointerEvent): void {
    if (!this.drag || !this.transform) return;
    this.transform = {
      ...this.transform,
      ox: this.transform.ox + e.clientX - this.drag.x,
      oy: this.transform.oy + e.clientY - this.drag.y,
    };
    this.userView = true;
    this.drag = { x: e.clientX, y: e.clientY };
    this.requestRender();
  }

  /** The collection shown now, and the step whose feature is active in it. */
  current(): { c: FeatureCollection; next: Step | null } | null {
    const st = this.store;
    const log = st.solved?.log;
    if (log) {
      const c = collectionAt(log, st.step, st.face);
      const next = stepNext(log, st.step);
      return c ? { c, next: next && next.face === st.face ? next : null } : null;
    }
    const c = st.composition?.collections.find((x) => x.face === st.face) ?? null;
    return c ? { c, next: null } : null;
  }

  render(): void {
    const { canvas, ctx } = this;
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    if (w === 0 || h === 0) return;
    this.labels = [];
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fbfbf8";
    ctx.fillRect(0, 0, w, h);

    const cur = this.current();
    if (!cur) {
      this.drawEmpty(w, h);
      return;
    }
    const { c, next } = cur;
    const sk = this.store.composition?.skeleton ?? null;
    const half = halfBase(c, sk);
    // Until the user zooms or pans, every step is framed to fit its collection (the
    // collections shrink as they contract); a face or corner change resets the user's view.
    const key = `${this.store.face}|${this.store.solvedKey ?? ""}|${w}x${h}`;
    if (key !== this.fitKey) this.userView = false;
    if (!this.transform || !this.userView) {
      // Frame the current collection; once it has shrunk to (almost) a point, frame the
      // face as composed too, so the faint original stays in view as context.
      let b = collectionBounds(c, Math.abs(half));
      const first = this.store.solved?.log.initial.find((x) => x.face === c.face);
      const tiny = first !== undefined && spanOf(c) < 0.05 * spanOf(first);
      if (first && tiny) {
        const a = collectionBounds(first, Math.abs(halfBase(first, sk)));
        b = {
          minX: Math.min(a.minX, b.minX),
          maxX: Math.max(a.maxX, b.maxX),
          minY: Math.min(a.minY, b.minY),
          maxY: Math.max(a.maxY, b.maxY),
        };
      }
      this.transform = fitTransform(b, w, h - 60);
      this.fitKey = key;
    }
    const t = this.transform;

    if (this.store.layers.heatmap) this.drawHeatmap(c, half, t, w, h);
    this.drawBaseAndJoints(c, half, t, h);
    this.drawInitialGhost(c, t);
    this.drawPotentials(c, t);
    this.drawFeatures(c, next, t);
    this.drawKey(c, h);
  }

  private drawEmpty(w: number, h: number): void {
    const { ctx } = this;
    ctx.fillStyle = "#666";
    ctx.font = "14px system-ui, sans-serif";
    ctx.textAlign = "center";
    const msg = this.store.solving
      ? "solving…"
      : this.store.solveError
        ? "no feature collection to show (see the message above)"
        : "no corner loaded";
    ctx.fillText(msg, w / 2, h / 2);
    ctx.textAlign = "left";
  }

  private drawBaseAndJoints(c: FeatureCollection, half: number, t: ViewTransform, h: number): void {
    const { ctx } = this;
    const left = toScreen(t, [-half, 0]);
    const right = toScreen(t, [half, 0]);
    ctx.save();
    ctx.strokeStyle = BASE_BLUE;
    ctx.lineWidth = 2;
    ctx.setLineDash([8, 5]);
    line(ctx, left, right);
    ctx.setLineDash([]);
    // Joint lines through the base line's ends, long enough to leave the view.
    ctx.strokeStyle = JOINT_ORANGE;
    ctx.lineWidth = 2;
    const reach = (h * 2) / t.scale;
    for (const [end, dir] of [
      [-half, c.left_joint],
      [half, c.right_joint],
    ] as [number, Vec2][]) {
      const a = toScreen(t, [end - dir[0] * reach * 0.05, -dir[1] * reach * 0.05]);
      const b = toScreen(t, [end + dir[0] * reach, dir[1] * reach]);
      line(ctx, a, b);
    }
    ctx.restore();
  }

  private drawFeatures(c: FeatureCollection, next: Step | null, t: ViewTransform): void {
    const { ctx } = this;
    const chosen = new Set(next?.chosen ?? []);
    ctx.save();
    ctx.font = "11px ui-monospace, monospace";
    ctx.lineCap = "round";
    c.features.forEach((f, k) => {
      const a = c.vertices[k];
      const b = c.vertices[k + 1];
      if (!a || !b) return;
      const pa = toScreen(t, a);
      const pb = toScreen(t, b);
      if (f.descriptor.fixed_shape !== undefined) {
        ctx.strokeStyle = "rgba(140, 86, 75, 0.35)";
        ctx.lineWidth = 9;
        line(ctx, pa, pb);
      }
      ctx.strokeStyle = featureColour(f);
      ctx.lineWidth = f.descriptor.joint_continuity ? 4 : 3;
      ctx.setLineDash(f.descriptor.generated ? [6, 4] : []);
      line(ctx, pa, pb);
      ctx.setLineDash([]);
      if (chosen.has(f.id)) this.frameActive(pa, pb, next!);
      // Annotation beside the feature's middle, offset along its outward normal.
      const mx = (pa[0] + pb[0]) / 2;
      const my = (pa[1] + pb[1]) / 2;
      const dx = pb[0] - pa[0];
      const dy = pb[1] - pa[1];
      const l = Math.hypot(dx, dy) || 1;
      const nx = dy / l;
      const ny = -dx / l;
      // Annotate features long enough on screen to carry a label, and always the active one.
      if (chosen.has(f.id) || Math.hypot(pb[0] - pa[0], pb[1] - pa[1]) >= 28) {
        ctx.fillStyle = chosen.has(f.id) ? "#b35900" : "#333";
        const label = `${f.id}: ${annotation(f)}`;
        this.labels.push(label);
        ctx.fillText(label, mx + nx * 12 + 4, my + ny * 12 + 4);
      }
    });
    // Vertices as small dots: where the features meet.
    ctx.fillStyle = "#222";
    for (const v of c.vertices) {
      const p = toScreen(t, v);
      ctx.beginPath();
      ctx.arc(p[0], p[1], 2.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.restore();
  }

  /** Orange frame around the active feature; its contraction length dotted (Fig. 9.25). */
  private frameActive(pa: Vec2, pb: Vec2, step: Step): void {
    const { ctx } = this;
    const t = this.transform!;
    const dx = pb[0] - pa[0];
    const dy = pb[1] - pa[1];
    const l = Math.hypot(dx, dy) || 1;
    const ux = dx / l;
    const uy = dy / l;
    const pad = 7;
    const corners: Vec2[] = [
      [pa[0] - ux * pad - uy * pad, pa[1] - uy * pad + ux * pad],
      [pb[0] + ux * pad - uy * pad, pb[1] + uy * pad + ux * pad],
      [pb[0] + ux * pad + uy * pad, pb[1] + uy * pad - ux * pad],
      [pa[0] - ux * pad + uy * pad, pa[1] - uy * pad - ux * pad],
    ];
    ctx.save();
    ctx.strokeStyle = JOINT_ORANGE;
    ctx.lineWidth = 2;
    ctx.beginPath();
    corners.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
    ctx.closePath();
    ctx.stroke();
    // Contraction length is measured parallel to the base line (§7.1.1): a dotted
    // horizontal line of that length through the feature's middle.
    const cl = step.contraction_length;
    if (Number.isFinite(cl) && cl > 0) {
      const my = (pa[1] + pb[1]) / 2;
      const mx = (pa[0] + pb[0]) / 2;
      const halfPx = (cl * t.scale) / 2;
      ctx.setLineDash([2, 4]);
      ctx.lineWidth = 2;
      line(ctx, [mx - halfPx, my + 10], [mx + halfPx, my + 10]);
    }
    ctx.restore();
  }

  /** The face's collection as composed, faint, behind the current one: what was contracted. */
  private drawInitialGhost(c: FeatureCollection, t: ViewTransform): void {
    const first = this.store.solved?.log.initial.find((x) => x.face === c.face);
    if (!first || first === c || first.vertices.length < 2) return;
    const { ctx } = this;
    ctx.save();
    ctx.strokeStyle = "rgba(90, 90, 90, 0.28)";
    ctx.lineWidth = 1.5;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    first.vertices.forEach((v, i) => {
      const p = toScreen(t, v);
      if (i) ctx.lineTo(p[0], p[1]);
      else ctx.moveTo(p[0], p[1]);
    });
    ctx.stroke();
    ctx.restore();
  }

  private drawPotentials(c: FeatureCollection, t: ViewTransform): void {
    const { ctx } = this;
    for (const p of c.potentials ?? []) {
      if (!p.segment) continue;
      const style = POTENTIAL_STYLE[String(p.kind).toLowerCase()] ?? {
        colour: "#444",
        width: 2,
        label: String(p.kind),
      };
      ctx.save();
      ctx.strokeStyle = style.colour;
      ctx.lineWidth = style.width;
      ctx.setLineDash([10, 6]);
      line(ctx, toScreen(t, p.segment[0]), toScreen(t, p.segment[1]));
      ctx.restore();
    }
  }

  private drawHeatmap(c: FeatureCollection, half: number, t: ViewTransform, w: number, h: number): void {
    // §7.1.2: x from the face's medial axis (x = 0), y from the base line, both normalised
    // to the collection's extent; drawn coarsely, it shows where features score high.
    const { ctx } = this;
    const xs = c.vertices.map((v) => Math.abs(v[0]));
    const ys = c.vertices.map((v) => v[1]);
    const X = Math.max(Math.abs(half), ...xs, 1e-9);
    const Y = Math.max(...ys, 1e-9);
    const field = this.store.config.params.score_field;
    const cell = 8;
    ctx.save();
    for (let sy = 0; sy < h; sy += cell) {
      for (let sx = 0; sx < w; sx += cell) {
        const wx = (sx + cell / 2 - t.ox) / t.scale;
        const wy = (t.oy - (sy + cell / 2)) / t.scale;
        if (wy < 0) continue;
        const v = Math.min(1, scoreField(field, Math.min(1, Math.abs(wx) / X), Math.min(1, wy / Y)) / 2);
        ctx.fillStyle = `rgba(${Math.round(255 * v)}, ${Math.round(120 * (1 - v))}, ${Math.round(255 * (1 - v))}, 0.18)`;
        ctx.fillRect(sx, sy, cell, cell);
      }
    }
    ctx.restore();
  }

  private drawKey(c: FeatureCollection, h: number): void {
    const { ctx } = this;
    ctx.save();
    ctx.font = "11px system-ui, sans-serif";
    let x = 8;
    let y = h - 12;
    const item = (colour: string, label: string, dash: number[] = [], width = 3) => {
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.setLineDash(dash);
      line(ctx, [x, y - 4], [x + 18, y - 4]);
      ctx.setLineDash([]);
      ctx.fillStyle = "#333";
      ctx.fillText(label, x + 22, y);
      x += 26 + ctx.measureText(label).width + 10;
    };
    item(BASE_BLUE, "base line", [6, 4], 2);
    item(JOINT_ORANGE, "joints", [], 2);
    item("#1f5fa8", "=");
    item("#6a3d9a", "|");
    item("#2a9d3a", "<");
    item("rgba(140, 86, 75, 0.35)", "f", [], 9);
    item("#7f7f7f", "g", [6, 4]);
    const pots = c.potentials;
    x = 8;
    y = h - 30;
    for (const [k, s] of Object.entries(POTENTIAL_STYLE)) item(s.colour, k.toUpperCase(), [10, 6], s.width);
    ctx.fillStyle = "#555";
    const note = pots === undefined ? "no step log: no scores, no potentials (—)" : `${pots.length} potential(s)`;
    ctx.fillText(`face F${c.face} · s = ${c.s.toFixed(3)} · ${note}`, 8, 30);
    ctx.fillText("label: id: descriptor  score  cl contraction length  reach {ids} (Fig. 9.25)", 8, 16);
    ctx.restore();
  }
}

/** Extent of a collection's polyline. */
function spanOf(c: FeatureCollection): number {
  const xs = c.vertices.map((v) => v[0]);
  const ys = c.vertices.map((v) => v[1]);
  return Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 1e-9);
}

function line(ctx: CanvasRenderingContext2D, a: Vec2, b: Vec2): void {
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
}
