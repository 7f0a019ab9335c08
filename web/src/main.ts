// First version of the page (by the "web" helper): a three.js canvas and a 2d canvas side
// by side, and the version the WASM core answered from its worker. The "ui" helper owns
// this file from here on (web/src/ui, views, state, io are theirs too).
//
// The browser tests (tests/e2e) rely on: canvas#view3d (WebGL), canvas#view2d (2d), and
// #core-version, whose `data-state` becomes "ready" (text = the version) or "error".

import * as THREE from 'three';
import { CoreClient } from './worker/client.js';

const app = document.querySelector<HTMLDivElement>('#app');
if (!app) throw new Error('index.html has no #app');

const style = document.createElement('style');
style.textContent = `
  body { margin: 0; font: 14px system-ui, sans-serif; background: #f4f4f2; color: #222; }
  header { padding: 8px 12px; border-bottom: 1px solid #ccc; display: flex; gap: 16px; align-items: baseline; }
  header h1 { font-size: 16px; margin: 0; }
  main { display: grid; grid-template-columns: 1fr 1fr; gap: 8px; padding: 8px; height: calc(100vh - 60px); }
  canvas { width: 100%; height: 100%; display: block; background: #fff; border: 1px solid #ccc; }
`;
document.head.append(style);

const header = document.createElement('header');
const title = document.createElement('h1');
title.textContent = 'cornerfold';
const versionLabel = document.createElement('span');
versionLabel.id = 'core-version';
versionLabel.dataset['state'] = 'loading';
versionLabel.textContent = 'core: loading…';
header.append(title, versionLabel);

const view3d = document.createElement('canvas');
view3d.id = 'view3d';
const view2d = document.createElement('canvas');
view2d.id = 'view2d';
const main = document.createElement('main');
main.append(view3d, view2d);
app.append(header, main);

function draw3d(canvas: HTMLCanvasElement): void {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  renderer.setClearColor(0xffffff);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, canvas.clientWidth / canvas.clientHeight, 0.1, 100);
  camera.position.set(2.2, 1.6, 2.6);
  camera.lookAt(-0.4, -0.4, -0.4);
  // The default corner's skeleton (a cube corner: edges −x, −y, −z from the top).
  const edges = [new THREE.Vector3(-1, 0, 0), new THREE.Vector3(0, -1, 0), new THREE.Vector3(0, 0, -1)];
  const colours = [0xd9480f, 0x2f9e44, 0x1c7ed6];
  edges.forEach((e, i) => {
    const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), e.clone().multiplyScalar(1.5)]);
    scene.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colours[i] })));
  });
  const faces = new THREE.Mesh(
    new THREE.BoxGeometry(1.5, 1.5, 1.5).translate(-0.75, -0.75, -0.75),
    new THREE.MeshBasicMaterial({ color: 0x868e96, transparent: true, opacity: 0.25 }),
  );
  scene.add(faces);
  renderer.render(scene, camera);
}

function draw2d(canvas: HTMLCanvasElement): void {
  const ratio = window.devicePixelRatio;
  canvas.width = Math.round(canvas.clientWidth * ratio);
  canvas.height = Math.round(canvas.clientHeight * ratio);
  const g = canvas.getContext('2d');
  if (!g) return;
  g.scale(ratio, ratio);
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  g.fillStyle = '#fff';
  g.fillRect(0, 0, w, h);
  g.strokeStyle = '#e9ecef';
  for (let x = 0; x < w; x += 20) g.strokeRect(x, 0, 0, h);
  for (let y = 0; y < h; y += 20) g.strokeRect(0, y, w, 0);
  g.setLineDash([8, 6]);
  g.strokeStyle = '#1c7ed6';
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(w * 0.15, h * 0.75);
  g.lineTo(w * 0.85, h * 0.75);
  g.stroke();
  g.setLineDash([]);
  g.fillStyle = '#495057';
  g.fillText('2d view: a face\u2019s feature collection appears here once the core composes it', 12, 20);
}

draw3d(view3d);
draw2d(view2d);

const client = new CoreClient();
client.ready().then(
  (version) => {
    versionLabel.dataset['state'] = 'ready';
    versionLabel.textContent = `core ${version}`;
  },
  (error: unknown) => {
    versionLabel.dataset['state'] = 'error';
    versionLabel.textContent = `core failed: ${error instanceof Error ? error.message : String(error)}`;
  },
);
