/**
 * A physical gimbal as three.js objects: three nested rings (TorusGeometry),
 * each turning about its own axis in its parent's frame, the outermost about
 * a fixed world axis, with a payload group in the innermost. Ring n lies in
 * the plane of its own axis and its child's axis (the innermost: its own axis
 * and the outermost's), so at rest the three rings are mutually perpendicular
 * and the pivots of each child sit on its parent. Colours and thicknesses are
 * the palette's (the rings in the axis hues, glowing on the dark stage).
 */
import {
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  SphereGeometry,
  TorusGeometry,
  type Object3D,
} from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { fromAxisAngle, type Vec3 } from '../math/quaternion';
import { createLabel, pointAlong, setQuaternion, type Axis } from './objects';
import { scenePalette } from './palette';

const UNIT: Record<Axis, Vec3> = { x: { x: 1, y: 0, z: 0 }, y: { x: 0, y: 1, z: 0 }, z: { x: 0, y: 0, z: 1 } };

export interface RingOptions {
  readonly radius: number;
  /** Thickness of the ring's tube (in the light theme; thicker as the palette's strokes say). */
  readonly tube?: number;
  readonly color: number;
  /** The ring's plane is perpendicular to this direction. */
  readonly normal: Vec3;
}

/** A flat ring (torus) centred on the origin, in the plane perpendicular to `normal`. */
export function createRing({ radius, tube = 0.035, color, normal }: RingOptions): Mesh {
  const palette = scenePalette();
  const geometry = new TorusGeometry(radius, tube * palette.width.stroke, 12, 120);
  // TorusGeometry lies in the xy plane; turn its normal (+z) to +y, the direction pointAlong aims.
  geometry.rotateX(-Math.PI / 2);
  const material = new MeshStandardMaterial({
    color,
    // On the dark stage the ring glows, so that its side away from the lights still clears the stage.
    emissive: color,
    emissiveIntensity: palette.glow,
    roughness: 0.5,
    metalness: 0.2,
  });
  const mesh = new Mesh(geometry, material);
  pointAlong(mesh, normal);
  return mesh;
}

/**
 * A rod along `direction` from `from` to `to` (distances from the origin), e.g. a pivot pin or an axis line;
 * `radius` is the light theme's, thicker as the palette's strokes say.
 */
export function createRod(direction: Vec3, from: number, to: number, radius: number, color: number): Mesh {
  const length = Math.abs(to - from);
  const r = radius * scenePalette().width.stroke;
  const geometry = new CylinderGeometry(r, r, length, 10);
  geometry.translate(0, (from + to) / 2, 0);
  const material = new MeshBasicMaterial({ color });
  const mesh = new Mesh(geometry, material);
  pointAlong(mesh, direction);
  return mesh;
}

export interface GimbalOptions {
  /** The rings' axes, outermost first (the matrix factors left to right). */
  readonly axes: readonly [Axis, Axis, Axis];
  /** Ring radii, outermost first. */
  readonly radii?: readonly [number, number, number];
  readonly tube?: number;
  /** Text by each ring's axis line, outermost first (e.g. "x · α"). */
  readonly labels: readonly [string, string, string];
}

export interface Gimbal {
  /** Add this to the scene; it holds the fixed stand and the rings. */
  readonly root: Group;
  /** The turning groups, outermost first: ring n turns about axes[n] in ring n−1's frame. */
  readonly rings: readonly [Group, Group, Group];
  /** Inside the innermost ring; turns with it (put the teapot here). */
  readonly payload: Group;
  /** Each ring's label (`labels`), outermost first. */
  readonly labels: readonly [CSS2DObject, CSS2DObject, CSS2DObject];
  /** Sets the three ring angles (radians), outermost first. */
  setAngles(angles: readonly [number, number, number]): void;
}

/** Builds the rig; the viewport's dispose frees its geometries and materials with the rest of the scene. */
export function createGimbal({ axes, radii = [1.6, 1.32, 1.04], tube = 0.035, labels }: GimbalOptions): Gimbal {
  const root = new Group();
  root.name = 'gimbal';
  const standRadius = radii[0] + 0.28;
  const palette = scenePalette();

  // The fixed stand: bearings on the outermost axis, which is a fixed world axis.
  for (const side of [1, -1]) {
    const bearing = new Mesh(
      new SphereGeometry(0.07, 16, 10),
      new MeshStandardMaterial({
        color: palette.pivot,
        emissive: palette.pivot,
        emissiveIntensity: palette.glow,
        roughness: 0.6,
      }),
    );
    const u = UNIT[axes[0]];
    bearing.position.set(u.x * side * standRadius, u.y * side * standRadius, u.z * side * standRadius);
    root.add(bearing);
  }

  const rings: Group[] = [];
  const ringLabels: CSS2DObject[] = [];
  let parent: Object3D = root;
  for (let n = 0; n < 3; n++) {
    const axis = axes[n]!;
    const child = axes[(n + 1) % 3]!;
    const normal = axes.find((a) => a !== axis && a !== child)!;
    const group = new Group();
    group.name = `ring-${axis}`;
    group.add(createRing({ radius: radii[n]!, tube, color: palette.axis[axis], normal: UNIT[normal] }));
    // Pivot pins from this ring out to its parent (the stand for the outermost).
    const outer = n === 0 ? standRadius : radii[n - 1]!;
    for (const side of [1, -1]) {
      const dir = { x: UNIT[axis].x * side, y: UNIT[axis].y * side, z: UNIT[axis].z * side };
      group.add(createRod(dir, radii[n]!, outer, tube * 0.7, palette.pivot));
    }
    // The ring's axis, drawn through the whole rig: thin beside the ring, but in its full colour.
    const reach = standRadius + 0.3 - n * 0.12;
    group.add(createRod(UNIT[axis], -reach, reach, 0.008, palette.axis[axis]));
    // The label sits just outside the ring's own pivot, so the outer and inner labels stay apart when their axes meet.
    const label = createLabel(labels[n]!, `axis-label axis-${axis} ring-label`);
    const k = radii[n]! + 0.12;
    label.position.set(UNIT[axis].x * k, UNIT[axis].y * k, UNIT[axis].z * k);
    group.add(label);
    ringLabels.push(label);
    parent.add(group);
    rings.push(group);
    parent = group;
  }
  const payload = new Group();
  parent.add(payload);

  return {
    root,
    rings: rings as [Group, Group, Group],
    payload,
    labels: ringLabels as [CSS2DObject, CSS2DObject, CSS2DObject],
    setAngles(angles) {
      for (let n = 0; n < 3; n++) setQuaternion(rings[n]!, fromAxisAngle(UNIT[axes[n]!], angles[n]!));
    },
  };
}
