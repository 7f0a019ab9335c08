// A display-only reading of an OBJ model for the translucent "conceptual model" layer:
// `v` and `f` lines, polygons fanned. Geometry that matters (extraction of the skeleton,
// §9.1) is the core's; this only draws what the user dropped, so a malformed line is
// skipped here and named by the core's reader.

export interface Preview {
  positions: Float32Array;
  triangles: Uint32Array;
}

/** Read in slices, yielding to the page between them, so a large model never freezes it. */
export async function objPreview(text: string, sliceLines = 20000): Promise<Preview> {
  const pos: number[] = [];
  const tri: number[] = [];
  const lines = text.split("\n");
  for (let i = 0; i < lines.length; i++) {
    if (i % sliceLines === sliceLines - 1) await new Promise((r) => setTimeout(r, 0));
    const line = lines[i]!.trim();
    if (line.startsWith("v ")) {
      const p = line.slice(2).trim().split(/\s+/).slice(0, 3).map(Number);
      if (p.length === 3 && p.every(Number.isFinite)) pos.push(...p);
      else pos.push(0, 0, 0); // keep the numbering; the core reports the line
    } else if (line.startsWith("f ")) {
      const n = pos.length / 3;
      const idx = line
        .slice(2)
        .trim()
        .split(/\s+/)
        .map((tok) => {
          const i = parseInt(tok.split("/")[0] ?? "", 10);
          return i < 0 ? n + i : i - 1;
        });
      if (idx.some((i) => !Number.isInteger(i) || i < 0 || i >= n)) continue;
      for (let k = 1; k + 1 < idx.length; k++) tri.push(idx[0]!, idx[k]!, idx[k + 1]!);
    }
  }
  return { positions: new Float32Array(pos), triangles: new Uint32Array(tri) };
}
