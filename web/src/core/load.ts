// Browser loader: the package's default init fetches the .wasm next to it (vite emits
// it as an asset and rewrites the URL).

import init, * as pkg from "../../pkg/cornerfold_wasm.js";
import { type Core, wrapCore } from "./core.js";
import { CoreError } from "./errors.js";

let loading: Promise<Core> | undefined;

/** Load the core once (per realm: the worker calls this). */
export function loadCore(): Promise<Core> {
  loading ??= init()
    .then(() => wrapCore(pkg))
    .catch((e: unknown) => {
      loading = undefined;
      throw new CoreError("crashed", `could not load the WASM core: ${e instanceof Error ? e.message : String(e)}`);
    });
  return loading;
}
