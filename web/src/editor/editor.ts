// The detail editor (§5.1–5.3): a designer's own details described as §5 asks. The detail
// drawn in its frame and editable, Table 5.1 per segment computed by the core, the classes
// of Table 5.2 editable (each change an undoable command), the θ-instance with the T/α
// repairs marked, "my details" kept in IndexedDB, exported as `cornerfold-detail/1`.
//
// Reached by `#editor` (a new detail), `#editor=library:NAME`, `#editor=mine:NAME` and
// `#editor=doc:PAYLOAD` (the drawing itself, packed as share links are), so the URL keeps
// what is open. Browser tests read it through `window.cornerfold.editor`.

import type { Detail, SegmentDescriptor, SegmentRow } from "../core/core.js";
import type { Vec2 } from "../state/types.js";
import { base64urlEncode, pipeThrough, unpackPayload, type GenerateTransformStream } from "../io/share";
import type { Store as CornerStore } from "../state/store";
import { DETAIL_FORMAT, type DetailDoc } from "../state/types";
import { clear, el } from "../ui/dom";
import { DrawingCanvas, InstanceCanvas } from "./canvas";
import {
  AddContourCommand,
  DeleteContourCommand,
  DeletePointCommand,
  InsertPointCommand,
  MovePointCommand,
  RenameCommand,
  SetClassesCommand,
} from "./commands";
import { attributeClasses, EditError, emptyDoc, segmentLabel, type ClassPatch, type EditorDoc } from "./doc";
import { listSaved, putSaved } from "./saved";
import { EditorStore, messageOf, type EditorApi, type EditorSource } from "./store";
import type { Command } from "../state/commands";

export const EDITOR_HASH = "#editor";

export function isEditorHash(hash: string): boolean {
  return hash === EDITOR_HASH || hash.startsWith(EDITOR_HASH + "=");
}

export interface EditorDeps {
  api: EditorApi;
  /** The corner's store: its library shows "my details", its messages the editor's news. */
  corner: CornerStore;
  /** Names of the built-in details (a saved detail may not take one). */
  libraryNames(): string[];
  /** Leave the editor for the corner view. */
  onClose(): void;
}

async function packDoc(doc: EditorDoc): Promise<string> {
  const bytes = new TextEncoder().encode(JSON.stringify(doc));
  return base64urlEncode(
    await pipeThrough(bytes, new CompressionStream("deflate-raw") as GenerateTransformStream, Infinity),
  );
}

async function unpackDoc(payload: string): Promise<EditorDoc> {
  const bytes = await unpackPayload(payload);
  return JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(bytes)) as EditorDoc;
}

/** The saved record's text as the document the configurations embed. */
export function docOfText(text: string): DetailDoc {
  return JSON.parse(text) as DetailDoc;
}

export class DetailEditor {
  readonly element: HTMLElement;
  readonly store: EditorStore;
  private readonly drawing: DrawingCanvas;
  private readonly instanceView: InstanceCanvas;
  private readonly table = el("table", { id: "editor-table", class: "editor-table" });
  private readonly failureList = el("ol", { id: "editor-failures", class: "editor-failures" });
  private readonly status = el("div", {
    id: "editor-status",
    class: "editor-status",
    "data-state": "idle",
    role: "status",
    "aria-live": "polite",
  });
  private readonly nameInput = el("input", {
    id: "editor-name",
    type: "text",
    "aria-label": "detail name",
    spellcheck: "false",
  });
  private readonly thetaSlider = el("input", {
    id: "editor-theta",
    type: "range",
    min: "15",
    max: "345",
    step: "1",
    "aria-label": "axes angle θ of the instance",
  });
  private readonly thetaValue = el("input", {
    id: "editor-theta-value",
    type: "number",
    min: "1",
    max: "359",
    step: "any",
    "aria-label": "θ in degrees",
  });
  private readonly tInput = el("input", {
    id: "editor-T",
    type: "number",
    min: "0.0001",
    step: "any",
    "aria-label": "T in metres",
  });
  private readonly alphaInput = el("input", {
    id: "editor-alpha",
    type: "number",
    min: "0.1",
    max: "89",
    step: "any",
    "aria-label": "α in degrees",
  });
  private readonly drawButton = el("button", {
    id: "editor-draw",
    text: "Draw contour",
    title: "click points from the axis-1 end to the axis-2 end; snaps to the axes, their parallels and a 5 cm grid",
  });
  private readonly finishButton = el("button", {
    id: "editor-finish",
    text: "Finish contour",
    hidden: true,
    title: "or click the last point again, or press Enter",
  });
  private readonly deletePointButton = el("button", {
    id: "editor-delete-point",
    text: "Delete point",
    disabled: true,
    title: "delete the selected point (Delete key)",
  });
  private readonly deleteContourButton = el("button", {
    id: "editor-delete-contour",
    text: "Delete contour",
    disabled: true,
  });
  private readonly undoButton = el("button", { id: "editor-undo", text: "Undo" });
  private readonly redoButton = el("button", { id: "editor-redo", text: "Redo" });
  private readonly saveButton = el("button", { id: "editor-save", class: "primary", text: "Save to my details" });
  private readonly exportButton = el("button", { id: "editor-export", text: "Export JSON" });
  private readonly sourceLabel = el("span", { id: "editor-source", class: "editor-source" });
  private hashTimer: ReturnType<typeof setTimeout> | null = null;
  private openSeq = 0;
  /** An `#editor…` hash is being opened (the library file or the saved record is read). */
  opening = false;

