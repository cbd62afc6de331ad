/**
 * The one place where our math values become three.js objects: teapots, axes,
 * arrows, labels, lights, and orientations from our Quat and row-major Mat3.
 * Colours and thicknesses come from the theme's palette (palette.ts), read
 * when an object is made.
 */
import {
  AmbientLight,
  BufferGeometry,
  Float32BufferAttribute,
  ConeGeometry,
  CustomBlending,
  CylinderGeometry,
  DirectionalLight,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  MeshStandardMaterial,
  OneFactor,
  OneMinusSrcAlphaFactor,
  Quaternion,
  SrcAlphaFactor,
  Vector3,
  type InterleavedBufferAttribute,
  type Material,
  type Object3D,
  type Scene,
} from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Mat3 } from '../math/matrix';
import type { Quat, Vec3 } from '../math/quaternion';
import { scenePalette } from './palette';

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
  /** Default: the palette's teapot colour. */
  readonly color?: number;
  /** Below 1 the teapot is drawn as a faint ghost (the palette's ghosts say how faint each may be). */
  readonly opacity?: number;
}

/** The Utah teapot, lid fitted, centred on the origin; a see-through one is a ghost (ghostMaterial). */
export function createTeapot({ size = 0.8, color, opacity = 1 }: TeapotOptions = {}): Mesh {
  return bodyMesh(teapotGeometry(size), color ?? scenePalette().body.teapot, opacity);
}

const tessellated = new Map<number, TeapotGeometry>();

/**
 * A teapot's geometry of `size`, its own to dispose: a copy of the one tessellated for that size, since a copy of the
 * arrays costs a fraction of the tessellation, which presenter mode would otherwise pay again for every teapot.
 */
function teapotGeometry(size: number): BufferGeometry {
  let made = tessellated.get(size);
  if (!made) tessellated.set(size, (made = new TeapotGeometry(size, 8, true, true, true, true, true)));
  return new BufferGeometry().copy(made);
}

/** Ghosts are drawn first of all: see ghostMaterial. */
const GHOST_RENDER_ORDER = -1;

function bodyMesh(geometry: BufferGeometry, color: number, opacity: number): Mesh {
  const mesh = new Mesh(geometry, surfaceMaterial(color, opacity));
  if (opacity < 1) mesh.renderOrder = GHOST_RENDER_ORDER;
  return mesh;
}

/**
 * The material of solid things in every view; a see-through one (opacity below 1) is a ghost's (ghostMaterial).
 * It glows as the palette says, as the marks do: on the dark stage the gold teapot's shadowed side was 2:1 against
 * it (the glow is a uniform, 0 on the page: no other shader to compile).
 */
export function surfaceMaterial(color: number, opacity = 1): MeshStandardMaterial | MeshLambertMaterial {
  if (opacity < 1) return ghostMaterial(color, opacity);
  return new MeshStandardMaterial({
    color,
    roughness: 0.45,
    metalness: 0.1,
    emissive: color,
    emissiveIntensity: scenePalette().glow,
  });
}

/**
 * A faint copy of a body (a pose on the way, p and q beside s). It takes the cheaper Lambert shader: software
 * WebGL spends seconds compiling a second, transparent variant of the standard one, and a faint copy shows no
 * highlights anyway. It glows as the palette says (on the dark stage its shadowed side would be a gap), and it
 * is blended as three.js's normal blending does, but drawn before the solid things (in their pass, with
 * GHOST_RENDER_ORDER, writing no depth): a body it overlaps stays whole in front of it, where a ghost drawn after
 * would veil it — a ghost must be opaque enough to read on the stage, and sits where the body turns.
 */
function ghostMaterial(color: number, opacity: number): MeshLambertMaterial {
  return new MeshLambertMaterial({
    color,
    opacity,
    emissive: color,
    emissiveIntensity: scenePalette().glow,
    depthWrite: false,
    blending: CustomBlending,
    blendSrc: SrcAlphaFactor,
    blendDst: OneMinusSrcAlphaFactor,
    blendSrcAlpha: OneFactor,
    blendDstAlpha: OneMinusSrcAlphaFactor,
  });
}

/**
 * The material of lit marks — tubes, rings, dots, arcs: a surface that glows as the palette says, so that its
 * side away from the lights still clears the stage (the glow is a uniform: no other shader to compile). A
 * see-through mark (a quieter dot) takes the Lambert shader, as a ghost does.
 */
