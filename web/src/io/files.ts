// What a dropped or picked file is, read without trusting it: an OBJ model (faces), an
// OBJ detail (`l` polylines only), a DXF detail, a detail JSON, a configuration JSON.
// Parsing proper happens in the core (worker); this only routes and caps sizes.

export const MAX_FILE_BYTES = 64 * 1024 * 1024;

export type FileKind = "model" | "city" | "detail" | "config" | "unknown";

export interface Classified {
  kind: FileKind;
  /** Why, when unknown (shown to the user). */
  reason?: string;
}

/** Classify by name and content. */
export function classify(name: string, text: string): Classified {
  const lower = name.toLowerCase();
  if (lower.endsWith(".dxf")) return { kind: "detail" };
  if (lower.endsWith(".obj")) {
    // A model has faces; a detail is polylines only (one `o`/`g` per contour).
    if (/^\s*f\s/m.test(text)) return { kind: "model" };
    if (/^\s*l\s/m.test(text)) return { kind: "detail" };
    return { kind: "model" }; // the reader names what is missing
  }
  // CityJSON (`.city.json`) and CityJSONSeq (`.city.jsonl`, `.jsonl`): a city model
  if (lower.endsWith(".city.json") || lower.endsWith(".jsonl")) return { kind: "city" };
  if (lower.endsWith(".json") && /"type"\s*:\s*"CityJSON"/.test(text.slice(0, 4096))) return { kind: "city" };
  if (lower.endsWith(".json")) {
    const m = /"format"\s*:\s*"(cornerfold-[a-z]+)\//.exec(text.slice(0, 4096));
    if (m?.[1] === "cornerfold-detail" || lower.endsWith(".detail.json")) return { kind: "detail" };
    return { kind: "config" };
  }
  return {
    kind: "unknown",
    reason:
      "cornerfold reads OBJ and CityJSON models, details (.detail.json, OBJ polylines, DXF) and configurations (.json)",
  };
}

/** Read a file as text, refusing files too large to be a model (a 50 MB garbage file…). */
export async function readText(file: File): Promise<string> {
  if (file.size > MAX_FILE_BYTES) {
    throw new Error(
      `${file.name}: the file is ${(file.size / 1048576).toFixed(1)} MB; cornerfold reads files up to ${MAX_FILE_BYTES / 1048576} MB`,
    );
  }
  return await file.text();
}

/** Line and column of a JSON.parse error (V8 gives a position or "line L column C"). */
export function jsonErrorPlace(text: string, error: unknown): string {
  const msg = error instanceof Error ? error.message : String(error);
  const lc = /line (\d+) column (\d+)/.exec(msg);
  if (lc) return `line ${lc[1]}, column ${lc[2]}`;
  const pos = /position (\d+)/.exec(msg);
  if (pos) {
    const p = Number(pos[1]);
    const before = text.slice(0, p);
    const line = before.split("\n").length;
    return `line ${line}, column ${p - before.lastIndexOf("\n")}`;
  }
  return "document";
}