  constructor(private deps: EditorDeps) {
    this.store = new EditorStore(deps.api);
    const drawCanvas = el("canvas", { id: "editor-canvas", "aria-label": "the detail drawn in its frame (editable)" });
    const instCanvas = el("canvas", {
      id: "editor-instance",
      "aria-label": "the detail's instance for the chosen axes angle",
    });
    this.drawing = new DrawingCanvas(drawCanvas, {
      move: (c, k, to) => this.run(new MovePointCommand(this.store, c, k, to)),
      insert: (c, k, at) => this.run(new InsertPointCommand(this.store, c, k, at)),
      finishContour: (pts) => void this.addContour(pts),
      select: (sel) => this.store.select(sel),
    });
    this.instanceView = new InstanceCanvas(instCanvas);
    const close = el("button", {
      id: "editor-close",
      text: "Close",
      title: "back to the corner",
      onclick: () => deps.onClose(),
    });
    const bar = el(
      "div",
      { class: "editor-bar" },
      el("strong", { text: "Detail editor" }),
      el("label", { class: "param" }, el("span", { text: "name" }), this.nameInput),
      this.drawButton,
      this.finishButton,
      this.deletePointButton,
      this.deleteContourButton,
      this.undoButton,
      this.redoButton,
      el("span", { class: "spacer" }),
      this.sourceLabel,
      this.saveButton,
      this.exportButton,
      close,
    );
    const thresholds = el(
      "div",
      { class: "editor-bar editor-instance-bar" },
      el(
        "label",
        { class: "param theta" },
        el("span", { text: "instance θ" }),
        this.thetaSlider,
        this.thetaValue,
        el("span", { text: "°" }),
      ),
      el("label", { class: "param" }, el("span", { text: "T (m)" }), this.tInput),
      el("label", { class: "param" }, el("span", { text: "α (°)" }), this.alphaInput),
    );
    this.element = el(
      "section",
      { id: "editor", class: "editor", hidden: true, "aria-label": "detail editor" },
      bar,
      this.status,
      el(
        "div",
        { class: "editor-views" },
        el(
          "figure",
          { class: "editor-figure" },
          drawCanvas,
          el("figcaption", {
            class: "hint",
            text: "drag: move · double-click a segment: insert · Delete: remove the selected point · red rings: failing §5.1 rules",
          }),
        ),
        el("figure", { class: "editor-figure" }, thresholds, instCanvas),
      ),
      this.failureList,
      el("div", { class: "editor-table-wrap" }, this.table),
    );

    this.drawButton.addEventListener("click", () => this.setTool(this.drawing.tool === "draw" ? "select" : "draw"));
    this.finishButton.addEventListener("click", () => this.drawing.finish());
    this.deletePointButton.addEventListener("click", () => this.deleteSelected());
    this.deleteContourButton.addEventListener("click", () => {
      const sel = this.store.selected;
      if (sel) this.run(new DeleteContourCommand(this.store, sel.contour));
    });
    this.undoButton.addEventListener("click", () => this.undo(false));
    this.redoButton.addEventListener("click", () => this.undo(true));
    this.saveButton.addEventListener("click", () => void this.save());
    this.exportButton.addEventListener("click", () => void this.exportJson());
    this.nameInput.addEventListener("change", () => {
      if (this.nameInput.value.trim() !== this.store.doc.name)
        this.run(new RenameCommand(this.store, this.nameInput.value));
    });
    const setTheta = (v: number) => {
      if (Number.isFinite(v) && v > 0 && v < 360) this.store.setView({ theta: v });
    };
    this.thetaSlider.addEventListener("input", () => setTheta(Number(this.thetaSlider.value)));
    this.thetaValue.addEventListener("change", () => setTheta(Number(this.thetaValue.value)));
    this.tInput.addEventListener("change", () => {
      const v = Number(this.tInput.value);
      if (v > 0) this.store.setView({ T: v });
    });
    this.alphaInput.addEventListener("change", () => {
      const v = Number(this.alphaInput.value);
      if (v > 0 && v < 90) this.store.setView({ alpha: v });
    });
    window.addEventListener("keydown", (e) => this.key(e));

    this.store.signals.docChanged.add((reason) => {
      this.drawing.show(this.store.doc, this.store.analysis.failures, reason === "load");
      this.renderBar();
      this.scheduleHash();
    });
    this.store.signals.analysed.add(() => this.renderAnalysis());
    this.store.signals.selectionChanged.add(() => {
      this.drawing.selected = this.store.selected;
      this.drawing.requestRender();
      this.renderBar();
    });
    this.store.signals.viewChanged.add(() => this.renderBar());
    this.renderBar();
  }

