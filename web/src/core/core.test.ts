// The real WASM core, loaded in Node: what the bindings promise the UI.
import { spawnSync } from "node:child_process";
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "./core.js";
import { CoreError, parseErrorMessage } from "./errors.js";
import { loadCoreNode } from "./load-node.js";
import { LIBRARY_NAMES } from "../state/defaultConfig.js";

const ROOT = fileURLToPath(new URL("../../..", import.meta.url));

const CUBE = {
  format: "cornerfold-corner/1",
  skeleton: {
    top: [0, 0, 0],
    edges: [
      [-1, 0, 0],
      [0, -1, 0],
      [0, 0, -1],
    ],
  },
  details: ["library:parapet"],
  assign: [0, 0, 0],
};

/** The error a call throws (fails the test when it does not throw). */
function thrown(call: () => unknown): CoreError {
  try {
    call();
  } catch (e) {
    if (e instanceof CoreError) return e;
    throw new Error(`expected a CoreError, got ${String(e)}`);
  }
  throw new Error("expected the call to throw");
}

/** Deep equality with numbers compared to an absolute tolerance. */
function expectClose(actual: unknown, expected: unknown, tol: number, path: string): void {
  if (typeof expected === "number") {
    expect(typeof actual, path).toBe("number");
    expect(Math.abs((actual as number) - expected), path).toBeLessThanOrEqual(tol);
  } else if (expected !== null && typeof expected === "object") {
    expect(actual !== null && typeof actual === "object", path).toBe(true);
    const a = actual as Record<string, unknown>;
    const e = expected as Record<string, unknown>;
    expect(Object.keys(a).sort(), path).toEqual(Object.keys(e).sort());
    for (const k of Object.keys(e)) expectClose(a[k], e[k], tol, `${path}.${k}`);
  } else {
    expect(actual, path).toEqual(expected);
  }
}

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

describe("the core in Node", () => {
  it("reports the workspace version", () => {
    const toml = readFileSync(join(ROOT, "Cargo.toml"), "utf8");
    const version = /\[workspace\.package\][^[]*?\nversion\s*=\s*"([^"]+)"/.exec(toml)?.[1];
    expect(version).toBeDefined();
    expect(core.version()).toBe(version);
  });

  it("normalises a configuration, filling in the documented defaults", () => {
    const config = core.parseCornerConfig(JSON.stringify(CUBE), "cube.json");
    // docs/formats.md: T = 0.01 m, α = 20°, score field x+y², cap "extend".
    expect(config.params).toEqual({ T: 0.01, alpha_deg: 20, score_field: "x+y2", cap: "extend" });
    expect(config.assign).toEqual([0, 0, 0]);
  });

  it("names file, line and column of malformed JSON, as bad input", () => {
    const e = thrown(() => core.parseCornerConfig('{\n  "format": "cornerfold-corner/1",\n  oops\n}', "broken.json"));
    expect(e.kind).toBe("bad_input");
    expect(e.message).toMatch(/^broken\.json: line 3, column 3: /);
  });

  it("rejects a foreign format version before composing or solving", () => {
    const foreign = JSON.stringify({ ...CUBE, format: "cornerfold-corner/9" });
    for (const call of [() => core.composeCorner(foreign, "f.json"), () => core.solveCorner(foreign, "f.json")]) {
      const e = thrown(call);
      expect(e.kind).toBe("bad_input");
      expect(e.message).toContain('f.json: format: expected "cornerfold-corner/1"');
    }
  });

  it("gives a detail file error the file name", () => {
    const e = thrown(() => core.parseDetail("[1, 2", "eave.detail.json"));
    expect(e.kind).toBe("bad_input");
    expect(e.message).toMatch(/^eave\.detail\.json: line 1, column 5: /);
  });

  /** The native CLI's answer for a configuration: its JSON summary and its OBJ export. */
  function nativeSolve(config: string): {
    summary: { vertices: number; triangles: number; steps: number; hash: string };
    obj: string;
  } {
    const dir = mkdtempSync(join(tmpdir(), "cornerfold-"));
    try {
      const path = join(dir, "cube.json");
      writeFileSync(path, config);
      const args = ["run", "-q", "-p", "cornerfold-cli", "--", "solve", path, "--obj", join(dir, "cube.obj")];
      const cli = spawnSync("cargo", args, { cwd: ROOT, encoding: "utf8" });
      if (cli.status !== 0) throw new Error(`cornerfold solve failed: ${cli.stderr}`);
      return { summary: JSON.parse(cli.stdout), obj: readFileSync(join(dir, "cube.obj"), "utf8") };
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }

  const lines = (obj: string, prefix: string) => obj.split("\n").filter((l) => l.startsWith(prefix));
  const facesPerGroup = (obj: string) => {
    const counts: [string, number][] = [];
    for (const l of obj.split("\n")) {
      if (l.startsWith("g ")) counts.push([l.slice(2), 0]);
      else if (l.startsWith("f ") && counts.length > 0) (counts[counts.length - 1] as [string, number])[1] += 1;
    }
    return counts;
  };
  const numbers = (obj: string, prefix: string) => lines(obj, prefix).flatMap((l) => l.split(" ").slice(1).map(Number));

  it("solves the parapet cube as the native CLI does: same counts, triangles and vertices", () => {
    const config = JSON.stringify(CUBE);
    const solved = core.solveCorner(config, "cube.json");
    const native = nativeSolve(config);
    expect(solved.positions.length).toBe(3 * native.summary.vertices);
    expect(solved.triangles.length).toBe(3 * native.summary.triangles);
    expect(solved.log.steps.length).toBe(native.summary.steps);
    // The documented layout: every index in range, one piece per triangle.
    expect(solved.trianglePiece.length).toBe(native.summary.triangles);
    expect(Math.max(...solved.triangles)).toBeLessThan(native.summary.vertices);
    expect(Math.max(...solved.trianglePiece)).toBeLessThan(solved.pieces.length);
    expect(solved.report.failures).toEqual([]);
    expect(solved.report.triangles).toBe(native.summary.triangles);
    // The exports hold the same mesh: the same groups with as many faces, the vertices to
    // 1e-12 m. (Which diagonal splits a planar quad may differ: see the next test.)
    const obj = core.exportObj(config, "cube.json");
    expect(facesPerGroup(obj)).toEqual(facesPerGroup(native.obj));
    const wasmV = numbers(obj, "v ");
    const nativeV = numbers(native.obj, "v ");
    expect(wasmV).toHaveLength(nativeV.length);
    expect(Math.max(...wasmV.map((x, k) => Math.abs(x - (nativeV[k] ?? NaN))))).toBeLessThan(1e-12);
    expect(Array.from(solved.positions)).toEqual(wasmV);
    const glb = core.exportGlb(config, "cube.json");
    expect(new TextDecoder().decode(glb.subarray(0, 4))).toBe("glTF");
    expect(new DataView(glb.buffer, glb.byteOffset).getUint32(8, true)).toBe(glb.length);
  }, 180_000);

  // SPEC: "the same input gives a bit-identical mesh natively and in WASM". The core's
  // elementary functions go through geom::DetMath (libm on both targets) for this.
  it("gives the bit-identical mesh natively and in WASM", () => {
    const config = JSON.stringify(CUBE);
    expect(core.solveCorner(config, "cube.json").hash).toBe(nativeSolve(config).summary.hash);
  }, 180_000);

  it("composes a configuration into one collection per face and θ per edge", () => {
    const composition = core.composeCorner(JSON.stringify(CUBE), "cube.json");
    expect(composition.collections).toHaveLength(3);
    // A cube corner: every pair of faces meets at 90° (eq. 6.3).
    for (const theta of composition.theta_deg) expect(theta).toBeCloseTo(90, 9);
  });
});

