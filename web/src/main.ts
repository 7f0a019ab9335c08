// cornerfold's page: one store, the core in a worker, the 3d and 2d views, the panels.
// Opens on the configuration in the URL hash (a shared link, or the one kept as the user
// edited), else on the embedded default; solves it in the worker and shows both views.
//
// The browser tests (tests/e2e) rely on: canvas#view3d (WebGL), canvas#view2d (2d),
// #core-version (data-state "ready" | "error"), #solve-status (data-state "solving" |
// "solved" | "composed" | "error"), #mesh-info (data-triangles, data-hash), #step-caption,
// the step buttons, and `window.cornerfold` (read-only probes).

import "./styles.css";
import { CoreClient } from "./worker/client.js";
import { History, LoadConfigCommand } from "./state/commands";
import { canonicalJson } from "./state/config";
import { EMBEDDED_DEFAULT, LIBRARY_NAMES } from "./state/defaultConfig";
import { errorOf, SolveScheduler, type CoreApi, type SolvedCorner } from "./state/solver";
import { Store } from "./state/store";
import type { BuildingSkeleton, CornerConfig } from "./state/types";
import { View2d } from "./views/view2d";
import { View3d } from "./views/view3d";
import { meshHash } from "./views/meshLayers";
import { configForCorner } from "./io/corner";
import { installDrop, filePicker } from "./io/drop";
import { canvasPng, download, downloadJson } from "./io/export";
import { HashSync } from "./io/hash";
import { importFiles } from "./io/importer";
import { el } from "./ui/dom";
import { faceTabs } from "./ui/faceTabs";
import { messageArea } from "./ui/messages";
import { cornersPanel, edgesPanel, layersPanel, libraryPanel, paramsPanel } from "./ui/panels";
import { stepControls } from "./ui/steps";
import { BuildingMode } from "./buildingMode";
import { DetailEditor, isEditorHash, loadSavedIntoLibrary } from "./editor/editor";
import type { EditorApi } from "./editor/store";
import { classify, readText } from "./io/files";

const client = new CoreClient();
/** Core requests in flight (a probe: tests show the page answers while the worker works). */
let inFlight = 0;
const counted = <T>(p: Promise<T>): Promise<T> => {
  inFlight++;
  return p.finally(() => inFlight--);
};
const rawApi: CoreApi = {
  solve: (config, file) => client.solve(config, file) as Promise<SolvedCorner>,
  compose: (config, file) => client.compose(config, file),
  parseConfig: (text, file) => client.request("parseConfig", { config: text, file }) as Promise<CornerConfig>,
  libraryNames: () => client.request("libraryNames", {}),
  library: (name) => client.request("library", { name }),
  parseDetail: (text, file) => client.request("parseDetail", { text, file }),
  extract: async (text, file) => {
    const bytes = new TextEncoder().encode(text);
    const m = await client.request("extract", { bytes, file }, [bytes.buffer]);
    return m as unknown as { skeleton: BuildingSkeleton; warnings?: { line: number; message: string }[] };
  },
  exportMesh: async (config, file, format) =>
    format === "glb"
      ? client.request("exportGlb", { config, file })
      : new TextEncoder().encode(await client.request(format === "obj" ? "exportObj" : "exportIfc", { config, file })),
  writeDetail: (detail) => client.request("writeDetail", { detail: detail as never }),
};
const editorApi: EditorApi = {
  readDetailDrawing: (text, file) => client.request("readDetailDrawing", { text, file }),
  parseDetail: (text, file) => client.request("parseDetail", { text, file }),
  writeDetail: (detail) => client.request("writeDetail", { detail }),
  detailAttributes: (detail) => client.request("detailAttributes", { detail }),
  checkDetail: (detail) => client.request("checkDetail", { detail }),
  detailInstance: (detail, theta, T, alpha) => client.request("detailInstance", { detail, theta, T, alpha }),
};
const api = Object.fromEntries(
  Object.entries(rawApi).map(([k, f]) => [
    k,
    (...args: unknown[]) => counted((f as (...a: unknown[]) => Promise<unknown>)(...args)),
  ]),
) as unknown as CoreApi;

const store = new Store(EMBEDDED_DEFAULT);
const history = new History();
const deps = { store, history, api };

// ---- layout -------------------------------------------------------------------------
const app = document.querySelector<HTMLDivElement>("#app");
if (!app) throw new Error("index.html has no #app");

