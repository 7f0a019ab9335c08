// The corner the app opens on when no link or file is given: a box building's roof
// corner — two roof edges with a parapet, the vertical wall edge with an insulated wall
// corner (SPEC "The app"; `public/default.corner.json`, embedded in the bundle so no
// request is needed). z is up; the top is the corner point of the roof.

import defaultJson from "../../../public/default.corner.json";
import { normaliseConfig } from "./config";
import type { CornerConfig } from "./types";

export const EMBEDDED_DEFAULT: CornerConfig = normaliseConfig(defaultJson);

/** Names of the built-in details (SPEC: at least parapet, eave, wall corner, plinth, ridge). */
export const LIBRARY_NAMES = [
  "parapet",
  "eave",
  "insulated-wall-corner",
  "inner-wall-corner",
  "plinth",
  "ridge",
  "uniform-layer",
  "roof-valley",
];
