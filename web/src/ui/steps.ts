// Step playback: first / previous / play-pause / next / last and a slider over the step
// log; the caption says what the step did and why. Both views follow the store's step.

import type { Store } from "../state/store";
import { stepCaption } from "./caption";
import { el } from "./dom";

export function stepControls(store: Store): HTMLElement {
  let timer: ReturnType<typeof setInterval> | null = null;
  const go = (k: number) => store.setStep(k);
  const stop = () => {
    if (timer) clearInterval(timer);
    timer = null;
    play.textContent = "Play";
    play.setAttribute("aria-label", "play");
  };
  const first = el("button", {
    id: "step-first",
    "aria-label": "first step",
    title: "first step",
    text: "|◀",
    onclick: () => (stop(), go(0)),
  });
  const prev = el("button", {
    id: "step-prev",
    "aria-label": "previous step",
    title: "previous step",
    text: "◀",
    onclick: () => (stop(), go(store.step - 1)),
  });
  const play = el("button", {
    id: "step-play",
    "aria-label": "play",
    title: "play / pause",
    text: "Play",
    onclick: () => {
      if (timer) return stop();
      if (store.step >= store.stepCount()) go(0);
      play.textContent = "Pause";
      play.setAttribute("aria-label", "pause");
      timer = setInterval(() => {
        if (store.step >= store.stepCount()) stop();
        else go(store.step + 1);
      }, 700);
    },
  });
  const next = el("button", {
    id: "step-next",
    "aria-label": "next step",
    title: "next step",
    text: "▶",
    onclick: () => (stop(), go(store.step + 1)),
  });
  const last = el("button", {
    id: "step-last",
    "aria-label": "last step",
    title: "last step",
    text: "▶|",
    onclick: () => (stop(), go(store.stepCount())),
  });
  const slider = el("input", { id: "step-slider", type: "range", min: 0, max: 0, value: 0, "aria-label": "step" });
  slider.addEventListener("input", () => (stop(), go(Number(slider.value))));
  const counter = el("span", { id: "step-counter", class: "counter", text: "0 / 0" });
  const caption = el("p", { id: "step-caption", class: "caption", "aria-live": "polite" });

  const update = () => {
    const n = store.stepCount();
    slider.max = String(n);
    slider.value = String(store.step);
    counter.textContent = `${store.step} / ${n}`;
    const log = store.solved?.log;
    caption.textContent = log
      ? stepCaption(log, store.step)
      : store.solving
        ? "Solving…"
        : store.composition
          ? "The feature collections as composed; the contraction did not run (see the message)."
          : "";
    const none = n === 0;
    for (const b of [first, prev, play, next, last]) b.disabled = none;
    slider.disabled = none;
    caption.dataset["step"] = String(store.step);
  };
  store.signals.stepChanged.add(update);
  store.signals.solved.add(update);
  store.signals.solveFailed.add(update);
  store.signals.solveStarted.add(update);
  store.signals.configChanged.add(() => stop());
  update();
  return el(
    "section",
    { class: "steps", "aria-label": "step playback" },
    el("div", { class: "step-buttons" }, first, prev, play, next, last, slider, counter),
    caption,
  );
}