const versionLabel = el("span", { id: "core-version", "data-state": "loading", text: "core: loading…" });
const status = el("span", { id: "solve-status", "data-state": "idle", text: "" });
const meshInfo = el("span", { id: "mesh-info", "data-triangles": "", "data-hash": "" });
const picker = filePicker((files) => void importFiles(files, importDeps));
const undoButton = el("button", { id: "undo", text: "Undo", title: "undo (Ctrl+Z)", onclick: () => history.undo() });
const redoButton = el("button", {
  id: "redo",
  text: "Redo",
  title: "redo (Ctrl+Shift+Z)",
  onclick: () => history.redo(),
});
const shareButton = el("button", { id: "share", class: "primary", text: "Share link", onclick: () => void share() });
const exportMenu = el(
  "div",
  { class: "export", role: "group", "aria-label": "export" },
  el("span", { text: "Export:" }),
  el("button", { id: "export-obj", text: "OBJ", onclick: () => void exportMesh("obj") }),
  el("button", { id: "export-glb", text: "GLB", onclick: () => void exportMesh("glb") }),
  el("button", {
    id: "export-ifc",
    text: "IFC",
    title: "IFC4: one element per detail",
    onclick: () => void exportMesh("ifc"),
  }),
  el("button", {
    id: "export-config",
    text: "config",
    onclick: () => downloadJson(exportName("corner.json"), { ...store.config, step: store.step }),
  }),
  el("button", { id: "export-png-3d", text: "PNG 3d", onclick: () => void exportPng("3d") }),
  el("button", { id: "export-png-2d", text: "PNG 2d", onclick: () => void exportPng("2d") }),
);

const modeCorner = el("button", {
  id: "mode-corner",
  class: "mode",
  "aria-pressed": "true",
  text: "Corner",
  title: "one corner: its 2d/3d contraction view",
  onclick: () => setMode("corner"),
});
const modeBuilding = el("button", {
  id: "mode-building",
  class: "mode",
  "aria-pressed": "false",
  text: "Building",
  title: "the whole building: every corner, edge sweep and face",
  onclick: () => setMode("building"),
});
const cornerTools = el("span", { class: "corner-tools" }, undoButton, redoButton, shareButton, exportMenu);
const header = el(
  "header",
  {},
  el("h1", { text: "cornerfold" }),
  el("span", { class: "modes", role: "group", "aria-label": "view" }, modeCorner, modeBuilding),
  el("label", {
    class: "button",
    for: "file-input",
    tabindex: 0,
    text: "Open files…",
    title:
      "OBJ model (opens the building view), detail (.detail.json, OBJ polylines, DXF) or configuration JSON (corner or building); or drop them on the page",
  }),
  picker,
  cornerTools,
  el("span", { class: "spacer" }),
  status,
  meshInfo,
  versionLabel,
);

const canvas3d = el("canvas", { id: "view3d", "aria-label": "3d view of the corner" });
const canvas2d = el("canvas", { id: "view2d", "aria-label": "2d view of a face's feature collection" });
const fitButton = el("button", { class: "overlay-button", id: "fit-3d", text: "Fit", title: "fit to view" });
const fit2dButton = el("button", {
  class: "overlay-button",
  id: "fit-2d",
  text: "Fit",
  title: "fit (or double-click)",
});

const sidebar = el(
  "aside",
  { class: "sidebar" },
  edgesPanel(store, history),
  libraryPanel(store, history, (entry) => {
    setMode("editor");
    void editor.openFile(`${entry.name}.detail.json`, JSON.stringify(entry.source));
  }),
  paramsPanel(store, history),
  layersPanel(store),
  cornersPanel(store, (i) => chooseCorner(i)),
);
const main = el(
  "main",
  {},
  sidebar,
  el("section", { class: "view view3d" }, canvas3d, fitButton),
  el("section", { class: "view view2d" }, faceTabs(store), el("div", { class: "canvas-wrap" }, canvas2d, fit2dButton)),
);
const steps = stepControls(store);
const building = new BuildingMode({
  client,
  cornerStore: store,
  openCornerView: (config, name) => {
    history.execute(new LoadConfigCommand(store, config, name));
    setMode("corner");
  },
  setMode: (mode) => setMode(mode),
});
let libraryNames: string[] = [...LIBRARY_NAMES];
const editor = new DetailEditor({
  api: editorApi,
  corner: store,
  libraryNames: () => libraryNames,
  onClose: () => void closeEditor(),
});
app.append(header, messageArea(store), main, building.element, editor.element, steps);
const importDeps = {
  ...deps,
  onModel: (file: string, text: string) => void building.openModel(file, text, null, "when planned"),
  onCityModel: (file: string, text: string) => void building.openCity(file, text),
  onBuildingConfig: (file: string, text: string) => void building.openConfig(file, text),
};
installDrop(document.body, (files) => void dropped(files));

