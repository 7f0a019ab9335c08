// The building view's panels: status with the progress bar and verdict, what was not
// built (per failed corner, edge, face), the building edges with their details (select an
// edge here or click it in the view, then pick its detail), and the corners (open one in
// the corner view). Text from the core goes in through textContent only.

import type { EdgeAssign } from "../core/core.js";
import { detailLabel, type BuildingStore, type ColourBy } from "../state/building";
import type { LibraryEntry } from "../state/store";
import { ROLE_COLOURS, ROLE_LABELS, detailLegend } from "../views/buildingColours";
import { clear, el } from "./dom";

export interface BuildingPanelDeps {
  store: BuildingStore;
  library(): LibraryEntry[];
  /** Assign (override) the detail of an edge; `flip` puts axis 1 on the edge's other face. */
  assign(edge: number, entry: EdgeAssign): void;
  openCorner(corner: number): void;
  loadSample(name: string): void;
  samples: string[];
}

const hex = (c: number) => `#${c.toString(16).padStart(6, "0")}`;

/** `render` at most once per animation frame: a 100-corner solve sends 100 notices. */
function perFrame(render: () => void): () => void {
  let queued = false;
  return () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      render();
    });
  };
}

export function statusPanel(deps: BuildingPanelDeps): HTMLElement {
  const { store } = deps;
  const bar = el("progress", { id: "building-progress", max: 1, value: 0 });
  const status = el("span", {
    id: "building-status",
    "data-state": "idle",
    text: "drop an OBJ model, or open a sample",
  });
  const verdict = el("p", { id: "building-verdict", class: "hint" });
  const colour = el(
    "select",
    { id: "building-colour", "aria-label": "colour the building by" },
    el("option", { value: "role", text: "by role" }),
    el("option", { value: "detail", text: "by detail" }),
  );
  colour.addEventListener("change", () => store.setColourBy(colour.value as ColourBy));
  const legend = el("ul", { id: "building-legend", class: "legend" });
  const sample = el(
    "select",
    { id: "building-sample", "aria-label": "sample model" },
    el("option", { value: "", text: "open a sample…" }),
    ...deps.samples.map((s) => el("option", { value: s, text: s })),
  );
  sample.addEventListener("change", () => {
    if (sample.value) deps.loadSample(sample.value);
    sample.value = "";
  });
  const model = el("p", { id: "building-model", class: "hint" });

  const renderLegend = () => {
    clear(legend);
    const items =
      store.colourBy === "role"
        ? (Object.keys(ROLE_COLOURS) as (keyof typeof ROLE_COLOURS)[]).map((k) => ({
            name: ROLE_LABELS[k],
            colour: ROLE_COLOURS[k],
          }))
        : [...detailLegend(store.effectiveAssign()), { name: "plain face", colour: 0xd8d3c4 }];
    for (const i of items)
      legend.append(el("li", {}, el("span", { class: "swatch", style: `background:${hex(i.colour)}` }), i.name));
  };
  const render = () => {
    const { done, total } = store.progress;
    bar.max = Math.max(total, 1);
    bar.value = done;
    bar.dataset["done"] = String(done);
    bar.dataset["total"] = String(total);
    status.dataset["state"] = store.state;
    model.textContent = store.model ? `model: ${store.model.file}` : "";
    const failed = store.outcomes.filter((o) => o && !o.solved).length;
    if (store.state === "solving")
      status.textContent = total ? `solving corner ${Math.min(done + 1, total)} of ${total}…` : "reading the model…";
    else if (store.state === "error") status.textContent = `not solved: ${store.error?.message ?? ""}`;
    else if (store.state === "solved" && store.solved) {
      const v = store.solved.summary.verdict;
      status.textContent = `${total - failed} of ${total} corners solved · ${v.triangles} triangles`;
      // A face built as the model warps it is said, never followed silently (core:
      // `building::builder::Faceted`).
      const faceted = store.solved.summary.faceted ?? [];
      const warped = faceted.length
        ? `; ${faceted.length === 1 ? "face" : "faces"} ${faceted.map((f) => f.face).join(", ")} built faceted, as the model warps ${faceted.length === 1 ? "it" : "them"} (up to ${(Math.max(...faceted.map((f) => f.off_plane)) * 1000).toFixed(1)} mm off plane)`
        : "";
      verdict.textContent =
        (v.ok
          ? `one closed 2-manifold (χ = ${v.euler_characteristic}), every corner, edge and face built; the validator accepts it`
          : `${v.closed_manifold ? "closed 2-manifold" : `not closed: ${v.boundary_edges} boundary edges in ${v.boundary_loops} loops`}, χ = ${v.euler_characteristic}` +
            (v.failures.length ? `; validator: ${v.failures.map((f) => f.check.replace(/_/g, " ")).join(", ")}` : "") +
            (failed || store.solved.summary.messages.length ? " — what was not built is listed below" : "")) + warped;
    } else status.textContent = "drop an OBJ model, or open a sample";
    if (store.state !== "solved") verdict.textContent = "";
  };
  store.signals.progress.add(perFrame(render));
  store.signals.solved.add(() => {
    render();
    renderLegend();
  });
  store.signals.failed.add(render);
  store.signals.modelChanged.add(render);
  store.signals.colourChanged.add(renderLegend);
  store.signals.configChanged.add(renderLegend);
  render();
  renderLegend();
  return el(
    "section",
    { class: "panel", "aria-label": "building" },
    el("h2", { text: "Building" }),
    sample,
    model,
    el("div", { class: "progress-row" }, bar),
    status,
    verdict,
    el("label", { class: "param" }, el("span", { text: "colour" }), colour),
    legend,
    el(
      "ul",
      { class: "legend markers", "aria-label": "corner markers" },
      ...(
        [
          ["solved", 0x2e9e4f],
          ["cannot be solved", 0xd62728],
          ["not solved yet", 0x9a9a9a],
        ] as const
      ).map(([name, c]) =>
        el("li", {}, el("span", { class: "swatch dot", style: `background:${hex(c)}` }), `corner ${name}`),
      ),
    ),
  );
}

