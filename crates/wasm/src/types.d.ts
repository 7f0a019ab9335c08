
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
  /** The first contour is the envelope the contraction uses. */
  contours: Contour[];
  description?: string;
  /** Stored instances for other angles (Fig. 5.7): `contours[c][k]` is point k of contour c. */
  instances?: { theta_deg: number; contours: Vec2[][] }[];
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
  | "hbp_contraction" | "ilp_shape_extraction" | "ofp_limited" | "joint_limited" | "overflow_limited" | "overlap_limited" | "parent_child" | "merge"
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

export interface MeshPiece {
  kind: PieceKind;
  owner_edge: number | null;
  face: number | null;
  step: number;
  feature: number | null;
  normal: Vec3;
  offset: number;
}

/** The validator's report (crates/core/src/validate): `failures` empty = every invariant holds. */
export interface Report {
  vertices: number;
  edges: number;
  triangles: number;
  tolerance: number;
  manifold: {
    boundary_edges: number;
    interior_edges: number;
    overused_edges: [number, number][];
    misoriented_edges: [number, number][];
    duplicate_triangles: number[];
    non_manifold_vertices: number[];
  };
  disc: { euler_characteristic: number; boundary_loops: number; loop_lengths: number[] };
  boundary: { expected_points: number; max_deviation: number; missing_points: number; tolerance: number } | null;
  self_intersection: { tested_pairs: number; pairs: [number, number][]; count: number };
  degenerate_triangles: number[];
  buildability: {
    min_feature_length: number | null;
    min_angle_deg: number | null;
    violations: {
      step: number | null;
      face: number;
      feature: number;
      what: "length" | "angle";
      value: number;
      /** The §8 rules that allowed it (empty: a failure). */
      allowed_by: string[];
    }[];
    t: number;
    alpha_deg: number;
  } | null;
  faithfulness: {
    checked: boolean;
    off_plane_triangles: number[];
    max_plane_distance: number;
    wrong_sweep_planes: number[];
    total_area: number;
    cap_area_share: number;
    hole_closing_area_share: number;
    capping_area_share: number;
  };
  /** One entry per failed check, named by `check` (e.g. "self_intersection"), with its counts. */
  failures: ({ check: string } & Record<string, unknown>)[];
}

/** Options of skeleton extraction (§9.1); every key optional. */
export interface ExtractOptions {
  tolerance?: number | null;
  sharp_angle_deg?: number;
  merge_angle_deg?: number;
  collinear_tolerance?: number | null;
  snap_angle_deg?: number;
}

export interface BuildingCorner {
  /** Top and edge directions in the cyclic convention of §6.1: an explicit skeleton. */
  skeleton: CornerSkeleton;
  edges: number[];
  convex: boolean[];
  faces: (number | null)[];
  re_entrant: boolean;
  fit: { n: number; half_apex_deg: number; residual_deg: number; regular: boolean };
  ordered_by_fan: boolean;
}

export interface BuildingEdge {
  corners: [number | null, number | null];
  start: Vec3;
  end: Vec3;
  length: number;
  dihedral_deg: number;
  convex: boolean;
  faces: [number, number];
  pieces: { pivot: Vec3; axis: Vec3; length: number; segments: number }[];
}

export interface BuildingFace {
  normal: Vec3;
  area: number;
  planar: boolean;
  corners: number[] | null;
}

/** The building skeleton of a model (§3, §4, §9.1). */
export interface BuildingSkeleton {
  tolerance: number;
  size: number;
  corners: BuildingCorner[];
  edges: BuildingEdge[];
  faces: BuildingFace[];
  repair: {
    vertices_welded: number;
    degenerate_triangles: number;
    duplicate_triangles: number;
    t_junctions: number;
    triangles_flipped: number;
    pieces: number;
    closed_pieces: number;
    non_manifold_edges: number;
  };
}

/** What `extractSkeleton` returns. */
export interface Extraction {
  skeleton: BuildingSkeleton;
  /** OBJ statements ignored, by line (at most a few kept; `warning_count` counts all). */
  warnings: { line: number; message: string }[];
  warning_count: number;
  triangles: number;
}

/** A building edge's detail (`cornerfold-building/1`, docs/formats.md). */
export interface EdgeAssign {
  edge: number;
  /** `"library:NAME"`, an embedded detail document, or null (the edge is not solved). */
  detail: string | DetailDoc | null;
  /** The building face in which the detail's axis 1 lies (one of the edge's two faces). */
  axis1_face: number;
  reason?: string;
}

/** The building configuration `cornerfold-building/1`. */
export interface BuildingConfig {
  format: string;
  skeleton: { model: string; scale?: string; tolerance?: number };
  assign?: EdgeAssign[];
  overrides?: EdgeAssign[];
  params?: Partial<Params>;
  d_share?: number;
}

/** What happened at one corner of a building. */
export interface CornerOutcome {
  corner: number;
  solved: boolean;
  d: number | null;
  vertices: number;
  triangles: number;
  kind?: CoreErrorKind;
  message?: string;
}

/** What a piece of the building mesh is (parallel to its pieces). */
export type PieceRole =
  | { role: "corner"; corner: number }
  | { role: "edge_sweep"; edge: number }
  | { role: "face_interior"; face: number };

export interface BuildingVerdict {
  vertices: number;
  triangles: number;
  euler_characteristic: number;
  boundary_edges: number;
  boundary_loops: number;
  closed_manifold: boolean;
  ok: boolean;
  failures: ({ check: string } & Record<string, unknown>)[];
}

/** `BuiltBuilding.summary`: everything of a solved building but its mesh. */
export interface BuildingSummary {
  assign: EdgeAssign[];
  corners: CornerOutcome[];
  /** Edges not swept and faces not built, with the reason. */
  messages: string[];
  roles: PieceRole[];
  verdict: BuildingVerdict;
}

/** `BuildingSession.plan()`: the skeleton and every edge's detail before any corner is solved. */
export interface BuildingPlanInfo {
  skeleton: BuildingSkeleton;
  assign: EdgeAssign[];
  config: BuildingConfig;
  warnings: { line: number; message: string }[];
  warning_count: number;
}
