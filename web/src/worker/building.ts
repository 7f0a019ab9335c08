// The worker's side of a building solve: plan, every corner, finish, with a
// progress notice after the plan and after each corner. Between two corners it gives the
// event loop a turn, so a newer building request can cancel this one (`isCurrent`) and
// other requests are answered meanwhile. Pure over a `Core`: vitest runs it in Node.

import type { Core } from "../core/core.js";
import { CoreError, toCoreError } from "../core/errors.js";
import type { BuildingArgs, Progress, Reply, SolvedBuilding } from "./protocol.js";

export interface BuildingHooks {
  /** Post a progress notice. */
  progress(p: Progress): void;
  /** Is request `id` still the newest building solve? */
  isCurrent(id: number): boolean;
  /** Yield to the event loop (a macrotask in the worker; immediate in tests). */
  pause(): Promise<void>;
  now(): number;
}

export async function solveBuilding(
  core: Core,
  id: number,
  args: BuildingArgs,
  hooks: BuildingHooks,
): Promise<SolvedBuilding> {
  const t0 = hooks.now();
  const session = core.planBuilding(args.bytes, args.file, args.config);
  try {
    const plan = session.plan();
    const total = session.cornerCount;
    const t1 = hooks.now();
    hooks.progress({ type: "progress", request: id, done: 0, total, plan });
    // Only the core's own time counts as solving; the turns given to the event loop
    // between corners are counted apart (`waited`).
    let solving = 0;
    for (let i = 0; i < total; i++) {
      await hooks.pause();
      if (!hooks.isCurrent(id)) throw new CoreError("cancelled", "a newer building solve replaced this one");
      const c0 = hooks.now();
      const outcome = session.solveCorner(i);
      solving += hooks.now() - c0;
      hooks.progress({ type: "progress", request: id, done: i + 1, total, outcome });
    }
    const t2 = hooks.now();
    const built = session.finish();
    const t3 = hooks.now();
    const finish = t3 - t2;
    return {
      ...built,
      plan,
      ms: { plan: t1 - t0, corners: solving, finish, waited: t2 - t1 - solving, total: t1 - t0 + solving + finish },
    };
  } finally {
    session.free();
  }
}

/** `solveBuilding` as a reply; never throws. */
export async function handleBuilding(core: Core, id: number, args: BuildingArgs, hooks: BuildingHooks): Promise<Reply> {
  try {
    return { id, type: "solveBuilding", ok: true, result: await solveBuilding(core, id, args, hooks) };
  } catch (thrown) {
    const error = thrown instanceof CoreError ? thrown : toCoreError(thrown, () => undefined);
    return { id, type: "solveBuilding", ok: false, error: error.toData() };
  }
}
