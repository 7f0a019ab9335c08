// Solving off the main thread: the scheduler debounces edits, sends the configuration
// to the core worker, and drops results that arrive for a configuration the user has
// already left (request ids). When the full solve fails but alignment works (a stage
// not landed yet, an unsolvable corner), the composition is still shown with the error.

import { solveKey } from "./config";
import type { SolveError, Store } from "./store";
import type { SolvedCorner as CoreSolvedCorner } from "../core/core.js";
import type { Composition, CornerConfig, Detail, Extraction, Solved } from "./types";

/** The mesh and the log as the worker hands them over (web/src/core `SolvedCorner`; the
 *  page does not need the hash, and a test may leave out the report). */
export type SolvedCorner = Omit<CoreSolvedCorner, "hash" | "report"> & Partial<Pick<CoreSolvedCorner, "report">>;

/** What the page asks of the core; web/src/worker's client is adapted to it in main.ts. */
export interface CoreApi {
  solve(config: string, file: string): Promise<SolvedCorner>;
  compose(config: string, file: string): Promise<Composition>;
  parseConfig(text: string, file: string): Promise<CornerConfig>;
  libraryNames(): Promise<string[]>;
  library(name: string): Promise<Detail>;
  parseDetail(text: string, file: string): Promise<Detail>;
  extract(text: string, file: string): Promise<ExtractedModel>;
  /** The solution of a configuration as OBJ, GLB or IFC4 bytes, written by the core. */
  exportMesh(config: string, file: string, format: "obj" | "glb" | "ifc"): Promise<Uint8Array>;
  /** A detail as a `cornerfold-detail/1` document (to embed one read from OBJ or DXF). */
  writeDetail(detail: Detail): Promise<string>;
}

/** An OBJ model as the core read it: its building skeleton and the reader's warnings. */
export type ExtractedModel = Pick<Extraction, "skeleton"> & Partial<Pick<Extraction, "warnings">>;

export function toSolved(s: SolvedCorner): Solved {
  return {
    composition: s.composition,
    log: s.log,
    mesh: { positions: s.positions, triangles: s.triangles, trianglePiece: s.trianglePiece, pieces: s.pieces },
    report: s.report,
  };
}

export function errorOf(e: unknown): SolveError {
  if (e && typeof e === "object" && "kind" in e && "message" in e) {
    return { kind: String((e as { kind: unknown }).kind), message: String((e as { message: unknown }).message) };
  }
  return { kind: "internal", message: e instanceof Error ? e.message : String(e) };
}

export class SolveScheduler {
  private latest = 0;
  private timer: ReturnType<typeof setTimeout> | null = null;
  /** Resolves when the solve in flight (if any) has been applied or dropped. */
  idle: Promise<void> = Promise.resolve();

  constructor(
    private store: Store,
    private api: CoreApi,
    private debounceMs = 120,
  ) {
    store.signals.configChanged.add((reason) => this.schedule(reason === "edit" ? this.debounceMs : 0));
  }

  /** Solve the current configuration after `delay` ms unless it is already solved. */
  schedule(delay = this.debounceMs): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      this.idle = this.run();
    }, delay);
  }

  /** Is a solve waiting for its debounce? */
  pending(): boolean {
    return this.timer !== null;
  }

  /** Solve now (used at start-up). */
  async run(): Promise<void> {
    const store = this.store;
    const key = solveKey(store.config);
    if (key === store.answeredKey) {
      // Only the step changed (back/forward, a link to the same corner): no new solve.
      const wanted = store.config.step;
      if (typeof wanted === "number") store.setStep(wanted);
      return;
    }
    const id = ++this.latest;
    const json = JSON.stringify(store.config);
    const file = store.configName;
    store.setSolving();
    try {
      const solved = await this.api.solve(json, file);
      if (id !== this.latest) return; // a newer edit is being solved: drop this one
      store.setSolved(toSolved(solved), key);
    } catch (e) {
      if (id !== this.latest) return;
      const error = errorOf(e);
      if (error.kind === "bad_input" || error.kind === "crashed" || error.kind === "panic") {
        store.setSolveFailed(error, key);
        return;
      }
      try {
        const composition = await this.api.compose(json, file);
        if (id !== this.latest) return;
        store.setComposedOnly(composition, key, error);
      } catch {
        if (id !== this.latest) return;
        store.setSolveFailed(error, key);
      }
    }
  }
}
