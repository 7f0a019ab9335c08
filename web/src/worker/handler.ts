// What the worker does with one request: call the core, shape the reply. Pure over a
// `Core`, so vitest runs it against the real core in Node.

import type { Core } from "../core/core.js";
import { CoreError, toCoreError } from "../core/errors.js";
import type { Reply, Request } from "./protocol.js";

function call(core: Core, request: Request): unknown {
  switch (request.type) {
    case "version":
      return core.version();
    case "parseConfig":
      return core.parseCornerConfig(request.config, request.file);
    case "compose":
      return core.composeCorner(request.config, request.file);
    case "solve":
      return core.solveCorner(request.config, request.file);
    case "libraryNames":
      return core.libraryNames();
    case "library":
      return core.libraryDetail(request.name);
    case "parseDetail":
      return core.parseDetail(request.text, request.file);
    case "writeDetail":
      return core.writeDetail(request.detail);
    case "readDetailDrawing":
      return core.readDetailDrawing(request.text, request.file);
    case "detailAttributes":
      return core.detailAttributes(request.detail);
    case "checkDetail":
      return core.checkDetail(request.detail);
    case "detailInstance":
      return core.detailInstance(request.detail, request.theta, request.T, request.alpha);
    case "extract":
      return core.extractSkeleton(request.bytes, request.file, request.scale, request.options);
    case "exportObj":
      return core.exportObj(request.config, request.file);
    case "exportGlb":
      return core.exportGlb(request.config, request.file);
    case "exportIfc":
      return core.exportIfc(request.config, request.file);
    case "panicForTest":
      core.panicForTest(request.message);
      return null;
    case "solveBuilding":
      // Asynchronous, with progress notices: building.ts (the worker routes it there).
      throw new CoreError("internal", "solveBuilding goes through handleBuilding (worker/building.ts)");
    case "buildingCornerConfig": {
      const session = core.planBuilding(request.bytes, request.file, request.config);
      try {
        return session.cornerConfig(request.corner);
      } finally {
        session.free();
      }
    }
    case "parseBuildingConfig":
      return core.parseBuildingConfig(request.config, request.file);
    case "exportBuildingObj":
      return core.exportBuildingObj(request.bytes, request.file, request.config);
    case "exportBuildingGlb":
      return core.exportBuildingGlb(request.bytes, request.file, request.config);
    case "exportBuildingIfc":
      return core.exportBuildingIfc(request.bytes, request.file, request.config);
    case "cityModel":
      return core.cityModel(request.bytes, request.file);
  }
}

/** Answer one request; never throws. */
export function handle(core: Core, request: Request): Reply {
  try {
    return { id: request.id, type: request.type, ok: true, result: call(core, request) } as Reply;
  } catch (thrown) {
    const error = toCoreError(thrown, () => undefined);
    return { id: request.id, type: request.type, ok: false, error: error.toData() };
  }
}

/** Buffers of a reply that can be moved instead of copied (the mesh arrays). */
export function transferables(reply: Reply): Transferable[] {
  if (!reply.ok) return [];
  switch (reply.type) {
    case "solve": {
      const { positions, triangles, trianglePiece } = reply.result;
      return [positions.buffer, triangles.buffer, trianglePiece.buffer];
    }
    case "solveBuilding": {
      const { positions, triangles, trianglePiece } = reply.result;
      return [positions.buffer, triangles.buffer, trianglePiece.buffer];
    }
    case "exportGlb":
    case "exportBuildingGlb":
      return [reply.result.buffer];
    default:
      return [];
  }
}
