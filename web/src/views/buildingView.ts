// The building view (three.js): the conceptual model translucent, the building
// mesh on top coloured by role or by detail, the building edges (click to select one and
// assign its detail), the corners as markers coloured by their outcome (click to open the
// corner's own 2d/3d contraction view). Renders on demand, never in a loop.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import type { BuildingStore } from "../state/building";
import { triangleColours } from "./buildingColours";
import { clearGroup } from "./dispose";

export interface BuildingViewEvents {
  onEdgeClick(edge: number): void;
  onCornerClick(corner: number): void;
}

const SOLVED = 0x2e9e4f;
const FAILED = 0xd62728;
const PENDING = 0x9a9a9a;
const SELECTED = 0xff7f0e;

export class BuildingView {
  readonly renderer: THREE.WebGLRenderer;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
  private controls: OrbitControls;
  private groups = {
    model: new THREE.Group(),
    mesh: new THREE.Group(),
    edges: new THREE.Group(),
    markers: new THREE.Group(),
  };
  private pickers: THREE.Mesh[] = [];
  private markers: THREE.Mesh[] = [];
  private frame = 0;
  private fitted = "";
  private raycaster = new THREE.Raycaster();
  /** Frames rendered, and the longest render in ms (probes: software GL is slow). */
  frames = 0;
  longestRenderMs = 0;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private store: BuildingStore,
    private events: BuildingViewEvents,
  ) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0xf4f4f0, 1);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener("change", () => this.requestRender());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(4, -3, 6);
    this.scene.add(sun);
    for (const g of Object.values(this.groups)) this.scene.add(g);
    const s = store.signals;
    s.modelChanged.add(() => this.rebuildModel());
    s.previewChanged.add(() => this.rebuildPreview());
    s.planned.add(() => {
      this.rebuildEdges();
      this.rebuildMarkers();
    });
    s.progress.add(() => this.recolourMarkers());
    s.solved.add(() => {
      this.rebuildEdges();
      this.rebuildMarkers();
      this.rebuildMesh();
      // a model without a preview (a city object) is framed by its mesh
      const model = this.store.model;
      if (model && model.triangles.length === 0 && this.fitted !== model.file) {
        this.fitted = model.file;
        this.fit();
      }
    });
    s.failed.add(() => this.rebuildMarkers());
    s.selectionChanged.add(() => this.rebuildEdges());
    s.colourChanged.add(() => this.rebuildMesh());
    s.configChanged.add(() => this.rebuildEdges());
    new ResizeObserver(() => this.requestRender()).observe(canvas);
    this.installPicking();
    // Made when first shown: draw what the store already holds.
    this.rebuildModel();
    this.rebuildEdges();
    this.rebuildMarkers();
    this.rebuildMesh();
  }

  requestRender(): void {
    if (this.throttle && this.store.state !== "solving") {
      // The solve has answered: draw at the next frame, not when the throttle ends.
      clearTimeout(this.throttle);
      this.throttle = null;
    }
    if (this.frame || this.throttle) return;
    // While corners arrive, at most one frame per 200 ms: drawing is the main thread's
    // biggest cost (software GL in the tests), and the page must stay responsive.
    const wait = this.store.state === "solving" ? 200 - (performance.now() - this.lastRender) : 0;
    if (wait > 0) {
      this.throttle = setTimeout(() => {
        this.throttle = null;
        this.requestRender();
      }, wait);
      return;
    }
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  private throttle: ReturnType<typeof setTimeout> | null = null;
  private lastRender = 0;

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
    const t0 = performance.now();
    this.lastRender = t0;
    this.renderer.render(this.scene, this.camera);
    this.longestRenderMs = Math.max(this.longestRenderMs, performance.now() - t0);
    this.frames++;
  }

  /** Frame the model from the south-east, a little from above (an axonometric habit). */
  fit(): void {
    const box = new THREE.Box3();
    for (const g of [this.groups.model, this.groups.mesh]) if (g.children.length) box.expandByObject(g);
    if (box.isEmpty()) return;
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-3);
    const dist = (r / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2))) * 1.02;
    const dir = new THREE.Vector3(0.62, -1, 0.72).normalize();
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.requestRender();
  }

  /** A length to size markers and pickers by: a share of the model's size. */
  private scale(): number {
    return (this.store.plan?.skeleton.size ?? 10) * 0.012;
  }

  private rebuildModel(): void {
    const g = this.groups.model;
    clearGroup(g);
    clearGroup(this.groups.mesh);
    this.clearShared(this.groups.edges);
    this.clearShared(this.groups.markers);
    this.pickers = [];
    this.markers = [];
    this.rebuildPreview();
  }

  /** The conceptual model, translucent (its display-only triangles). */
  private rebuildPreview(): void {
    const g = this.groups.model;
    clearGroup(g);
    const model = this.store.model;
    if (!model || model.triangles.length === 0) return this.requestRender();
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.BufferAttribute(model.positions, 3));
    geo.setIndex(new THREE.BufferAttribute(model.triangles, 1));
    geo.computeVertexNormals();
    g.add(
      new THREE.Mesh(
        geo,
        new THREE.MeshLambertMaterial({
          color: 0xb8c4d0,
          transparent: true,
          opacity: 0.22,
          side: THREE.DoubleSide,
          depthWrite: false,
        }),
      ),
    );
    g.add(
      new THREE.LineSegments(
        new THREE.EdgesGeometry(geo, 20),
        new THREE.LineBasicMaterial({ color: 0x7a8a99, transparent: true, opacity: 0.45 }),
      ),
    );
    if (this.fitted !== model.file) {
      this.fitted = model.file;
      this.fit();
    }
    this.requestRender();
  }

  // Shared materials: a 100-corner building has hundreds of markers and pickers.
  private materials = {
    hidden: new THREE.MeshBasicMaterial({ color: SELECTED, transparent: true, opacity: 0, depthWrite: false }),
    picked: new THREE.MeshBasicMaterial({ color: SELECTED, transparent: true, opacity: 0.45, depthWrite: false }),
    solved: new THREE.MeshLambertMaterial({ color: SOLVED, depthTest: false }),
    failed: new THREE.MeshLambertMaterial({ color: FAILED, depthTest: false }),
    pending: new THREE.MeshLambertMaterial({ color: PENDING, depthTest: false }),
  };

  /** Remove a group's children, disposing their geometry (materials are shared here). */
  private clearShared(g: THREE.Group): void {
    for (const child of [...g.children]) {
      g.remove(child);
      (child as THREE.Mesh).geometry?.dispose();
    }
  }

  private rebuildEdges(): void {
    const g = this.groups.edges;
    for (const child of [...g.children]) {
      g.remove(child);
      const m = child as THREE.Mesh;
      m.geometry?.dispose();
      if (m.type === "LineSegments") (m.material as THREE.Material).dispose();
    }
    this.pickers = [];
    const sk = this.store.plan?.skeleton;
    if (!sk) return this.requestRender();
    const assign = this.store.effectiveAssign();
    const notBuilt = new Set<number>();
    for (const m of this.store.solved?.summary.messages ?? []) {
      const e = /^edge (\d+)/.exec(m);
      if (e) notBuilt.add(Number(e[1]));
    }
    const r = this.scale();
    // All edges as one set of line segments, coloured per edge (one draw call).
    const pos: number[] = [];
    const col: number[] = [];
    const picker = new THREE.CylinderGeometry(r * 0.6, r * 0.6, 1, 6);
    sk.edges.forEach((e, i) => {
      const a = new THREE.Vector3(...e.start);
      const b = new THREE.Vector3(...e.end);
      const selected = this.store.selectedEdge === i;
      const colour = new THREE.Color(
        selected ? SELECTED : assign[i]?.detail === null || notBuilt.has(i) ? FAILED : 0x333333,
      );
      pos.push(a.x, a.y, a.z, b.x, b.y, b.z);
      col.push(colour.r, colour.g, colour.b, colour.r, colour.g, colour.b);
      const len = a.distanceTo(b);
      if (len <= 0) return;
      const p = new THREE.Mesh(picker, selected ? this.materials.picked : this.materials.hidden);
      p.scale.set(1, len, 1);
      p.position.copy(a).lerp(b, 0.5);
      p.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
      p.userData = { edge: i };
      // Not drawn unless selected (the raycaster still finds it: it ignores `visible`).
      p.visible = selected;
      g.add(p);
      this.pickers[i] = p;
    });
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
    geo.setAttribute("color", new THREE.Float32BufferAttribute(col, 3));
    // Drawn over the building mesh (which wraps the conceptual model's edges).
    const lines = new THREE.LineSegments(
      geo,
      new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.6, depthTest: false }),
    );
    lines.renderOrder = 10;
    g.add(lines);
    this.requestRender();
  }

  private markerMaterial(i: number): THREE.Material {
    const o = this.store.outcomes[i];
    return o === undefined ? this.materials.pending : o.solved ? this.materials.solved : this.materials.failed;
  }

  private rebuildMarkers(): void {
    const g = this.groups.markers;
    this.clearShared(g);
    this.markers = [];
    const sk = this.store.plan?.skeleton;
    if (!sk) return this.requestRender();
    const sphere = new THREE.SphereGeometry(this.scale() * 1.1, 12, 8);
    sk.corners.forEach((c, i) => {
      const marker = new THREE.Mesh(sphere, this.markerMaterial(i));
      const o = this.store.outcomes[i];
      if (o && !o.solved) marker.scale.setScalar(1.5 / 1.1);
      marker.position.set(...c.skeleton.top);
      marker.renderOrder = 11;
      marker.userData = { corner: i };
      g.add(marker);
      this.markers[i] = marker;
    });
    this.requestRender();
  }

  /** Outcomes arrive one per corner: only the markers' colours and sizes change. */
  private recolourMarkers(): void {
    const sk = this.store.plan?.skeleton;
    if (!sk || this.markers.length !== sk.corners.length) return this.rebuildMarkers();
    this.markers.forEach((m, i) => {
      const o = this.store.outcomes[i];
      m.material = this.markerMaterial(i);
      m.scale.setScalar(o && !o.solved ? 1.5 / 1.1 : 1);
    });
    this.requestRender();
  }

  private rebuildMesh(): void {
    const g = this.groups.mesh;
    clearGroup(g);
    const s = this.store.solved;
    if (!s || s.triangles.length === 0) {
      this.requestRender();
      return;
    }
    const colours = triangleColours(
      { trianglePiece: s.trianglePiece, pieces: s.pieces, roles: s.summary.roles, assign: s.summary.assign },
      this.store.colourBy,
    );
    // Non-indexed, so every triangle keeps its piece's colour and a flat normal.
    const nt = s.triangles.length / 3;
    const pos = new Float32Array(nt * 9);
    const col = new Float32Array(nt * 9);
    for (let t = 0; t < nt; t++) {
      const hex = colours[t]!;
      const rgb = [((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255];
      for (let c = 0; c < 3; c++) {
        const v = s.triangles[t * 3 + c]!;
        for (let k = 0; k < 3; k++) {
          pos[t * 9 + c * 3 + k] = s.positions[v * 3 + k]!;
          col[t * 9 + c * 3 + k] = rgb[k]!;
        }
      }
    }
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    geo.setAttribute("color", new THREE.BufferAttribute(col, 3));
    geo.computeVertexNormals();
    const mesh = new THREE.Mesh(
      geo,
      new THREE.MeshLambertMaterial({
        vertexColors: true,
        side: THREE.DoubleSide,
        polygonOffset: true,
        polygonOffsetFactor: 1,
        polygonOffsetUnits: 1,
      }),
    );
    mesh.name = "building-mesh";
    g.add(mesh);
    g.add(
      new THREE.LineSegments(
        new THREE.EdgesGeometry(geo, 10),
        new THREE.LineBasicMaterial({ color: 0x303030, transparent: true, opacity: 0.45 }),
      ),
    );
    this.requestRender();
  }

  private installPicking(): void {
    let down: { x: number; y: number } | null = null;
    this.canvas.addEventListener("pointerdown", (e) => (down = { x: e.clientX, y: e.clientY }));
    this.canvas.addEventListener("pointerup", (e) => {
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      const r = this.canvas.getBoundingClientRect();
      const ndc = new THREE.Vector2(
        ((e.clientX - r.left) / r.width) * 2 - 1,
        -((e.clientY - r.top) / r.height) * 2 + 1,
      );
      this.raycaster.setFromCamera(ndc, this.camera);
      // Markers first: a corner sits on the end of its edges.
      const corner = this.raycaster.intersectObjects(this.markers.filter(Boolean), false)[0];
      if (corner) return this.events.onCornerClick((corner.object.userData as { corner: number }).corner);
      const edge = this.raycaster.intersectObjects(this.pickers.filter(Boolean), false)[0];
      if (edge) this.events.onEdgeClick((edge.object.userData as { edge: number }).edge);
    });
  }

  private project(p: THREE.Vector3): [number, number] {
    const v = p.clone().project(this.camera);
    return [((v.x + 1) / 2) * this.canvas.clientWidth, ((1 - v.y) / 2) * this.canvas.clientHeight];
  }

  markerScreenPoint(i: number): [number, number] | null {
    const m = this.markers[i];
    return m ? this.project(m.position) : null;
  }

  edgeScreenPoint(i: number): [number, number] | null {
    const p = this.pickers[i];
    return p ? this.project(p.position) : null;
  }
}
