// Colours of the building mesh, per triangle: by role (corner pieces, edge sweeps, face
// interiors) or by detail (the detail of the building edge a piece belongs to). Pure (a
// lookup over the core's piece table, no geometry), so vitest checks it.

import type { EdgeAssign, MeshPiece, PieceRole } from "../core/core.js";
import type { ColourBy } from "../state/building";
import { detailLabel } from "../state/building";

export const ROLE_COLOURS = { corner: 0xe39b3b, edge_sweep: 0x5b8fc7, face_interior: 0xd8d3c4 } as const;
export const ROLE_LABELS = {
  corner: "corner pieces",
  edge_sweep: "edge sweeps",
  face_interior: "face interiors",
} as const;
const DETAIL_PALETTE = [0x4e79a7, 0x59a14f, 0xe15759, 0xb07aa1, 0x76b7b2, 0x9c755f, 0xedc948, 0xff9da7, 0xbab0ac];
const PLAIN = 0xd8d3c4;
const UNKNOWN = 0xaaaaaa;

export interface ColourInput {
  trianglePiece: Uint32Array;
  pieces: MeshPiece[];
  roles: PieceRole[];
  assign: EdgeAssign[];
}

/** The building edge a piece belongs to, if any (face interiors belong to none). In the
 *  building mesh the core gives every piece its building edge (`owner_edge`). */
export function pieceEdge(input: ColourInput, piece: number): number | null {
  const role = input.roles[piece];
  if (!role || role.role === "face_interior") return null;
  if (role.role === "edge_sweep") return role.edge;
  return input.pieces[piece]?.owner_edge ?? null;
}

/** Detail names in first-use order, each with its colour (the legend). */
export function detailLegend(assign: EdgeAssign[]): { name: string; colour: number }[] {
  const names: string[] = [];
  for (const a of assign) {
    const n = detailLabel(a.detail);
    if (a.detail !== null && !names.includes(n)) names.push(n);
  }
  return names.map((name, i) => ({ name, colour: DETAIL_PALETTE[i % DETAIL_PALETTE.length]! }));
}

/** One colour (0xRRGGBB) per triangle. */
export function triangleColours(input: ColourInput, by: ColourBy): Uint32Array {
  const n = input.trianglePiece.length;
  const out = new Uint32Array(n);
  const legend = new Map(detailLegend(input.assign).map((l) => [l.name, l.colour]));
  const perPiece = input.roles.map((role, p) => {
    if (by === "role") return ROLE_COLOURS[role.role];
    if (role.role === "face_interior") return PLAIN;
    const edge = pieceEdge(input, p);
    const a = edge === null ? undefined : input.assign[edge];
    return a && a.detail !== null ? (legend.get(detailLabel(a.detail)) ?? UNKNOWN) : UNKNOWN;
  });
  for (let t = 0; t < n; t++) out[t] = perPiece[input.trianglePiece[t]!] ?? UNKNOWN;
  return out;
}