/** Per failed corner, not-swept edge and not-built face: what and why. */
export function problemsPanel(store: BuildingStore): HTMLElement {
  const list = el("ul", { id: "building-problems", class: "problems" });
  const section = el(
    "section",
    { class: "panel", "aria-label": "not built", hidden: true },
    el("h2", { text: "Not built" }),
    list,
  );
  const render = () => {
    clear(list);
    const items: { kind: string; index: number; text: string }[] = [];
    for (const o of store.outcomes) {
      // The core's message names the file, the corner and its position: keep the position.
      const why = (o?.message ?? "").replace(/^.*?: corner \d+ at (\([^)]*\)): /, "at $1: ");
      if (o && !o.solved)
        items.push({
          kind: "corner",
          index: o.corner,
          text: `corner ${o.corner} cannot be solved (${(o.kind ?? "").replace(/_/g, " ")}) ${why}`,
        });
    }
    for (const m of store.solved?.summary.messages ?? []) {
      const k = /^(edge|face|corner) (\d+)/.exec(m);
      items.push({ kind: k?.[1] ?? "other", index: k ? Number(k[2]) : -1, text: m });
    }
    if (store.state === "error" && store.error)
      items.push({
        kind: "building",
        index: -1,
        text: `${store.error.kind.replace(/_/g, " ")}: ${store.error.message}`,
      });
    section.hidden = items.length === 0;
    for (const i of items)
      list.append(
        el("li", { class: `problem problem-${i.kind}`, "data-kind": i.kind, "data-index": i.index, text: i.text }),
      );
  };
  store.signals.progress.add(perFrame(render));
  store.signals.solved.add(render);
  store.signals.failed.add(render);
  render();
  return section;
}

