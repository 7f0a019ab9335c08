// The building view of the page: its layout, solving the building in the
// worker corner by corner (a progress notice per corner; a newer solve cancels an older
// one), edge assignment as overrides in the building configuration, exports, the share
// link, and opening a corner's own contraction view. main.ts switches between the corner
// view and this one.

import type { EdgeAssign } from "./core/core.js";
import type { BuildingConfigInput } from "./state/types";
import { History, OverrideEdgeCommand } from "./state/commands";
import { normaliseConfig } from "./state/config";
import type { CornerConfig } from "./state/types";
import { BUILDING_FORMAT, BuildingStore, type BuildingModel } from "./state/building";
import type { Store } from "./state/store";
import { errorOf } from "./state/solver";
import type { CoreClient } from "./worker/client.js";
import type { SolvedBuilding } from "./worker/protocol.js";
import { BuildingView } from "./views/buildingView";
import { buildingCornersPanel, buildingEdgesPanel, problemsPanel, statusPanel } from "./ui/buildingPanels";
import { el } from "./ui/dom";
import { download, downloadJson, canvasPng } from "./io/export";
import { decodeBuildingHash, encodeBuildingHash, isBuildingHash } from "./io/buildingShare";
import { objPreview } from "./io/objPreview";
import type { CityModelInfo } from "./core/core.js";
import { CityPanel, type CityOutcome } from "./ui/cityPanel";

/** A model name naming object ID of a CityJSON file: `FILE#ID` (as the core reads it). */
export function cityRef(model: string): { file: string; id: string } | null {
  const k = model.indexOf("#");
  if (k < 0) return null;
  const file = model.slice(0, k);
  return /\.jsonl?$/i.test(file) ? { file, id: model.slice(k + 1) } : null;
}

/** Where the messages of a solve go: one source per OBJ model, and one per CityJSON file
 *  for all its objects (each build replaces the last one's message, the list keeps every
 *  outcome), the object named first. */
function messageSource(model: string): { source: string; prefix: string } {
  const ref = cityRef(model);
  return ref ? { source: `${ref.file}, object`, prefix: `"${ref.id}": ` } : { source: model, prefix: "" };
}

/** The CityJSON model listed in the view: its text, its objects, what building each gave. */
interface CityState {
  file: string;
  text: string;
  info: CityModelInfo;
  outcomes: Map<string, CityOutcome>;
}

export const SAMPLE_MODELS = ["box", "l-shape", "pentagon", "hipped", "hall"];

export interface BuildingModeDeps {
  client: CoreClient;
  /** The corner view's store: its library (details to assign) and its message area. */
  cornerStore: Store;
  /** Open a corner configuration in the corner view. */
  openCornerView(config: CornerConfig, name: string): void;
  setMode(mode: "corner" | "building"): void;
}

export class BuildingMode {
  readonly store = new BuildingStore();
  readonly element: HTMLElement;
  private canvas: HTMLCanvasElement;
  private lazyView: BuildingView | null = null;
  private seq = 0;
  private timer: ReturnType<typeof setTimeout> | null = null;
  /** Every edit of the building as a command (state/commands.ts): undo and redo. */
  readonly history = new History();
  /** Milliseconds of the last solve in the worker, and from request to answer in the page. */
  lastTimes: { worker: SolvedBuilding["ms"]; page: number } | null = null;
  /** The CityJSON model whose buildings are listed (null for an OBJ model). */
  city: CityState | null = null;
  private cityPanel: CityPanel;
  /** "Build all" in progress: a newer build of one object stops it. */
  private buildAllRun = 0;

