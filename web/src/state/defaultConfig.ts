// The corner the app opens on when no link or file is given: a box building's roof
// corner — two roof edges with a parapet, the vertical wall edge with an insulated wall
// corner (SPEC "The app"). z is up; the top is the corner point of the roof.
// Used until `public/default.corner.json` (the compose helper's) is embedded instead.

import type { CornerConfig } from "./types";

export const EMBEDDED_DEFAULT: CornerConfig = {
  format: "cornerfold-corner/1",
  skeleton: { top: [0, 0, 0], edges: [[-1, 0, 0], [0, -1, 0], [0, 0, -1]] },
  details: ["library:parapet", "library:insulated-wall-corner"],
  assign: [0, { detail: 0, mirror: true }, 1],
  params: { T: 0.01, alpha_deg: 20, score_field: "x+y2", cap: "extend" },
};

/** Names of the built-in details (SPEC: at least parapet, eave, wall corner, plinth, ridge). */
export const LIBRARY_NAMES = ["parapet", "eave", "insulated-wall-corner", "plinth", "ridge", "uniform-layer"];
