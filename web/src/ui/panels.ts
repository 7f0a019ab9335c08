// The side panels: edges (θ and the assigned detail per edge), the library with
// thumbnails, the parameters, the layer toggles, and an extracted model's corners.

import { AssignDetailCommand, SetMirrorCommand, SetParamsCommand, type History } from "../state/commands";
import { isMirrored, resolveAssign, sourceName } from "../state/config";
import type { LayerName, Store } from "../state/store";
import { CAP_STYLES, SCORE_FIELDS, type CapStyle, type ScoreField } from "../state/types";
import { drawThumbnail } from "../views/thumbnail";
import { clear, el } from "./dom";

export function edgesPanel(store: Store, history: History): HTMLElement {
  const list = el("ol", { id: "edge-list", class: "edge-list", start: 0 });
  const render = () => {
    clear(list);
    const c = store.config;
    const theta = store.composition?.theta_deg;
    c.assign.forEach((a, i) => {
      const idx = resolveAssign(c, a);
      const src = idx >= 0 ? c.details[idx] : undefined;
      const mirror = el("input", {
        type: "checkbox",
        "aria-label": `mirror the detail of edge ${i}`,
        checked: isMirrored(a),
      });
      mirror.addEventListener("change", () => history.execute(new SetMirrorCommand(store, i, mirror.checked)));
      const item = el(
        "li",
        {
          class: `edge${store.selectedEdge === i ? " selected" : ""}`,
          "data-edge": i,
          tabindex: 0,
          onclick: (e: Event) => {
            if (e.target !== mirror) store.selectEdge(store.selectedEdge === i ? null : i);
          },
          onkeydown: (e: Event) => {
            if ((e as KeyboardEvent).key === "Enter") store.selectEdge(i);
          },
        },
        el("span", { class: "swatch", "data-edge": i }),
        el("span", { class: "edge-name", text: `e${i}` }),
        el("span", { class: "theta", text: theta?.[i] !== undefined ? `θ ${theta[i]!.toFixed(1)}°` : "θ —" }),
        el("span", { class: "detail-name", text: src !== undefined ? sourceName(src) : "(missing)" }),
        el("label", { class: "mirror", title: "mirror: axis 1 in the face before the edge" }, mirror, "mirror"),
      );
      list.append(item);
    });
  };
  for (const s of [
    store.signals.configChanged,
    store.signals.solved,
    store.signals.solveFailed,
    store.signals.selectionChanged,
  ])
    s.add(render);
  render();
  return el(
    "section",
    { class: "panel", "aria-label": "edges" },
    el("h2", { text: "Edges" }),
    el("p", { class: "hint", text: "Select an edge here or click it in the 3d view, then pick a detail." }),
    list,
  );
}

export function libraryPanel(
  store: Store,
  history: History,
  onEditFile?: (entry: Store["library"][number]) => void,
): HTMLElement {
  const grid = el("div", { id: "library", class: "library" });
  const render = () => {
    clear(grid);
    for (const entry of store.library) {
      const thumb = el("canvas", { class: "thumb", width: 96, height: 72 });
      const card = el(
        "button",
        {
          class: "detail-card",
          "data-name": entry.name,
          title: entry.file ? `from ${entry.file}` : "built-in",
          onclick: () => {
            const edge = store.selectedEdge;
            if (edge === null) {
              store.report({
                level: "info",
                source: "library",
                text: `select an edge first, then click "${entry.name}" to assign it`,
              });
              return;
            }
            history.execute(new AssignDetailCommand(store, edge, entry.source));
          },
        },
        thumb,
        el("span", { class: "name", text: entry.name }),
        entry.origin !== "library"
          ? el("span", { class: `badge ${entry.origin}`, text: entry.origin === "mine" ? "mine" : "file" })
          : null,
      );
      // Open it in the detail editor: built-in and saved ones by name; a dropped file's
      // detail has no name the URL could find, so it is opened from the document itself.
      const edit = el("a", {
        class: "edit-detail",
        "data-name": entry.name,
        title: `open "${entry.name}" in the detail editor`,
        text: "edit",
        href:
          entry.origin === "library"
            ? `#editor=library:${entry.name}`
            : entry.origin === "mine"
              ? `#editor=mine:${encodeURIComponent(entry.name)}`
              : "#editor",
      });
      if (entry.origin === "file")
        edit.addEventListener("click", (e) => {
          e.preventDefault();
          onEditFile?.(entry);
        });
      grid.append(el("div", { class: "detail-cell" }, card, edit));
      requestAnimationFrame(() => drawThumbnail(thumb, entry.detail));
    }
  };
  store.signals.libraryChanged.add(render);
  render();
  return el(
    "section",
    { class: "panel", "aria-label": "library" },
    el(
      "h2",
      { text: "Library" },
      el("a", {
        id: "new-detail",
        class: "new-detail",
        href: "#editor",
        title: "draw a detail of your own in the detail editor",
        text: "+ new detail",
      }),
    ),
    grid,
  );
}

