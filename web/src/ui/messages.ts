// Messages in the page: errors name the file and the place; nothing here is HTML.

import type { Store } from "../state/store";
import { clear, el } from "./dom";

export function messageArea(store: Store): HTMLElement {
  const list = el("div", { id: "messages", class: "messages", role: "status", "aria-live": "polite" });
  const render = () => {
    clear(list);
    store.messages.forEach((m, i) => {
      list.append(
        el(
          "div",
          { class: `message ${m.level}`, "data-source": m.source },
          el("strong", { text: m.source ? `${m.source}: ` : "" }),
          el("span", { class: "text", text: m.text }),
          el("button", { class: "dismiss", "aria-label": "dismiss", text: "×", onclick: () => store.dismiss(i) }),
        ),
      );
    });
  };
  store.signals.messagesChanged.add(render);
  render();
  return list;
}
