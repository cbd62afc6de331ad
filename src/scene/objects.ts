/**
 * The one place where our math values become three.js objects: teapots, axes,
 * arrows, labels, lights, and orientations from our Quat and row-major Mat3.
 */
import {
  AmbientLight,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  MeshStandardMaterial,
  Quaternion,
  Vector3,
  type Object3D,
  type Scene,
} from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Mat3 } from '../math/matrix';
import type { Quat, Vec3 } from '../math/quaternion';

/** Axis colours, fixed in every theme (as three.js's AxesHelper: x red, y green, z blue). */
export const AXIS_COLORS = { x: 0xd7301f, y: 0x117a3d, z: 0x2166ac } as const;
/** p, q and the interpolated s keep one colour each across all chapters. */
export const ROLE_COLORS = { p: 0x7b3294, q: 0xe08214, s: 0x008b8b, neutral: 0x8c96a8 } as const;
export type Axis = 'x' | 'y' | 'z';

const UNIT: Record<Axis, Vector3> = { x: new Vector3(1, 0, 0), y: new Vector3(0, 1, 0), z: new Vector3(0, 0, 1) };

export function addLights(scene: Scene): void {
  scene.add(new HemisphereLight(0xffffff, 0x8899aa, 1.6));
  scene.add(new AmbientLight(0xffffff, 0.35));
  const key = new DirectionalLight(0xffffff, 1.8);
  key.position.set(3, 5, 4);
  scene.add(key);
}

export interface TeapotOptions {
  /** Height scale in scene units (TeapotGeometry's own default is 50). */
  readonly size?: number;
  readonly color?: number;
  /** Below 1 the teapot is drawn as a faint ghost. */
  readonly opacity?: number;
}

/** The Utah teapot, lid fitted, centred on the origin. */
export function createTeapot({ size = 0.8, color = 0xc9a227, opacity = 1 }: TeapotOptions = {}): Mesh {
  const geometry = new TeapotGeometry(size, 8, true, true, true, true, true);
  return new Mesh(geometry, surfaceMaterial(color, opacity));
}

/**
 * The material of solid things in every view. A see-through one (opacity below 1) gets the cheaper
 * Lambert shader: software WebGL spends seconds compiling a second, transparent variant of the
 * standard one, and a faint copy shows no highlights anyway.
 */
export function surfaceMaterial(color: number, opacity = 1): MeshStandardMaterial | MeshLambertMaterial {
  if (opacity < 1) return new MeshLambertMaterial({ color, transparent: true, opacity, depthWrite: false });
  return new MeshStandardMaterial({ color, roughness: 0.45, metalness: 0.1 });
}

/** A text label that stays upright on screen; `className` styles it (e.g. "axis-label axis-x"). */
export function createLabel(text: string, className: string): CSS2DObject {
  const element = document.createElement('span');
  element.className = className;
  element.textContent = text;
  return new CSS2DObject(element);
}

/** An arrow from the origin along `direction`, `length` long (scene units). */
export function createArrow(direction: Vec3, length: number, color: number, radius = 0.02): Group {
  const group = new Group();
  const material = new MeshBasicMaterial({ color });
  const headLength = Math.min(0.18, length * 0.3);
  const shaft = new Mesh(new CylinderGeometry(radius, radius, length - headLength, 10), material);
  shaft.position.y = (length - headLength) / 2;
  const head = new Mesh(new ConeGeometry(radius * 3, headLength, 14), material);
  head.position.y = length - headLength / 2;
  group.add(shaft, head);
  pointAlong(group, direction);
  return group;
}

/** Turns an object whose own +y is its length so that it points along `direction`. */
export function pointAlong(object: Object3D, direction: Vec3): void {
  const d = new Vector3(direction.x, direction.y, direction.z);
  if (d.lengthSq() === 0) return;
  object.quaternion.setFromUnitVectors(UNIT.y, d.normalize());
}

export interface AxesOptions {
  readonly length?: number;
  /** Suffix for the letters, e.g. "′" for the body's own axes. */
  readonly suffix?: string;
  readonly radius?: number;
  /** Upper-case letters for body axes (X, Y, Z). */
  readonly upper?: boolean;
}

/** Three labelled arrows: x red, y green, z blue. */
export function createAxes({ length = 1.4, suffix = '', radius = 0.015, upper = false }: AxesOptions = {}): Group {
  const group = new Group();
  for (const axis of ['x', 'y', 'z'] as const) {
    const arrow = createArrow(UNIT[axis], length, AXIS_COLORS[axis], radius);
    const letter = (upper ? axis.toUpperCase() : axis) + suffix;
    const label = createLabel(letter, `axis-label axis-${axis}`);
    label.position.copy(UNIT[axis]).multiplyScalar(length + 0.14);
    group.add(arrow, label);
  }
  return group;
}

/** A polyline through `points` (scene units). */
export function createPolyline(points: readonly Vec3[], color: number, opacity = 1): Line {
  const geometry = new BufferGeometry().setFromPoints(points.map((p) => new Vector3(p.x, p.y, p.z)));
  const material = new LineBasicMaterial({ color, transparent: opacity < 1, opacity });
  return new Line(geometry, material);
}

/** Replaces a polyline's points in place. */
export function setPolylinePoints(line: Line, points: readonly Vec3[]): void {
  line.geometry.dispose();
  line.geometry = new BufferGeometry().setFromPoints(points.map((p) => new Vector3(p.x, p.y, p.z)));
}

/** Orients an object by our row-major 3×3 rotation matrix. */
export function setRotationMatrix(object: Object3D, m: Mat3): void {
  // Matrix4.set takes rows, as our Mat3 stores them; only .elements is column-major.
  const m4 = new Matrix4().set(m[0]!, m[1]!, m[2]!, 0, m[3]!, m[4]!, m[5]!, 0, m[6]!, m[7]!, m[8]!, 0, 0, 0, 0, 1);
  object.quaternion.setFromRotationMatrix(m4);
}

/** Orients an object by our quaternion (x, y, z, w — the same component order as three.js). */
export function setQuaternion(object: Object3D, q: Quat): void {
  object.quaternion.copy(new Quaternion(q.x, q.y, q.z, q.w).normalize());
}

export function setPosition(object: Object3D, v: Vec3): void {
  object.position.set(v.x, v.y, v.z);
}

/**
 * `count` teapots of one size sharing one geometry, each with its own material: several views of one lesson cost
 * one tessellation.
 */
export function createTeapots(
  count: number,
  { size = 0.8, color = 0xc9a227, opacity = 1 }: TeapotOptions = {},
): Mesh[] {
  const geometry = new TeapotGeometry(size, 8, true, true, true, true, true);
  return Array.from({ length: count }, () => new Mesh(geometry, surfaceMaterial(color, opacity)));
}

/**
 * Transforms an object by our row-major 3×3 matrix as it is: any linear map, not only a rotation (a blend of two
 * rotation matrices squashes the teapot). From then on the object keeps this matrix; its position, quaternion and
 * scale are not used.
 */
export function setLinearMatrix(object: Object3D, m: Mat3): void {
  object.matrixAutoUpdate = false;
  object.matrix.set(m[0]!, m[1]!, m[2]!, 0, m[3]!, m[4]!, m[5]!, 0, m[6]!, m[7]!, m[8]!, 0, 0, 0, 0, 1);
  object.matrixWorldNeedsUpdate = true;
}
