
// ---- cornerfold JSON contract (crates/wasm/src/types.d.ts) ----
// The shapes of the JSON strings the bindings return, as serde writes the core's types.
// glam vectors serialise as arrays: Vec2 = [x, y], Vec3 = [x, y, z].

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];

/** Kind prefix of every exception message: "<kind>: <message>". */
export type CoreErrorKind = "bad_input" | "unsolvable" | "not_implemented" | "internal";

export type ScoreField = "x2+y2" | "xy2" | "x+y2" | "x";
export type CapStyle = "extend" | "fan";

export interface Params {
  T: number;
  alpha_deg: number;
  score_field: ScoreField;
  d?: number;
  cap: CapStyle;
}

/** Explicit (top + edge directions in cyclic order, §6.1) or a corner of a model file
 *  that the page resolves by skeleton extraction before solving. */
export type SkeletonSpec = ExplicitSkeleton | ModelCorner;

export interface ExplicitSkeleton {
  top: Vec3;
  edges: Vec3[];
}

export interface ModelCorner {
  model: string;
  corner: number;
  /** "m" (default), "cm" or "mm". */
  scale?: string;
  tolerance?: number;
}

export type DetailKey = number | string;
export type AssignRef = number | string | { detail: DetailKey; mirror?: boolean };

/** `cornerfold-corner/1` (docs/formats.md). */
export interface CornerConfig {
  format: string;
  skeleton: SkeletonSpec;
  /** "library:NAME" or an embedded `cornerfold-detail/1` object. */
  details: (string | DetailDoc)[];
  assign: AssignRef[];
  params?: Partial<Params>;
  step?: number;
}

/** A `cornerfold-detail/1` document as a user writes it (validated by the core). */
export type DetailDoc = Record<string, unknown>;

export type Orientation = "=" | "|" | "<";

export interface SegmentDescriptor {
  orientation: Orientation;
  fixed_shape?: number;
  parent?: number;
  child?: number;
  significant: boolean;
}

export interface Contour {
  name?: string;
  points: Vec2[];
  segments: SegmentDescriptor[];
}

export interface Detail {
  name: string;
  theta_deg: number;
  contours: Contour[];
}

export interface CornerSkeleton {
  top: Vec3;
  edges: Vec3[];
}

export interface Descriptor {
  orientation: Orientation;
  joint_continuity: boolean;
  fixed_shape?: number;
  parent?: number;
  child?: number;
  generated: boolean;
  active: boolean;
}

export interface Feature {
  id: number;
  descriptor: Descriptor;
  owner_edge: number;
  source?: { contour: number; segment: number };
}

export interface FeatureCollection {
  face: number;
  s: number;
  left_joint: Vec2;
  right_joint: Vec2;
  vertices: Vec2[];
  features: Feature[];
}

export interface Composition {
  skeleton: CornerSkeleton;
  d: number;
  theta_deg: number[];
  edge_composition: Vec3[][][];
  collections: FeatureCollection[];
}

export type Procedure =
  | "full_horizontal" | "full_slanted" | "side_effect" | "partial_to_t" | "hole_closing"
  | "hbp_contraction" | "ilp_shape_extraction" | "ofp_limited" | "parent_child" | "merge"
  | "beyond_zero" | "final_partial" | "cap";

export type PieceKind = "feature_sweep" | "hole_closing" | "capping" | "cap";

export interface SweptPiece {
  kind: PieceKind;
  face: number;
  feature: number | null;
  owner_edge: number | null;
  polygon: { s: number; p: Vec2 }[];
}

export interface Step {
  index: number;
  face: number;
  procedure: Procedure;
  chosen: number[];
  reason: string;
  score: number;
  contraction_length: number;
  limit: number | null;
  delta_a: number;
  delta_h: number;
  s_before: number;
  s_after: number;
  pieces: SweptPiece[];
  after: FeatureCollection;
  allowances?: string[];
}

export interface StepLog {
  initial: FeatureCollection[];
  steps: Step[];
  last: FeatureCollection[];
}

export interface MeshPiece {
  kind: PieceKind;
  owner_edge: number | null;
  face: number | null;
  step: number;
  feature: number | null;
  normal: Vec3;
  offset: number;
}