  constructor(private deps: BuildingModeDeps) {
    const canvas = el("canvas", { id: "building3d", "aria-label": "3d view of the building" });
    const fit = el("button", { class: "overlay-button", id: "fit-building", text: "Fit", title: "fit to view" });
    const panelDeps = {
      store: this.store,
      library: () => deps.cornerStore.library,
      assign: (_edge: number, entry: EdgeAssign) => this.assign(entry),
      openCorner: (i: number) => void this.openCorner(i),
      loadSample: (name: string) => void this.loadSample(name),
      samples: SAMPLE_MODELS,
    };
    const toolbar = el(
      "div",
      { class: "building-toolbar", role: "group", "aria-label": "building exports" },
      el("button", { id: "building-undo", text: "Undo", title: "undo (Ctrl+Z)", onclick: () => this.undoLast() }),
      el("button", { id: "building-redo", text: "Redo", title: "redo (Ctrl+Shift+Z)", onclick: () => this.redoLast() }),
      el("button", { id: "building-share", class: "primary", text: "Share link", onclick: () => void this.share() }),
      el("span", { text: "Export:" }),
      el("button", { id: "building-export-obj", text: "OBJ", onclick: () => void this.exportMesh("obj") }),
      el("button", { id: "building-export-glb", text: "GLB", onclick: () => void this.exportMesh("glb") }),
      el("button", {
        id: "building-export-ifc",
        text: "IFC",
        title: "IFC4: one element per detail",
        onclick: () => void this.exportMesh("ifc"),
      }),
      el("button", { id: "building-export-config", text: "config", onclick: () => this.exportConfig() }),
      el("button", { id: "building-export-png", text: "PNG", onclick: () => void this.exportPng(canvas) }),
    );
    this.cityPanel = new CityPanel({
      build: (id) => void this.buildObject(id),
      buildAll: () => void this.buildAll(),
    });
    const sidebar = el(
      "aside",
      { class: "sidebar" },
      statusPanel(panelDeps),
      this.cityPanel.element,
      problemsPanel(this.store),
      buildingEdgesPanel(panelDeps),
      buildingCornersPanel(panelDeps),
    );
    this.element = el(
      "main",
      { id: "building-main", class: "building-main", hidden: true },
      sidebar,
      el("section", { class: "view building-view" }, toolbar, el("div", { class: "canvas-wrap" }, canvas, fit)),
    );
    this.canvas = canvas;
    fit.addEventListener("click", () => this.view.fit());
    this.store.signals.configChanged.add(() => this.schedule());
    this.store.signals.planned.add(() => void this.planned());
  }

  /** A dropped CityJSON file or CityJSONSeq: its buildings listed, `object` (or the first
   *  with corners) built. A reader error is shown with its file, object and place, and
   *  the page stays where it was. */
  async openCity(
    file: string,
    text: string,
    object: string | null = null,
    config: BuildingConfigInput | null = null,
  ): Promise<void> {
    let info: CityModelInfo;
    try {
      info = await this.deps.client.request("cityModel", { bytes: new TextEncoder().encode(text), file });
    } catch (e) {
      const err = errorOf(e);
      // the core's message starts with the file name: the source says it already
      const text = err.message.startsWith(`${file}: `) ? err.message.slice(file.length + 2) : err.message;
      this.report("error", file, `${err.kind.replace(/_/g, " ")}: ${text}`);
      return;
    }
    this.city = { file, text, info, outcomes: new Map() };
    const problems = info.objects.filter((o) => o.problem).length;
    this.report(
      info.objects.length ? "info" : "warning",
      file,
      info.objects.length
        ? `${info.objects.length} buildings read (CityJSON ${info.version})${problems ? `, ${problems} with nothing to build (see the list)` : ""}`
        : `no Building or BuildingPart in the file${info.notes.length ? ": " + info.notes.join("; ") : ""}`,
    );
    this.renderCity();
    const first = info.objects.find((o) => o.id === object) ?? info.objects.find((o) => o.corners) ?? info.objects[0];
    if (!first) return this.deps.setMode("building");
    await this.buildObject(first.id, object === first.id ? config : null);
  }

  private renderCity(note = ""): void {
    const c = this.city;
    this.cityPanel.render(c?.info ?? null, c?.outcomes ?? new Map(), this.currentObject(), note);
  }

  /** The id of the city object in the view. */
  currentObject(): string | null {
    const m = this.store.model;
    const ref = m ? cityRef(m.file) : null;
    return ref && this.city && ref.file === this.city.file ? ref.id : null;
  }

