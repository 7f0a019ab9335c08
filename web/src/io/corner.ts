// From an extracted corner of a model to a configuration: the skeleton as found, and a
// first guess of details an architect would start from (they reassign in the panel):
// a vertical edge gets the insulated wall corner, a horizontal edge at a roof corner the
// parapet, a corner whose edges rise (the foot of a wall) the plinth, a sloped edge the ridge.

import type { CornerConfig, ExtractedCorner, Params } from "../state/types";
import { CORNER_FORMAT } from "../state/types";

export function guessDetail(corner: ExtractedCorner, edge: number): string {
  const e = corner.skeleton.edges[edge]!;
  const len = Math.hypot(e[0], e[1], e[2]) || 1;
  const z = e[2] / len;
  const rises = corner.skeleton.edges.some((d) => d[2] / (Math.hypot(d[0], d[1], d[2]) || 1) > 0.5);
  if (Math.abs(z) > 0.9) return "insulated-wall-corner";
  if (rises) return "plinth";
  if (Math.abs(z) > 0.2) return "ridge";
  return "parapet";
}

export function configForCorner(corner: ExtractedCorner, params: Params): CornerConfig {
  const names = corner.skeleton.edges.map((_, i) => guessDetail(corner, i));
  const details = [...new Set(names)].map((n) => `library:${n}`);
  return {
    format: CORNER_FORMAT,
    skeleton: { top: corner.skeleton.top, edges: corner.skeleton.edges },
    details,
    assign: names.map((n) => details.indexOf(`library:${n}`)),
    params: { ...params },
  };
}
