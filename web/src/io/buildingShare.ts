// Share links for a building: `#b=` + base64url(deflate-raw(JSON)) of the building
// configuration together with the conceptual model's OBJ text (the configuration only
// names its model; a link must open on its own). The caps of corner links apply: the
// encoded length and the inflated size (share.ts). Decoding never trusts the link.

import { BUILDING_FORMAT } from "../state/building";
import type { BuildingConfigInput } from "../state/types";
import {
  base64urlEncode,
  MAX_CONFIG_BYTES,
  MAX_LINK_CHARS,
  pipeThrough,
  ShareLinkError,
  unpackPayload,
  type GenerateTransformStream,
} from "./share";

export const BUILDING_HASH_PREFIX = "#b=";

/** What a building link carries. */
export interface BuildingLink {
  config: BuildingConfigInput;
  model: { file: string; obj: string };
}

export function isBuildingHash(hash: string): boolean {
  return hash.startsWith(BUILDING_HASH_PREFIX);
}

/** Keys sorted, so equal buildings give equal links. */
function canonical(value: unknown): string {
  return JSON.stringify(value, (_k, v: unknown) =>
    v && typeof v === "object" && !Array.isArray(v)
      ? Object.fromEntries(Object.entries(v as Record<string, unknown>).sort(([a], [b]) => (a < b ? -1 : 1)))
      : v,
  );
}

/** The `#b=` hash; throws `ShareLinkError("oversized")` when the link would exceed the cap. */
export async function encodeBuildingHash(link: BuildingLink): Promise<string> {
  const json = new TextEncoder().encode(canonical(link));
  if (json.byteLength > MAX_CONFIG_BYTES) {
    throw new ShareLinkError(
      "oversized",
      `the building and its model are ${(json.byteLength / 1024).toFixed(0)} KiB; a link carries at most ${MAX_CONFIG_BYTES / 1024} KiB: export the configuration and the model instead`,
    );
  }
  const packed = await pipeThrough(json, new CompressionStream("deflate-raw") as GenerateTransformStream, Infinity);
  const payload = base64urlEncode(packed);
  if (payload.length > MAX_LINK_CHARS) {
    throw new ShareLinkError(
      "oversized",
      `the link would be ${payload.length} characters (at most ${MAX_LINK_CHARS}): export the configuration and the model instead`,
    );
  }
  return BUILDING_HASH_PREFIX + payload;
}

export async function decodeBuildingHash(hash: string): Promise<BuildingLink> {
  if (!isBuildingHash(hash)) throw new ShareLinkError("damaged", "the link does not carry a cornerfold building");
  const raw = await unpackPayload(hash.slice(BUILDING_HASH_PREFIX.length));
  let value: unknown;
  try {
    value = JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(raw));
  } catch {
    throw new ShareLinkError("damaged", "the link is damaged (its building is not valid JSON text)");
  }
  const v = value as Partial<BuildingLink> | null;
  const fmt = v?.config && typeof v.config === "object" ? (v.config as { format?: unknown }).format : undefined;
  if (typeof fmt === "string" && fmt.startsWith("cornerfold-building/") && fmt !== BUILDING_FORMAT) {
    throw new ShareLinkError(
      "foreign",
      `the link was made by another version of cornerfold (format "${fmt}"; this page reads "${BUILDING_FORMAT}")`,
    );
  }
  if (fmt !== BUILDING_FORMAT || typeof v?.model?.file !== "string" || typeof v.model.obj !== "string") {
    throw new ShareLinkError(
      "damaged",
      `the link's building is not usable: it needs a "${BUILDING_FORMAT}" configuration and the model's OBJ text`,
    );
  }
  // The core reads the configuration itself (parseBuildingConfig) before it is used.
  return { config: v.config as BuildingConfigInput, model: { file: v.model.file, obj: v.model.obj } };
}
