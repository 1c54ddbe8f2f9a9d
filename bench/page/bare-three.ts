/**
 * The baseline for `npm run bench:page`: the smallest honest three.js WebGL page. One
 * WebGLRenderer (the same context attributes as the site's views), a perspective camera, a
 * small lit object like the figures' airplane (five Lambert parts with dark edges, ambient
 * and directional light) and a few plain arrows, turning on every animation frame.
 *
 * Its gzip JS is the yardstick for an embed page's weight, and its frame time at the same
 * canvas size is the yardstick for the heaviest figure's. `?w=` and `?h=` set the canvas
 * size in CSS pixels (default 640×480), so the bench can match the figure it compares with.
 *
 * `window.benchFrames` counts drawn frames, like `data-frames` on the site's canvases;
 * `window.benchPause(true)` stops the loop and `benchPause(false)` starts it again, so the
 * bench can keep this page open beside the figures' pages and take turns measuring them.
 */
import {
  AmbientLight,
  BoxGeometry,
  type BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  WebGLRenderer,
} from "three";

declare global {
  interface Window {
    benchFrames: number;
    benchPause(paused: boolean): void;
  }
}

const params = new URLSearchParams(location.search);
const size = (name: string, fallback: number): number => {
  const value = Number(params.get(name));
  return Number.isFinite(value) && value >= 16 && value <= 4096 ? value : fallback;
};
const width = size("w", 640);
const height = size("h", 480);

const canvas = document.createElement("canvas");
canvas.style.width = `${width}px`;
canvas.style.height = `${height}px`;
document.body.append(canvas);
const context = canvas.getContext("webgl2", { alpha: true, antialias: true, powerPreference: "low-power" });
if (!context) throw new Error("no WebGL2");
const renderer = new WebGLRenderer({ canvas, context, antialias: true, alpha: true });
renderer.setClearColor(0x000000, 0);
renderer.setPixelRatio(Math.min(devicePixelRatio || 1, 2));
renderer.setSize(width, height, false);

const camera = new PerspectiveCamera(35, width / height, 0.05, 100);
camera.up.set(0, 0, 1);
camera.position.set(5.4, 3.2, 2.9);
camera.lookAt(0, 0, 0);

const scene = new Scene();
scene.add(new AmbientLight("#ffffff", 1.6));
const sun = new DirectionalLight("#ffffff", 2.2);
sun.position.set(3, 2, 5);
scene.add(sun);

const object = new Group();
const edges = new LineBasicMaterial({ color: "#1b1f24", transparent: true, opacity: 0.55 });
const part = (geometry: BufferGeometry, colour: string, x: number, y: number, z: number): void => {
  const mesh = new Mesh(geometry, new MeshLambertMaterial({ color: colour }));
  mesh.position.set(x, y, z);
  mesh.add(new LineSegments(new EdgesGeometry(geometry, 20), edges));
  object.add(mesh);
};
part(new BoxGeometry(1.3, 0.26, 0.26), "#c5ccd3", 0, 0, 0);
part(new ConeGeometry(0.17, 0.45, 16).rotateZ(-Math.PI / 2), "#e69f00", 0.875, 0, 0);
part(new BoxGeometry(0.42, 0.9, 0.06), "#56b4e9", 0.05, 0.58, 0);
part(new BoxGeometry(0.42, 0.9, 0.06), "#cc79a7", 0.05, -0.58, 0);
part(new BoxGeometry(0.3, 0.06, 0.5), "#f0e442", -0.5, 0, 0.38);
scene.add(object);

// Three arrows (shaft and head), like the figures' coordinate axes.
for (const [colour, turn] of [
  ["#d55e00", [0, 0, -Math.PI / 2]],
  ["#009e73", [0, 0, 0]],
  ["#0072b2", [Math.PI / 2, 0, 0]],
] as const) {
  const material = new MeshBasicMaterial({ color: colour });
  const arrow = new Group();
  const shaft = new Mesh(new CylinderGeometry(0.02, 0.02, 1.8, 12), material);
  shaft.position.y = 0.9;
  const head = new Mesh(new ConeGeometry(0.07, 0.2, 16), material);
  head.position.y = 1.9;
  arrow.add(shaft, head);
  arrow.rotation.set(turn[0], turn[1], turn[2]);
  scene.add(arrow);
}

window.benchFrames = 0;
let handle = 0;
const frame = (now: number): void => {
  object.rotation.set(now / 900, now / 1300, now / 1700);
  renderer.render(scene, camera);
  window.benchFrames += 1;
  handle = requestAnimationFrame(frame);
};
handle = requestAnimationFrame(frame);
window.benchPause = (paused) => {
  cancelAnimationFrame(handle);
  if (!paused) handle = requestAnimationFrame(frame);
};
