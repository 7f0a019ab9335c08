// Node loader (vitest): reads web/pkg/cornerfold_wasm_bg.wasm and hands its bytes to the
// package's init, so tests call the real core. Never imported by the app.

import { readFile } from "node:fs/promises";
import init, * as pkg from "../../pkg/cornerfold_wasm.js";
import { type Core, wrapCore } from "./core.js";

let loading: Promise<Core> | undefined;

export function loadCoreNode(): Promise<Core> {
  loading ??= (async () => {
    const bytes = await readFile(new URL("../../pkg/cornerfold_wasm_bg.wasm", import.meta.url));
    await init({ module_or_path: bytes });
    return wrapCore(pkg);
  })();
  return loading;
}
