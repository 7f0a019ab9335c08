// Emptying a three.js group frees what its children hold on the GPU: both 3d views
// rebuild their groups on every solve.
import * as THREE from "three";

/** Remove every child of `g` and dispose their geometries and materials. */
export function clearGroup(g: THREE.Group): void {
  for (const child of [...g.children]) {
    g.remove(child);
    child.traverse((o) => {
      const m = o as THREE.Mesh;
      m.geometry?.dispose();
      const mat = m.material as THREE.Material | THREE.Material[] | undefined;
      if (Array.isArray(mat)) mat.forEach((x) => x.dispose());
      else mat?.dispose();
    });
  }
}
