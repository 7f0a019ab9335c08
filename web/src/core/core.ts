// The typed face of the generated wasm-bindgen package (web/pkg). `wrapCore` is shared
// by the browser loader (load.ts) and the Node loader for vitest (load-node.ts); only
// the worker calls it in the app: the page never runs the core on the main thread.

import type * as Pkg from "../../pkg/cornerfold_wasm.js";
// The JSON types are generated from the Rust types (web/src/generated, `npm run types`).
import type {
  AnnotatedLog,
  BuildingConfig,
  BuildingPlanInfo,
  BuildingSolved,
  CityModelInfo,
  Composition,
  CornerOutcome,
  CornerConfig,
  Detail,
  ExtractOptions,
  MarkedInstance,
  RuleFailure,
  SegmentRow,
  Extraction,
  MeshPiece,
  Report,
} from "../generated/index.js";
import { toCoreError } from "./errors.js";

export type * from "../../pkg/cornerfold_wasm.js";
export type * from "../generated/index.js";
export type CorePackage = typeof Pkg;
/** `BuiltBuilding.summary`: everything of a solved building but its mesh. */
export type BuildingSummary = BuildingSolved;
/** `extractSkeleton`'s options: every key optional (serde fills the defaults). */
export type ExtractOptionsInput = Partial<ExtractOptions>;

/**
 * A solved corner. Mesh layout of `cornerfold::Mesh`: `positions` xyz per
 * vertex, `triangles` three vertex indices per triangle (counter-clockwise seen from
 * outside), `trianglePiece[t]` indexes `pieces`.
 */
export interface SolvedCorner {
  positions: Float64Array;
  triangles: Uint32Array;
  trianglePiece: Uint32Array;
  pieces: MeshPiece[];
  /** The step log with every collection annotated (Fig. 9.25). */
  log: AnnotatedLog;
  composition: Composition;
  /** The validator's report: every invariant held (a failing mesh is an error instead). */
  report: Report;
  /** `Mesh::hash`, equal to the CLI's for the same configuration. */
  hash: string;
}

/** The building mesh (layout as `SolvedCorner`'s) and its summary. */
export interface BuiltBuilding {
  positions: Float64Array;
  triangles: Uint32Array;
  trianglePiece: Uint32Array;
  pieces: MeshPiece[];
  summary: BuildingSummary;
  hash: string;
}

/** A building being solved in stages (state in the core's memory; `free` it). */
export interface BuildingSession {
  cornerCount: number;
  plan(): BuildingPlanInfo;
  /** A failed corner is an outcome with its message, not an exception. */
  solveCorner(i: number): CornerOutcome;
  cornerConfig(i: number): CornerConfig;
  /** Stitch the corners solved so far, one mesh, verdict. */
  finish(): BuiltBuilding;
  free(): void;
}

/** Every function throws a `CoreError` (errors.ts) on failure. */
export interface Core {
  version(): string;
  /** Parse and normalise a `cornerfold-corner/1` configuration (defaults filled in). */
  parseCornerConfig(json: string, file: string): CornerConfig;
  composeCorner(configJson: string, file: string): Composition;
  solveCorner(configJson: string, file: string): SolvedCorner;
  libraryNames(): string[];
  libraryDetail(name: string): Detail;
  /** A detail file by its extension: `.obj` polylines, `.dxf`, else `cornerfold-detail/1` JSON. */
  parseDetail(text: string, file: string): Detail;
  /** A `Detail` written as a `cornerfold-detail/1` document. */
  writeDetail(detail: Detail): string;
  /** A `cornerfold-detail/1` document as drawn (classes inferred, not made regular). */
  readDetailDrawing(text: string, file: string): Detail;
  /** Table 5.1 per segment of a drawn detail, with its classes (the detail editor). */
  detailAttributes(detail: Detail): SegmentRow[];
  /** Every §5.1 rule failure of a drawn detail with its place (empty = the readers accept it). */
  checkDetail(detail: Detail): RuleFailure[];
  /** The θ-instance (Fig. 5.5/5.8) with the repairs of Fig. 5.6 for T and α marked. */
  detailInstance(detail: Detail, thetaDeg: number, T: number, alphaDeg: number): MarkedInstance;
  /** The building skeleton of an OBJ model (§9.1); `scale` "m" (default), "cm" or "mm". */
  extractSkeleton(bytes: Uint8Array, file: string, scale?: string, options?: ExtractOptionsInput): Extraction;
  /** The corner solution of a configuration as OBJ text / glTF binary. */
  exportObj(configJson: string, file: string): string;
  exportGlb(configJson: string, file: string): Uint8Array;
  /** The corner solution as an IFC4 file (docs/formats.md "IFC4 export"). */
  exportIfc(configJson: string, file: string): string;
  /** Panics inside the core on purpose (tests of the crash path). */
  panicForTest(message: string): void;
  /** A building: OBJ bytes and a `cornerfold-building/1` configuration
   *  (`""` = every default), solved in stages. */
  planBuilding(bytes: Uint8Array, file: string, configJson: string): BuildingSession;
  parseBuildingConfig(json: string, file: string): BuildingConfig;
  exportBuildingObj(bytes: Uint8Array, file: string, configJson: string): string;
  exportBuildingGlb(bytes: Uint8Array, file: string, configJson: string): Uint8Array;
  /** The building as IFC4 (docs/formats.md "IFC4 export"). */
  exportBuildingIfc(bytes: Uint8Array, file: string, configJson: string): string;
  /** The Building and BuildingPart objects of a CityJSON file or CityJSONSeq; the building
   *  bindings take object ID of FILE as the model name `FILE#ID`. */
  cityModel(bytes: Uint8Array, file: string): CityModelInfo;
}