export function markMaterial(color: number, opacity = 1): MeshStandardMaterial | MeshLambertMaterial {
  const glow = { emissive: color, emissiveIntensity: scenePalette().glow };
  if (opacity < 1) return new MeshLambertMaterial({ color, transparent: true, opacity, depthWrite: false, ...glow });
  return new MeshStandardMaterial({ color, roughness: 0.45, metalness: 0.1, ...glow });
}

/** A text label that stays upright on screen; `className` styles it (e.g. "axis-label axis-x"). */
export function createLabel(text: string, className: string): CSS2DObject {
  const element = document.createElement('span');
  element.className = className;
  element.textContent = text;
  return new CSS2DObject(element);
}

/**
 * An arrow from the origin along `direction`, `length` long (scene units); `radius` is the shaft's in the
 * light theme, thicker as the palette's strokes say (presenter mode).
 */
export function createArrow(direction: Vec3, length: number, color: number, radius = 0.02): Group {
  const group = new Group();
  const material = new MeshBasicMaterial({ color });
  const headLength = Math.min(0.18, length * 0.3);
  // A thicker shaft only: the head keeps its size, so that arrows that meet do not merge into one blot.
  const r = radius * scenePalette().width.stroke;
  const shaft = new Mesh(new CylinderGeometry(r, r, length - headLength, 10), material);
  shaft.position.y = (length - headLength) / 2;
  const head = new Mesh(new ConeGeometry(radius * 3, headLength, 14), material);
  head.position.y = length - headLength / 2;
  group.add(shaft, head);
  pointAlong(group, direction);
  return group;
}

/**
 * Draws `object` and everything in it over the scene, without the depth test, after what has a lower `order` (the
 * solid things are 0): a mark that must stay in sight where a body would hide it. Its materials must be its own
 * (each mark here makes its own).
 */
export function drawOver(object: Object3D, order: number): void {
  object.traverse((part) => {
    const { material } = part as { material?: Material | Material[] };
    if (!material) return;
    for (const m of Array.isArray(material) ? material : [material]) m.depthTest = false;
    part.renderOrder = order;
  });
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

/** Three labelled arrows: x red, y green, z blue (the palette's shades of them). */
export function createAxes({ length = 1.4, suffix = '', radius = 0.015, upper = false }: AxesOptions = {}): Group {
  const group = new Group();
  const colors = scenePalette().axis;
  for (const axis of ['x', 'y', 'z'] as const) {
    const arrow = createArrow(UNIT[axis], length, colors[axis], radius);
    const letter = (upper ? axis.toUpperCase() : axis) + suffix;
    const label = createLabel(letter, `axis-label axis-${axis}`);
    label.position.copy(UNIT[axis]).multiplyScalar(length + 0.14);
    group.add(arrow, label);
  }
  return group;
}

/** A polyline: a plain WebGL line (one pixel wide) where the palette's lines are that thin, else a wide line. */
export type Polyline = Line | Line2;

/**
 * A polyline through `points` (scene units), as wide as the palette's lines (or its `fine` ones, for a
 * reference grid): one pixel in the light theme (the cheap WebGL line: a wide line in both themes made slerp's
 * orbit frame four times slower in software WebGL), more in presenter mode (three.js's screen-space wide line,
 * which sets its own resolution from each view's viewport as it is drawn). Each kind's program is kept compiled
 * for both (`keepLinePrograms`, renderer.ts), so that presenter mode switched in place compiles no shader.
 */
export function createPolyline(points: readonly Vec3[], color: number, weight: 'line' | 'fine' = 'line'): Polyline {
  const width = scenePalette().width[weight];
  if (width <= 1) return new Line(lineGeometry(points), new LineBasicMaterial({ color }));
  return new Line2(wideLineGeometry(points), new LineMaterial({ color, linewidth: width }));
}

/**
 * Several polylines of one colour and weight as one object, drawn at once (a reference grid's lines: one draw call,
 * not one each, which software WebGL pays for in every frame). Each polyline is its own run of segments.
 */
export function createPolylines(
  lines: readonly (readonly Vec3[])[],
  color: number,
  weight: 'line' | 'fine' = 'line',
): LineSegments | LineSegments2 {
  const ends: number[] = [];
  for (const line of lines)
    for (let i = 1; i < line.length; i++) {
      const a = line[i - 1]!,
        b = line[i]!;
      ends.push(a.x, a.y, a.z, b.x, b.y, b.z);
    }
  const width = scenePalette().width[weight];
  if (width <= 1) {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(ends, 3));
    return new LineSegments(geometry, new LineBasicMaterial({ color }));
  }
  return new LineSegments2(
    new LineSegmentsGeometry().setPositions(ends),
    new LineMaterial({ color, linewidth: width }),
  );
}

