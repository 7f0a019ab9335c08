// Messages between the page and the core worker. Every request carries an id; the
// reply carries the same id and either a result or a typed error. The worker also
// speaks unasked: `ready` once the core is loaded, `crashed` when it must be restarted.

import type { Composition, CornerConfig, Detail, ExtractOptions, Extraction, SolvedCorner } from '../core/core.js';
import type { CoreErrorData } from '../core/errors.js';

/** What each request sends (without the id) and what its reply carries. */
export interface Calls {
  version: { args: Record<string, never>; result: string };
  parseConfig: { args: { config: string; file: string }; result: CornerConfig };
  compose: { args: { config: string; file: string }; result: Composition };
  solve: { args: { config: string; file: string }; result: SolvedCorner };
  libraryNames: { args: Record<string, never>; result: string[] };
  library: { args: { name: string }; result: Detail };
  parseDetail: { args: { text: string; file: string }; result: Detail };
  writeDetail: { args: { detail: Detail }; result: string };
  /** Skeleton extraction from an OBJ model (§9.1); `bytes` is moved to the worker when
   *  sent with `request(..., [bytes.buffer])`. */
  extract: { args: { bytes: Uint8Array; file: string; scale?: string; options?: ExtractOptions }; result: Extraction };
  exportObj: { args: { config: string; file: string }; result: string };
  exportGlb: { args: { config: string; file: string }; result: Uint8Array };
  exportIfc: { args: { config: string; file: string }; result: string };
  /** Panics inside the core (tests of the crash path). */
  panicForTest: { args: { message: string }; result: null };
}

export type CallType = keyof Calls;

export type Request = { [T in CallType]: { id: number; type: T } & Calls[T]['args'] }[CallType];

export type Reply =
  | { [T in CallType]: { id: number; type: T; ok: true; result: Calls[T]['result'] } }[CallType]
  | { id: number; type: CallType; ok: false; error: CoreErrorData };

export type Notice = { type: 'ready'; version: string } | { type: 'crashed'; error: CoreErrorData };

export type FromWorker = Reply | Notice;

export function isReply(message: FromWorker): message is Reply {
  return 'id' in message;
}
