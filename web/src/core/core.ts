// The typed face of the generated wasm-bindgen package (web/pkg). `wrapCore` is shared
// by the browser loader (load.ts) and the Node loader for vitest (load-node.ts); only
// the worker calls it in the app: the page never runs the core on the main thread.

import type * as Pkg from '../../pkg/cornerfold_wasm.js';
import type { Composition, CornerConfig, Detail, MeshPiece, StepLog } from '../../pkg/cornerfold_wasm.js';
import { toCoreError } from './errors.js';

export type * from '../../pkg/cornerfold_wasm.js';
export type CorePackage = typeof Pkg;

/**
 * A solved corner. Mesh layout of `cornerfold::solution::Mesh`: `positions` xyz per
 * vertex, `triangles` three vertex indices per triangle (counter-clockwise seen from
 * outside), `trianglePiece[t]` indexes `pieces`.
 */
export interface SolvedCorner {
  positions: Float64Array;
  triangles: Uint32Array;
  trianglePiece: Uint32Array;
  pieces: MeshPiece[];
  log: StepLog;
  composition: Composition;
}

/** An OBJ model read by the core: its triangles (for display) and its building skeleton. */
export interface ExtractedModelData {
  positions: Float64Array;
  triangles: Uint32Array;
  /** `skeleton::extract::BuildingSkeleton` (web/src/state/types.ts). */
  skeleton: unknown;
}

/** Every function throws a `CoreError` (errors.ts) on failure. */
export interface Core {
  version(): string;
  /** Parse and normalise a `cornerfold-corner/1` configuration (defaults filled in). */
  parseCornerConfig(json: string, file: string): CornerConfig;
  composeCorner(configJson: string, file: string): Composition;
  solveCorner(configJson: string, file: string): SolvedCorner;
  libraryNames(): string[];
  libraryDetail(name: string): Detail;
  parseDetail(text: string, file: string): Detail;
  /** Read an OBJ model and extract its building skeleton (§9.1). */
  extractModel(text: string, file: string): ExtractedModelData;
  /** Solve a configuration and write its mesh as OBJ or GLB bytes (issue 9's exporters). */
  exportCorner(configJson: string, file: string, format: 'obj' | 'glb'): Uint8Array;
  /** Panics inside the core on purpose (tests of the crash path). */
  panicForTest(message: string): void;
}

export function wrapCore(pkg: CorePackage): Core {
  const guard = <T>(call: () => T): T => {
    try {
      return call();
    } catch (thrown) {
      throw toCoreError(thrown, () => pkg.takePanicMessage());
    }
  };
  // JSON.parse of our own serde output: a failure is a bug, reported as internal.
  const json = <T>(text: string): T => JSON.parse(text) as T;

  return {
    version: () => guard(() => pkg.version()),
    parseCornerConfig: (text, file) => guard(() => json<CornerConfig>(pkg.parseCornerConfig(text, file))),
    composeCorner: (text, file) => guard(() => json<Composition>(pkg.composeCorner(text, file))),
    solveCorner: (text, file) =>
      guard(() => {
        const solved = pkg.solveCorner(text, file);
        try {
          return {
            positions: solved.positions,
            triangles: solved.triangles,
            trianglePiece: solved.trianglePiece,
            pieces: json<MeshPiece[]>(solved.pieces),
            log: json<StepLog>(solved.log),
            composition: json<Composition>(solved.composition),
          };
        } finally {
          solved.free();
        }
      }),
    libraryNames: () => guard(() => pkg.libraryNames()),
    libraryDetail: (name) => guard(() => json<Detail>(pkg.libraryDetail(name))),
    parseDetail: (text, file) => guard(() => json<Detail>(pkg.parseDetail(text, file))),
    extractModel: (text, file) =>
      guard(() => {
        const model = pkg.extractModel(text, file);
        try {
          return { positions: model.positions, triangles: model.triangles, skeleton: json<unknown>(model.skeleton) };
        } finally {
          model.free();
        }
      }),
    exportCorner: (text, file, format) => guard(() => pkg.exportCorner(text, file, format)),
    panicForTest: (message) => guard(() => pkg.panicForTest(message)),
  };
}
