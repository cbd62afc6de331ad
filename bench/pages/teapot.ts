/**
 * The baseline of the frame-time and first-frame benchmarks (bench/pages.bench.ts): a bare three.js page drawing one
 * lit teapot — TeapotGeometry(1, 15), MeshStandardMaterial — with the renderer settings of src/scene/viewport.ts
 * (WebGL2, antialias, alpha, pixel ratio at most 2, scissor, clear, one viewport), the camera and lights of a
 * chapter's view (src/scene/objects.ts addLights), OrbitControls, and a frame drawn only on a change.
 * `?w=&h=` is the canvas's size in CSS pixels (a chapter's canvas, to compare at the same size); `?spin=1` turns the
 * teapot a little every frame, for as long as the page is open (the baseline of a chapter playing).
 */
import {
  AmbientLight,
  DirectionalLight,
  HemisphereLight,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';

const query = new URLSearchParams(location.search);
const width = Number(query.get('w')) || 640;
const height = Number(query.get('h')) || 480;

const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
canvas.style.width = `${width}px`;
canvas.style.height = `${height}px`;
const spin = query.get('spin') === '1';
// src/scene/renderer.ts's settings, the drawing buffer kept between frames included.
const attributes = { antialias: true, alpha: true, preserveDrawingBuffer: true, powerPreference: 'default' } as const;
const gl = canvas.getContext('webgl2', attributes) as WebGL2RenderingContext;
const renderer = new WebGLRenderer({ canvas, context: gl, ...attributes });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setSize(width, height, false);

const scene = new Scene();
scene.add(new HemisphereLight(0xffffff, 0x8899aa, 1.6));
scene.add(new AmbientLight(0xffffff, 0.35));
const key = new DirectionalLight(0xffffff, 1.8);
key.position.set(3, 5, 4);
scene.add(key);
const teapot = new Mesh(
  new TeapotGeometry(1, 15),
  new MeshStandardMaterial({ color: 0xc9a227, roughness: 0.45, metalness: 0.1 }),
);
scene.add(teapot);

const camera = new PerspectiveCamera(40, width / height, 0.05, 200);
camera.position.set(4.2, 3, 5.4);
camera.lookAt(0, 0, 0);
const controls = new OrbitControls(camera, canvas);
controls.enablePan = false;

let pending = false;
function draw() {
  pending = false;
  renderer.setScissorTest(true);
  renderer.setClearColor(0x000000, 0);
  renderer.clear();
  renderer.setViewport(0, 0, width, height);
  renderer.setScissor(0, 0, width, height);
  renderer.render(scene, camera);
  if (spin) {
    teapot.rotation.y += 0.02;
    request();
  }
}
const request = () => {
  if (!pending) {
    pending = true;
    requestAnimationFrame(draw);
  }
};
controls.addEventListener('change', request);
request();
