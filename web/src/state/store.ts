// The one store of the app's state (the three.js editor's `Editor`): the configuration
// being edited, the last good solve, the step shown, the library, the loaded model, the
// view toggles, and the messages. Everything changes through a method here that
// dispatches a typed signal; the views subscribe and redraw.

import { Signal } from "./events";
import { cloneConfig, solveKey } from "./config";
import type { BuildingSkeleton, Composition, CornerConfig, Detail, DetailSource, Solved } from "./types";

export type LayerName = "model" | "skeleton" | "composition" | "solution" | "edges" | "heatmap";

export interface LibraryEntry {
  /** What a configuration writes to use it: `"library:NAME"` or the embedded document. */
  source: DetailSource;
  name: string;
  /** The core's reading of it (for the thumbnail); null while unknown. */
  detail: Detail | null;
  /** Built in, dropped from a file, or one of "my details" (kept in this browser). */
  origin: "library" | "file" | "mine";
  /** File the detail came from (for messages). */
  file?: string;
}

export interface Message {
  level: "error" | "warning" | "info";
  /** Where it came from: a file name, "link", "solve"… (shown as text). */
  source: string;
  text: string;
}

export interface LoadedModel {
  file: string;
  positions: Float32Array;
  triangles: Uint32Array;
  skeleton: BuildingSkeleton | null;
}

export type ConfigReason = "edit" | "undo" | "load" | "link" | "history";

export interface SolveError {
  kind: string;
  message: string;
}

export class Store {
  config: CornerConfig;
  configName: string;
  solved: Solved | null = null;
  /** The alignment shown: the solve's, or alone when only composition succeeded. */
  composition: Composition | null = null;
  /** Key (`solveKey`) of the configuration `solved` belongs to. */
  solvedKey: string | null = null;
  solving = false;
  /** Key of the configuration the last answer (solved or failed) was for. */
  answeredKey: string | null = null;
  solveError: SolveError | null = null;
  /** Number of steps applied (0 = the initial collections). */
  step = 0;
  face = 0;
  selectedEdge: number | null = null;
  library: LibraryEntry[] = [];
  model: LoadedModel | null = null;
  layers: Record<LayerName, boolean> = {
    model: true,
    skeleton: true,
    composition: true,
    solution: true,
    edges: true,
    heatmap: false,
  };
  messages: Message[] = [];

  readonly signals = {
    configChanged: new Signal<ConfigReason>(),
    solveStarted: new Signal<void>(),
    solved: new Signal<Solved>(),
    solveFailed: new Signal<SolveError>(),
    stepChanged: new Signal<number>(),
    faceChanged: new Signal<number>(),
    selectionChanged: new Signal<number | null>(),
    libraryChanged: new Signal<void>(),
    modelChanged: new Signal<void>(),
    layersChanged: new Signal<void>(),
    messagesChanged: new Signal<void>(),
  };

  constructor(config: CornerConfig, name = "default.corner.json") {
    this.config = cloneConfig(config);
    this.configName = name;
  }

  /** Replace the configuration (commands call this; so do loads). */
  setConfig(config: CornerConfig, reason: ConfigReason, name?: string): void {
    this.config = cloneConfig(config);
    if (name) this.configName = name;
    const n = this.config.skeleton.edges.length;
    if (this.face >= n) this.face = 0;
    if (this.selectedEdge !== null && this.selectedEdge >= n) this.selectedEdge = null;
    this.signals.configChanged.dispatch(reason);
  }

  stepCount(): number {
    return this.solved?.log.steps.length ?? 0;
  }

  setSolving(): void {
    this.solving = true;
    this.signals.solveStarted.dispatch();
  }

  /** A solve finished for `key`; the step is kept when the link or file asked for one. */
  setSolved(solved: Solved, key: string): void {
    this.solved = solved;
    this.composition = solved.composition;
    this.solvedKey = key;
    this.answeredKey = key;
    this.solving = false;
    this.solveError = null;
    const n = solved.log.steps.length;
    const wanted = this.config.step;
    this.step = typeof wanted === "number" ? Math.min(wanted, n) : n;
    this.signals.solved.dispatch(solved);
    this.signals.stepChanged.dispatch(this.step);
  }

  /**
   * The solve failed but composition worked (e.g. a stage not implemented yet): show the
   * skeleton, the edge composition and the initial collections, and say what failed.
   */
  setComposedOnly(composition: Composition, key: string, error: SolveError): void {
    this.solved = null;
    this.composition = composition;
    this.solvedKey = key;
    this.step = 0;
    this.setSolveFailed(error, key);
    this.signals.stepChanged.dispatch(0);
  }

  setSolveFailed(error: SolveError, key: string): void {
    this.solving = false;
    this.answeredKey = key;
    this.solveError = error;
    this.signals.solveFailed.dispatch(error);
  }

  /** Has the current configuration been answered (and nothing is in flight)? */
  idle(): boolean {
    return !this.solving && this.answeredKey === solveKey(this.config);
  }

  /** Is the shown solution the one of the current configuration? */
  solvedIsCurrent(): boolean {
    return this.solved !== null && this.solvedKey === solveKey(this.config);
  }

  setStep(step: number): void {
    const s = Math.max(0, Math.min(Math.round(step), this.stepCount()));
    if (s === this.step && this.config.step === s) return;
    this.step = s;
    this.config.step = s;
    this.signals.stepChanged.dispatch(s);
  }

  setFace(face: number): void {
    if (face === this.face) return;
    this.face = face;
    this.signals.faceChanged.dispatch(face);
  }

  selectEdge(edge: number | null): void {
    if (edge === this.selectedEdge) return;
    this.selectedEdge = edge;
    this.signals.selectionChanged.dispatch(edge);
  }

  setLayer(layer: LayerName, on: boolean): void {
    this.layers[layer] = on;
    this.signals.layersChanged.dispatch();
  }

  /** Add or replace (same name and origin) a library entry. */
  addLibraryEntry(entry: LibraryEntry): void {
    const i = this.library.findIndex((e) => e.name === entry.name && e.origin === entry.origin);
    if (i >= 0) this.library[i] = entry;
    else this.library.push(entry);
    this.signals.libraryChanged.dispatch();
  }

  setModel(model: LoadedModel | null): void {
    this.model = model;
    this.signals.modelChanged.dispatch();
  }

  report(message: Message): void {
    this.messages.push(message);
    if (this.messages.length > 20) this.messages.shift();
    this.signals.messagesChanged.dispatch();
  }

  dismiss(index: number): void {
    this.messages.splice(index, 1);
    this.signals.messagesChanged.dispatch();
  }

  clearMessages(source?: string): void {
    const before = this.messages.length;
    this.messages = source ? this.messages.filter((m) => m.source !== source) : [];
    if (this.messages.length !== before) this.signals.messagesChanged.dispatch();
  }
}