describe("details", () => {
  it("lists exactly the library files in public/library", () => {
    const files = readdirSync(join(ROOT, "public", "library"))
      .filter((f) => f.endsWith(".detail.json"))
      .map((f) => f.slice(0, -".detail.json".length));
    expect([...core.libraryNames()].sort()).toEqual(files.sort());
  });

  it("the page's fallback list (used when the core's list cannot be read) names the same details", () => {
    expect([...LIBRARY_NAMES].sort()).toEqual([...core.libraryNames()].sort());
  });

  it("reads a library file as its library entry, and writes it back", () => {
    for (const name of core.libraryNames()) {
      const text = readFileSync(join(ROOT, "public", "library", `${name}.detail.json`), "utf8");
      const parsed = core.parseDetail(text, `${name}.detail.json`);
      expect(parsed).toEqual(core.libraryDetail(name));
      // Reading normalises (classification, regularisation): written and read again, the
      // same detail comes back up to rounding.
      expectClose(core.parseDetail(core.writeDetail(parsed), "again.detail.json"), parsed, 1e-12, name);
    }
  });

  it("names an unknown library detail", () => {
    const e = thrown(() => core.libraryDetail("no-such-detail"));
    expect(e.kind).toBe("bad_input");
    expect(e.message).toContain("no-such-detail");
  });
});

describe("skeleton extraction", () => {
  const box = readFileSync(join(ROOT, "public", "models", "box.obj"));

  it("finds the eight corners of the 10 × 8 × 6 m box, three edges each", () => {
    const { skeleton } = core.extractSkeleton(new Uint8Array(box), "box.obj");
    expect(skeleton.corners).toHaveLength(8);
    expect(skeleton.edges).toHaveLength(12);
    const tops = skeleton.corners.map((c) => c.skeleton.top.map((x) => Math.round(x * 1e6) / 1e6).join(" ")).sort();
    const expected = [];
    for (const x of [0, 10]) for (const y of [0, 8]) for (const z of [0, 6]) expected.push(`${x} ${y} ${z}`);
    expect(tops).toEqual(expected.sort());
    for (const c of skeleton.corners) expect(c.skeleton.edges).toHaveLength(3);
    expect(skeleton.size).toBeCloseTo(Math.sqrt(10 ** 2 + 8 ** 2 + 6 ** 2), 9);
  });

  it("scales a model drawn in centimetres", () => {
    const { skeleton } = core.extractSkeleton(new Uint8Array(box), "box.obj", "cm");
    expect(skeleton.size).toBeCloseTo(Math.sqrt(200) / 100, 9);
  });

  it("names the file and line of a broken OBJ", () => {
    const broken = new TextEncoder().encode("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 nine\n");
    const e = thrown(() => core.extractSkeleton(broken, "broken.obj"));
    expect(e.kind).toBe("bad_input");
    expect(e.message).toMatch(/broken\.obj.*line 4/);
  });
});

describe("error messages", () => {
  it("split the kind prefix of the bindings", () => {
    expect(parseErrorMessage("unsolvable: face 2: rule ILP: no room")).toEqual({
      kind: "unsolvable",
      message: "face 2: rule ILP: no room",
    });
    expect(parseErrorMessage("not_implemented: x\ny")).toEqual({ kind: "not_implemented", message: "x\ny" });
    // A message without a known prefix is a bug of ours, not the user's.
    expect(parseErrorMessage("bad: thing")).toEqual({ kind: "internal", message: "bad: thing" });
  });
});