/** While the editor is open, a dropped detail file opens in it; anything else as usual. */
async function dropped(files: Iterable<File>): Promise<void> {
  if (!editor.isOpen) return importFiles(files, importDeps);
  for (const f of files) {
    const text = await readText(f).catch(() => null);
    if (text !== null && classify(f.name, text).kind === "detail") await editor.openFile(f.name, text);
    else await importFiles([f], importDeps);
  }
}

/** The corner view, the building view, or the detail editor. */
function setMode(mode: "corner" | "building" | "editor"): void {
  const b = mode === "building";
  const e = mode === "editor";
  main.hidden = b || e;
  steps.hidden = b || e;
  cornerTools.hidden = b || e;
  status.hidden = b || e;
  meshInfo.hidden = b || e;
  building.element.hidden = !b;
  editor.show(e);
  document.body.dataset["mode"] = mode;
  modeCorner.setAttribute("aria-pressed", String(mode === "corner"));
  modeBuilding.setAttribute("aria-pressed", String(b));
  if (b) building.view.requestRender();
  else if (!e) view3d.requestRender();
}

/** `#editor…` in the URL: open the editor on what it names. */
async function openEditor(hash: string): Promise<void> {
  setMode("editor");
  await editor.openHash(hash, { T: store.config.params.T, alpha: store.config.params.alpha_deg });
}

async function closeEditor(): Promise<void> {
  setMode("corner");
  // Back to the corner's own link (Back returns to the editor).
  window.history.pushState(null, "", await hashSync.link());
}

window.addEventListener("hashchange", () => {
  if (isEditorHash(location.hash)) void openEditor(location.hash);
  else if (editor.isOpen) setMode("corner");
});

const view3d = new View3d(canvas3d, store, {
  onEdgeClick: (edge) => store.selectEdge(store.selectedEdge === edge ? null : edge),
  onCornerClick: (corner) => chooseCorner(corner),
});
const view2d = new View2d(canvas2d, store);
fitButton.addEventListener("click", () => view3d.fit());
fit2dButton.addEventListener("click", () => view2d.fit());

// ---- solving, status ----------------------------------------------------------------
const scheduler = new SolveScheduler(store, api);

store.signals.solveStarted.add(() => setStatus("solving", "solving…"));
store.signals.solved.add((s) => {
  const triangles = s.mesh.triangles.length / 3;
  setStatus("solved", `solved: ${s.log.steps.length} steps`);
  meshInfo.textContent = `${triangles} triangles · ${s.mesh.positions.length / 3} vertices`;
  meshInfo.dataset["triangles"] = String(triangles);
  meshInfo.dataset["hash"] = meshHash(s.mesh);
  store.clearMessages("solve");
});
store.signals.solveFailed.add((e) => {
  const composed = store.solved === null && store.composition !== null && store.solvedKey === store.answeredKey;
  setStatus(composed ? "composed" : "error", composed ? "composed only" : "not solved");
  if (!store.solved) {
    meshInfo.textContent = "";
    meshInfo.dataset["triangles"] = "";
    meshInfo.dataset["hash"] = "";
  }
  store.clearMessages("solve");
  const stale = store.solved && !store.solvedIsCurrent() ? " — the view still shows the last corner that solved" : "";
  store.report({
    level: e.kind === "not_implemented" ? "warning" : "error",
    source: "solve",
    text: `${e.kind.replace("_", " ")}: ${e.message}${stale}`,
  });
});

function setStatus(state: string, text: string): void {
  status.dataset["state"] = state;
  status.textContent = text;
}

client.ready().then(
  (v) => {
    versionLabel.dataset["state"] = "ready";
    versionLabel.textContent = `core ${v}`;
  },
  (e: unknown) => {
    versionLabel.dataset["state"] = "error";
    versionLabel.textContent = `core failed: ${errorOf(e).message}`;
  },
);
client.onCrash((e) =>
  store.report({
    level: "error",
    source: "core",
    text: `${e.message} — the core was restarted; the last corner stays on screen`,
  }),
);

// ---- the URL hash, share links --------------------------------------------------------
const hashSync = new HashSync(store, {
  onBadLink: (e, initial) =>
    store.report({
      level: "error",
      source: "link",
      text: `${e.message}. ${initial ? "Showing the default corner instead." : "The current corner is kept."}`,
    }),
  onLinkConfig: (config) => store.setConfig(config, "history", "shared link"),
  defaultConfig: EMBEDDED_DEFAULT,
  paused: () => editor.isOpen,
});