  /** Build object `id` of the listed CityJSON model (a click in the list). */
  async buildObject(id: string, config: BuildingConfigInput | null = null, fromAll = false): Promise<void> {
    const c = this.city;
    if (!c) return;
    if (!fromAll) this.buildAllRun++;
    await this.openModel(`${c.file}#${id}`, c.text, config);
    // solve now rather than on the timer, so "Build all" can wait for each object
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    this.renderCity();
    await this.solve();
    this.renderCity();
  }

  /** Build every object of the listed CityJSON model in turn, each with the progress bar. */
  async buildAll(): Promise<void> {
    const c = this.city;
    if (!c) return;
    const run = ++this.buildAllRun;
    c.outcomes.clear();
    for (const o of c.info.objects) {
      if (run !== this.buildAllRun || this.city !== c) return;
      await this.buildObject(o.id, null, true);
    }
    if (run === this.buildAllRun) {
      this.renderCity("Build all finished:");
      const all = [...c.outcomes.values()];
      const built = all.filter((o) => o.built).length;
      const solved = all.reduce((s, o) => s + o.cornersSolved, 0);
      const corners = all.reduce((s, o) => s + o.corners, 0);
      this.deps.cornerStore.clearMessages(`building: ${c.file}, object`);
      this.deps.cornerStore.clearMessages(`building: ${c.file}`);
      this.report(
        built === all.length ? "info" : "warning",
        c.file,
        `built all: ${built} of ${all.length} objects built (${all.filter((o) => o.closed).length} closed), ${solved} of ${corners} corners solved; the list says what each gave and why an object was not built`,
      );
      this.element.dataset["buildAll"] = "done";
    }
  }

  /** What the solve of a city object gave, for its row of the list. */
  private cityOutcome(file: string, outcome: CityOutcome): void {
    const ref = cityRef(file);
    if (this.city && ref && ref.file === this.city.file) this.city.outcomes.set(ref.id, outcome);
  }

  /** The 3d view, made when first needed: a second WebGL context at load would slow the
   *  first paint of the corner view. */
  get view(): BuildingView {
    this.lazyView ??= new BuildingView(this.canvas, this.store, {
      onEdgeClick: (edge) => this.store.selectEdge(this.store.selectedEdge === edge ? null : edge),
      onCornerClick: (corner) => void this.openCorner(corner),
    });
    return this.lazyView;
  }

  /** The view if it was made (probes that must not make it). */
  viewIfMade(): BuildingView | null {
    return this.lazyView;
  }

  /** Messages of the building view name their source "building: FILE" (the importer
   *  clears the file's own messages when its extraction answers). */
  private report(level: "error" | "warning" | "info", source: string, text: string): void {
    this.deps.cornerStore.report({ level, source: `building: ${source}`, text });
  }

  /** Solve a model in the building view (`config`: from a link or a file). `show`:
   *  switch to the building view now, or once the core has found the model's corners (a
   *  dropped file: a broken one leaves the page where it was, with the message). The
   *  display-only preview of its triangles is read once the core has accepted the model. */
  async openModel(
    file: string,
    text: string,
    config: BuildingConfigInput | null = null,
    show: "now" | "when planned" = "now",
  ): Promise<void> {
    const model: BuildingModel = { file, text, positions: new Float32Array(0), triangles: new Uint32Array(0) };
    if (!cityRef(file) && this.city) {
      this.city = null;
      this.renderCity();
    }
    this.history.clear();
    this.showWhenPlanned = show === "when planned" ? model : null;
    if (show === "now") this.deps.setMode("building");
    this.store.setModel(model, config ? { ...config, skeleton: { ...config.skeleton, model: file } } : null);
    this.lazyView?.requestRender();
  }

  /** The model to show once its plan arrives (a dropped file). */
  private showWhenPlanned: BuildingModel | null = null;

