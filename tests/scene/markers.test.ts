// @vitest-environment happy-dom
/**
 * Marks drawn at once: many dots or rings are one instanced mesh (scene/markers.ts), each instance where createDot
 * or createRing would have put its own mesh, and disposeTree frees the instances' buffer too; many polylines of one
 * colour are one set of line segments (scene/objects.ts), and a polyline moved keeps its buffers.
 */
import { Group, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createDots, createRing, createRings } from '../../src/scene/markers';
import { Line2 } from 'three/addons/lines/Line2.js';
import { createPolyline, createPolylines, setPolylinePoints } from '../../src/scene/objects';
import { disposeTree } from '../../src/scene/renderer';

/** What a Float32Array keeps of a unit rotation's entries (2⁻²⁴ ≈ 6e-8 each), with room for the decomposition. */
const FLOAT32 = 1e-6;

const at = (mesh: ReturnType<typeof createDots>, i: number) => {
  const matrix = new Matrix4();
  mesh.getMatrixAt(i, matrix);
  const position = new Vector3();
  const rotation = new Quaternion();
  matrix.decompose(position, rotation, new Vector3());
  return { position, rotation };
};

describe('instanced markers', () => {
  it('puts one dot at each position, in one draw, with bounds around all of them', () => {
    const positions = [
      { x: 1, y: 0, z: 0 },
      { x: 0, y: -2, z: 0.5 },
      { x: -3, y: 1, z: 2 },
    ];
    const dots = createDots(positions, 0.05, 0x336699);
    expect(dots.count).toBe(3);
    positions.forEach((p, i) => expect(at(dots, i).position.toArray()).toEqual([p.x, p.y, p.z]));
    // Bounds of the geometry at the origin alone would cull the dot at (−3, 1, 2).
    const far = new Vector3(-3, 1, 2);
    expect(dots.boundingSphere!.containsPoint(far)).toBe(true);
  });

  it('turns each ring as createRing turns its own: the hole faces the direction given', () => {
    const places = [
      { position: { x: 0, y: 0, z: 1 }, direction: { x: 1, y: 0, z: 0 } },
      { position: { x: 2, y: 0, z: 0 }, direction: { x: 0, y: 0.6, z: 0.8 } },
    ];
    const rings = createRings(places, 0.1, 0.01, 0x000000);
    expect(rings.count).toBe(2);
    places.forEach(({ position, direction }, i) => {
      const one = createRing(0.1, 0.01, 0x000000, direction);
      // The instance matrices are a Float32Array (what the GPU reads): single precision, about 6e-8.
      const { position: p, rotation } = at(rings, i);
      expect(p.toArray()).toEqual([position.x, position.y, position.z]);
      expect(rotation.angleTo(one.quaternion)).toBeLessThan(FLOAT32);
      const up = new Vector3(0, 1, 0).applyQuaternion(rotation);
      expect(up.distanceTo(new Vector3(direction.x, direction.y, direction.z))).toBeLessThan(FLOAT32);
    });
  });

  it('is freed whole by disposeTree: geometry, material and the instances’ own buffer', () => {
    const dots = createDots([{ x: 0, y: 0, z: 0 }], 0.05, 0x336699);
    const freed: string[] = [];
    dots.addEventListener('dispose', () => freed.push('instances'));
    dots.geometry.addEventListener('dispose', () => freed.push('geometry'));
    (dots.material as unknown as { addEventListener(type: 'dispose', f: () => void): void }).addEventListener(
      'dispose',
      () => freed.push('material'),
    );
    const group = new Group().add(dots);
    disposeTree(group);
    expect(freed.sort()).toEqual(['geometry', 'instances', 'material']);
    expect(group.children).toHaveLength(0);
  });
});

describe('polylines drawn at once', () => {
  it('are one set of segments: each polyline its own run, none joining the end of one to the start of the next', () => {
    const a = [
      { x: 0, y: 0, z: 0 },
      { x: 1, y: 0, z: 0 },
      { x: 1, y: 1, z: 0 },
    ];
    const b = [
      { x: 5, y: 5, z: 5 },
      { x: 6, y: 5, z: 5 },
    ];
    const lines = createPolylines([a, b, [{ x: 9, y: 9, z: 9 }]], 0x808080, 'fine');
    const position = lines.geometry.getAttribute('position');
    const ends = Array.from({ length: position.count }, (_, i) => [
      position.getX(i),
      position.getY(i),
      position.getZ(i),
    ]);
    // Three segments: a's two and b's one; a single point draws none.
    expect(ends).toEqual([
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [1, 1, 0],
      [5, 5, 5],
      [6, 5, 5],
    ]);
  });
});

describe('a polyline moved to new points', () => {
  const path = (shift: number) => [
    { x: shift, y: 0, z: 0 },
    { x: shift, y: 1, z: 0 },
    { x: shift, y: 1, z: 1 },
  ];
  const ends = (line: ReturnType<typeof createPolyline>) => {
    if (line instanceof Line2) {
      const start = line.geometry.getAttribute('instanceStart');
      const end = line.geometry.getAttribute('instanceEnd');
      return Array.from({ length: start.count }, (_, i) => [start.getX(i), start.getY(i), start.getZ(i), end.getZ(i)]);
    }
    const position = line.geometry.getAttribute('position');
    return Array.from({ length: position.count }, (_, i) => [position.getX(i), position.getY(i), position.getZ(i)]);
  };

  for (const present of [false, true])
    it(`keeps its geometry when it has as many points (${present ? 'a wide line' : 'a plain line'}), else takes a new one`, () => {
      document.documentElement.classList.toggle('present', present);
      try {
        const line = createPolyline(path(0), 0x808080);
        expect(line instanceof Line2).toBe(present);
        const geometry = line.geometry;
        setPolylinePoints(line, path(2));
        expect(line.geometry).toBe(geometry);
        expect(ends(line)).toEqual(ends(createPolyline(path(2), 0x808080)));
        // Its bounds follow, or the view would cull it where it was.
        expect(line.geometry.boundingSphere!.center.x).toBeCloseTo(2);
        setPolylinePoints(line, [...path(2), { x: 5, y: 5, z: 5 }]);
        expect(line.geometry).not.toBe(geometry);
        expect(ends(line)).toHaveLength(present ? 3 : 4);
      } finally {
        document.documentElement.classList.remove('present');
      }
    });
});
