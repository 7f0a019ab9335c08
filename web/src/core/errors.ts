// Errors from the core, typed. The bindings throw `Error("<kind>: <core message>")`
// (crates/wasm/src/error.rs); a panic surfaces as a WebAssembly.RuntimeError whose
// readable message the panic hook kept (crates/wasm/src/panic.rs).

import type { ErrorKind as CoreErrorKind } from "../generated/index.js";

/** The core's kinds, plus `panic` (a bug that crashed the module), `crashed`
 *  (the worker died or could not start) and `cancelled` (a newer request of the same
 *  kind replaced it: a building solve abandoned between two corners). */
export type ErrorKind = CoreErrorKind | "panic" | "crashed" | "cancelled";

export const CORE_ERROR_KINDS: readonly CoreErrorKind[] = ["bad_input", "unsolvable", "not_implemented", "internal"];

/** What crosses the worker boundary (structured-clone safe). */
export interface CoreErrorData {
  kind: ErrorKind;
  message: string;
}

export class CoreError extends Error implements CoreErrorData {
  readonly kind: ErrorKind;

  constructor(kind: ErrorKind, message: string) {
    super(message);
    this.name = "CoreError";
    this.kind = kind;
  }

  static from(data: CoreErrorData): CoreError {
    return new CoreError(data.kind, data.message);
  }

  toData(): CoreErrorData {
    return { kind: this.kind, message: this.message };
  }
}

const PREFIX = /^(bad_input|unsolvable|not_implemented|internal): ([\s\S]*)$/;

/** Split a binding's exception message into kind and message; unprefixed → internal. */
export function parseErrorMessage(text: string): CoreErrorData {
  const m = PREFIX.exec(text);
  if (m && m[1] !== undefined && m[2] !== undefined) return { kind: m[1] as CoreErrorKind, message: m[2] };
  return { kind: "internal", message: text };
}

/** Turn anything a binding threw into a CoreError. `panicMessage` fetches the message
 *  the panic hook kept, when the module trapped. */
export function toCoreError(thrown: unknown, panicMessage: () => string | undefined): CoreError {
  if (thrown instanceof CoreError) return thrown;
  if (thrown instanceof WebAssembly.RuntimeError) {
    let kept: string | undefined;
    try {
      kept = panicMessage();
    } catch {
      kept = undefined; // the module is broken beyond reading its last words
    }
    return new CoreError("panic", kept ?? `the core crashed: ${thrown.message}`);
  }
  if (thrown instanceof Error) {
    const { kind, message } = parseErrorMessage(thrown.message);
    return new CoreError(kind, message);
  }
  return new CoreError("internal", String(thrown));
}