  private async planned(): Promise<void> {
    const model = this.store.model;
    if (!model) return;
    if (this.showWhenPlanned === model) {
      this.showWhenPlanned = null;
      this.deps.setMode("building");
    }
    // a city object's input is not previewed (the view frames its built mesh instead)
    if (model.positions.length === 0 && !cityRef(model.file)) {
      const preview = await objPreview(model.text);
      if (this.store.model !== model) return;
      model.positions = preview.positions;
      model.triangles = preview.triangles;
      this.store.signals.previewChanged.dispatch();
    }
  }

  async loadSample(name: string): Promise<void> {
    const file = `${name}.obj`;
    try {
      const r = await fetch(new URL(`models/${file}`, document.baseURI));
      if (!r.ok) throw new Error(`HTTP ${r.status}`);
      await this.openModel(file, await r.text());
    } catch (e) {
      this.report("error", file, `the sample could not be loaded: ${e instanceof Error ? e.message : String(e)}`);
    }
  }

  /** A dropped `cornerfold-building/1` file: applied to the model in the view. */
  async openConfig(name: string, text: string): Promise<void> {
    const model = this.store.model;
    if (!model)
      return this.report(
        "error",
        name,
        "a building configuration needs its model: drop the OBJ model first (or both together, the model first)",
      );
    try {
      const config = await this.deps.client.request("parseBuildingConfig", { config: text, file: name });
      this.history.clear();
      this.deps.setMode("building");
      this.store.setConfig({ ...config, skeleton: { ...config.skeleton, model: model.file } }, "load");
      this.report("info", name, `building configuration applied to ${model.file}`);
    } catch (e) {
      this.report("error", name, errorOf(e).message);
    }
  }

  /** Open the building a `#b=` link carries; false when the hash is not one. */
  async openLink(hash: string): Promise<boolean> {
    if (!isBuildingHash(hash)) return false;
    try {
      const link = await decodeBuildingHash(hash);
      // a city object's link carries its whole CityJSON file: its list comes back too
      const ref = cityRef(link.model.file);
      if (ref) await this.openCity(ref.file, link.model.obj, ref.id, link.config);
      else await this.openModel(link.model.file, link.model.obj, link.config);
    } catch (e) {
      this.report(
        "error",
        "link",
        `${e instanceof Error ? e.message : String(e)}. Showing the default corner instead.`,
      );
      return false;
    }
    return true;
  }

  private args(): { bytes: Uint8Array; file: string; config: string } | null {
    const m = this.store.model;
    const c = this.store.config;
    if (!m || !c) return null;
    return { bytes: new TextEncoder().encode(m.text), file: m.file, config: JSON.stringify(c) };
  }