async function share(): Promise<void> {
  const link = await hashSync.link();
  try {
    await navigator.clipboard.writeText(link);
    store.report({ level: "info", source: "share", text: "link copied: it opens this corner at this step" });
  } catch {
    store.report({ level: "info", source: "share", text: "copy this link (the clipboard was not available): " + link });
  }
  shareButton.dataset["link"] = link;
}

// ---- library ------------------------------------------------------------------------
async function loadLibrary(): Promise<void> {
  let names = LIBRARY_NAMES;
  try {
    names = await api.libraryNames();
    libraryNames = [...names];
  } catch {
    // The core's list is not bound yet: use the names the SPEC promises.
  }
  const missing: string[] = [];
  for (const name of names) {
    let detail = null;
    try {
      detail = await api.library(name);
    } catch {
      missing.push(name);
    }
    store.addLibraryEntry({ source: `library:${name}`, name, detail, origin: "library" });
  }
  if (missing.length)
    store.report({
      level: "warning",
      source: "library",
      text: `the core could not read ${missing.length} built-in detail(s) (${missing.join(", ")}); they show no thumbnail`,
    });
  // "My details" after the built-in ones.
  await loadSavedIntoLibrary(store, editorApi);
}

// ---- model corners ------------------------------------------------------------------
function chooseCorner(i: number): void {
  const m = store.model;
  const corner = m?.skeleton?.corners[i];
  if (!m || !corner) return;
  history.execute(new LoadConfigCommand(store, configForCorner(corner, store.config.params), `${m.file} corner ${i}`));
}

// ---- exports ------------------------------------------------------------------------
function exportName(ext: string): string {
  return `cornerfold-${store.configName.replace(/\.[^.]*$/, "").replace(/[^A-Za-z0-9_-]+/g, "-")}.${ext}`;
}

async function exportMesh(format: "obj" | "glb" | "ifc"): Promise<void> {
  // Written by the core's exporters (a group per owner edge) in the worker.
  try {
    const bytes = await api.exportMesh(JSON.stringify(store.config), store.configName, format);
    const type = { obj: "text/plain", glb: "model/gltf-binary", ifc: "application/x-step" }[format];
    download(exportName(format), new Blob([bytes as BlobPart], { type }));
  } catch (e) {
    const err = errorOf(e);
    store.report({
      level: "error",
      source: "export",
      text: `${format.toUpperCase()}: ${err.kind.replace("_", " ")}: ${err.message}`,
    });
  }
}

async function exportPng(which: "3d" | "2d"): Promise<void> {
  if (which === "3d") view3d.render();
  else view2d.render();
  download(exportName(`${which}.png`), await canvasPng(which === "3d" ? canvas3d : canvas2d));
}

window.addEventListener("keydown", (e) => {
  if (!(e.ctrlKey || e.metaKey) || e.key.toLowerCase() !== "z") return;
  if (e.target instanceof HTMLInputElement && e.target.type !== "checkbox" && e.target.type !== "range") return;
  e.preventDefault();
  // each view has its own history: the building's edits are not the corner's
  const h = document.body.dataset["mode"] === "building" ? building.history : history;
  if (e.shiftKey) h.redo();
  else h.undo();
});

