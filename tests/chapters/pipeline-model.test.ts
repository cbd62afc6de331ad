/** The pipeline chapter's model: key quaternions → slerp or squad at t → the rotation matrix, and the blend of matrices it avoids. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseParams } from '../../src/app/params';
import {
  PRESETS,
  SPEED_SAMPLES,
  params,
  pipelineModel,
  publishPipeline,
  type PipelineState,
} from '../../src/chapters/pipeline/model';
import { determinantMat3, mat3FromArray, mat3FromMat4 } from '../../src/math/matrix';
import { angleBetween, fromAxisAngle, negate, toMatrix4, type Quat } from '../../src/math/quaternion';
import { DEG, unitQuat } from '../math/helpers';

const DEFAULTS = parseParams(params, new URLSearchParams()).state;
const state = (patch: Partial<PipelineState> = {}): PipelineState => ({ ...DEFAULTS, ...patch });
const arr = (q: Quat) => [q.x, q.y, q.z, q.w];
const closeQ = (a: Quat, b: Quat, digits = 9) => arr(a).forEach((v, i) => expect(v).toBeCloseTo(arr(b)[i]!, digits));
const keysOf = (qs: readonly Quat[]) => qs.map(arr);

describe('step 2: the in-between quaternion at t', () => {
  it('is the key itself at a key, by slerp and by squad; the segment that starts there is current', () => {
    for (const interp of ['slerp', 'squad'] as const) {
      // The key at 1/3, with t as the URL writes it.
      const model = pipelineModel(state({ t: 0.3333, interp }));
      expect(model.segment).toEqual({ index: 1, u: 0 });
      expect(model.q).toEqual(model.rows[1]!.used);
      closeQ(pipelineModel(state({ t: 1, interp })).q, model.rows[3]!.used, 12);
    }
  });

  it('is the lecture’s slerp with the segment’s own u: 90° about z, halfway, is 45° about z', () => {
    const model = pipelineModel(state({ times: [0, 0.5, 0.75, 1], t: 0.25 }));
    expect(model.segment).toEqual({ index: 0, u: 0.5 });
    if (model.how.kind !== 'slerp') throw new Error('slerp expected');
    expect(model.how.details.phi / DEG).toBeCloseTo(45, 4);
    expect(model.how.details.l1).toBeCloseTo(Math.sin(22.5 * DEG) / Math.sin(45 * DEG), 6);
    closeQ(model.q, fromAxisAngle({ x: 0, y: 0, z: 1 }, 45 * DEG), 6);
  });

  it('turns at a constant angular speed over a segment by slerp, for any keys', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, c, t) => {
        const model = pipelineModel(state({ keys: keysOf([a, b, c]), t }));
        expect(model.speeds).toHaveLength(SPEED_SAMPLES - 1);
        expect(Math.max(...model.speeds) - Math.min(...model.speeds)).toBeLessThan(1e-6);
      }),
    );
    // The default keys as the URL writes them (6 decimals) too.
    const speeds = pipelineModel(state({ t: 0.4 })).speeds;
    expect(Math.max(...speeds) - Math.min(...speeds)).toBeLessThan(1e-9);
  });

  it('by squad, passes through the keys but not at a constant speed', () => {
    const model = pipelineModel(state({ t: 0.4, interp: 'squad' }));
    expect(Math.max(...model.speeds) - Math.min(...model.speeds)).toBeGreaterThan(1e-3);
    if (model.how.kind !== 'squad') throw new Error('squad expected');
    expect(model.how.blend).toBeCloseTo(2 * model.segment.u * (1 - model.segment.u), 12);
  });
});

describe('step 1: the keys on one hemisphere', () => {
  it('negates a key whose dot product with the key before is negative, so the path is the short one', () => {
    const model = pipelineModel(state({ keys: PRESETS[1].keys, t: 0.75 }));
    const row = model.rows[2]!;
    expect(row.negated).toBe(true);
    expect(row.dotBefore).toBeCloseTo(-0.92388 * 0.707107 - 0.382683 * 0.707107, 5);
    closeQ(row.used, negate(row.given), 12);
    // From 90° to 135° about y, the short way: 45° over the segment, not 315°.
    const ends = [
      pipelineModel(state({ keys: PRESETS[1].keys, t: 0.5 })).q,
      pipelineModel(state({ keys: PRESETS[1].keys, t: 1 })).q,
    ];
    expect(angleBetween(ends[0]!, ends[1]!) / DEG).toBeCloseTo(45, 3);
    const speeds = model.speeds.map((s) => s / DEG);
    // 45° over half the track: 90° per unit of t, at every sample.
    speeds.forEach((s) => expect(s).toBeCloseTo(90, 3));
    expect(pipelineModel(state()).rows.some((r) => r.negated)).toBe(false);
  });
});

describe('step 3: the rotation matrix, and the blend of matrices it avoids', () => {
  it('is the lecture’s matrix of q(t), a rotation: determinant 1', () => {
    const model = pipelineModel(state({ t: 0.6 }));
    expect(model.matrix).toEqual(mat3FromMat4(toMatrix4(model.q)));
    expect(model.determinant).toBeCloseTo(1, 12);
  });

  it('blending the key matrices instead shrinks: det 0.25 halfway between keys 120° apart, and 1 at a key', () => {
    const keys = keysOf([{ x: 0, y: 0, z: 0, w: 1 }, fromAxisAngle({ x: 1, y: 0, z: 0 }, 120 * DEG)]);
    expect(pipelineModel(state({ keys, t: 0.5 })).lerpedDeterminant).toBeCloseTo(0.25, 6);
    expect(pipelineModel(state({ keys, t: 0 })).lerpedDeterminant).toBeCloseTo(1, 12);
    fc.assert(
      fc.property(fc.double({ min: 0.05, max: 0.95, noNaN: true }), (t) => {
        const model = pipelineModel(state({ keys, t }));
        expect(model.lerpedDeterminant).toBeLessThan(1 - 1e-3);
        expect(model.determinant).toBeCloseTo(1, 9);
      }),
    );
  });

  it('publishes the segment, u, q, the determinants and the unrounded speeds', () => {
    const published = publishPipeline(pipelineModel(state({ t: 0.4 })));
    expect(published).toMatchObject({ segment: 1, negated: [false, false, false, false] });
    expect(determinantMat3(mat3FromArray(published.matrix as number[]))).toBeCloseTo(1, 9);
  });
});