  private schedule(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      void this.solve();
    }, 30);
  }

  /** Is nothing pending (no solve scheduled or in flight)? */
  idle(): boolean {
    return this.timer === null && this.store.state !== "solving";
  }

  async solve(): Promise<void> {
    const args = this.args();
    if (!args) return;
    const id = ++this.seq;
    const t0 = performance.now();
    this.store.startSolve();
    try {
      const solved = await this.deps.client.request("solveBuilding", args, [], (p) => {
        if (id !== this.seq) return;
        if (p.plan) this.store.setPlan(p.plan, p.total);
        if (p.outcome) this.store.addOutcome(p.outcome, p.done, p.total);
      });
      if (id !== this.seq) return;
      this.lastTimes = { worker: solved.ms, page: performance.now() - t0 };
      this.store.setSolved(solved);
      const { corners, messages, verdict } = solved.summary;
      const failed = corners.filter((c) => !c.solved).length;
      const built = solved.triangles.length > 0;
      this.cityOutcome(args.file, {
        built,
        closed: built && verdict.closed_manifold,
        cornersSolved: corners.length - failed,
        corners: corners.length,
      });
      const { source, prefix } = messageSource(args.file);
      this.deps.cornerStore.clearMessages(`building: ${source}`);
      this.report(
        verdict.ok ? "info" : "warning",
        source,
        prefix +
          (verdict.ok
            ? `building solved: ${corners.length} corners, one closed 2-manifold of ${verdict.triangles} triangles`
            : `${corners.length - failed} of ${corners.length} corners solved, ${messages.length} edges or faces not built; the rest of the building is shown (see "Not built")`),
      );
    } catch (e) {
      if (id !== this.seq) return;
      const err = errorOf(e);
      if (err.kind === "cancelled") return;
      this.cityOutcome(args.file, {
        built: false,
        closed: false,
        cornersSolved: 0,
        corners: this.store.plan?.skeleton.corners.length ?? 0,
        error: err.message,
      });
      this.store.setFailed(err);
      const { source, prefix } = messageSource(args.file);
      this.deps.cornerStore.clearMessages(`building: ${source}`);
      // a city object's message names its file and object: the source and prefix say them
      const ref = cityRef(args.file);
      const said = ref ? `${ref.file}: object "${ref.id}": ` : null;
      const text = said && err.message.startsWith(said) ? err.message.slice(said.length) : err.message;
      this.report("error", source, `${prefix}${err.kind.replace(/_/g, " ")}: ${text}`);
    }
  }

  assign(entry: EdgeAssign): void {
    if (!this.store.config) return;
    this.history.execute(new OverrideEdgeCommand(this.store, entry));
  }

  undoLast(): void {
    this.history.undo();
  }

  redoLast(): void {
    this.history.redo();
  }

  async openCorner(i: number): Promise<void> {
    const args = this.args();
    if (!args) return;
    const name = `${args.file} corner ${i}`;
    try {
      const config = await this.deps.client.request("buildingCornerConfig", { ...args, corner: i });
      this.deps.openCornerView(normaliseConfig(config), name);
    } catch (e) {
      this.report("error", name, `its contraction view cannot be opened: ${errorOf(e).message}`);
    }
  }

  async link(): Promise<string> {
    const m = this.store.model;
    const c = this.store.config;
    if (!m || !c) throw new Error("no building to share: open a model first");
    const hash = await encodeBuildingHash({
      config: { ...c, format: BUILDING_FORMAT },
      model: { file: m.file, obj: m.text },
    });
    return location.href.split("#")[0] + hash;
  }

  private async share(): Promise<void> {
    const button = this.element.querySelector<HTMLButtonElement>("#building-share");
    try {
      const link = await this.link();
      if (button) button.dataset["link"] = link;
      try {
        await navigator.clipboard.writeText(link);
        this.report("info", "share", "link copied: it opens this building with its edge assignments");
      } catch {
        this.report("info", "share", "copy this link (the clipboard was not available): " + link);
      }
    } catch (e) {
      this.report("error", "share", e instanceof Error ? e.message : String(e));
    }
  }

  private baseName(): string {
    return (this.store.model?.file ?? "building").replace(/\.[^.]*$/, "").replace(/[^A-Za-z0-9_-]+/g, "-");
  }

  private async exportMesh(format: "obj" | "glb" | "ifc"): Promise<void> {
    const args = this.args();
    if (!args) return this.report("info", "export", "open a model first");
    try {
      // Written by the core's exporters in the worker (the same building the view shows).
      const bytes =
        format === "glb"
          ? await this.deps.client.request("exportBuildingGlb", args)
          : new TextEncoder().encode(
              await this.deps.client.request(format === "obj" ? "exportBuildingObj" : "exportBuildingIfc", args),
            );
      const type = { obj: "text/plain", glb: "model/gltf-binary", ifc: "application/x-step" }[format];
      download(`cornerfold-${this.baseName()}-building.${format}`, new Blob([bytes as BlobPart], { type }));
    } catch (e) {
      const err = errorOf(e);
      this.report("error", "export", `${format.toUpperCase()}: ${err.kind.replace(/_/g, " ")}: ${err.message}`);
    }
  }

  private exportConfig(): void {
    const c = this.store.config;
    if (c) downloadJson(`cornerfold-${this.baseName()}.building.json`, c);
  }

  private async exportPng(canvas: HTMLCanvasElement): Promise<void> {
    this.view.render();
    download(`cornerfold-${this.baseName()}-building.png`, await canvasPng(canvas));
  }
}