  labelOf(contour: number, segment: number): string {
    return segmentLabel(this.store.doc, contour, segment);
  }

  /** Page coordinates of a drawing point (tests click there). */
  screenPoint(p: Vec2): [number, number] {
    const r = this.drawing.canvas.getBoundingClientRect();
    const [u, v] = this.drawing.frame.toScreen(p);
    return [r.left + u, r.top + v];
  }

  get isOpen(): boolean {
    return !this.element.hidden;
  }

  show(on: boolean): void {
    this.element.hidden = !on;
    if (on) this.drawing.refit();
  }

  /** Open what an `#editor…` hash names; a bad one says why and opens a new detail. */
  async openHash(hash: string, params: { T: number; alpha: number }): Promise<void> {
    const seq = ++this.openSeq;
    this.opening = true;
    this.store.T = params.T;
    this.store.alpha = params.alpha;
    const arg = hash.startsWith(EDITOR_HASH + "=") ? decodeURIComponent(hash.slice(EDITOR_HASH.length + 1)) : "";
    try {
      let doc: EditorDoc;
      let source: EditorSource;
      if (arg === "") {
        doc = emptyDoc(this.freshName());
        source = { kind: "new" };
      } else if (arg.startsWith("library:")) {
        const name = arg.slice(8);
        if (!this.deps.libraryNames().includes(name))
          throw new Error(`no built-in detail "${name}" (known: ${this.deps.libraryNames().join(", ")})`);
        // The drawing as the library file has it (its falls and all), not the regular form:
        // Table 5.1 measures what was drawn.
        const res = await fetch(`library/${encodeURIComponent(name)}.detail.json`);
        if (!res.ok) throw new Error(`library/${name}.detail.json: the page could not load it (${res.status})`);
        doc = await this.deps.api.readDetailDrawing(await res.text(), `library:${name}`);
        source = { kind: "library", name };
      } else if (arg.startsWith("mine:")) {
        const name = arg.slice(5);
        const saved = (await listSaved()).find((s) => s.name === name);
        if (!saved) throw new Error(`"${name}" is not in my details of this browser`);
        doc = await this.deps.api.readDetailDrawing(saved.text, name);
        source = { kind: "mine", name };
      } else if (arg.startsWith("doc:")) {
        const raw = await unpackDoc(arg.slice(4));
        doc = await this.deps.api.readDetailDrawing(JSON.stringify({ format: DETAIL_FORMAT, ...raw }), "link");
        source = { kind: "new" };
      } else {
        throw new Error(`"${arg}" is not something the editor opens (library:NAME, mine:NAME)`);
      }
      if (seq !== this.openSeq) return;
      this.store.load(doc, source);
      this.say("idle", "");
    } catch (e) {
      if (seq !== this.openSeq) return;
      this.store.load(emptyDoc(this.freshName()), { kind: "new" });
      this.say("error", `${hash}: ${messageOf(e)}. A new detail is open instead.`);
    } finally {
      if (seq === this.openSeq) this.opening = false;
    }
  }

