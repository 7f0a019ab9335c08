// The data the core hands to the page, as serde writes the Rust types (field names are
// the Rust ones: crates/core/src/{config,compose,feature,contract,solution}). glam vectors
// serialise as arrays. `Option<T>` fields without `skip_serializing_if` arrive as `null`;
// those with it are absent (`?`). Keep this file in step with the Rust sources.

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];

// ---- configuration `cornerfold-corner/1` (config.rs) -------------------------------

export const CORNER_FORMAT = "cornerfold-corner/1";
export const DETAIL_FORMAT = "cornerfold-detail/1";

export type ScoreField = "x2+y2" | "xy2" | "x+y2" | "x";
export const SCORE_FIELDS: readonly ScoreField[] = ["x+y2", "x2+y2", "xy2", "x"];
export type CapStyle = "extend" | "fan";
export const CAP_STYLES: readonly CapStyle[] = ["extend", "fan"];

export interface Params {
  /** Minimal buildable segment length T, metres. */
  T: number;
  /** Minimal buildable angle α, degrees. */
  alpha_deg: number;
  score_field: ScoreField;
  /** Distance of the edge composition from the top; absent = automatic (§4). */
  d?: number;
  cap: CapStyle;
}

export interface SkeletonSpec {
  top: Vec3;
  edges: Vec3[];
}

/** A `cornerfold-detail/1` document as written in a file (validated by the core). */
export type DetailDoc = { [key: string]: unknown };
/** `"library:NAME"` or an embedded detail document. */
export type DetailSource = string | DetailDoc;
export type DetailKey = number | string;
export interface MirroredAssign {
  detail: DetailKey;
  mirror?: boolean;
}
export type AssignRef = number | string | MirroredAssign;

export interface CornerConfig {
  format: string;
  skeleton: SkeletonSpec;
  details: DetailSource[];
  /** One entry per edge, in edge order. */
  assign: AssignRef[];
  params: Params;
  /** Current step shown (number of steps applied; a shared link restores it). */
  step?: number;
}

// ---- details (detail/mod.rs) --------------------------------------------------------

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

// ---- skeleton, composition (skeleton/mod.rs, compose/mod.rs) ------------------------

export interface CornerSkeleton {
  top: Vec3;
  edges: Vec3[];
}

export interface Composition {
  skeleton: CornerSkeleton;
  d: number;
  theta_deg: number[];
  /** Per edge, per contour: a 3d polyline in the plane normal to the edge at distance d. */
  edge_composition: Vec3[][][];
  collections: FeatureCollection[];
}

// ---- feature collections (feature/mod.rs) -------------------------------------------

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
  // Filled by the feature analysis once it lands (§7.1, §7.2); rendered when present.
  contraction_length?: number | null;
  preservation_score?: number | null;
  /** Maximal contraction allowed by the potentials (`null` = infinite). */
  max_contraction?: number | null;
}

export type PotentialKind = "hbp" | "ofp" | "ilp";

/** A potential (Def. 7.6) as the analysis reports it; fields optional until it lands. */
export interface Potential {
  kind: PotentialKind | string;
  /** The 2d segment that draws it, when the analysis gives one. */
  segment?: [Vec2, Vec2];
  length?: number;
  score?: number;
  reach?: number[];
}

export interface FeatureCollection {
  face: number;
  s: number;
  left_joint: Vec2;
  right_joint: Vec2;
  vertices: Vec2[];
  features: Feature[];
  potentials?: Potential[];
}

// ---- step log (contract/mod.rs) -----------------------------------------------------

export type Procedure =
  | "full_horizontal" | "full_slanted" | "side_effect" | "partial_to_t" | "hole_closing"
  | "hbp_contraction" | "ilp_shape_extraction" | "ofp_limited" | "joint_limited" | "overflow_limited" | "overlap_limited" | "parent_child" | "merge"
  | "beyond_zero" | "final_partial" | "cap";

export type PieceKind = "feature_sweep" | "hole_closing" | "capping" | "cap";

export interface FacePoint {
  s: number;
  p: Vec2;
}

export interface SweptPiece {
  kind: PieceKind;
  face: number;
  feature: number | null;
  owner_edge: number | null;
  polygon: FacePoint[];
}

export interface Step {
  index: number;
  face: number;
  procedure: Procedure;
  chosen: number[];
  reason: string;
  score: number;
  contraction_length: number;
  /** Upper limit from potentials (`null` = infinite). */
  limit: number | null;
  delta_a: number;
  delta_h: number;
  s_before: number;
  s_after: number;
  pieces: SweptPiece[];
  after: FeatureCollection;
  allowances?: string[];
  /** For beyond_zero: the contraction it was before the base line passed zero. */
  beyond_zero_of?: Procedure;
  /** For cap: what the cap closed (its triangles in 3d and their area share). */
  cap?: { share: number; area: number; triangles: [Vec3, Vec3, Vec3][] };
}

export interface StepLog {
  initial: FeatureCollection[];
  steps: Step[];
  last: FeatureCollection[];
}

// ---- mesh (solution/mod.rs; typed arrays across the worker boundary) ----------------

export interface MeshPiece {
  kind: PieceKind;
  owner_edge: number | null;
  face: number | null;
  step: number;
  feature: number | null;
  normal: Vec3;
  offset: number;
}

export interface Mesh {
  /** xyz per vertex. */
  positions: Float64Array;
  /** Three vertex indices per triangle, counter-clockwise seen from outside. */
  triangles: Uint32Array;
  /** `trianglePiece[t]` indexes `pieces`. */
  trianglePiece: Uint32Array;
  pieces: MeshPiece[];
}

/** Everything one solve produces. `report` is the validator's, when it lands. */
export interface Solved {
  composition: Composition;
  log: StepLog;
  mesh: Mesh;
  report?: unknown;
}

// ---- building skeleton from an OBJ (skeleton::extract, issue 5) ---------------------

/** `skeleton::extract::BuildingCorner` (the fields the page uses). */
export interface ExtractedCorner {
  /** Top and edge directions in the skeleton's cyclic convention (§6.1). */
  skeleton: CornerSkeleton;
  /** Per skeleton edge: the building edge. */
  edges: number[];
  /** Per skeleton edge: convex (true) or re-entrant (false). */
  convex: boolean[];
  re_entrant: boolean;
  [key: string]: unknown;
}

/** `skeleton::extract::BuildingSkeleton` (the fields the page uses). */
export interface BuildingSkeleton {
  tolerance: number;
  size: number;
  corners: ExtractedCorner[];
  [key: string]: unknown;
}

// ---- errors -------------------------------------------------------------------------

export type CoreErrorKind = "bad_input" | "unsolvable" | "not_implemented" | "internal";
