// Share links: `#c=` + base64url(deflate-raw(configuration JSON)) via the browser's
// CompressionStream (SPEC "File formats"). Decoding never trusts the link: the encoded
// length is capped, the inflated size is capped while streaming (a small link must not
// inflate into gigabytes), the text must be UTF-8 JSON of the right format version.

import { canonicalJson, normaliseConfig, shapeProblem } from "../state/config";
import { CORNER_FORMAT, type CornerConfig } from "../state/types";

/** Longest `#c=` payload accepted (characters of base64url). */
export const MAX_LINK_CHARS = 64 * 1024;
/** Largest inflated configuration accepted (bytes). */
export const MAX_CONFIG_BYTES = 1024 * 1024;

export const HASH_PREFIX = "#c=";

export type ShareLinkProblem = "damaged" | "foreign" | "oversized";

export class ShareLinkError extends Error {
  constructor(
    readonly problem: ShareLinkProblem,
    message: string,
  ) {
    super(message);
    this.name = "ShareLinkError";
  }
}

export function base64urlEncode(bytes: Uint8Array): string {
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) {
    bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

export function base64urlDecode(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text) || text.length % 4 === 1) {
    throw new ShareLinkError("damaged", "the link is damaged (it contains characters a cornerfold link never has)");
  }
  const b64 = text.replace(/-/g, "+").replace(/_/g, "/") + "===".slice((text.length + 3) % 4);
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

export async function pipeThrough(
  bytes: Uint8Array,
  stream: GenerateTransformStream,
  cap: number,
): Promise<Uint8Array> {
  const reader = new Blob([bytes as BlobPart]).stream().pipeThrough(stream).getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.byteLength;
    if (total > cap) {
      await reader.cancel().catch(() => undefined);
      throw new ShareLinkError(
        "oversized",
        `the link's configuration is larger than ${cap / 1024} KiB once unpacked; it was not opened`,
      );
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let o = 0;
  for (const c of chunks) {
    out.set(c, o);
    o += c.byteLength;
  }
  return out;
}

export type GenerateTransformStream = TransformStream<Uint8Array, Uint8Array>;

/** The hash (`#c=…`) that carries `config`. Keys are sorted so equal configurations give equal links. */
export async function encodeShareHash(config: CornerConfig): Promise<string> {
  const json = new TextEncoder().encode(canonicalJson(config));
  const packed = await pipeThrough(json, new CompressionStream("deflate-raw") as GenerateTransformStream, Infinity);
  return HASH_PREFIX + base64urlEncode(packed);
}

/**
 * A link's payload (after its `#c=` / `#b=` prefix) back to the bytes it packed: refused
 * when longer than MAX_LINK_CHARS, inflated under the MAX_CONFIG_BYTES cap.
 */
export async function unpackPayload(payload: string): Promise<Uint8Array> {
  if (payload.length > MAX_LINK_CHARS) {
    throw new ShareLinkError(
      "oversized",
      `the link is too long (${payload.length} characters; at most ${MAX_LINK_CHARS}); it was not opened`,
    );
  }
  const packed = base64urlDecode(payload);
  try {
    return await pipeThrough(
      packed,
      new DecompressionStream("deflate-raw") as GenerateTransformStream,
      MAX_CONFIG_BYTES,
    );
  } catch (e) {
    if (e instanceof ShareLinkError) throw e;
    throw new ShareLinkError(
      "damaged",
      "the link is damaged (its data does not unpack); it may have been cut off when copied",
    );
  }
}

/** Is this hash a configuration link at all? */
export function isShareHash(hash: string): boolean {
  return hash.startsWith(HASH_PREFIX);
}

/** Read a configuration from a `#c=` hash; throws `ShareLinkError` with a user-facing message. */
export async function decodeShareHash(hash: string): Promise<CornerConfig> {
  if (!isShareHash(hash)) throw new ShareLinkError("damaged", "the link does not carry a cornerfold configuration");
  const raw = await unpackPayload(hash.slice(HASH_PREFIX.length));
  let text: string;
  try {
    text = new TextDecoder("utf-8", { fatal: true }).decode(raw);
  } catch {
    throw new ShareLinkError("damaged", "the link is damaged (its data is not text)");
  }
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    throw new ShareLinkError("damaged", "the link is damaged (its configuration is not valid JSON)");
  }
  const fmt = value && typeof value === "object" ? (value as { format?: unknown }).format : undefined;
  if (typeof fmt === "string" && fmt.startsWith("cornerfold-corner/") && fmt !== CORNER_FORMAT) {
    throw new ShareLinkError(
      "foreign",
      `the link was made by another version of cornerfold (format "${fmt}"; this page reads "${CORNER_FORMAT}")`,
    );
  }
  const problem = shapeProblem(value);
  if (problem) throw new ShareLinkError("damaged", `the link's configuration is not usable: ${problem}`);
  return normaliseConfig(value);
}
