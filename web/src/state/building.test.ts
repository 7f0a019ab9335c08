import { describe, expect, it } from "vitest";
import { BuildingStore, defaultBuildingConfig, detailLabel, withOverride } from "./building";
import { History, OverrideEdgeCommand } from "./commands";
import { decodeBuildingHash, encodeBuildingHash } from "../io/buildingShare";
import { MAX_LINK_CHARS, ShareLinkError } from "../io/share";

describe("building configuration edits", () => {
  it("one override per edge, the newest wins, the reason is not written", () => {
    let c = defaultBuildingConfig("box.obj");
    c = withOverride(c, { edge: 3, detail: "library:eave", axis1_face: 1, reason: "x" });
    c = withOverride(c, { edge: 1, detail: null, axis1_face: 0 });
    c = withOverride(c, { edge: 3, detail: "library:parapet", axis1_face: 2 });
    expect(c.overrides).toEqual([
      { edge: 1, detail: null, axis1_face: 0 },
      { edge: 3, detail: "library:parapet", axis1_face: 2 },
    ]);
    expect(defaultBuildingConfig("box.obj").overrides).toEqual([]);
  });

  it("the effective assignment puts the configuration's overrides over the core's answer", () => {
    const s = new BuildingStore();
    s.plan = { assign: [0, 1, 2].map((edge) => ({ edge, detail: "library:ridge", axis1_face: 0 })) } as never;
    s.config = withOverride(defaultBuildingConfig("m.obj"), { edge: 2, detail: null, axis1_face: 1 });
    expect(s.effectiveAssign().map((a) => detailLabel(a.detail))).toEqual(["ridge", "ridge", "none"]);
  });
});

describe("building share links", () => {
  const link = {
    config: withOverride(defaultBuildingConfig("box.obj"), { edge: 0, detail: "library:eave", axis1_face: 1 }),
    model: { file: "box.obj", obj: "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" },
  };

  it("round-trips the configuration and the model, and equal buildings give equal links", async () => {
    const hash = await encodeBuildingHash(link);
    expect(hash.startsWith("#b=")).toBe(true);
    expect(await decodeBuildingHash(hash)).toEqual(link);
    expect(await encodeBuildingHash(JSON.parse(JSON.stringify(link)))).toBe(hash);
  });

  it("refuses damaged, foreign and oversized links with a reason", async () => {
    const hash = await encodeBuildingHash(link);
    await expect(decodeBuildingHash(hash.slice(0, hash.length - 10))).rejects.toBeInstanceOf(ShareLinkError);
    const foreign = await encodeBuildingHash({
      ...link,
      config: { ...link.config, format: "cornerfold-building/9" },
    }).catch(() => null);
    if (foreign) await expect(decodeBuildingHash(foreign)).rejects.toThrow(/another version/);
    await expect(decodeBuildingHash("#b=" + "A".repeat(MAX_LINK_CHARS + 1))).rejects.toThrow(/too long/);
    // A model too large for a link is refused when the link is made, not cut.
    const noise = Array.from({ length: 60000 }, (_, i) => `v ${(i * 7919) % 10007} ${(i * 104729) % 10009} ${i}`).join(
      "\n",
    );
    await expect(encodeBuildingHash({ ...link, model: { file: "big.obj", obj: noise } })).rejects.toThrow(
      /export the configuration/,
    );
  });
});

describe("building edits as commands", () => {
  function store(): { s: BuildingStore; reasons: string[] } {
    const s = new BuildingStore();
    s.config = defaultBuildingConfig("box.obj");
    const reasons: string[] = [];
    s.signals.configChanged.add((r) => reasons.push(r));
    return { s, reasons };
  }
  const overrides = (s: BuildingStore) => (s.config?.overrides ?? []).map((o) => [o.edge, o.detail, o.axis1_face]);

  it("undo and redo walk every override back and forth exactly", () => {
    const { s, reasons } = store();
    const h = new History();
    h.execute(new OverrideEdgeCommand(s, { edge: 3, detail: "library:eave", axis1_face: 1 }));
    h.execute(new OverrideEdgeCommand(s, { edge: 1, detail: null, axis1_face: 0 }));
    h.execute(new OverrideEdgeCommand(s, { edge: 3, detail: "library:eave", axis1_face: 2 }));
    const last = structuredClone(s.config);
    expect(overrides(s)).toEqual([
      [1, null, 0],
      [3, "library:eave", 2],
    ]);
    expect(h.undo()).toBe(true);
    expect(overrides(s)).toEqual([
      [3, "library:eave", 1],
      [1, null, 0],
    ]);
    expect(h.undo()).toBe(true);
    expect(h.undo()).toBe(true);
    expect(s.config).toEqual(defaultBuildingConfig("box.obj"));
    expect(h.undo()).toBe(false);
    expect(h.canRedo()).toBe(true);
    expect(h.redo()).toBe(true);
    expect(overrides(s)).toEqual([[3, "library:eave", 1]]);
    expect(h.redo() && h.redo()).toBe(true);
    expect(s.config).toEqual(last);
    expect(h.redo()).toBe(false);
    // every change told the view to re-solve, an undo as "undo"
    expect(reasons).toEqual(["edit", "edit", "edit", "undo", "undo", "undo", "edit", "edit", "edit"]);
  });

  it("a new edit after an undo drops what could be redone; the history names its edits", () => {
    const { s } = store();
    const h = new History();
    h.execute(new OverrideEdgeCommand(s, { edge: 0, detail: "library:ridge", axis1_face: 0 }));
    h.undo();
    h.execute(new OverrideEdgeCommand(s, { edge: 2, detail: "library:parapet", axis1_face: 1 }));
    expect(h.canRedo()).toBe(false);
    expect(overrides(s)).toEqual([[2, "library:parapet", 1]]);
    expect(h.toJSON()).toEqual({
      done: [{ type: "OverrideEdge", edge: 2, detail: "library:parapet", axis1_face: 1 }],
      undone: [],
    });
    h.clear();
    expect(h.canUndo() || h.canRedo()).toBe(false);
  });

  it("an edit needs a configuration", () => {
    expect(() => new OverrideEdgeCommand(new BuildingStore(), { edge: 0, detail: null, axis1_face: 0 })).toThrow(
      /open a model first/,
    );
  });
});
