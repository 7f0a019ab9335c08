// A detail's thumbnail for the library panel, drawn from its contours (§5): the two
// structural axes from v0 (axis 2 at θ clockwise from axis 1) and the contours.

import type { Detail } from "../state/types";

export function drawThumbnail(canvas: HTMLCanvasElement, detail: Detail | null): void {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 96;
  const h = canvas.clientHeight || 72;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  const ctx = canvas.getContext("2d");
  if (!ctx) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, w, h);
  const pts = detail?.contours.flatMap((c) => c.points) ?? [];
  if (!detail || pts.length === 0) {
    ctx.fillStyle = "#999";
    ctx.font = "10px system-ui, sans-serif";
    ctx.textAlign = "center";
    ctx.fillText(detail ? "no contour" : "…", w / 2, h / 2);
    return;
  }
  const xs = [0, ...pts.map((p) => p[0])];
  const ys = [0, ...pts.map((p) => p[1])];
  const minX = Math.min(...xs),
    maxX = Math.max(...xs),
    minY = Math.min(...ys),
    maxY = Math.max(...ys);
  const s = Math.min((w - 10) / Math.max(maxX - minX, 1e-9), (h - 10) / Math.max(maxY - minY, 1e-9));
  const tx = (x: number) => 5 + (x - minX) * s + (w - 10 - (maxX - minX) * s) / 2;
  const ty = (y: number) => h - 5 - (y - minY) * s - (h - 10 - (maxY - minY) * s) / 2;
  // Axes: axis 1 along +x, axis 2 along (cos θ, −sin θ).
  const th = (detail.theta_deg * Math.PI) / 180;
  const L = Math.max(maxX - minX, maxY - minY);
  ctx.strokeStyle = "#bbb";
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(tx(0), ty(0));
  ctx.lineTo(tx(L), ty(0));
  ctx.moveTo(tx(0), ty(0));
  ctx.lineTo(tx(Math.cos(th) * L), ty(-Math.sin(th) * L));
  ctx.stroke();
  ctx.setLineDash([]);
  detail.contours.forEach((c, i) => {
    ctx.strokeStyle = i === 0 ? "#1f3f66" : "#7a8fa6";
    ctx.lineWidth = i === 0 ? 1.6 : 1;
    ctx.beginPath();
    c.points.forEach((p, k) => (k ? ctx.lineTo(tx(p[0]), ty(p[1])) : ctx.moveTo(tx(p[0]), ty(p[1]))));
    ctx.stroke();
  });
}
