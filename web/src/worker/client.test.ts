// The worker protocol end to end in Node: the client talks to a stand-in worker that
// runs the real request handler over the real core (only the thread is missing).
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "../core/core.js";
import { CoreError } from "../core/errors.js";
import { loadCoreNode } from "../core/load-node.js";
import { CoreClient, type WorkerEventLike, type WorkerLike } from "./client.js";
import { handle } from "./handler.js";
import type { FromWorker, Request } from "./protocol.js";

type Listener = (event: WorkerEventLike) => void;

class InProcessWorker implements WorkerLike {
  readonly listeners: Record<string, Listener[]> = { message: [], error: [], messageerror: [] };
  terminated = false;
  received: Request[] = [];

  constructor(
    private readonly core: Core,
    private readonly onRequest?: (w: InProcessWorker, r: Request) => boolean,
  ) {
    queueMicrotask(() => this.emit({ type: "ready", version: core.version() }));
  }

  addEventListener(type: string, listener: Listener): void {
    this.listeners[type]?.push(listener);
  }

  postMessage(message: unknown): void {
    const request = message as Request;
    this.received.push(request);
    if (this.onRequest?.(this, request)) return;
    setTimeout(() => this.emit(handle(this.core, request)), 0);
  }

  terminate(): void {
    this.terminated = true;
  }

  emit(data: FromWorker): void {
    if (!this.terminated) for (const l of this.listeners["message"] ?? []) l({ data });
  }

  fail(message: string): void {
    for (const l of this.listeners["error"] ?? []) l({ message, preventDefault: () => undefined });
  }
}

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

describe("CoreClient", () => {
  it("says ready with the version and answers requests by id, in any order", async () => {
    const client = new CoreClient(() => new InProcessWorker(core));
    expect(await client.ready()).toBe(core.version());
    const [a, b] = await Promise.all([
      client.version(),
      client.request("parseConfig", { config: '{"format":"x"', file: "a.json" }).catch((e: unknown) => e),
    ]);
    expect(a).toBe(core.version());
    expect(b).toBeInstanceOf(CoreError);
    expect((b as CoreError).kind).toBe("bad_input");
    expect((b as CoreError).message).toMatch(/^a\.json: line 1/);
  });

  it("answers an extraction request with a typed error naming the line", async () => {
    const client = new CoreClient(() => new InProcessWorker(core));
    const bytes = new TextEncoder().encode("v 0 0 0\nf 1 2 3\n");
    const e = await client.request("extract", { bytes, file: "m.obj" }).catch((x: unknown) => x);
    expect(e).toBeInstanceOf(CoreError);
    expect((e as CoreError).kind).toBe("bad_input");
    expect((e as CoreError).message).toMatch(/m\.obj.*line 2/);
  });

  it("rejects pending requests when the worker crashes, tells listeners, and restarts on the next request", async () => {
    const workers: InProcessWorker[] = [];
    // The first worker swallows requests, then dies; later ones behave.
    const client = new CoreClient(() => {
      const w = new InProcessWorker(core, workers.length === 0 ? () => true : undefined);
      workers.push(w);
      return w;
    });
    const crashes: CoreError[] = [];
    client.onCrash((e) => crashes.push(e));
    const pending = client.version();
    await client.ready();
    workers[0]?.fail("out of memory");
    const e = await pending.catch((x: unknown) => x);
    expect(e).toBeInstanceOf(CoreError);
    expect((e as CoreError).kind).toBe("crashed");
    expect((e as CoreError).message).toContain("out of memory");
    expect(crashes).toHaveLength(1);
    expect(workers[0]?.terminated).toBe(true);

    expect(await client.version()).toBe(core.version());
    expect(client.starts).toBe(2);
  });

  it("treats a crashed notice from the worker (after a panic) like a crash", async () => {
    const workers: InProcessWorker[] = [];
    const client = new CoreClient(() => {
      const w = new InProcessWorker(
        core,
        workers.length === 0
          ? (worker, r) => {
              setTimeout(() => {
                worker.emit({
                  id: r.id,
                  type: r.type,
                  ok: false,
                  error: { kind: "panic", message: "index out of bounds" },
                });
                worker.emit({ type: "crashed", error: { kind: "panic", message: "index out of bounds" } });
              }, 0);
              return true;
            }
          : undefined,
      );
      workers.push(w);
      return w;
    });
    const crashes: CoreError[] = [];
    client.onCrash((e) => crashes.push(e));
    const e = await client.solve("{}").catch((x: unknown) => x);
    expect((e as CoreError).kind).toBe("panic");
    await new Promise((r) => setTimeout(r, 5));
    expect(crashes.map((c) => c.kind)).toEqual(["panic"]);
    expect(await client.version()).toBe(core.version());
  });

  it("restart() fails what is pending and starts a new worker", async () => {
    const client = new CoreClient(() => new InProcessWorker(core, () => true));
    const pending = client.version();
    const version = client.restart();
    expect(((await pending.catch((x: unknown) => x)) as CoreError).kind).toBe("crashed");
    expect(await version).toBe(core.version());
    expect(client.starts).toBe(2);
  });
});
