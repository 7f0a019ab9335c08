// Routing dropped or picked files: configurations are checked by the core before they
// replace the current corner; details join the library; an OBJ model is shown at once
// and its building skeleton extracted in the worker. Every failure becomes a message
// naming the file and the place, and the current corner stays.

import { LoadConfigCommand, type History } from "../state/commands";
import { normaliseConfig, shapeProblem } from "../state/config";
import { errorOf, type CoreApi } from "../state/solver";
import type { Store } from "../state/store";
import { DETAIL_FORMAT, type Detail, type DetailDoc } from "../state/types";
import { classify, jsonErrorPlace, readText } from "./files";
import { objPreview } from "./objPreview";

export interface ImportDeps {
  store: Store;
  history: History;
  api: CoreApi;
  /** An OBJ model was dropped: the building view opens on it. */
  onModel?(file: string, text: string): void;
  /** A CityJSON file or CityJSONSeq was dropped: the building view lists its buildings. */
  onCityModel?(file: string, text: string): void;
  /** A `cornerfold-building/1` configuration was dropped. */
  onBuildingConfig?(file: string, text: string): void;
}

/** A detail document to embed in a configuration, for details read from OBJ or DXF. */
export function detailDoc(d: Detail): DetailDoc {
  return { format: DETAIL_FORMAT, name: d.name, theta_deg: d.theta_deg, contours: d.contours };
}

function fail(store: Store, file: string, message: string): void {
  // The core's messages already start with the file name; do not say it twice.
  const text = message.startsWith(`${file}: `) ? message.slice(file.length + 2) : message;
  store.report({ level: "error", source: file, text });
}

export async function importFiles(files: Iterable<File>, deps: ImportDeps): Promise<void> {
  for (const f of files) await importFile(f, deps);
}

export async function importFile(file: File, deps: ImportDeps): Promise<void> {
  const { store } = deps;
  let text: string;
  try {
    text = await readText(file);
  } catch (e) {
    return fail(store, file.name, e instanceof Error ? e.message : String(e));
  }
  const kind = classify(file.name, text);
  store.clearMessages(file.name);
  switch (kind.kind) {
    case "config":
      return importConfig(file.name, text, deps);
    case "detail":
      return importDetail(file.name, text, deps);
    case "city":
      if (deps.onCityModel) return deps.onCityModel(file.name, text);
      return fail(store, file.name, "a CityJSON model opens in the building view");
    case "model":
      deps.onModel?.(file.name, text);
      return importModel(file.name, text, deps);
    default:
      return fail(store, file.name, `not a file cornerfold reads: ${kind.reason}`);
  }
}

async function importConfig(name: string, text: string, deps: ImportDeps): Promise<void> {
  const { store, history, api } = deps;
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    // The core's reader names the line and column (the browser's JSON.parse may not).
    const reason = await api.parseConfig(text, name).then(
      () => null,
      (c: unknown) => errorOf(c).message,
    );
    return fail(
      store,
      name,
      reason ?? `${jsonErrorPlace(text, e)}: not valid JSON (${e instanceof Error ? e.message : e})`,
    );
  }
  if (
    raw &&
    typeof raw === "object" &&
    String((raw as { format?: unknown }).format ?? "").startsWith("cornerfold-building/") &&
    deps.onBuildingConfig
  ) {
    return deps.onBuildingConfig(name, text);
  }
  const problem = shapeProblem(raw);
  if (problem) return fail(store, name, problem);
  try {
    // The core's reading names the line and column of what it rejects.
    const checked = await api.parseConfig(text, name);
    const config = normaliseConfig({ ...checked, step: (raw as { step?: number }).step });
    history.execute(new LoadConfigCommand(store, config, name));
    store.report({ level: "info", source: name, text: "configuration loaded" });
  } catch (e) {
    fail(store, name, errorOf(e).message);
  }
}

async function importDetail(name: string, text: string, { store, api }: ImportDeps): Promise<void> {
  try {
    const detail = await api.parseDetail(text, name);
    let doc: DetailDoc;
    if (name.toLowerCase().endsWith(".json")) doc = JSON.parse(text) as DetailDoc;
    else
      doc = await api.writeDetail(detail).then(
        (t) => JSON.parse(t) as DetailDoc,
        () => detailDoc(detail),
      );
    store.addLibraryEntry({ source: doc, name: detail.name, detail, origin: "file", file: name });
    store.report({
      level: "info",
      source: name,
      text: `detail "${detail.name}" added to the library: select an edge and click it`,
    });
  } catch (e) {
    fail(store, name, errorOf(e).message);
  }
}

async function importModel(name: string, text: string, { store, api }: ImportDeps): Promise<void> {
  const previous = store.model;
  store.report({ level: "info", source: name, text: "finding the corners of the model…" });
  // The core reads and extracts in the worker while the page reads a display-only
  // preview of the triangles in slices.
  const extraction = api.extract(text, name);
  let answered = false;
  extraction.then(
    () => (answered = true),
    () => (answered = true),
  );
  const preview = await objPreview(text);
  if (!answered)
    store.setModel({ file: name, positions: preview.positions, triangles: preview.triangles, skeleton: null });
  try {
    const model = await extraction;
    if (store.model && store.model.file !== name && store.model !== previous) return; // another model was dropped meanwhile
    const skeleton = model.skeleton;
    store.clearMessages(name);
    store.setModel({ file: name, positions: preview.positions, triangles: preview.triangles, skeleton });
    for (const w of model.warnings?.slice(0, 3) ?? [])
      store.report({ level: "warning", source: name, text: `line ${w.line}: ${w.message}` });
    const n = skeleton.corners?.length ?? 0;
    // A model with no corner whose edges all end at its open boundary (a row's middle
    // house) is still built: its edges swept between the boundary's planes.
    const edgesOnly = n === 0 && (skeleton.edges?.length ?? 0) > 0;
    store.report({
      level: n || edgesOnly ? "info" : "warning",
      source: name,
      text: n
        ? `${n} corners found: click a marker or pick one in the list to solve it`
        : edgesOnly
          ? `no corner, ${skeleton.edges.length} edges ending at the open boundary: built in the building view`
          : "no corners found in this model",
    });
  } catch (e) {
    store.clearMessages(name);
    fail(store, name, errorOf(e).message);
    store.setModel(previous);
  }
}
