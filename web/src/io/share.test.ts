import { describe, expect, it } from "vitest";
import {
  base64urlDecode,
  base64urlEncode,
  decodeShareHash,
  encodeShareHash,
  MAX_CONFIG_BYTES,
  MAX_LINK_CHARS,
  ShareLinkError,
} from "./share";
import type { CornerConfig } from "../state/types";

const cube: CornerConfig = {
  format: "cornerfold-corner/1",
  skeleton: {
    top: [0, 0, 0],
    edges: [
      [-1, 0, 0],
      [0, -1, 0],
      [0, 0, -1],
    ],
  },
  details: ["library:parapet", { format: "cornerfold-detail/1", name: "<img src=x onerror=alert(1)>", contours: [] }],
  assign: [0, { detail: 1, mirror: true }, 0],
  params: { T: 0.02, alpha_deg: 25, score_field: "x2+y2", cap: "fan", d: 1.5 },
  step: 3,
};

async function deflate(bytes: Uint8Array): Promise<Uint8Array> {
  const buf = await new Response(
    new Blob([bytes as BlobPart]).stream().pipeThrough(new CompressionStream("deflate-raw")),
  ).arrayBuffer();
  return new Uint8Array(buf);
}

async function problemOf(hash: string): Promise<string> {
  try {
    await decodeShareHash(hash);
  } catch (e) {
    if (e instanceof ShareLinkError) return e.problem;
    throw e;
  }
  return "none";
}

describe("share links", () => {
  it("base64url round-trips every byte value without padding or + /", () => {
    const bytes = new Uint8Array(256).map((_, i) => i);
    const text = base64urlEncode(bytes);
    expect(text).toMatch(/^[A-Za-z0-9_-]+$/);
    expect([...base64urlDecode(text)]).toEqual([...bytes]);
  });

  it("round-trips a configuration with embedded details and the step", async () => {
    const hash = await encodeShareHash(cube);
    expect(hash.startsWith("#c=")).toBe(true);
    expect(await decodeShareHash(hash)).toEqual(cube);
  });

  it("fills defaulted params so a minimal link reads as the full configuration", async () => {
    const minimal = { format: cube.format, skeleton: cube.skeleton, details: ["library:eave"], assign: [0, 0, 0] };
    const json = new TextEncoder().encode(JSON.stringify(minimal));
    const hash = "#c=" + base64urlEncode(await deflate(json));
    const c = await decodeShareHash(hash);
    expect(c.params).toEqual({ T: 0.01, alpha_deg: 20, score_field: "x+y2", cap: "extend" });
  });

  it("names a damaged link: a cut-off link, foreign characters, garbage", async () => {
    const hash = await encodeShareHash(cube);
    expect(await problemOf(hash.slice(0, hash.length - 10))).toBe("damaged");
    expect(await problemOf(hash.slice(0, 20))).toBe("damaged");
    expect(await problemOf("#c=" + "Zm9v".repeat(8))).toBe("damaged");
    expect(await problemOf("#c=abc$def")).toBe("damaged");
  });

  it("never opens a flipped character as the original (deflate-raw has no checksum: a flip either fails or reads differently)", async () => {
    const hash = await encodeShareHash(cube);
    for (let k = 3; k < hash.length; k += 7) {
      const flipped = hash.slice(0, k) + (hash[k] === "A" ? "B" : "A") + hash.slice(k + 1);
      const out = await decodeShareHash(flipped).catch((e: unknown) => e);
      if (out instanceof ShareLinkError) continue;
      expect(out).not.toEqual(cube);
    }
  });

  it("names a foreign version", async () => {
    const json = new TextEncoder().encode(JSON.stringify({ ...cube, format: "cornerfold-corner/7" }));
    expect(await problemOf("#c=" + base64urlEncode(await deflate(json)))).toBe("foreign");
  });

  it("refuses an over-long link before decoding it", async () => {
    expect(await problemOf("#c=" + "A".repeat(MAX_LINK_CHARS + 4))).toBe("oversized");
  });

  it("stops inflating a small link that would unpack past the cap", async () => {
    const bomb = new Uint8Array(MAX_CONFIG_BYTES * 4).fill(32); // 4 MiB of spaces
    const packed = await deflate(bomb);
    const hash = "#c=" + base64urlEncode(packed);
    expect(hash.length).toBeLessThan(MAX_LINK_CHARS); // small enough to pass the first check
    expect(await problemOf(hash)).toBe("oversized");
  });
});
