// The Web Worker that owns the WASM core. It loads the core, says `ready`, and answers
// requests in order. After a panic the module's state is unknown: the worker reports
// `crashed` and closes; the page's client starts a fresh one.

import { loadCore } from "../core/load.js";
import { CoreError, toCoreError } from "../core/errors.js";
import { handleBuilding } from "./building.js";
import { handle, transferables } from "./handler.js";
import type { FromWorker, Reply, Request } from "./protocol.js";

const send = (message: FromWorker, transfer: Transferable[] = []) => self.postMessage(message, { transfer });

const core = loadCore();

core.then(
  (c) => send({ type: "ready", version: c.version() }),
  (e: unknown) => {
    send({ type: "crashed", error: toCoreError(e, () => undefined).toData() });
    self.close();
  },
);

/** The newest building solve: an older one stops between two corners. */
let latestBuilding = 0;
const buildingHooks = {
  progress: (p: FromWorker) => send(p),
  isCurrent: (id: number) => id === latestBuilding,
  // A macrotask, so requests that arrived meanwhile are read before the next corner; a
  // MessageChannel, not setTimeout, which nested is clamped to 4 ms (0.4 s per 100 corners).
  pause: () =>
    new Promise<void>((resolve) => {
      const channel = new MessageChannel();
      channel.port1.onmessage = () => {
        channel.port1.close();
        resolve();
      };
      channel.port2.postMessage(null);
    }),
  now: () => performance.now(),
};

function answer(reply: Reply): void {
  send(reply, transferables(reply));
  if (!reply.ok && reply.error.kind === "panic") {
    send({ type: "crashed", error: reply.error });
    self.close();
  }
}

self.addEventListener("message", (event: MessageEvent<Request>) => {
  const request = event.data;
  if (request.type === "solveBuilding") latestBuilding = request.id;
  core.then(
    (c) => {
      if (request.type === "solveBuilding") void handleBuilding(c, request.id, request, buildingHooks).then(answer);
      else answer(handle(c, request));
    },
    () => {
      const error = new CoreError("crashed", "the WASM core did not load");
      send({ id: request.id, type: request.type, ok: false, error: error.toData() });
    },
  );
});
