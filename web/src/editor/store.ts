// The detail editor's state: the document being edited, where it came from, what the core
// said about it (Table 5.1 rows, §5.1 failures, the θ-instance with its repairs), the view
// θ and the thresholds T and α. Changes go through `setDoc` (commands) or the setters, and
// every change asks the core again; an answer for a state the user has left is dropped.

import { Signal } from "../state/events";
import { History } from "../state/commands";
import type { Detail, MarkedInstance, RuleFailure, SegmentRow } from "../core/core.js";
import { cloneDoc, emptyDoc, type EditorDoc } from "./doc";
import type { DocHolder } from "./commands";

/** What the editor asks of the core (the worker in the page, the Node core in vitest). */
export interface EditorApi {
  readDetailDrawing(text: string, file: string): Promise<Detail>;
  parseDetail(text: string, file: string): Promise<Detail>;
  writeDetail(detail: Detail): Promise<string>;
  detailAttributes(detail: Detail): Promise<SegmentRow[]>;
  checkDetail(detail: Detail): Promise<RuleFailure[]>;
  detailInstance(detail: Detail, theta: number, T: number, alpha: number): Promise<MarkedInstance>;
}

/** Where the open detail came from: what the URL says (`#editor=…`). */
export type EditorSource =
  { kind: "new" } | { kind: "library"; name: string } | { kind: "mine"; name: string } | { kind: "file"; file: string };

export interface Analysis {
  rows: SegmentRow[];
  failures: RuleFailure[];
  instance: MarkedInstance | null;
  /** Why there is no instance (a rule failure, or the core found none for this θ). */
  instanceError: string | null;
}

export class EditorStore implements DocHolder {
  doc: EditorDoc = emptyDoc();
  source: EditorSource = { kind: "new" };
  /** True once edited since it was opened or saved. */
  dirty = false;
  theta = 120;
  T = 0.01;
  alpha = 20;
  analysis: Analysis = { rows: [], failures: [], instance: null, instanceError: null };
  /** A point picked in the drawing (for delete, and to show in the table). */
  selected: { contour: number; point: number } | null = null;
  readonly history = new History();
  private seq = 0;
  private answered = 0;

  readonly signals = {
    docChanged: new Signal<"edit" | "undo" | "load">(),
    analysed: new Signal<void>(),
    selectionChanged: new Signal<void>(),
    viewChanged: new Signal<void>(),
  };

  constructor(private api: EditorApi) {}

  setDoc(doc: EditorDoc, reason: "edit" | "undo" | "load"): void {
    this.doc = cloneDoc(doc);
    this.dirty = reason !== "load";
    if (this.selected && !this.doc.contours[this.selected.contour]?.points[this.selected.point]) this.selected = null;
    this.signals.docChanged.dispatch(reason);
    void this.analyse();
  }

  /** Open a document (a new history: undo does not go back into another detail). */
  load(doc: EditorDoc, source: EditorSource): void {
    this.source = source;
    this.history.clear();
    this.selected = null;
    this.setDoc(doc, "load");
  }

  markSaved(name: string): void {
    this.source = { kind: "mine", name };
    this.dirty = false;
    this.signals.docChanged.dispatch("load");
  }

  setView(patch: { theta?: number; T?: number; alpha?: number }): void {
    if (patch.theta !== undefined) this.theta = patch.theta;
    if (patch.T !== undefined) this.T = patch.T;
    if (patch.alpha !== undefined) this.alpha = patch.alpha;
    this.signals.viewChanged.dispatch();
    void this.analyse();
  }

  select(sel: { contour: number; point: number } | null): void {
    this.selected = sel;
    this.signals.selectionChanged.dispatch();
  }

  /** Has the core answered for the current document and view? */
  idle(): boolean {
    return this.answered === this.seq;
  }

  async analyse(): Promise<void> {
    const id = ++this.seq;
    const doc = cloneDoc(this.doc);
    const { theta, T, alpha } = this;
    const next: Analysis = { rows: [], failures: [], instance: null, instanceError: null };
    if (doc.contours.length > 0) {
      try {
        [next.rows, next.failures] = await Promise.all([this.api.detailAttributes(doc), this.api.checkDetail(doc)]);
        if (next.failures.length === 0) {
          try {
            next.instance = await this.api.detailInstance(doc, theta, T, alpha);
          } catch (e) {
            next.instanceError = messageOf(e);
          }
        } else {
          next.instanceError = `no instance while ${next.failures.length} rule(s) fail`;
        }
      } catch (e) {
        next.instanceError = messageOf(e);
      }
    } else {
      next.instanceError = "no contour yet: draw one";
    }
    if (id !== this.seq) return; // the user has moved on
    this.analysis = next;
    this.answered = id;
    this.signals.analysed.dispatch();
  }
}

export function messageOf(e: unknown): string {
  if (e && typeof e === "object" && "message" in e) return String((e as { message: unknown }).message);
  return String(e);
}
