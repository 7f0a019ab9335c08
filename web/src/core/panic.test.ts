// A panic in the core reaches JS as a readable `panic` error, not "unreachable".
// (Own file: vitest gives it its own module instance, since a panicked module is spent.)
import { expect, it, vi } from "vitest";
import { CoreError } from "./errors.js";
import { loadCoreNode } from "./load-node.js";

it("a panic becomes a CoreError of kind panic carrying the panic message", async () => {
  const core = await loadCoreNode();
  // The hook also logs the panic (with a stack) for a developer's console.
  const consoleError = vi.spyOn(console, "error").mockImplementation(() => undefined);
  let caught: unknown;
  try {
    core.panicForTest("boom 42");
  } catch (e) {
    caught = e;
  }
  const logged = consoleError.mock.calls.map((args) => String(args[0]));
  consoleError.mockRestore();
  expect(logged.some((line) => line.includes("boom 42"))).toBe(true);
  expect(caught).toBeInstanceOf(CoreError);
  expect((caught as CoreError).kind).toBe("panic");
  expect((caught as CoreError).message).toContain("panic requested by a test: boom 42");
  expect((caught as CoreError).message).toContain("crates/wasm/src/panic.rs");
});
