/** The rotation chapter's 3D picture: p's circles about each axis with the arcs they sweep, the arrows, and the turn markers. Pure. */
import { type Quat } from '../../math/quaternion';
import { pointOnSweep, sweepArc, sweepCircle, type SweepCircle } from '../../math/sweep';
import { addVec3, crossVec3, degToRad, lengthVec3, scaleVec3, type Vec3 } from '../../math/vector';
// Types only (erased): the model's values the picture is drawn from.
import type { AxisAngleRotation, Composition, Order } from './model';

/** A leg of the path: p's circle about one axis, and the arc it sweeps. */
export interface PictureLeg {
  /** 'main' for the path the teapot takes, 'other' for the product drawn for contrast. */
  readonly style: 'main' | 'other';
  /** Which rotation turns it: q's axis or r's. */
  readonly by: 'q' | 'r';
  readonly circle: SweepCircle;
  /** The angle swept, radians (as signed as the rotation's; more than a turn covers the circle). */
  readonly angle: number;
  /** The whole circle (empty when p lies on the axis and there is none). */
  readonly ring: readonly Vec3[];
  /** Where the leg starts and ends. */
  readonly from: Vec3;
  readonly to: Vec3;
  /** Halfway along the arc, where its angle is named. */
  readonly mid: Vec3;
}

export type ArrowRole = 'p' | 'mid' | 'end' | 'otherMid' | 'otherEnd';
export interface PictureArrow {
  readonly role: ArrowRole;
  readonly vector: Vec3;
  /** Notation, the same in every language: p, p′, p″, r p r*. */
  readonly label: string;
}

/** A curved arrow around an axis showing which way a signed angle turns (right-handed). */
export interface TurnMarker {
  /** 'u' for (u, θ), 'negU' for (−u, −θ): both turn the same way. */
  readonly role: 'u' | 'negU';
  /** The small circle around the axis it is drawn on (its centre is on the axis). */
  readonly circle: SweepCircle;
  /** How far round it goes, radians, signed as the angle it shows. */
  readonly sweep: number;
  /** Its middle (for the label) and its end, with the direction of travel there (for the arrowhead). */
  readonly mid: Vec3;
  readonly end: Vec3;
  readonly tangent: Vec3;
}

export interface Picture {
  /** Scene units per unit of p: max(1, |p|), so that p fits beside the axes. */
  readonly extent: number;
  /** Length of the drawn axis arrow u (the drag handle is at its tip). */
  readonly axisLength: number;
  readonly u: Vec3;
  readonly rAxis: Vec3 | null;
  readonly legs: readonly PictureLeg[];
  readonly arrows: readonly PictureArrow[];
  readonly markers: readonly TurnMarker[];
  /** The orientation of the teapot: the combined rotation shown (q, rq or qr). */
  readonly pose: Quat;
}

/** Below this radius (relative to the picture), a circle is a point and is not drawn. */
const DEGENERATE_RADIUS = 1e-9;
/** How much of a turn a turn marker's arc covers. */
const MARKER_SWEEP = degToRad(250);

function leg(style: PictureLeg['style'], by: PictureLeg['by'], axis: Vec3, from: Vec3, angleDeg: number): PictureLeg {
  const circle = sweepCircle(axis, from);
  const angle = degToRad(angleDeg);
  const flat = circle.radius <= DEGENERATE_RADIUS * Math.max(1, lengthVec3(from));
  return {
    style,
    by,
    circle,
    angle,
    ring: flat ? [] : sweepArc(circle, 0, 2 * Math.PI),
    from,
    to: pointOnSweep(circle, angle),
    mid: pointOnSweep(circle, angle / 2),
  };
}

/** A curved arrow of radius `radius` around `axis` at `at`, turning the way `angle`'s sign says. */
export function turnMarker(
  role: TurnMarker['role'],
  axis: Vec3,
  at: Vec3,
  radius: number,
  angleDeg: number,
): TurnMarker {
  // Any point off the axis starts the arc; the circle through it about the axis is the marker.
  const helper = Math.abs(axis.x) < 0.9 ? { x: 1, y: 0, z: 0 } : { x: 0, y: 1, z: 0 };
  const across = crossVec3(axis, helper);
  const circle = sweepCircle(axis, addVec3(at, scaleVec3(across, radius / lengthVec3(across))));
  const sweep = Math.sign(angleDeg) * MARKER_SWEEP;
  // d/dα of c + cos α·a + sin α·(u × a), in the direction of travel.
  const c = Math.cos(sweep),
    s = Math.sin(sweep),
    sign = Math.sign(angleDeg);
  const tangent = {
    x: sign * (-s * circle.start.x + c * circle.side.x),
    y: sign * (-s * circle.start.y + c * circle.side.y),
    z: sign * (-s * circle.start.z + c * circle.side.z),
  };
  return { role, circle, sweep, mid: pointOnSweep(circle, sweep / 2), end: pointOnSweep(circle, sweep), tangent };
}

export function picture(
  rotation: AxisAngleRotation,
  p: Vec3,
  pPrime: Vec3,
  second: Composition | null,
  order: Order,
): Picture {
  const extent = Math.max(1, lengthVec3(p));
  const axisLength = 1.3 * extent;
  const u = rotation.axis.unit;
  const markers =
    rotation.angleDeg === 0
      ? []
      : [
          turnMarker('u', u, scaleVec3(u, 0.8 * axisLength), 0.15 * extent, rotation.angleDeg),
          turnMarker('negU', scaleVec3(u, -1), scaleVec3(u, -0.72 * axisLength), 0.15 * extent, -rotation.angleDeg),
        ];
  const base = { extent, axisLength, u, markers };
  if (!second) {
    return {
      ...base,
      rAxis: null,
      legs: [leg('main', 'q', u, p, rotation.angleDeg)],
      arrows: [
        { role: 'p', vector: p, label: 'p' },
        { role: 'end', vector: pPrime, label: 'p′' },
      ],
      pose: rotation.q,
    };
  }
  const { r } = second;
  const rAxis = r.axis.unit;
  const lecture = [leg('main', 'q', u, p, rotation.angleDeg), leg('main', 'r', rAxis, pPrime, r.angleDeg)];
  if (order === 'rq') {
    return {
      ...base,
      rAxis,
      legs: lecture,
      arrows: [
        { role: 'p', vector: p, label: 'p' },
        { role: 'mid', vector: pPrime, label: 'p′' },
        { role: 'end', vector: second.rqRotated, label: 'p″' },
      ],
      pose: second.rq,
    };
  }
  return {
    ...base,
    rAxis,
    legs: [
      leg('main', 'r', rAxis, p, r.angleDeg),
      leg('main', 'q', u, second.rFirst, rotation.angleDeg),
      ...lecture.map((l) => ({ ...l, style: 'other' as const })),
    ],
    arrows: [
      { role: 'p', vector: p, label: 'p' },
      { role: 'mid', vector: second.rFirst, label: 'r p r*' },
      { role: 'end', vector: second.qrRotated, label: 'p″ (qr)' },
      { role: 'otherMid', vector: pPrime, label: 'p′' },
      { role: 'otherEnd', vector: second.rqRotated, label: 'p″ (rq)' },
    ],
    pose: second.qr,
  };
}
