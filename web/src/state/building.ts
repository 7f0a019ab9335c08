// The building view's state: the conceptual model (its OBJ text, kept for
// every solve and for the share link), the `cornerfold-building/1` configuration being
// edited, and the answer of the core: the plan (skeleton, every edge's detail), the corner
// outcomes as they arrive, the building mesh. Every change dispatches a typed signal.

import { Signal } from "./events";
import type { BuildingPlanInfo, CornerOutcome, EdgeAssign } from "../core/core.js";
import type { BuildingConfigInput } from "./types";
import type { SolvedBuilding } from "../worker/protocol.js";

export const BUILDING_FORMAT = "cornerfold-building/1";

export interface BuildingModel {
  file: string;
  /** The OBJ text (what the core reads, and what a share link carries). */
  text: string;
  /** Display-only triangles of the model (objPreview). */
  positions: Float32Array;
  triangles: Uint32Array;
}

export type BuildingState = "idle" | "solving" | "solved" | "error";
export type ColourBy = "role" | "detail";

export interface BuildingError {
  kind: string;
  message: string;
}

export class BuildingStore {
  model: BuildingModel | null = null;
  config: BuildingConfigInput | null = null;
  state: BuildingState = "idle";
  plan: BuildingPlanInfo | null = null;
  /** Corner outcomes of the solve in progress (or the last one), by corner. */
  outcomes: CornerOutcome[] = [];
  progress = { done: 0, total: 0 };
  solved: SolvedBuilding | null = null;
  error: BuildingError | null = null;
  selectedEdge: number | null = null;
  colourBy: ColourBy = "role";

  readonly signals = {
    modelChanged: new Signal<void>(),
    /** The display-only triangles of the model are read (after the core accepted it). */
    previewChanged: new Signal<void>(),
    configChanged: new Signal<"edit" | "load" | "undo">(),
    planned: new Signal<BuildingPlanInfo>(),
    progress: new Signal<void>(),
    solved: new Signal<SolvedBuilding>(),
    failed: new Signal<BuildingError>(),
    selectionChanged: new Signal<number | null>(),
    colourChanged: new Signal<void>(),
  };

  setModel(model: BuildingModel, config: BuildingConfigInput | null): void {
    this.model = model;
    this.config = config ?? defaultBuildingConfig(model.file);
    this.plan = null;
    this.solved = null;
    this.outcomes = [];
    this.selectedEdge = null;
    this.signals.modelChanged.dispatch();
    this.signals.configChanged.dispatch("load");
  }

  setConfig(config: BuildingConfigInput, reason: "edit" | "undo" | "load"): void {
    this.config = structuredClone(config);
    this.signals.configChanged.dispatch(reason);
  }

  startSolve(): void {
    this.state = "solving";
    this.outcomes = [];
    this.progress = { done: 0, total: this.plan?.skeleton.corners.length ?? 0 };
    this.error = null;
    this.signals.progress.dispatch();
  }

  setPlan(plan: BuildingPlanInfo, total: number): void {
    this.plan = plan;
    this.progress = { done: 0, total };
    this.signals.planned.dispatch(plan);
    this.signals.progress.dispatch();
  }

  addOutcome(outcome: CornerOutcome, done: number, total: number): void {
    this.outcomes[outcome.corner] = outcome;
    this.progress = { done, total };
    this.signals.progress.dispatch();
  }

  setSolved(solved: SolvedBuilding): void {
    this.solved = solved;
    this.plan = solved.plan;
    this.outcomes = solved.summary.corners;
    this.progress = { done: solved.summary.corners.length, total: solved.summary.corners.length };
    this.state = "solved";
    this.error = null;
    this.signals.progress.dispatch();
    this.signals.solved.dispatch(solved);
  }

  setFailed(error: BuildingError): void {
    this.state = "error";
    this.error = error;
    this.signals.failed.dispatch(error);
  }

  selectEdge(edge: number | null): void {
    if (edge === this.selectedEdge) return;
    this.selectedEdge = edge;
    this.signals.selectionChanged.dispatch(edge);
  }

  setColourBy(by: ColourBy): void {
    this.colourBy = by;
    this.signals.colourChanged.dispatch();
  }

  /** The detail of every edge as the core fixed it, with the configuration's overrides
   *  on top (the overrides the page just made show before the next answer). */
  effectiveAssign(): EdgeAssign[] {
    const base = (this.solved?.summary.assign ?? this.plan?.assign ?? []).map((a) => ({ ...a }));
    for (const o of [...(this.config?.assign ?? []), ...(this.config?.overrides ?? [])]) {
      if (o.edge >= 0 && o.edge < base.length) base[o.edge] = { ...o };
    }
    return base;
  }
}

export function defaultBuildingConfig(file: string): BuildingConfigInput {
  return { format: BUILDING_FORMAT, skeleton: { model: file }, assign: [], overrides: [] };
}

/** The configuration with edge `edge`'s detail (and axis-1 face) set as an override; a
 *  previous override of the same edge is replaced, so the list stays one per edge. */
export function withOverride(config: BuildingConfigInput, entry: EdgeAssign): BuildingConfigInput {
  const c = structuredClone(config);
  const { reason: _reason, ...clean } = entry;
  c.overrides = [...(c.overrides ?? []).filter((o) => o.edge !== entry.edge), clean];
  return c;
}

/** The name shown for a detail source. */
export function detailLabel(detail: EdgeAssign["detail"]): string {
  if (detail === null) return "none";
  if (typeof detail === "string") return detail.replace(/^library:/, "");
  const name = (detail as { name?: unknown }).name;
  return typeof name === "string" ? name : "embedded detail";
}
