// Edits as command objects with execute / undo / toJSON (the three.js editor's
// `commands/`). A command records the configuration before and after, so undo restores
// exactly; `toJSON` is the edit in the configuration's own vocabulary.

import { withOverride, type BuildingStore } from "./building";
import { assignDetail, cloneConfig, setMirror } from "./config";
import type { Store } from "./store";
import type { BuildingConfigInput, CornerConfig, DetailSource, EdgeAssign, Params } from "./types";

export interface Command {
  readonly name: string;
  execute(): void;
  undo(): void;
  toJSON(): unknown;
}

/** Base: swaps whole configurations (they are small), which makes undo exact. */
abstract class ConfigCommand implements Command {
  abstract readonly name: string;
  protected before: CornerConfig;
  protected after: CornerConfig | null = null;

  constructor(protected store: Store) {
    this.before = cloneConfig(store.config);
  }

  protected abstract apply(c: CornerConfig): CornerConfig;

  execute(): void {
    this.after ??= this.apply(cloneConfig(this.before));
    this.store.setConfig(this.after, "edit");
  }

  undo(): void {
    this.store.setConfig(this.before, "undo");
  }

  abstract toJSON(): unknown;
}

export class SetParamsCommand extends ConfigCommand {
  readonly name = "Set parameters";
  constructor(
    store: Store,
    private patch: Partial<Params> & { d?: number | undefined },
  ) {
    super(store);
  }
  protected apply(c: CornerConfig): CornerConfig {
    const params = { ...c.params, ...this.patch };
    if (this.patch.d === undefined && "d" in this.patch) delete params.d;
    delete c.step; // a new solve starts at its last step
    return { ...c, params };
  }
  toJSON(): unknown {
    return { type: "SetParams", params: this.patch };
  }
}

export class AssignDetailCommand extends ConfigCommand {
  readonly name = "Assign detail";
  constructor(
    store: Store,
    private edge: number,
    private source: DetailSource,
  ) {
    super(store);
  }
  protected apply(c: CornerConfig): CornerConfig {
    const next = assignDetail(c, this.edge, this.source);
    delete next.step;
    return next;
  }
  toJSON(): unknown {
    return { type: "AssignDetail", edge: this.edge, detail: this.source };
  }
}

export class SetMirrorCommand extends ConfigCommand {
  readonly name = "Mirror detail";
  constructor(
    store: Store,
    private edge: number,
    private mirror: boolean,
  ) {
    super(store);
  }
  protected apply(c: CornerConfig): CornerConfig {
    const next = setMirror(c, this.edge, this.mirror);
    delete next.step;
    return next;
  }
  toJSON(): unknown {
    return { type: "SetMirror", edge: this.edge, mirror: this.mirror };
  }
}

/** A whole configuration from a file, a link or an extracted corner. */
export class LoadConfigCommand extends ConfigCommand {
  readonly name = "Load configuration";
  private beforeName: string;
  constructor(
    store: Store,
    private config: CornerConfig,
    private file: string,
  ) {
    super(store);
    this.beforeName = store.configName;
  }
  protected apply(): CornerConfig {
    return cloneConfig(this.config);
  }
  override execute(): void {
    this.after ??= this.apply();
    this.store.setConfig(this.after, "load", this.file);
  }
  override undo(): void {
    this.store.setConfig(this.before, "undo", this.beforeName);
  }
  toJSON(): unknown {
    return { type: "LoadConfig", file: this.file, config: this.config };
  }
}

// ---- the building view's edits (its `cornerfold-building/1` configuration) ----------

/** Base of the building's edits: swaps whole building configurations, as `ConfigCommand`
 *  does for a corner, so undo and redo restore exactly (every change re-solves). */
abstract class BuildingConfigCommand implements Command {
  abstract readonly name: string;
  protected before: BuildingConfigInput;
  protected after: BuildingConfigInput | null = null;

  constructor(protected store: BuildingStore) {
    if (!store.config) throw new Error("no building configuration to edit: open a model first");
    this.before = structuredClone(store.config);
  }

  protected abstract apply(c: BuildingConfigInput): BuildingConfigInput;

  execute(): void {
    this.after ??= this.apply(structuredClone(this.before));
    this.store.setConfig(this.after, "edit");
  }

  undo(): void {
    this.store.setConfig(this.before, "undo");
  }

  abstract toJSON(): unknown;
}

/** A building edge's detail (and the face its axis 1 lies in), as an override: the
 *  building view's one edit (the edges panel's detail choice and its axis-1 flip). */
export class OverrideEdgeCommand extends BuildingConfigCommand {
  readonly name = "Assign edge detail";
  constructor(
    store: BuildingStore,
    private entry: EdgeAssign,
  ) {
    super(store);
  }
  protected apply(c: BuildingConfigInput): BuildingConfigInput {
    return withOverride(c, this.entry);
  }
  toJSON(): unknown {
    return {
      type: "OverrideEdge",
      edge: this.entry.edge,
      detail: this.entry.detail,
      axis1_face: this.entry.axis1_face,
    };
  }
}

/** Undo / redo stacks. */
export class History {
  private done: Command[] = [];
  private undone: Command[] = [];

  execute(cmd: Command): void {
    cmd.execute();
    this.done.push(cmd);
    this.undone = [];
  }

  undo(): boolean {
    const cmd = this.done.pop();
    if (!cmd) return false;
    cmd.undo();
    this.undone.push(cmd);
    return true;
  }

  redo(): boolean {
    const cmd = this.undone.pop();
    if (!cmd) return false;
    cmd.execute();
    this.done.push(cmd);
    return true;
  }

  /** Forget both stacks (a new document opened: undo does not reach into the old one). */
  clear(): void {
    this.done = [];
    this.undone = [];
  }

  canUndo(): boolean {
    return this.done.length > 0;
  }
  canRedo(): boolean {
    return this.undone.length > 0;
  }

  toJSON(): unknown {
    return { done: this.done.map((c) => c.toJSON()), undone: this.undone.map((c) => c.toJSON()) };
  }
}