  /** A dropped or picked detail file (JSON, OBJ, DXF) opens here with its inferred classes. */
  async openFile(file: string, text: string): Promise<void> {
    try {
      const lower = file.toLowerCase();
      const doc =
        lower.endsWith(".obj") || lower.endsWith(".dxf")
          ? await this.deps.api.parseDetail(text, file)
          : await this.deps.api.readDetailDrawing(text, file);
      this.store.load(doc, { kind: "file", file });
      this.say(
        "info",
        `${file}: opened; its classes are the core's inference (§5.2): confirm or change them in the table`,
      );
    } catch (e) {
      this.say("error", messageOf(e));
    }
  }

  private freshName(): string {
    const taken = new Set([...this.deps.corner.library.map((e) => e.name)]);
    for (let i = 1; ; i++) if (!taken.has(`my-detail-${i}`)) return `my-detail-${i}`;
  }

  /** Run a command; an impossible edit is refused with its message, nothing changes. */
  run(cmd: Command & { prepare?(): unknown }): void {
    try {
      cmd.prepare?.();
    } catch (e) {
      this.say("error", e instanceof EditError ? e.message : messageOf(e));
      return;
    }
    this.store.history.execute(cmd);
    this.say("idle", "");
    // The history records the command after it ran: the buttons see it now.
    this.renderBar();
  }

  private undo(redo: boolean): void {
    if (redo) this.store.history.redo();
    else this.store.history.undo();
    this.renderBar();
  }

  private async addContour(points: Vec2[]): Promise<void> {
    // The core infers the classes of the new segments (§5.2: =, | within 2°, else <).
    const bare = {
      format: DETAIL_FORMAT,
      name: this.store.doc.name,
      theta_deg: this.store.doc.theta_deg,
      contours: [{ points }],
    };
    try {
      const read = await this.deps.api.readDetailDrawing(JSON.stringify(bare), "drawn contour");
      const contour = read.contours[0]!;
      contour.name = this.store.doc.contours.length === 0 ? "envelope" : `layer ${this.store.doc.contours.length}`;
      this.run(new AddContourCommand(this.store, contour));
      this.setTool("select");
    } catch (e) {
      this.say("error", messageOf(e));
    }
  }

  private deleteSelected(): void {
    const sel = this.store.selected;
    if (sel) this.run(new DeletePointCommand(this.store, sel.contour, sel.point));
  }

  private setTool(tool: "select" | "draw"): void {
    this.drawing.setTool(tool);
    this.drawButton.setAttribute("aria-pressed", String(tool === "draw"));
    this.finishButton.hidden = tool !== "draw";
    if (tool === "draw")
      this.say(
        "info",
        "click the points of the contour from its axis-1 end to its axis-2 end; click the last point again (or Enter) to finish, Esc to cancel",
      );
    else this.say("idle", "");
  }

