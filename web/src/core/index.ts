// web/src/core: the typed wrapper around the WASM core. The app uses it only through
// the worker (web/src/worker/client.ts); tests load it in Node (load-node.ts).
export * from "./core.js";
export * from "./errors.js";
// the page's error kind (the core's four plus panic, crashed, cancelled), not the core's
export type { ErrorKind } from "./errors.js";
