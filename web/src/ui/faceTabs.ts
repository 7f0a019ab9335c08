// One tab per face over the 2d view; the tab follows the step being played.

import type { Store } from "../state/store";
import { faceForStep } from "../views/collection";
import { clear, el } from "./dom";

export function faceTabs(store: Store): HTMLElement {
  const bar = el("div", { class: "tabs", role: "tablist", "aria-label": "faces" });
  const render = () => {
    clear(bar);
    const n = store.composition?.collections.length ?? store.config.skeleton.edges.length;
    for (let i = 0; i < n; i++) {
      const tab = el("button", {
        role: "tab",
        class: "tab",
        id: `face-tab-${i}`,
        "aria-selected": String(i === store.face),
        text: `F${i} (e${i}–e${(i + 1) % n})`,
        onclick: () => store.setFace(i),
      });
      bar.append(tab);
    }
  };
  store.signals.faceChanged.add(render);
  store.signals.solved.add(render);
  store.signals.configChanged.add(render);
  store.signals.solveFailed.add(render);
  store.signals.stepChanged.add((k) => {
    const log = store.solved?.log;
    const f = log ? faceForStep(log, k) : null;
    if (f !== null) store.setFace(f);
  });
  render();
  return bar;
}
