// The building view's list of a CityJSON model's buildings: one row per Building /
// BuildingPart (id, corners, LOD) with the outcome of its last build, a click builds it;
// "Build all" builds every object in turn. Text from the file goes in through textContent.

import type { CityModelInfo } from "../core/core.js";
import { clear, el } from "./dom";

/** What building one object gave (`error`: it was not built, and why). */
export interface CityOutcome {
  built: boolean;
  closed: boolean;
  cornersSolved: number;
  corners: number;
  error?: string;
}

export interface CityPanelDeps {
  build(id: string): void;
  buildAll(): void;
}

export class CityPanel {
  readonly element: HTMLElement;
  private list = el("ol", { id: "city-objects", class: "corner-list" });
  private summary = el("p", { id: "city-summary", class: "hint" });
  private title = el("h2", { text: "City objects" });

  constructor(private deps: CityPanelDeps) {
    const all = el("button", { id: "city-build-all", text: "Build all", onclick: () => deps.buildAll() });
    this.element = el(
      "section",
      { class: "panel", id: "city-panel", "aria-label": "city objects", hidden: true },
      this.title,
      el("p", { class: "hint", text: "Click a building to build it." }),
      all,
      this.summary,
      this.list,
    );
  }

  /** Show `info` (null hides the panel); `current` is the object in the view. */
  render(info: CityModelInfo | null, outcomes: Map<string, CityOutcome>, current: string | null, note = ""): void {
    this.element.hidden = !info;
    clear(this.list);
    if (!info) return;
    this.title.textContent = `City objects of ${info.file} (${info.objects.length})`;
    for (const o of info.objects) {
      const r = outcomes.get(o.id);
      const state = !r ? "pending" : r.error ? "failed" : r.built ? (r.closed ? "solved" : "partial") : "failed";
      const result = !r
        ? ""
        : r.error
          ? ` — not built: ${r.error}`
          : ` — ${r.built ? "built" : "not built"}${r.built ? (r.closed ? ", closed" : ", not closed") : ""}, ${r.cornersSolved} of ${r.corners} corners solved`;
      const corners = o.corners === null ? "no corners" : `${o.corners} corners`;
      this.list.append(
        el(
          "li",
          {},
          el("button", {
            class: `corner ${state}${o.id === current ? " current" : ""}`,
            "data-object": o.id,
            "data-state": state,
            "data-built": r ? String(r.built) : undefined,
            "data-closed": r ? String(r.closed) : undefined,
            "data-corners-solved": r ? r.cornersSolved : undefined,
            "data-corners": r ? r.corners : undefined,
            "aria-current": o.id === current ? "true" : undefined,
            title: o.problem ?? o.notes.join("; ") ?? "",
            onclick: () => this.deps.build(o.id),
            text: `${o.id} (${o.kind}${o.parent ? ` of ${o.parent}` : ""}): ${corners}, LOD ${o.lod ?? "none"}${result}`,
          }),
        ),
      );
    }
    const done = [...outcomes.values()];
    const built = done.filter((d) => d.built).length;
    const closed = done.filter((d) => d.built && d.closed).length;
    const corners = done.reduce((s, d) => s + d.corners, 0);
    const solved = done.reduce((s, d) => s + d.cornersSolved, 0);
    this.summary.textContent =
      (note ? note + " " : "") +
      (done.length
        ? `${done.length} of ${info.objects.length} objects built so far: ${built} built, ${closed} closed, ${solved} of ${corners} corners solved`
        : `${info.objects.length} objects (CityJSON ${info.version})`);
    this.summary.dataset["built"] = String(built);
    this.summary.dataset["closed"] = String(closed);
    this.summary.dataset["corners"] = String(corners);
    this.summary.dataset["cornersSolved"] = String(solved);
    this.summary.dataset["done"] = String(done.length);
  }
}