export function wrapCore(pkg: CorePackage): Core {
  const guard = <T>(call: () => T): T => {
    try {
      return call();
    } catch (thrown) {
      throw toCoreError(thrown, () => pkg.takePanicMessage());
    }
  };
  // JSON.parse of our own serde output: a failure is a bug, reported as internal.
  const json = <T>(text: string): T => JSON.parse(text) as T;

  return {
    version: () => guard(() => pkg.version()),
    parseCornerConfig: (text, file) => guard(() => json<CornerConfig>(pkg.parseCornerConfig(text, file))),
    composeCorner: (text, file) => guard(() => json<Composition>(pkg.composeCorner(text, file))),
    solveCorner: (text, file) =>
      guard(() => {
        const solved = pkg.solveCorner(text, file);
        try {
          return {
            positions: solved.positions,
            triangles: solved.triangles,
            trianglePiece: solved.trianglePiece,
            pieces: json<MeshPiece[]>(solved.pieces),
            log: json<AnnotatedLog>(solved.log),
            composition: json<Composition>(solved.composition),
            report: json<Report>(solved.report),
            hash: solved.hash,
          };
        } finally {
          solved.free();
        }
      }),
    libraryNames: () => guard(() => pkg.libraryNames()),
    libraryDetail: (name) => guard(() => json<Detail>(pkg.libraryDetail(name))),
    parseDetail: (text, file) => guard(() => json<Detail>(pkg.parseDetail(text, file))),
    writeDetail: (detail) => guard(() => pkg.writeDetail(JSON.stringify(detail))),
    readDetailDrawing: (text, file) => guard(() => json<Detail>(pkg.readDetailDrawing(text, file))),
    detailAttributes: (detail) => guard(() => json<SegmentRow[]>(pkg.detailAttributes(JSON.stringify(detail)))),
    checkDetail: (detail) => guard(() => json<RuleFailure[]>(pkg.checkDetail(JSON.stringify(detail)))),
    detailInstance: (detail, theta, T, alpha) =>
      guard(() => json<MarkedInstance>(pkg.detailInstance(JSON.stringify(detail), theta, T, alpha))),
    extractSkeleton: (bytes, file, scale = "", options) =>
      guard(() => json<Extraction>(pkg.extractSkeleton(bytes, file, scale, options ? JSON.stringify(options) : ""))),
    exportObj: (text, file) => guard(() => pkg.exportObj(text, file)),
    exportGlb: (text, file) => guard(() => pkg.exportGlb(text, file)),
    exportIfc: (text, file) => guard(() => pkg.exportIfc(text, file)),
    panicForTest: (message) => guard(() => pkg.panicForTest(message)),
    planBuilding: (bytes, file, configJson) =>
      guard(() => {
        const session = pkg.planBuilding(bytes, file, configJson);
        return {
          cornerCount: session.cornerCount,
          plan: () => guard(() => json<BuildingPlanInfo>(session.plan())),
          solveCorner: (i) => guard(() => json<CornerOutcome>(session.solveCorner(i))),
          cornerConfig: (i) => guard(() => json<CornerConfig>(session.cornerConfig(i))),
          finish: () =>
            guard(() => {
              const built = session.finish();
              try {
                return {
                  positions: built.positions,
                  triangles: built.triangles,
                  trianglePiece: built.trianglePiece,
                  pieces: json<MeshPiece[]>(built.pieces),
                  summary: json<BuildingSummary>(built.summary),
                  hash: built.hash,
                };
              } finally {
                built.free();
              }
            }),
          free: () => session.free(),
        };
      }),
    parseBuildingConfig: (text, file) => guard(() => json<BuildingConfig>(pkg.parseBuildingConfig(text, file))),
    exportBuildingObj: (bytes, file, configJson) => guard(() => pkg.exportBuildingObj(bytes, file, configJson)),
    exportBuildingGlb: (bytes, file, configJson) => guard(() => pkg.exportBuildingGlb(bytes, file, configJson)),
    exportBuildingIfc: (bytes, file, configJson) => guard(() => pkg.exportBuildingIfc(bytes, file, configJson)),
    cityModel: (bytes, file) => guard(() => json<CityModelInfo>(pkg.cityModel(bytes, file))),
  };
}
