// Which triangles of the corner solution are done, current or still to come at a step
// position, and their colours by owner edge: pure, so vitest checks it.

import type { Mesh, StepLog } from "../state/types";

export const EDGE_COLOURS = [0x4e79a7, 0x59a14f, 0xe15759, 0xb07aa1, 0x76b7b2, 0x9c755f, 0xedc948, 0xbab0ac];
export const HIGHLIGHT = 0xff7f0e;
const NO_OWNER = 0xbbbbbb;

export type Phase = 0 | 1 | 2; // done, current step, future (material index)

export interface MeshLayers {
  /** Non-indexed xyz, three vertices per triangle, sorted by phase. */
  positions: Float32Array;
  colours: Float32Array;
  groups: { start: number; count: number; material: Phase }[];
  counts: [number, number, number];
}

/**
 * Triangles swept by steps before position k are done, those of step k−1 are the
 * current step's (highlighted), later ones are ghosts of what is to come.
 */
export function trianglePhases(mesh: Mesh, log: StepLog, k: number): Phase[] {
  const position = new Map<number, number>();
  log.steps.forEach((s, j) => position.set(s.index, j));
  const phases: Phase[] = [];
  const nt = mesh.triangles.length / 3;
  for (let t = 0; t < nt; t++) {
    const piece = mesh.pieces[mesh.trianglePiece[t] ?? -1];
    const j = piece ? (position.get(piece.step) ?? piece.step) : 0;
    phases.push(j === k - 1 ? 1 : j < k ? 0 : 2);
  }
  return phases;
}

export function meshLayers(mesh: Mesh, log: StepLog, k: number): MeshLayers {
  const phases = trianglePhases(mesh, log, k);
  const order = phases.map((p, t) => [p, t] as const).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const nt = phases.length;
  const positions = new Float32Array(nt * 9);
  const colours = new Float32Array(nt * 9);
  const counts: [number, number, number] = [0, 0, 0];
  order.forEach(([phase, t], o) => {
    counts[phase]++;
    const owner = mesh.pieces[mesh.trianglePiece[t] ?? -1]?.owner_edge;
    const hex = owner === null || owner === undefined ? NO_OWNER : EDGE_COLOURS[owner % EDGE_COLOURS.length]!;
    const rgb = [((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255];
    for (let c = 0; c < 3; c++) {
      const v = mesh.triangles[t * 3 + c]!;
      for (let a = 0; a < 3; a++) {
        positions[o * 9 + c * 3 + a] = mesh.positions[v * 3 + a]!;
        colours[o * 9 + c * 3 + a] = rgb[a]!;
      }
    }
  });
  const groups: MeshLayers["groups"] = [];
  let start = 0;
  ([0, 1, 2] as Phase[]).forEach((p) => {
    if (counts[p]) groups.push({ start: start * 3, count: counts[p] * 3, material: p });
    start += counts[p];
  });
  return { positions, colours, groups, counts };
}

/** FNV-1a over the mesh's bytes: the same mesh gives the same hash (share round-trip test). */
export function meshHash(mesh: Mesh): string {
  let h = 0x811c9dc5;
  const feed = (bytes: Uint8Array) => {
    for (let i = 0; i < bytes.length; i++) {
      h ^= bytes[i]!;
      h = Math.imul(h, 0x01000193) >>> 0;
    }
  };
  feed(new Uint8Array(mesh.positions.buffer, mesh.positions.byteOffset, mesh.positions.byteLength));
  feed(new Uint8Array(mesh.triangles.buffer, mesh.triangles.byteOffset, mesh.triangles.byteLength));
  return h.toString(16).padStart(8, "0");
}
