// Every change to the edited detail is a command with execute / undo / toJSON (as
// web/src/state/commands.ts for the corner): it keeps the whole document before and after
// (a detail is small), so undo restores it exactly; toJSON says the edit in the detail's
// own vocabulary. An edit the document cannot take throws `EditError` before anything
// changes (the caller shows the message at its place).

import type { Command } from "../state/commands";
import type { Contour } from "../core/core.js";
import type { Vec2 } from "../state/types.js";
import {
  addContour,
  cloneDoc,
  deleteContour,
  deletePoint,
  insertPoint,
  movePoint,
  renameDoc,
  setClasses,
  type ClassPatch,
  type EditorDoc,
} from "./doc";

/** What the commands change: the editor store implements it. */
export interface DocHolder {
  doc: EditorDoc;
  setDoc(doc: EditorDoc, reason: "edit" | "undo"): void;
}

abstract class DocCommand implements Command {
  abstract readonly name: string;
  private readonly before: EditorDoc;
  private after: EditorDoc | null = null;

  constructor(protected holder: DocHolder) {
    this.before = cloneDoc(holder.doc);
  }

  protected abstract apply(doc: EditorDoc): EditorDoc;

  /** Compute the result now, so an impossible edit fails before it enters the history. */
  prepare(): this {
    this.after ??= this.apply(cloneDoc(this.before));
    return this;
  }

  execute(): void {
    this.prepare();
    this.holder.setDoc(cloneDoc(this.after!), "edit");
  }

  undo(): void {
    this.holder.setDoc(cloneDoc(this.before), "undo");
  }

  abstract toJSON(): unknown;
}

export class MovePointCommand extends DocCommand {
  readonly name = "Move point";
  constructor(
    holder: DocHolder,
    private contour: number,
    private point: number,
    private to: Vec2,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return movePoint(d, this.contour, this.point, this.to);
  }
  toJSON(): unknown {
    return { type: "MovePoint", contour: this.contour, point: this.point, to: this.to };
  }
}

export class InsertPointCommand extends DocCommand {
  readonly name = "Insert point";
  constructor(
    holder: DocHolder,
    private contour: number,
    private segment: number,
    private at: Vec2,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return insertPoint(d, this.contour, this.segment, this.at);
  }
  toJSON(): unknown {
    return { type: "InsertPoint", contour: this.contour, segment: this.segment, at: this.at };
  }
}

export class DeletePointCommand extends DocCommand {
  readonly name = "Delete point";
  constructor(
    holder: DocHolder,
    private contour: number,
    private point: number,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return deletePoint(d, this.contour, this.point);
  }
  toJSON(): unknown {
    return { type: "DeletePoint", contour: this.contour, point: this.point };
  }
}

/** A drawn contour, with the classes the core inferred for it (§5.2). */
export class AddContourCommand extends DocCommand {
  readonly name = "Draw contour";
  constructor(
    holder: DocHolder,
    private contour: Contour,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return addContour(d, this.contour);
  }
  toJSON(): unknown {
    return { type: "AddContour", contour: this.contour };
  }
}

export class DeleteContourCommand extends DocCommand {
  readonly name = "Delete contour";
  constructor(
    holder: DocHolder,
    private contour: number,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return deleteContour(d, this.contour);
  }
  toJSON(): unknown {
    return { type: "DeleteContour", contour: this.contour };
  }
}

/** Table 5.2 classes of one segment: orientation, fixed shape and its axis, parent/child, S. */
export class SetClassesCommand extends DocCommand {
  readonly name = "Set classes";
  constructor(
    holder: DocHolder,
    private contour: number,
    private segment: number,
    private patch: ClassPatch,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return setClasses(d, this.contour, this.segment, this.patch);
  }
  toJSON(): unknown {
    // `undefined` (a class removed) is written as null.
    const classes = Object.fromEntries(Object.entries(this.patch).map(([k, v]) => [k, v ?? null]));
    return { type: "SetClasses", contour: this.contour, segment: this.segment, classes };
  }
}

export class RenameCommand extends DocCommand {
  readonly name = "Rename detail";
  constructor(
    holder: DocHolder,
    private to: string,
  ) {
    super(holder);
  }
  protected apply(d: EditorDoc): EditorDoc {
    return renameDoc(d, this.to);
  }
  toJSON(): unknown {
    return { type: "Rename", name: this.to };
  }
}
