// The 3d view (three.js): the conceptual model (translucent), the corner skeleton
// (edges, top, faces), the edge composition (each detail in its edge-normal plane, §6.2),
// the corner solution coloured by owner edge with its edges drawn, the pieces of the
// current step highlighted, and clickable corner markers of an extracted model.
// Renders on demand (store signals, orbit changes), never in a loop.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import type { Store } from "../state/store";
import type { Vec3 } from "../state/types";
import { EDGE_COLOURS, HIGHLIGHT, meshLayers } from "./meshLayers";
import { clearGroup } from "./dispose";

export interface View3dEvents {
  /** The user clicked skeleton edge `edge` (raycast). */
  onEdgeClick(edge: number): void;
  /** The user clicked the marker of extracted corner `corner`. */
  onCornerClick(corner: number): void;
}

export class View3d {
  readonly renderer: THREE.WebGLRenderer;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  private controls: OrbitControls;
  private groups = {
    model: new THREE.Group(),
    skeleton: new THREE.Group(),
    composition: new THREE.Group(),
    solution: new THREE.Group(),
    markers: new THREE.Group(),
  };
  private edgePickers: THREE.Mesh[] = [];
  private frame = 0;
  private fitted = "";
  private raycaster = new THREE.Raycaster();

  constructor(
    readonly canvas: HTMLCanvasElement,
    private store: Store,
    private events: View3dEvents,
  ) {
    // preserveDrawingBuffer: PNG export and pixel checks read the canvas after rendering.
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0xf4f4f0, 1);
    this.camera.up.set(0, 0, 1); // the core's z is up (cube corner example, SPEC)
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener("change", () => this.requestRender());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(3, 2, 5);
    this.scene.add(sun);
    for (const g of Object.values(this.groups)) this.scene.add(g);