export function buildingEdgesPanel(deps: BuildingPanelDeps): HTMLElement {
  const { store } = deps;
  const list = el("ol", { id: "building-edges", class: "building-edges", start: 0 });
  const render = () => {
    clear(list);
    const sk = store.plan?.skeleton;
    if (!sk) return;
    const assign = store.effectiveAssign();
    const library = deps.library();
    sk.edges.forEach((e, i) => {
      const a = assign[i];
      if (!a) return;
      const selected = store.selectedEdge === i;
      const item = el(
        "li",
        {
          class: `bedge${selected ? " selected" : ""}`,
          "data-edge": i,
          tabindex: 0,
          onclick: (ev: Event) => {
            if (!(ev.target instanceof HTMLSelectElement || ev.target instanceof HTMLButtonElement))
              store.selectEdge(selected ? null : i);
          },
          onkeydown: (ev: Event) => {
            if ((ev as KeyboardEvent).key === "Enter") store.selectEdge(i);
          },
        },
        el("span", { class: "edge-name", text: `e${i}` }),
        el("span", {
          class: "edge-kind",
          // The default's plain layer beside a face too narrow for the edge's detail is
          // said on the row, not only in the reason (core: `building::narrow`).
          text: `${e.convex ? "" : "re-entrant · "}${e.length.toFixed(2)} m · ${e.dihedral_deg.toFixed(0)}°${
            a.reason?.startsWith("a narrow part: ") ? " · narrow part" : ""
          }`,
          title: a.reason ?? "",
        }),
        el("span", { class: `detail-name${a.detail === null ? " none" : ""}`, text: detailLabel(a.detail) }),
      );
      // The editor only on the selected edge (a 100-corner building has 150 edges).
      if (selected) item.append(...editor(deps, i, a, e.faces, library));
      list.append(item);
      if (selected) requestAnimationFrame(() => item.scrollIntoView({ block: "nearest" }));
    });
  };
  for (const s of [
    store.signals.planned,
    store.signals.solved,
    store.signals.selectionChanged,
    store.signals.configChanged,
  ])
    s.add(render);
  render();
  return el(
    "section",
    { class: "panel", "aria-label": "building edges" },
    el("h2", { text: "Building edges" }),
    el("p", {
      class: "hint",
      text: "Click an edge in the view or here, then pick its detail; the building solves again.",
    }),
    list,
  );
}

/** The detail picker and the axis-1 toggle of one building edge. */
function editor(
  deps: BuildingPanelDeps,
  i: number,
  a: EdgeAssign,
  faces: [number, number],
  library: LibraryEntry[],
): HTMLElement[] {
  const current = detailLabel(a.detail);
  const select = el(
    "select",
    { class: "edge-detail", "aria-label": `detail of building edge ${i}` },
    el("option", { value: "none", text: "none (not solved)", selected: a.detail === null }),
    ...library.map((entry, k) =>
      el("option", { value: String(k), text: entry.name, selected: a.detail !== null && entry.name === current }),
    ),
  );
  if (a.detail !== null && !library.some((l) => l.name === current))
    select.append(el("option", { value: "keep", text: current, selected: true }));
  select.addEventListener("change", () => {
    if (select.value === "keep") return;
    const entry = select.value === "none" ? null : library[Number(select.value)];
    deps.assign(i, { edge: i, detail: entry ? entry.source : null, axis1_face: a.axis1_face });
  });
  const other = faces[0] === a.axis1_face ? faces[1] : faces[0];
  const flip = el("button", {
    class: "flip",
    title: `axis 1 of the detail lies in face ${a.axis1_face}; click to put it in face ${other}`,
    text: `axis 1: f${a.axis1_face}`,
  });
  flip.addEventListener("click", () => deps.assign(i, { edge: i, detail: a.detail, axis1_face: other }));
  return [select, flip];
}

export function buildingCornersPanel(deps: BuildingPanelDeps): HTMLElement {
  const { store } = deps;
  const list = el("ol", { id: "building-corners", class: "corner-list", start: 0 });
  const render = () => {
    clear(list);
    const sk = store.plan?.skeleton;
    if (!sk) return;
    sk.corners.forEach((c, i) => {
      const o = store.outcomes[i];
      const state = o === undefined ? "pending" : o.solved ? "solved" : "failed";
      list.append(
        el(
          "li",
          {},
          el("button", {
            class: `corner ${state}`,
            "data-corner": i,
            "data-state": state,
            onclick: () => deps.openCorner(i),
            title: o?.message ?? "open this corner's 2d/3d contraction view",
            text: `corner ${i}: ${c.skeleton.edges.length} edges${c.re_entrant ? ", re-entrant" : ""} — ${state}${o?.d ? ` (d ${o.d.toFixed(2)} m)` : ""}`,
          }),
        ),
      );
    });
  };
  store.signals.planned.add(render);
  store.signals.progress.add(perFrame(render));
  store.signals.solved.add(render);
  render();
  return el(
    "section",
    { class: "panel", "aria-label": "building corners" },
    el("h2", { text: "Corners" }),
    el("p", { class: "hint", text: "Click a marker or a corner here to open its contraction view." }),
    list,
  );
}