  private key(e: KeyboardEvent): void {
    if (!this.isOpen) return;
    const t = e.target;
    if (t instanceof HTMLInputElement || t instanceof HTMLSelectElement) return;
    if (e.key === "Escape") {
      this.drawing.cancel();
      this.setTool("select");
    } else if (e.key === "Enter" && this.drawing.tool === "draw") this.drawing.finish();
    else if ((e.key === "Delete" || e.key === "Backspace") && this.store.selected) {
      e.preventDefault();
      this.deleteSelected();
    } else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "z") {
      // The page's own Ctrl+Z listener undoes corner edits; in the editor this one acts.
      e.stopImmediatePropagation();
      e.preventDefault();
      this.undo(e.shiftKey);
    }
  }

  say(state: "idle" | "info" | "error", message: string): void {
    this.status.dataset["state"] = state;
    this.status.textContent = message;
    this.status.hidden = message === "";
  }

  // ---- keep and use ------------------------------------------------------------------

  /** The `cornerfold-detail/1` text of the document, as the core writes it. */
  async documentText(): Promise<string> {
    return this.deps.api.writeDetail(this.store.doc);
  }

  private async save(): Promise<void> {
    const name = this.store.doc.name;
    if (this.deps.libraryNames().includes(name)) {
      this.say(
        "error",
        `"${name}" is a built-in detail's name: give yours another name (the name field) before saving`,
      );
      this.nameInput.focus();
      return;
    }
    if (this.store.analysis.failures.length) {
      this.say(
        "error",
        `not saved: ${this.store.analysis.failures.length} rule(s) of §5.1 fail (listed below the drawing); my details keep their previous version`,
      );
      return;
    }
    try {
      const text = await this.documentText();
      // The core reads it back before IndexedDB is touched: a detail it would refuse is never saved.
      let detail = null as Detail | null;
      await putSaved({ name, text, saved: Date.now() }, async (t) => {
        detail = await this.deps.api.parseDetail(t, `${name}.detail.json`);
      });
      this.deps.corner.addLibraryEntry({ source: docOfText(text), name, detail, origin: "mine" });
      this.store.markSaved(name);
      this.say(
        "info",
        `saved "${name}" in my details (this browser): it is in the library panel; select an edge of the corner and click it to use it`,
      );
    } catch (e) {
      this.say("error", `not saved: ${messageOf(e)}; my details keep their previous version`);
    }
  }

  private async exportJson(): Promise<void> {
    try {
      const text = await this.documentText();
      const url = URL.createObjectURL(new Blob([text], { type: "application/json" }));
      const a = el("a", { href: url, download: `${this.store.doc.name.replace(/[^A-Za-z0-9_-]+/g, "-")}.detail.json` });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
      this.exportButton.dataset["text"] = text;
    } catch (e) {
      this.say("error", `export: ${messageOf(e)}`);
    }
  }

  // ---- the URL -------------------------------------------------------------------------

  private scheduleHash(): void {
    if (this.hashTimer) clearTimeout(this.hashTimer);
    this.hashTimer = setTimeout(() => void this.writeHash(), 150);
  }

  /** The hash for what is open: its name while unchanged, else the drawing itself. */
  async currentHash(): Promise<string> {
    const s = this.store.source;
    if (!this.store.dirty && s.kind === "library") return `${EDITOR_HASH}=library:${s.name}`;
    if (!this.store.dirty && s.kind === "mine") return `${EDITOR_HASH}=mine:${encodeURIComponent(s.name)}`;
    if (this.store.doc.contours.length === 0) return EDITOR_HASH;
    return `${EDITOR_HASH}=doc:${await packDoc(this.store.doc)}`;
  }

  private async writeHash(): Promise<void> {
    if (!this.isOpen) return;
    const hash = await this.currentHash();
    if (this.isOpen && location.hash !== hash)
      history.replaceState(null, "", location.pathname + location.search + hash);
  }

  // ---- rendering -----------------------------------------------------------------------

  private renderBar(): void {
    const s = this.store;
    if (document.activeElement !== this.nameInput) this.nameInput.value = s.doc.name;
    this.thetaSlider.value = String(s.theta);
    if (document.activeElement !== this.thetaValue) this.thetaValue.value = String(s.theta);
    if (document.activeElement !== this.tInput) this.tInput.value = String(s.T);
    if (document.activeElement !== this.alphaInput) this.alphaInput.value = String(s.alpha);
    this.undoButton.disabled = !s.history.canUndo();
    this.redoButton.disabled = !s.history.canRedo();
    this.deletePointButton.disabled = s.selected === null;
    this.deleteContourButton.disabled = s.selected === null;
    const src = s.source;
    const where =
      src.kind === "library"
        ? `built-in "${src.name}"`
        : src.kind === "mine"
          ? `my details: "${src.name}"`
          : src.kind === "file"
            ? `from ${src.file}`
            : "new detail";
    this.sourceLabel.textContent = `${where}${s.dirty ? " · edited (not saved)" : ""}`;
    this.element.dataset["dirty"] = String(s.dirty);
  }

  private renderAnalysis(): void {
    const { doc, analysis, theta } = this.store;
    this.drawing.show(doc, analysis.failures);
    const inst = analysis.instance;
    this.instanceView.show(
      theta,
      inst
        ? {
            instance: inst.instance,
            unrepaired: inst.unrepaired,
            repairs: inst.repairs,
            labels: (c, s, k) =>
              s.origin != null ? segmentLabel(doc, c, s.origin) : s.generated ? "g" : segmentLabel(doc, c, k),
          }
        : null,
      analysis.instanceError,
    );
    this.element.dataset["analysed"] = String(Date.now());
    clear(this.failureList);
    this.failureList.hidden = analysis.failures.length === 0;
    analysis.failures.forEach((f) => {
      const at =
        f.contour !== undefined && f.segment !== undefined && doc.contours[f.contour]?.segments[f.segment]
          ? ` (${segmentLabel(doc, f.contour, f.segment)})`
          : "";
      this.failureList.append(
        el("li", { class: "failure", "data-rule": f.rule }, el("strong", { text: `${f.place}${at}: ` }), f.message),
      );
    });
    this.renderTable(analysis.rows);
  }

  private renderTable(rows: SegmentRow[]): void {
    clear(this.table);
    const doc = this.store.doc;
    const failing = new Set(
      this.store.analysis.failures.filter((f) => f.segment !== undefined).map((f) => `${f.contour}:${f.segment}`),
    );
    const head = (t: string, title: string) => el("th", { text: t, title });
    this.table.append(
      el(
        "thead",
        {},
        el(
          "tr",
          {},
          head("", "segment (Fig. 5.4)"),
          head("contour", ""),
          head("L", "Euclidean length (m), Table 5.1"),
          head("A1", "angle to axis 1"),
          head("L1", "projected length on axis 1 (m)"),
          head("A2", "angle to axis 2"),
          head("L2", "projected length on axis 2 (m)"),
          head("class", "Table 5.2: = parallel set 1, | parallel set 2, < angled"),
          head("dist.", "distance of its parallel set to its axis once exact (m)"),
          head("fixed shape", "id of the fixed shape it belongs to (blank: none), §5.3"),
          head("fixed to", "the axis the fixed shape keeps its pose to"),
          head("parent", "parent of the pair with this id (§8.2)"),
          head("child", "child of the pair with this id (§8.2)"),
          head("S", "significant (vol: encloses a functional volume)"),
        ),
      ),
    );
    const body = el("tbody", {});
    for (const r of rows) {
      const s = doc.contours[r.contour]?.segments[r.segment];
      if (!s) continue;
      const ic = attributeClasses(s);
      const label = segmentLabel(doc, r.contour, r.segment);
      const tag = (intentional: boolean) =>
        el("span", {
          class: `ic ${intentional ? "intentional" : "incidental"}`,
          title: intentional ? "intentional: kept by the templates" : "incidental: may change",
          text: intentional ? "I" : "i",
        });
      const num = (v: number, unit: string, intentional: boolean | null, cls: string, toggle?: HTMLElement) =>
        el(
          "td",
          { class: `num ${cls}` },
          `${unit === "°" ? v.toFixed(2) : v.toFixed(3)}${unit}`,
          toggle ?? (intentional === null ? null : tag(intentional)),
        );
      const patch = (p: ClassPatch) => this.run(new SetClassesCommand(this.store, r.contour, r.segment, p));
      // The angle to an axis made intentional (the segment joins that axis' parallel set)
      // or incidental (angled) with one click: the same command as the class selector.
      const angleToggle = (axis: 1 | 2, intentional: boolean) => {
        const b = el("button", {
          class: `ic toggle ${intentional ? "intentional" : "incidental"}`,
          "data-axis": axis,
          "aria-label": `${label}: angle to axis ${axis} ${intentional ? "intentional" : "incidental"}`,
          title: intentional
            ? `intentional: click to make it incidental (class <)`
            : `incidental: click to make it intentional (class ${axis === 1 ? "=" : "|"}, parallel set ${axis})`,
          text: intentional ? "I" : "i",
        });
        b.addEventListener("click", () => patch({ orientation: intentional ? "<" : axis === 1 ? "=" : "|" }));
        return b;
      };
      const orient = el(
        "select",
        { class: "orientation", "aria-label": `${label} class` },
        ...(["=", "|", "<"] as const).map((o) => el("option", { value: o, text: o, selected: s.orientation === o })),
      );
      orient.addEventListener("change", () => patch({ orientation: orient.value as SegmentDescriptor["orientation"] }));
      const idInput = (key: "fixed_shape" | "parent" | "child") => {
        const input = el("input", {
          type: "number",
          min: "0",
          step: "1",
          class: key.replace("_", "-"),
          "aria-label": `${label} ${key.replace("_", " ")}`,
          value: s[key] !== undefined ? String(s[key]) : "",
        });
        input.addEventListener("change", () => {
          const v = input.value.trim();
          if (v === "") return patch({ [key]: undefined });
          const n = Number(v);
          if (!Number.isInteger(n) || n < 0) {
            input.setCustomValidity("a non-negative whole number");
            input.reportValidity();
            return;
          }
          input.setCustomValidity("");
          patch({ [key]: n });
        });
        return input;
      };
      const axis = el(
        "select",
        { class: "fixed-axis", "aria-label": `${label} fixed to axis`, disabled: s.fixed_shape === undefined },
        el("option", { value: "1", text: "axis 1", selected: (s.fixed_axis ?? 1) === 1 }),
        el("option", { value: "2", text: "axis 2", selected: s.fixed_axis === 2 }),
      );
      axis.addEventListener("change", () => patch({ fixed_axis: Number(axis.value) }));
      const sig = el("input", {
        type: "checkbox",
        class: "significant",
        "aria-label": `${label} significant`,
        checked: s.significant,
      });
      sig.addEventListener("change", () => patch({ significant: sig.checked }));
      const d = r.regular_distance;
      body.append(
        el(
          "tr",
          {
            "data-label": label,
            "data-contour": r.contour,
            "data-segment": r.segment,
            class: failing.has(`${r.contour}:${r.segment}`) ? "failing" : "",
          },
          el("th", { text: label, scope: "row" }),
          el("td", { text: doc.contours[r.contour]?.name ?? String(r.contour) }),
          num(r.drawn.length, "", ic.length, "length"),
          num(r.drawn.angle_axis1_deg, "°", ic.angleAxis1, "a1", angleToggle(1, ic.angleAxis1)),
          num(r.drawn.projected_axis1, "", null, "l1"),
          num(r.drawn.angle_axis2_deg, "°", ic.angleAxis2, "a2", angleToggle(2, ic.angleAxis2)),
          num(r.drawn.projected_axis2, "", null, "l2"),
          el("td", {}, orient),
          el(
            "td",
            { class: "num dist", text: d !== undefined ? (Math.abs(d) < 5e-4 ? "0.000" : d.toFixed(3)) : "—" },
            d !== undefined ? tag(ic.distance) : null,
          ),
          el("td", {}, idInput("fixed_shape")),
          el("td", {}, axis),
          el("td", {}, idInput("parent")),
          el("td", {}, idInput("child")),
          el("td", {}, sig),
        ),
      );
    }
    this.table.append(body);
    if (rows.length === 0) this.table.append(el("caption", { text: "No segment yet." }));
  }
}

/** Saved details of this browser as library entries (read by the core for thumbnails). */
export async function loadSavedIntoLibrary(corner: CornerStore, api: EditorApi): Promise<void> {
  let saved;
  try {
    saved = await listSaved();
  } catch (e) {
    corner.report({ level: "warning", source: "my details", text: `not available: ${messageOf(e)}` });
    return;
  }
  for (const s of saved) {
    let detail: Detail | null = null;
    try {
      detail = await api.parseDetail(s.text, `${s.name}.detail.json`);
    } catch (e) {
      corner.report({ level: "warning", source: "my details", text: `"${s.name}": ${messageOf(e)}` });
      continue;
    }
    corner.addLibraryEntry({ source: docOfText(s.text), name: s.name, detail, origin: "mine" });
  }
}
