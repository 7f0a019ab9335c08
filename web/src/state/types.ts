// The data the core hands to the page. Every type of the core's JSON is generated from the
// Rust types by ts-rs (web/src/generated, `npm run types`; a cargo test fails when it
// drifts). This file only re-exports them and derives, by type transformations, the few
// variants the page needs (a union narrowed, annotation fields made optional): no type of
// the core's JSON is declared here by hand.

import type {
  AnnotatedCollection,
  AnnotatedFeature,
  AnnotatedLog,
  AnnotatedStep,
  BuildingConfig,
  BuildingCorner,
  CapStyle,
  CornerConfig as GeneratedCornerConfig,
  CornerSkeleton,
  DetailSource,
  ExplicitSkeleton,
  Feature as PlainFeature,
  FeatureCollection as PlainCollection,
  MeshPiece,
  ScoreField,
  Composition,
  Report,
} from "../generated/index";

export type * from "../generated/index";

/** glam's `DVec2` / `DVec3` as serde writes them: arrays. */
export type Vec2 = PlainCollection["left_joint"];
export type Vec3 = CornerSkeleton["top"];

// ---- configuration `cornerfold-corner/1` (config.rs) -------------------------------

export const CORNER_FORMAT = "cornerfold-corner/1";
export const DETAIL_FORMAT = "cornerfold-detail/1";

/** Every score field / cap style, in the order the panel offers them; `satisfies` keeps
 *  these lists within the generated unions. */
export const SCORE_FIELDS = ["x+y2", "x2+y2", "xy2", "x"] as const satisfies readonly ScoreField[];
export const CAP_STYLES = ["extend", "fan"] as const satisfies readonly CapStyle[];

/** A `cornerfold-detail/1` document embedded in a configuration (validated by the core). */
export type DetailDoc = Exclude<DetailSource, string>;

/** The configuration as the page keeps it: the core's `parseCornerConfig` output, whose
 *  skeleton the page has made explicit (a model corner is resolved by skeleton extraction
 *  before the configuration reaches the store, io/corner.ts). */
export type CornerConfig = Omit<GeneratedCornerConfig, "skeleton"> & { skeleton: ExplicitSkeleton };

/** A building configuration as the page writes it (a new model's default, a link's):
 *  `params` and `d_share` may be left to the core's defaults. `BuildingConfig` is the
 *  core's normalised answer (`parseBuildingConfig`, the plan). */
export type BuildingConfigInput = Omit<BuildingConfig, "params" | "d_share"> &
  Partial<Pick<BuildingConfig, "params" | "d_share">>;

// ---- feature collections: plain (composition) or annotated (step log) --------------

/** The analysis fields the step log adds to a feature (steplog/annotate.rs). */
type FeatureAnalysis = Omit<AnnotatedFeature, keyof PlainFeature>;

/** A feature as the 2d view draws it: the analysis fields are there for the step log's
 *  collections and absent for the composition's (shown as "—"). */
export type Feature = PlainFeature & Partial<FeatureAnalysis>;

/** A collection as the 2d view draws it (the step log's or the composition's). */
export type FeatureCollection = Omit<PlainCollection, "features"> & {
  features: Feature[];
  potentials?: AnnotatedCollection["potentials"];
};

/** The step log as `solveCorner` returns it: every collection annotated (Fig. 9.25). */
export type StepLog = AnnotatedLog;
export type Step = AnnotatedStep;
export type Potential = AnnotatedCollection["potentials"][number];

// ---- the corner's mesh (typed arrays across the worker boundary) -------------------

/** The mesh as the page holds it: `cornerfold::Mesh`'s layout in typed arrays
 *  (`SolvedCorner` in core/core.ts), its pieces the core's JSON. */
export interface Mesh {
  /** xyz per vertex. */
  positions: Float64Array;
  /** Three vertex indices per triangle, counter-clockwise seen from outside. */
  triangles: Uint32Array;
  /** `trianglePiece[t]` indexes `pieces`. */
  trianglePiece: Uint32Array;
  pieces: MeshPiece[];
}

/** Everything one solve produces. */
export interface Solved {
  composition: Composition;
  log: StepLog;
  mesh: Mesh;
  report?: Report;
}

// ---- building skeleton (skeleton::extract) -----------------------------------------

export type ExtractedCorner = BuildingCorner;

// ---- errors -------------------------------------------------------------------------

export type { ErrorKind as CoreErrorKind } from "../generated/index";