// ---- probes for tests and power users (read-only) -------------------------------------
declare global {
  interface Window {
    cornerfold: {
      config(): string;
      step(): number;
      /** True once the current configuration's solve has answered and nothing is pending. */
      idle(): boolean;
      /** Core requests in flight in the worker. */
      workerBusy(): number;
      triangleCount(): number | null;
      meshHash(): string | null;
      screenPointOfEdge(i: number): [number, number] | null;
      screenPointOfCorner(i: number): [number, number] | null;
      /** The 2d view's feature labels as last drawn (Fig. 9.25). */
      labels2d(): string[];
      /** Make the core panic inside the worker (browser tests of crash recovery). */
      crashCoreForTest(message: string): Promise<void>;
      /** The detail editor. */
      editor: {
        open(): boolean;
        /** True once the core has answered for the current drawing and view. */
        idle(): boolean;
        doc(): string;
        source(): unknown;
        rows(): {
          label: string;
          classes: unknown;
          length: number;
          a1: number;
          l1: number;
          a2: number;
          l2: number;
          distance: number | null;
        }[];
        failures(): unknown[];
        instance(): unknown;
        instanceError(): string | null;
        /** Page coordinates of a point of the drawing (metres). */
        screenPoint(x: number, y: number): [number, number];
        hash(): Promise<string>;
      };
      /** The building view. */
      building: {
        mode(): string;
        state(): string;
        idle(): boolean;
        progress(): { done: number; total: number };
        triangles(): number | null;
        hash(): string | null;
        /** Corner outcomes: solved flags and messages. */
        corners(): { corner: number; solved: boolean; message?: string }[];
        messages(): string[];
        verdict(): unknown;
        config(): string | null;
        /** Worker and page milliseconds of the last solve. */
        times(): unknown;
        framesRendered(): number;
        longestRenderMs(): number;
        screenPointOfCorner(i: number): [number, number] | null;
        screenPointOfEdge(i: number): [number, number] | null;
        link(): Promise<string>;
        /** The listed CityJSON model: its objects, the one in the view, each outcome. */
        city(): {
          file: string;
          current: string | null;
          objects: { id: string; corners: number | null; lod: string | null }[];
          outcomes: Record<string, unknown>;
        } | null;
      };
    };
  }
}
window.cornerfold = {
  config: () => canonicalJson({ ...store.config, step: store.step }),
  step: () => store.step,
  idle: () => store.idle() && !scheduler.pending(),
  workerBusy: () => inFlight,
  triangleCount: () => (store.solved ? store.solved.mesh.triangles.length / 3 : null),
  meshHash: () => (store.solved ? meshHash(store.solved.mesh) : null),
  screenPointOfEdge: (i) => view3d.edgeScreenPoint(i),
  screenPointOfCorner: (i) => view3d.markerScreenPoint(i),
  editor: {
    open: () => editor.isOpen,
    idle: () => editor.store.idle() && !editor.opening,
    doc: () => JSON.stringify(editor.store.doc),
    source: () => ({ ...editor.store.source, dirty: editor.store.dirty }),
    rows: () =>
      editor.store.analysis.rows.map((r) => ({
        label: editor.labelOf(r.contour, r.segment),
        classes: r.classes,
        length: r.drawn.length,
        a1: r.drawn.angle_axis1_deg,
        l1: r.drawn.projected_axis1,
        a2: r.drawn.angle_axis2_deg,
        l2: r.drawn.projected_axis2,
        distance: r.regular_distance ?? null,
      })),
    failures: () => editor.store.analysis.failures,
    instance: () => editor.store.analysis.instance,
    instanceError: () => editor.store.analysis.instanceError,
    screenPoint: (x, y) => editor.screenPoint([x, y]),
    hash: () => editor.currentHash(),
  },
  labels2d: () => view2d.labels.slice(),
  crashCoreForTest: (message) =>
    client.request("panicForTest", { message }).then(
      () => undefined,
      () => undefined,
    ),
  building: {
    mode: () => document.body.dataset["mode"] ?? "corner",
    city: () =>
      building.city && {
        file: building.city.file,
        current: building.currentObject(),
        objects: building.city.info.objects.map((o) => ({ id: o.id, corners: o.corners, lod: o.lod })),
        outcomes: Object.fromEntries(building.city.outcomes),
      },
    state: () => building.store.state,
    idle: () => building.idle(),
    progress: () => ({ ...building.store.progress }),
    triangles: () => (building.store.solved ? building.store.solved.triangles.length / 3 : null),
    hash: () => building.store.solved?.hash ?? null,
    corners: () =>
      building.store.outcomes
        .filter(Boolean)
        .map((o) => ({ corner: o.corner, solved: o.solved, ...(o.message ? { message: o.message } : {}) })),
    messages: () => [...(building.store.solved?.summary.messages ?? [])],
    verdict: () => building.store.solved?.summary.verdict ?? null,
    config: () => (building.store.config ? JSON.stringify(building.store.config) : null),
    times: () => building.lastTimes,
    framesRendered: () => building.viewIfMade()?.frames ?? 0,
    longestRenderMs: () => building.viewIfMade()?.longestRenderMs ?? 0,
    screenPointOfCorner: (i) => building.view.markerScreenPoint(i),
    screenPointOfEdge: (i) => building.view.edgeScreenPoint(i),
    link: () => building.link(),
  },
};

// ---- start --------------------------------------------------------------------------
void (async () => {
  void loadLibrary();
  if (isEditorHash(location.hash)) {
    // The editor on top; the default corner behind it for when the designer goes back.
    void scheduler.run();
    await openEditor(location.hash);
    return;
  }
  if (await building.openLink(location.hash)) {
    void scheduler.run();
    return;
  }
  const linked = await hashSync.readInitial();
  if (linked) store.setConfig(linked, "link", "shared link");
  else void scheduler.run();
})();
