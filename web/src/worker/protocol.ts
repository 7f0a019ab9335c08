// Messages between the page and the core worker. Every request carries an id; the
// reply carries the same id and either a result or a typed error. The worker also
// speaks unasked: `ready` once the core is loaded, `crashed` when it must be restarted.

import type {
  BuildingConfig,
  BuildingPlanInfo,
  BuiltBuilding,
  CityModelInfo,
  Composition,
  CornerConfig,
  CornerOutcome,
  Detail,
  ExtractOptionsInput,
  Extraction,
  MarkedInstance,
  RuleFailure,
  SegmentRow,
  SolvedCorner,
} from "../core/core.js";
import type { CoreErrorData } from "../core/errors.js";

/** What each request sends (without the id) and what its reply carries. */
export interface Calls {
  version: { args: Record<string, never>; result: string };
  parseConfig: { args: { config: string; file: string }; result: CornerConfig };
  compose: { args: { config: string; file: string }; result: Composition };
  solve: { args: { config: string; file: string }; result: SolvedCorner };
  libraryNames: { args: Record<string, never>; result: string[] };
  library: { args: { name: string }; result: Detail };
  parseDetail: { args: { text: string; file: string }; result: Detail };
  writeDetail: { args: { detail: Detail }; result: string };
  /** The detail editor: the drawing as read, Table 5.1, §5.1 checks, the marked θ-instance. */
  readDetailDrawing: { args: { text: string; file: string }; result: Detail };
  detailAttributes: { args: { detail: Detail }; result: SegmentRow[] };
  checkDetail: { args: { detail: Detail }; result: RuleFailure[] };
  detailInstance: { args: { detail: Detail; theta: number; T: number; alpha: number }; result: MarkedInstance };
  /** Skeleton extraction from an OBJ model (§9.1); `bytes` is moved to the worker when
   *  sent with `request(..., [bytes.buffer])`. */
  extract: {
    args: { bytes: Uint8Array; file: string; scale?: string; options?: ExtractOptionsInput };
    result: Extraction;
  };
  exportObj: { args: { config: string; file: string }; result: string };
  exportGlb: { args: { config: string; file: string }; result: Uint8Array };
  exportIfc: { args: { config: string; file: string }; result: string };
  /** Panics inside the core (tests of the crash path). */
  panicForTest: { args: { message: string }; result: null };
  /** A whole building, corner by corner: a `progress` notice after the plan and
   *  after each corner; a newer `solveBuilding` cancels it between two corners. */
  solveBuilding: { args: BuildingArgs; result: SolvedBuilding };
  /** The corner configuration corner `corner` of the building is solved with. */
  buildingCornerConfig: { args: BuildingArgs & { corner: number }; result: CornerConfig };
  parseBuildingConfig: { args: { config: string; file: string }; result: BuildingConfig };
  exportBuildingObj: { args: BuildingArgs; result: string };
  exportBuildingGlb: { args: BuildingArgs; result: Uint8Array };
  /** IFC4 of the building (one element per detail group). */
  exportBuildingIfc: { args: BuildingArgs; result: string };
  /** The buildings of a CityJSON file or CityJSONSeq (a building request names one as
   *  `file#id`). */
  cityModel: { args: { bytes: Uint8Array; file: string }; result: CityModelInfo };
}

/** A building request: the model's OBJ bytes (copied: the page keeps them), its name, and
 *  the `cornerfold-building/1` configuration as JSON (`""` = every default). */
export interface BuildingArgs {
  bytes: Uint8Array;
  file: string;
  config: string;
}

/** A solved building: its mesh, summary, the plan it started from, and the core's times. */
export interface SolvedBuilding extends BuiltBuilding {
  plan: BuildingPlanInfo;
  /** Milliseconds in the worker: plan (read + extract + assign), corners (the core solving
   *  them), finish (stitch + validate), total = their sum; `waited`: the turns given to the
   *  event loop between corners (not the core's time). */
  ms: { plan: number; corners: number; finish: number; waited: number; total: number };
}

/** Progress of request `request`: `done` of `total` corners solved (`outcome` the last). */
export interface Progress {
  type: "progress";
  request: number;
  done: number;
  total: number;
  plan?: BuildingPlanInfo;
  outcome?: CornerOutcome;
}

export type CallType = keyof Calls;

export type Request = { [T in CallType]: { id: number; type: T } & Calls[T]["args"] }[CallType];

export type Reply =
  | { [T in CallType]: { id: number; type: T; ok: true; result: Calls[T]["result"] } }[CallType]
  | { id: number; type: CallType; ok: false; error: CoreErrorData };

export type Notice = { type: "ready"; version: string } | { type: "crashed"; error: CoreErrorData } | Progress;

export type FromWorker = Reply | Notice;

export function isReply(message: FromWorker): message is Reply {
  return "id" in message;
}
