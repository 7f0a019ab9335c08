//! cornerfold — procedural shape contraction (Paskaleva 2023, "the thesis").
//!
//! Pipeline, one module per stage, named after the thesis' terms:
//! `detail` (§5) → `skeleton` (§6.1, §9.1) → `compose` (§6.2–6.3, §9.2) →
//! `feature` (§7) → `contract` (§8, §9.3) → `solution` (§7.3) → `validate`;
//! `pipeline` runs the chain on one corner, `building` on every corner of a model.
//!
//! The public surface is flat: every module is private and this file re-exports, stage by
//! stage, exactly what the CLI, the WASM binding, the tests and the fuzz targets call, plus
//! the types those items' signatures name. One door per stage, so a room's insides can move
//! without breaking a caller (docs/ARCHITECTURE.md, "The public surface"). Inside the core,
//! paths stay `crate::room::item`.
//!
//! Tolerance policy: all geometry is f64; lengths are in metres. `tolerance` holds the one
//! scaling rule and the named predicates; thresholds that the user sets (T, α) are never
//! mixed with numerical tolerances.
//!
//! The core is pure: no I/O except parsing bytes that the caller hands in.

// A public type that a re-exported item's signature names but that is not re-exported
// itself would leave callers unable to name it: warn (clippy's -D warnings makes it fail).
#![warn(unnameable_types)]

mod building;
mod compose;
mod config;
mod contract;
mod corpus;
mod detail;
mod error;
mod feature;
mod geom;
mod io;
mod limits;
mod pipeline;
mod skeleton;
mod solution;
mod soup;
mod steplog;
mod tolerance;
mod validate;

// Errors: the kind every stage's error reports (bad input, unsolvable, not implemented, internal).
pub use error::ErrorKind;

// Input and output (§9.1's polygon soup; OBJ, GLB, IFC4, CityJSON bytes in and out).
pub use io::cityjson::{
    is_cityjson_seq, read_cityjson, read_cityjson_seq, read_seq_feature, read_seq_header,
    write_cityjson, write_seq_feature, write_seq_header, CityJsonError, CityModel, CityObjectSoup,
    DetailedSurface, Frame, ObjectKind, ReadOptions, SeqHeader, SurfaceGroup, SurfaceSemantic,
    DETAILED_GEOMETRY_ATTRIBUTE, MAX_CITYJSON_BYTES,
};
pub use io::glb::write_glb;
pub use io::ifc::{IfcError, IfcSummary};
pub use io::ifc_groups::{corner_ifc, IfcExportError};
pub use io::obj::{read_obj, ObjError, Unit};
pub use io::obj_write::write_obj;
pub use soup::{ObjWarning, PolygonSoup};

// Detail descriptions (§5): Table 5.1 attributes, templates, repair (Fig. 5.6), readers, library.
pub use detail::{
    axis2_direction, bisector_crossings, contour_attributes, distance_to_axis1, distance_to_axis2,
    finish_detail, instance, instance_with_repairs, interpolate_stored, library_detail,
    library_names, outward_bisector, parse_detail_dxf, parse_detail_json, parse_detail_obj,
    read_detail_drawing, rotate, rule_failures, write_detail_json, BisectorCrossing, Buildability,
    Contour, Detail, DetailError, InterpolationVariable, MarkedInstance, Orientation, RepairKind,
    RepairMark, Rule, RuleFailure, SegmentAttributes, SegmentDescriptor, StoredInstance,
    LIBRARY_NAMES,
};

// The corner configuration (cornerfold-corner/1): skeleton, details per edge, Params (§4, §9.3).
pub use config::{
    parse_corner_config, AssignRef, CapStyle, ConfigError, CornerConfig, DetailKey, DetailSource,
    ExplicitSkeleton, JoinRule, MirroredAssign, ModelCorner, Params, ResolveError, ScoreField,
    SkeletonSpec, CORNER_FORMAT,
};

// The corner skeleton (§6.1) and its extraction from a polygon soup (§9.1).
pub use skeleton::extract::{
    extract, BuildingCorner, BuildingEdge, BuildingFace, BuildingSkeleton, EdgePiece,
    ExtractOptions, OpenLoop, PyramidFit, RepairStats,
};
pub use skeleton::{
    Convexity, CornerSkeleton, EdgeFrame, FaceFrame, NormalisedSkeleton, SkeletonError,
};

// Alignment (§6.2–6.3, §9.2): edge and segment composition, one feature collection per face.
pub use compose::{
    compose, outward_bisector as compose_outward_bisector, place, project_point, ComposeError,
    Composition,
};

// The feature collection's analysis (§7): descriptors, contraction length, reach, scores.
pub use feature::{
    analyse, CollectionAnalysis, Descriptor, Feature, FeatureCollection, FeatureInfo,
    FeatureOrientation, FeatureSource, Potential, PotentialEnd, PotentialKind,
};

// Procedural shape contraction (§8, §9.3) and its step log (annotated for Fig. 9.25's view).
pub use contract::overlap::seam_stops;
pub use contract::{contract, ContractError};
pub use steplog::annotate::{
    annotate_log, AnnotatedCollection, AnnotatedFeature, AnnotatedLog, AnnotatedPotential,
    AnnotatedStep,
};
pub use steplog::{CapRecord, FacePoint, PieceKind, Procedure, Step, StepLog, SweptPiece};

// The corner solution (§7.3): swept pieces stitched and capped into one mesh.
pub use solution::topology::{boundary_loops, edge_uses};
pub use solution::{build, expected_boundary, Mesh, MeshPiece, PlanarFace, SolutionError};

// The tolerance model: the weld distance a model of a given size is welded at.
pub use tolerance::weld_tolerance;

// Validation: the invariants of SPEC (manifold, disc, self-intersection, faithful, buildable).
pub use validate::{
    arris_origin, measure_surface, validate, BoundaryReport, BuildabilityReport, DiscReport,
    Failure, FaithfulnessReport, IntersectionReport, ManifoldReport, PieceRef, Report, SharpCorner,
    ShortArris, SolveContext, SurfaceReport, Violation,
};

// The whole chain on one corner configuration (§6–§8) and the error of a whole solve.
pub use pipeline::{
    compose_config, compose_config_fit, solve_config, solve_config_classified,
    solve_config_unchecked, SolveError, Solved,
};

// The whole building (Abstract, §4, Fig. 1.1 d): at once, or staged (plan, corner i, finish).
pub use building::cityjson::{detailed_surface, object_skeleton};
pub use building::compound::{classify as classify_compound, CompoundClass, FaceReading};
pub use building::corners::{corner_config, corner_demand, corner_fits, Demand, SolvedCorner};
pub use building::ifc::building_ifc;
pub use building::staged::{
    corner as solve_building_corner, corner_config as building_corner_config,
    finish as finish_building, plan as plan_building, BuildingPlan,
};
pub use building::{
    default_assignment, is_narrow_part, parse_building_config, solve_building, uniform_assignment,
    BuildingConfig, BuildingError, BuildingSolved, BuildingVerdict, CornerOutcome, EdgeAssign,
    Faceted, ModelRef, PieceRole,
};

// The corner corpus (tests/cases): runner, expectations, golden hashes.
pub use corpus::{
    golden_diff, parse_expectation, parse_golden, run_case, CaseOutcome, CountRange, Expectation,
    Golden, GoldenEntry, MeshExpect, Outcome, ProcedureRule, Status, Summary, SurfaceTally,
};

/// Version of the core, shown by the CLI and the page.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