    const s = store.signals;
    s.solved.add(() => this.rebuild());
    s.solveFailed.add(() => this.rebuild());
    s.stepChanged.add(() => this.rebuildSolution());
    s.layersChanged.add(() => this.applyLayers());
    s.modelChanged.add(() => this.rebuild());
    s.selectionChanged.add(() => this.rebuildSkeleton());
    new ResizeObserver(() => this.requestRender()).observe(canvas);
    this.installPicking();
  }

  requestRender(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  /** Render now (PNG export and tests call this before reading pixels). */
  render(): void {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (w === 0 || h === 0) return;
    const dpr = window.devicePixelRatio || 1;
    const size = this.renderer.getSize(new THREE.Vector2());
    if (size.x !== w || size.y !== h || this.renderer.getPixelRatio() !== dpr) {
      this.renderer.setPixelRatio(dpr);
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
    }
    this.renderer.render(this.scene, this.camera);
  }

  /** Frame everything visible (the "fit" button; also after each new corner). */
  fit(): void {
    const box = new THREE.Box3();
    for (const g of Object.values(this.groups)) if (g.visible) box.expandByObject(g);
    if (box.isEmpty()) return;
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-3);
    const dist = (r / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2))) * 1.05;
    // Look at the corner from outside, slightly from above: the octant the faces face.
    const dir = this.viewDirection();
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.requestRender();
  }

  private viewDirection(): THREE.Vector3 {
    const sk = this.store.composition?.skeleton;
    const dir = new THREE.Vector3(1, 1.3, 0.9);
    if (sk && sk.edges.length) {
      // Opposite to the mean edge direction: the corner's outside.
      const m = new THREE.Vector3();
      for (const e of sk.edges) m.add(new THREE.Vector3(...e));
      // A small skew and a lift so that no edge is seen end-on and the top reads as a top.
      if (m.lengthSq() > 1e-12) dir.copy(m.normalize().negate()).add(new THREE.Vector3(0.12, -0.18, 0.45));
    }
    return dir.normalize();
  }

  private rebuild(): void {
    this.rebuildModel();
    this.rebuildSkeleton();
    this.rebuildComposition();
    this.rebuildSolution();
    this.applyLayers();
    const key = `${this.store.solvedKey ?? ""}|${this.store.model?.file ?? ""}`;
    if (key !== this.fitted) {
      this.fitted = key;
      this.fit();
    }
    this.requestRender();
  }

  private rebuildModel(): void {
    const g = this.groups.model;
    clearGroup(g);
    clearGroup(this.groups.markers);
    const model = this.store.model;
    if (!model) return;
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.BufferAttribute(model.positions, 3));
    geo.setIndex(new THREE.BufferAttribute(model.triangles, 1));
    geo.computeVertexNormals();
    const mat = new THREE.MeshLambertMaterial({
      color: 0xb8c4d0,
      transparent: true,
      opacity: 0.25,
      side: THREE.DoubleSide,
      depthWrite: false,
    });
    g.add(new THREE.Mesh(geo, mat));
    g.add(
      new THREE.LineSegments(
        new THREE.EdgesGeometry(geo, 20),
        new THREE.LineBasicMaterial({ color: 0x7a8a99, transparent: true, opacity: 0.5 }),
      ),
    );
    geo.computeBoundingSphere();
    const r = (geo.boundingSphere?.radius ?? 1) * 0.025;
    (model.skeleton?.corners ?? []).forEach((c, i) => {
      const marker = new THREE.Mesh(
        new THREE.SphereGeometry(r, 16, 12),
        new THREE.MeshLambertMaterial({ color: c.re_entrant ? 0xd62728 : 0xff7f0e }),
      );
      marker.position.set(...c.skeleton.top);
      marker.userData = { corner: i };
      this.groups.markers.add(marker);
    });
  }

  /** Length to draw the skeleton's edges: a bit beyond the edge composition. */
  private edgeLength(): number {
    const d = this.store.composition?.d;
    return d && d > 0 ? d * 1.35 : 1;
  }

  private rebuildSkeleton(): void {
    const g = this.groups.skeleton;
    clearGroup(g);
    this.edgePickers = [];
    const sk = this.store.composition?.skeleton ?? this.store.config.skeleton;
    const top = new THREE.Vector3(...sk.top);
    const L = this.edgeLength();
    const n = sk.edges.length;
    const ends = sk.edges.map((e) => new THREE.Vector3(...e).normalize().multiplyScalar(L).add(top));
    ends.forEach((end, i) => {
      const selected = this.store.selectedEdge === i;
      const colour = selected ? HIGHLIGHT : EDGE_COLOURS[i % EDGE_COLOURS.length]!;
      const geo = new THREE.BufferGeometry().setFromPoints([top, end]);
      g.add(new THREE.Line(geo, new THREE.LineBasicMaterial({ color: colour, linewidth: 2 })));
      // A fat invisible cylinder makes the edge easy to hit with the mouse.
      const len = top.distanceTo(end);
      const picker = new THREE.Mesh(
        new THREE.CylinderGeometry(L * 0.03, L * 0.03, len, 8),
        new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: selected ? 0.35 : 0 }),
      );
      picker.position.copy(top).lerp(end, 0.5);
      picker.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), end.clone().sub(top).normalize());
      picker.userData = { edge: i };
      g.add(picker);
      this.edgePickers.push(picker);
    });
    // Faces: translucent triangles between neighbouring edges.
    const pos: number[] = [];
    for (let i = 0; i < n; i++) {
      const a = ends[i]!;
      const b = ends[(i + 1) % n]!;
      pos.push(top.x, top.y, top.z, a.x, a.y, a.z, b.x, b.y, b.z);
    }
    const fg = new THREE.BufferGeometry();
    fg.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
    fg.computeVertexNormals();
    g.add(
      new THREE.Mesh(
        fg,
        new THREE.MeshBasicMaterial({
          color: 0x9aa7b4,
          transparent: true,
          opacity: 0.12,
          side: THREE.DoubleSide,
          depthWrite: false,
        }),
      ),
    );
    const dot = new THREE.Mesh(
      new THREE.SphereGeometry(L * 0.02, 16, 12),
      new THREE.MeshBasicMaterial({ color: 0x222222 }),
    );
    dot.position.copy(top);
    g.add(dot);
    this.requestRender();
  }

  private rebuildComposition(): void {
    const g = this.groups.composition;
    clearGroup(g);
    const comp = this.store.composition;
    if (!comp) return;
    comp.edge_composition.forEach((contours, edge) => {
      const colour = EDGE_COLOURS[edge % EDGE_COLOURS.length]!;
      for (const contour of contours) {
        if (contour.length < 2) continue;
        const geo = new THREE.BufferGeometry().setFromPoints(contour.map((p: Vec3) => new THREE.Vector3(...p)));
        g.add(new THREE.Line(geo, new THREE.LineBasicMaterial({ color: colour })));
      }
    });
  }

  private rebuildSolution(): void {
    const g = this.groups.solution;
    clearGroup(g);
    const solved = this.store.solved;
    if (!solved) return this.requestRender();
    const layers = meshLayers(solved.mesh, solved.log, this.store.step);
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.BufferAttribute(layers.positions, 3));
    geo.setAttribute("color", new THREE.BufferAttribute(layers.colours, 3));
    geo.computeVertexNormals();
    for (const grp of layers.groups) geo.addGroup(grp.start, grp.count, grp.material);
    const materials = [
      new THREE.MeshLambertMaterial({
        vertexColors: true,
        side: THREE.DoubleSide,
        polygonOffset: true,
        polygonOffsetFactor: 1,
        polygonOffsetUnits: 1,
      }),
      new THREE.MeshLambertMaterial({
        color: HIGHLIGHT,
        emissive: 0x662200,
        side: THREE.DoubleSide,
        polygonOffset: true,
        polygonOffsetFactor: 1,
        polygonOffsetUnits: 1,
      }),
      new THREE.MeshLambertMaterial({
        vertexColors: true,
        transparent: true,
        opacity: 0.14,
        side: THREE.DoubleSide,
        depthWrite: false,
      }),
    ];
    const mesh = new THREE.Mesh(geo, materials);
    mesh.name = "corner-solution";
    g.add(mesh);
    if (this.store.layers.edges) {
      const edges = new THREE.LineSegments(
        new THREE.EdgesGeometry(geo, 1),
        new THREE.LineBasicMaterial({ color: 0x222222, transparent: true, opacity: 0.7 }),
      );
      edges.name = "solution-edges";
      g.add(edges);
    }
    this.requestRender();
  }

  private applyLayers(): void {
    const l = this.store.layers;
    this.groups.model.visible = l.model;
    this.groups.markers.visible = l.model;
    this.groups.skeleton.visible = l.skeleton;
    this.groups.composition.visible = l.composition;
    this.groups.solution.visible = l.solution;
    const edges = this.groups.solution.getObjectByName("solution-edges");
    if ((edges !== undefined) !== l.edges) this.rebuildSolution();
    this.requestRender();
  }

  private installPicking(): void {
    let down: { x: number; y: number } | null = null;
    this.canvas.addEventListener("pointerdown", (e) => (down = { x: e.clientX, y: e.clientY }));
    this.canvas.addEventListener("pointerup", (e) => {
      // A click, not the end of an orbit drag.
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      const r = this.canvas.getBoundingClientRect();
      const ndc = new THREE.Vector2(
        ((e.clientX - r.left) / r.width) * 2 - 1,
        -((e.clientY - r.top) / r.height) * 2 + 1,
      );
      this.raycaster.setFromCamera(ndc, this.camera);
      const targets: THREE.Object3D[] = [];
      if (this.groups.markers.visible) targets.push(...this.groups.markers.children);
      if (this.groups.skeleton.visible) targets.push(...this.edgePickers);
      const hit = this.raycaster.intersectObjects(targets, false)[0];
      if (!hit) return;
      const data = hit.object.userData as { edge?: number; corner?: number };
      if (data.corner !== undefined) this.events.onCornerClick(data.corner);
      else if (data.edge !== undefined) this.events.onEdgeClick(data.edge);
    });
  }

  /** Screen position (CSS px, relative to the canvas) of a world point: tests click markers with it. */
  project(p: Vec3): [number, number] {
    const v = new THREE.Vector3(...p).project(this.camera);
    return [((v.x + 1) / 2) * this.canvas.clientWidth, ((1 - v.y) / 2) * this.canvas.clientHeight];
  }

  /** Midpoint of skeleton edge `i` on screen (for tests and keyboard focus rings). */
  edgeScreenPoint(i: number): [number, number] | null {
    const p = this.edgePickers[i];
    return p ? this.project([p.position.x, p.position.y, p.position.z]) : null;
  }

  markerScreenPoint(i: number): [number, number] | null {
    const m = this.groups.markers.children[i];
    return m ? this.project([m.position.x, m.position.y, m.position.z]) : null;
  }
}