export function paramsPanel(store: Store, history: History): HTMLElement {
  const num = (id: string, label: string, min: string) => {
    // step "any": T = 0.01 must not count as off the spinner's grid.
    const input = el("input", { id, type: "number", step: "any", min, required: true });
    return { input, row: el("label", { class: "param" }, el("span", { text: label }), input) };
  };
  const T = num("param-T", "T (m)", "0.0001");
  const alpha = num("param-alpha", "α (°)", "0.1");
  const d = num("param-d", "d (m)", "0.001");
  const dAuto = el("input", { id: "param-d-auto", type: "checkbox", "aria-label": "d automatic" });
  const score = el(
    "select",
    { id: "param-score" },
    ...SCORE_FIELDS.map((f) => el("option", { value: f, text: f.replace("2", "²").replace("2", "²") })),
  );
  const cap = el("select", { id: "param-cap" }, ...CAP_STYLES.map((c) => el("option", { value: c, text: c })));

  const update = () => {
    const p = store.config.params;
    T.input.value = String(p.T);
    alpha.input.value = String(p.alpha_deg);
    dAuto.checked = p.d === undefined;
    d.input.disabled = dAuto.checked;
    d.input.value = p.d !== undefined ? String(p.d) : store.composition ? store.composition.d.toFixed(3) : "";
    score.value = p.score_field;
    cap.value = p.cap;
  };
  const commit = (patch: ConstructorParameters<typeof SetParamsCommand>[1]) =>
    history.execute(new SetParamsCommand(store, patch));
  const positive = (input: HTMLInputElement): number | null => {
    const v = Number(input.value);
    const ok = input.value.trim() !== "" && Number.isFinite(v) && v > 0;
    input.setCustomValidity(ok ? "" : "a positive number");
    return ok ? v : null;
  };
  T.input.addEventListener("input", () => {
    const v = positive(T.input);
    if (v !== null && v !== store.config.params.T) commit({ T: v });
  });
  alpha.input.addEventListener("input", () => {
    const v = positive(alpha.input);
    if (v !== null && v !== store.config.params.alpha_deg) commit({ alpha_deg: v });
  });
  d.input.addEventListener("change", () => {
    const v = positive(d.input);
    if (v !== null) commit({ d: v });
  });
  dAuto.addEventListener("change", () =>
    commit(dAuto.checked ? { d: undefined } : { d: Number(d.input.value) || store.composition?.d || 1 }),
  );
  score.addEventListener("change", () => commit({ score_field: score.value as ScoreField }));
  cap.addEventListener("change", () => commit({ cap: cap.value as CapStyle }));
  store.signals.configChanged.add(update);
  store.signals.solved.add(update);
  update();
  return el(
    "section",
    { class: "panel params", "aria-label": "parameters" },
    el("h2", { text: "Parameters" }),
    T.row,
    alpha.row,
    el("label", { class: "param" }, el("span", { text: "score field" }), score),
    el(
      "label",
      { class: "param" },
      el("span", { text: "d (m)" }),
      d.input,
      el("label", { class: "auto" }, dAuto, "auto"),
    ),
    el("label", { class: "param" }, el("span", { text: "cap" }), cap),
  );
}

const LAYER_LABELS: [LayerName, string][] = [
  ["model", "model"],
  ["skeleton", "skeleton"],
  ["composition", "edge composition"],
  ["solution", "corner solution"],
  ["edges", "mesh edges"],
  ["heatmap", "score heat map (2d)"],
];

export function layersPanel(store: Store): HTMLElement {
  const rows = LAYER_LABELS.map(([layer, label]) => {
    const box = el("input", { type: "checkbox", id: `layer-${layer}`, checked: store.layers[layer] });
    box.addEventListener("change", () => store.setLayer(layer, box.checked));
    return el("label", { class: "layer" }, box, label);
  });
  return el("section", { class: "panel", "aria-label": "layers" }, el("h2", { text: "Layers" }), ...rows);
}

/** The corners found in a dropped model: choose one to solve it. */
export function cornersPanel(store: Store, onChoose: (corner: number) => void): HTMLElement {
  const list = el("ol", { id: "corner-list", class: "corner-list", start: 0 });
  const section = el(
    "section",
    { class: "panel", "aria-label": "model corners", hidden: true },
    el("h2", { text: "Model corners" }),
    list,
  );
  const render = () => {
    clear(list);
    const m = store.model;
    section.hidden = !m;
    if (!m) return;
    const corners = m.skeleton?.corners ?? [];
    if (!m.skeleton) list.append(el("li", { class: "hint", text: "finding corners…" }));
    else if (corners.length === 0) list.append(el("li", { class: "hint", text: "no corners found" }));
    corners.forEach((c, i) => {
      list.append(
        el(
          "li",
          {},
          el("button", {
            class: "corner",
            "data-corner": i,
            onclick: () => onChoose(i),
            text: `corner ${i}: ${c.skeleton.edges.length} edges${c.re_entrant ? " (re-entrant)" : ""} at (${c.skeleton.top.map((v) => v.toFixed(2)).join(", ")})`,
          }),
        ),
      );
    });
  };
  store.signals.modelChanged.add(render);
  render();
  return section;
}
