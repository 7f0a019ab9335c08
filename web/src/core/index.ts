// web/src/core: the typed wrapper around the WASM core. The app uses it only through
// the worker (web/src/worker/client.ts); tests load it in Node (load-node.ts).
export * from "./core.js";
export * from "./errors.js";
