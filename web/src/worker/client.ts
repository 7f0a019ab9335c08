// The page's side of the core worker: typed request → promise of result. If the worker
// crashes (a panic in the core, a failed load, an uncaught error) every pending request
// is rejected with a `CoreError` of kind `crashed`/`panic`, listeners are told, and the
// next request starts a fresh worker (or call `restart()`).

import { CoreError, type CoreErrorData } from "../core/errors.js";
import type { CallType, Calls, FromWorker, Progress, Request } from "./protocol.js";
import { isReply } from "./protocol.js";

/** What the client reads of a worker's events (MessageEvent / ErrorEvent). */
export interface WorkerEventLike {
  data?: unknown;
  message?: string;
  preventDefault?(): void;
}

/** The part of `Worker` the client uses (a stand-in one in tests). */
export interface WorkerLike {
  postMessage(message: unknown, transfer: Transferable[]): void;
  terminate(): void;
  addEventListener(type: "message" | "error" | "messageerror", listener: (event: WorkerEventLike) => void): void;
}

export type WorkerFactory = () => WorkerLike;

export const defaultWorkerFactory: WorkerFactory = () =>
  new Worker(new URL("./core.worker.ts", import.meta.url), { type: "module", name: "cornerfold-core" });

interface Pending {
  resolve: (value: never) => void;
  reject: (error: CoreError) => void;
  onProgress?: (p: Progress) => void;
}

type ArgsOf<T extends CallType> = Calls[T]["args"];

export class CoreClient {
  private worker: WorkerLike | undefined;
  private readonly pending = new Map<number, Pending>();
  private nextId = 1;
  private readyPromise: Promise<string> | undefined;
  private resolveReady: ((version: string) => void) | undefined;
  private rejectReady: ((error: CoreError) => void) | undefined;
  private readonly crashListeners = new Set<(error: CoreError) => void>();
  /** How many workers were started (1 + restarts). */
  starts = 0;

  constructor(private readonly factory: WorkerFactory = defaultWorkerFactory) {}

  /** Resolves with the core's version once the worker has loaded it. */
  ready(): Promise<string> {
    this.ensureWorker();
    return this.readyPromise as Promise<string>;
  }

  /** Send a request; resolves with its result or rejects with a `CoreError`. Buffers in
   *  `transfer` are moved to the worker instead of copied (a large OBJ's bytes). */
  request<T extends CallType>(
    type: T,
    args: ArgsOf<T>,
    transfer: Transferable[] = [],
    onProgress?: (p: Progress) => void,
  ): Promise<Calls[T]["result"]> {
    const worker = this.ensureWorker();
    const id = this.nextId++;
    const message = { ...args, id, type } as Request;
    return new Promise<Calls[T]["result"]>((resolve, reject) => {
      this.pending.set(id, {
        resolve: resolve as (value: never) => void,
        reject,
        ...(onProgress ? { onProgress } : {}),
      });
      worker.postMessage(message, transfer);
    });
  }

  version(): Promise<string> {
    return this.request("version", {});
  }
  solve(config: string, file = "configuration"): Promise<Calls["solve"]["result"]> {
    return this.request("solve", { config, file });
  }
  compose(config: string, file = "configuration"): Promise<Calls["compose"]["result"]> {
    return this.request("compose", { config, file });
  }

  /** Called with the error whenever the worker crashes. Returns an unsubscribe function. */
  onCrash(listener: (error: CoreError) => void): () => void {
    this.crashListeners.add(listener);
    return () => this.crashListeners.delete(listener);
  }

  /** Throw away the current worker (failing its pending requests) and start a new one. */
  restart(): Promise<string> {
    this.crash({ kind: "crashed", message: "the core worker was restarted" }, false);
    return this.ready();
  }

  dispose(): void {
    this.crash({ kind: "crashed", message: "the core worker was stopped" }, false);
  }

  private ensureWorker(): WorkerLike {
    if (this.worker) return this.worker;
    const worker = this.factory();
    this.worker = worker;
    this.starts += 1;
    this.readyPromise = new Promise<string>((resolve, reject) => {
      this.resolveReady = resolve;
      this.rejectReady = reject;
    });
    this.readyPromise.catch(() => undefined); // a crash before anyone asked is not unhandled
    worker.addEventListener("message", (event) => {
      if (this.worker === worker) this.receive(event.data as FromWorker);
    });
    worker.addEventListener("error", (event) => {
      event.preventDefault?.();
      if (this.worker === worker)
        this.crash({ kind: "crashed", message: `the core worker failed: ${event.message || "unknown error"}` });
    });
    worker.addEventListener("messageerror", () => {
      if (this.worker === worker)
        this.crash({ kind: "crashed", message: "a message from the core worker could not be read" });
    });
    return worker;
  }

  private receive(message: FromWorker): void {
    if (!isReply(message)) {
      if (message.type === "ready") this.resolveReady?.(message.version);
      else if (message.type === "progress") this.pending.get(message.request)?.onProgress?.(message);
      else this.crash(message.error);
      return;
    }
    const pending = this.pending.get(message.id);
    if (!pending) return;
    this.pending.delete(message.id);
    if (message.ok) pending.resolve(message.result as never);
    else pending.reject(CoreError.from(message.error));
  }

  private crash(data: CoreErrorData, notify = true): void {
    const worker = this.worker;
    if (!worker) return;
    this.worker = undefined;
    worker.terminate();
    const error = CoreError.from(data);
    this.rejectReady?.(error);
    for (const pending of this.pending.values()) pending.reject(error);
    this.pending.clear();
    if (notify) for (const listener of this.crashListeners) listener(error);
  }
}