/**
 * Moves a polyline to `points`: written into its buffers when it has as many points as before (a trace that follows
 * a path every frame allocates nothing), else given a new geometry.
 */
export function setPolylinePoints(line: Polyline, points: readonly Vec3[]): void {
  if (line instanceof Line2) {
    // A wide line's buffer holds each segment's two ends: (start xyz, end xyz) per segment.
    const ends = line.geometry.getAttribute('instanceStart') as InterleavedBufferAttribute | undefined;
    if (points.length >= 2 && ends && ends.data.array.length === (points.length - 1) * 6) {
      const array = ends.data.array;
      for (let i = 1; i < points.length; i++) {
        const a = points[i - 1]!,
          b = points[i]!,
          at = (i - 1) * 6;
        array[at] = a.x;
        array[at + 1] = a.y;
        array[at + 2] = a.z;
        array[at + 3] = b.x;
        array[at + 4] = b.y;
        array[at + 5] = b.z;
      }
      ends.data.needsUpdate = true;
      line.geometry.computeBoundingBox();
      line.geometry.computeBoundingSphere();
      return;
    }
    line.geometry.dispose();
    line.geometry = wideLineGeometry(points);
    return;
  }
  const position = line.geometry.getAttribute('position');
  if (position.count === points.length) {
    points.forEach((p, i) => position.setXYZ(i, p.x, p.y, p.z));
    position.needsUpdate = true;
    line.geometry.computeBoundingSphere();
    return;
  }
  line.geometry.dispose();
  line.geometry = lineGeometry(points);
}

const lineGeometry = (points: readonly Vec3[]) =>
  new BufferGeometry().setFromPoints(points.map((p) => new Vector3(p.x, p.y, p.z)));

/** A wide line needs two points at least: fewer draw nothing (a point twice, or the origin twice). */
function wideLineGeometry(points: readonly Vec3[]): LineGeometry {
  const at = points.length >= 2 ? points : [points[0] ?? { x: 0, y: 0, z: 0 }, points[0] ?? { x: 0, y: 0, z: 0 }];
  return new LineGeometry().setPositions(at.flatMap((p) => [p.x, p.y, p.z]));
}

/**
 * One line of each kind the two palettes draw (a plain line, a wide line), for a renderer to compile and keep: a
 * program stays while a material uses it, so the one presenter mode's scenes need is there when P makes them.
 */
export function linesOfBothPalettes(): Object3D[] {
  const ends = [new Vector3(0, 0, 0), new Vector3(0, 0, 0)];
  return [
    new Line(new BufferGeometry().setFromPoints(ends), new LineBasicMaterial()),
    new Line2(new LineGeometry().setPositions([0, 0, 0, 0, 0, 0]), new LineMaterial({ linewidth: 2 })),
  ];
}

/** Orients an object by our row-major 3×3 rotation matrix. */
export function setRotationMatrix(object: Object3D, m: Mat3): void {
  // Matrix4.set takes rows, as our Mat3 stores them; only .elements is column-major.
  const m4 = new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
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
export function createTeapots(count: number, { size = 0.8, color, opacity = 1 }: TeapotOptions = {}): Mesh[] {
  const geometry = teapotGeometry(size);
  const c = color ?? scenePalette().body.teapot;
  return Array.from({ length: count }, () => bodyMesh(geometry, c, opacity));
}

/**
 * Transforms an object by our row-major 3×3 matrix as it is: any linear map, not only a rotation (a blend of two
 * rotation matrices squashes the teapot). From then on the object keeps this matrix; its position, quaternion and
 * scale are not used.
 */
export function setLinearMatrix(object: Object3D, m: Mat3): void {
  object.matrixAutoUpdate = false;
  object.matrix.set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
  object.matrixWorldNeedsUpdate = true;
}
