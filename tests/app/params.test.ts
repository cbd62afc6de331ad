import { describe, expect, it } from 'vitest';
import {
  boolParam,
  enumParam,
  evenTimes,
  formatUrlNumber,
  keysParam,
  listParam,
  numberParam,
  numbersParam,
  parseNumber,
  parseParams,
  quatParam,
  serializeParams,
  timesParam,
  vec3Param,
} from '../../src/app/params';
import { quat } from '../../src/math/quaternion';
import { params as kf3dParams } from '../../src/chapters/keyframes-3d/model';

const specs = [
  enumParam('order', ['xyz', 'XYZ', 'yxz'], 'xyz'),
  numberParam('x', { default: 30, min: -180, max: 180, decimals: 2 }),
  numberParam('step', { default: 3, min: 0, max: 3, decimals: 0, integer: true }),
  boolParam('long', false),
  quatParam('q', quat(0, 0, 0, 1)),
  vec3Param('axis', { x: 0, y: 0, z: 1 }, { nonZero: true }),
  numbersParam('m', 9, null, 6),
  listParam('show', ['lerp', 'nlerp'], ['nlerp']),
] as const;

const parse = (query: string) => parseParams(specs, new URLSearchParams(query));

describe('parseNumber', () => {
  it('accepts plain decimals and exponents', () => {
    expect(parseNumber('45')).toBe(45);
    expect(parseNumber('-45.5')).toBe(-45.5);
    expect(parseNumber('.5')).toBe(0.5);
    expect(parseNumber('1e-3')).toBe(0.001);
  });
  it('rejects what Number() would quietly accept', () => {
    for (const text of ['', ' ', '0x10', 'Infinity', '-Infinity', 'NaN', '1,5', '12abc', '1e400', '--1'])
      expect(parseNumber(text), text).toBeNull();
  });
});

describe('parseParams', () => {
  it('gives every default, silently, when nothing is in the URL', () => {
    const { state, notices } = parse('');
    expect(state).toEqual({
      order: 'xyz',
      x: 30,
      step: 3,
      long: false,
      q: quat(0, 0, 0, 1),
      axis: { x: 0, y: 0, z: 1 },
      m: null,
      show: ['nlerp'],
    });
    expect(notices).toEqual([]);
  });

  it('reads good values of every kind', () => {
    const { state, notices } = parse(
      'order=XYZ&x=-45.25&step=0&long=1&q=0,0,0.7071068,0.7071068&axis=1,2,3&m=1,0,0,0,1,0,0,0,1&show=lerp,nlerp',
    );
    expect(notices).toEqual([]);
    expect(state.order).toBe('XYZ');
    expect(state.x).toBe(-45.25);
    expect(state.step).toBe(0);
    expect(state.long).toBe(true);
    expect(state.q).toEqual(quat(0, 0, 0.7071068, 0.7071068));
    expect(state.axis).toEqual({ x: 1, y: 2, z: 3 });
    expect(state.m).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(state.show).toEqual(['lerp', 'nlerp']);
  });

  it('is case-sensitive for names and values', () => {
    const { state, notices } = parse('order=Xyz&X=10');
    expect(state.order).toBe('xyz');
    expect(state.x).toBe(30);
    expect(notices).toEqual([{ kind: 'invalid', name: 'order', value: 'Xyz', used: 'xyz' }]);
  });

  it('clamps out-of-range numbers with a notice', () => {
    const { state, notices } = parse('x=500');
    expect(state.x).toBe(180);
    expect(notices).toEqual([{ kind: 'clamped', name: 'x', value: '500', used: '180' }]);
    expect(parse('x=-1e9').state.x).toBe(-180);
  });

  it('replaces invalid values by defaults and reports each one', () => {
    const { state, notices } = parse('x=abc&step=1.5&long=yes&axis=0,0,0&m=1,2,3&show=lerp,slerp');
    expect(state).toMatchObject({ x: 30, step: 3, long: false, axis: { x: 0, y: 0, z: 1 }, m: null, show: ['nlerp'] });
    expect(notices.map((n) => [n.name, n.kind])).toEqual([
      ['x', 'invalid'],
      ['step', 'invalid'],
      ['long', 'invalid'],
      ['axis', 'invalid'],
      ['m', 'invalid'],
      ['show', 'invalid'],
    ]);
  });

  it('normalizes a non-unit quaternion and rejects zero or non-finite ones', () => {
    const scaled = parse('q=0,0,2,0');
    expect(scaled.state.q).toEqual(quat(0, 0, 1, 0));
    expect(scaled.notices[0]).toMatchObject({ kind: 'normalized', name: 'q', used: '0,0,1,0' });
    for (const bad of ['0,0,0,0', '0,0,Infinity,1', '1,2,3', '1,2,3,4,5', 'NaN,0,0,1']) {
      const { state, notices } = parse(`q=${bad}`);
      expect(state.q, bad).toEqual(quat(0, 0, 0, 1));
      expect(notices[0]?.kind, bad).toBe('invalid');
    }
  });

  it('treats hostile text as plain data and shortens it in the notice', () => {
    const hostile = `<img src=x onerror=alert(1)>${'A'.repeat(100)}`;
    const { state, notices } = parse(`order=${encodeURIComponent(hostile)}`);
    expect(state.order).toBe('xyz');
    expect(notices[0]!.value.length).toBeLessThanOrEqual(41);
    expect(notices[0]!.value.startsWith('<img src=x')).toBe(true);
  });

  it('ignores unknown keys', () => {
    expect(parse('foo=bar&__proto__=1').notices).toEqual([]);
  });
});

describe('serializeParams', () => {
  it('leaves defaults out', () => {
    expect(serializeParams(specs, parse('').state)).toEqual([]);
  });

  it('writes angles with 2 decimals, components with 6, and no -0', () => {
    const { state } = parse('x=12.3456&q=0,0.3826834,0,0.9238795&order=yxz');
    expect(serializeParams(specs, state)).toEqual([
      ['order', 'yxz'],
      ['x', '12.35'],
      ['q', '0,0.382683,0,0.923879'],
    ]);
    expect(formatUrlNumber(-0.000001, 2)).toBe('0');
  });

  it('round-trips: parse(serialize(state)) is the same state', () => {
    const { state } = parse(
      'order=XYZ&x=-45.25&step=1&long=1&q=0.5,0.5,0.5,0.5&axis=1,2,3&m=0,-1,0,1,0,0,0,0,1&show=lerp',
    );
    const again = parseParams(specs, new URLSearchParams(serializeParams(specs, state)));
    expect(again.notices).toEqual([]);
    expect(again.state).toEqual(state);
  });
});

describe('keyframes, times and the other kinds the later chapters use', () => {
  const kf = [
    keysParam('keys', {
      components: [
        { min: -10, max: 10, decimals: 4 },
        { min: -10, max: 10, decimals: 4 },
        { min: -720, max: 720, decimals: 2 },
      ],
      minKeys: 2,
      maxKeys: 8,
      default: [
        [0, 0, 0],
        [5, 0, 90],
      ],
    }),
    timesParam('times', 'keys'),
    keysParam('quats', {
      components: [0, 1, 2, 3].map(() => ({ min: -1, max: 1, decimals: 6 })),
      minKeys: 2,
      maxKeys: 8,
      default: [
        [0, 0, 0, 1],
        [0, 0, 1, 0],
      ],
      unit: true,
    }),
    quatParam('p', quat(1, 2, 3, 4), { general: { min: -1000, max: 1000 } }),
    vec3Param('from', { x: 0, y: 0, z: 0 }, { range: { min: -180, max: 180 }, decimals: 2 }),
    numbersParam('pt', 2, [1, 0], 4, { min: -10, max: 10 }),
    numberParam('rangle', { default: null, min: -720, max: 720, decimals: 2 }),
  ] as const;
  const read = (query: string) => parseParams(kf, new URLSearchParams(query));

  it('reads keys as lists of numbers, clamps each component to its range, and keeps at most maxKeys', () => {
    expect(read('keys=1,2,30;-3,4,-45.5;0,0,720').state.keys).toEqual([
      [1, 2, 30],
      [-3, 4, -45.5],
      [0, 0, 720],
    ]);
    const clamped = read('keys=11,2,30;0,0,800');
    expect(clamped.state.keys).toEqual([
      [10, 2, 30],
      [0, 0, 720],
    ]);
    expect(clamped.notices).toMatchObject([{ kind: 'clamped', name: 'keys', used: '10,2,30;0,0,720' }]);
    const nine = Array.from({ length: 9 }, (_, i) => `${i},0,0`).join(';');
    expect(read(`keys=${nine}`).state.keys).toHaveLength(8);
    for (const bad of ['1,2,30', '1,2;3,4', '1,2,3;a,b,c', '', ';', '1,2,3;;4,5,6']) {
      const { state, notices } = read(`keys=${bad}`);
      expect(state.keys, bad).toEqual([
        [0, 0, 0],
        [5, 0, 90],
      ]);
      expect(
        notices.map((n) => n.kind),
        bad,
      ).toEqual(['invalid']);
    }
  });

  it('names a default too long to spell out (a chapter’s four keys) instead of writing its numbers', () => {
    const { state, notices } = parseParams(kf3dParams, new URLSearchParams('keys=junk'));
    expect(state.keys).toEqual(kf3dParams[0].default);
    expect(notices).toEqual([{ kind: 'invalidDefault', name: 'keys', value: 'junk', used: '' }]);
    // A short default is still written out.
    expect(parseParams(kf3dParams, new URLSearchParams('order=junk')).notices).toEqual([
      { kind: 'invalid', name: 'order', value: 'junk', used: 'xyz' },
    ]);
  });

  it('takes times that fit the keys, and falls back to even spacing with a notice that spells it out', () => {
    expect(read('keys=0,0,0;1,1,1;2,2,2&times=0,0.25,1').state.times).toEqual([0, 0.25, 1]);
    expect(read('keys=0,0,0;1,1,1;2,2,2').state.times).toBeNull();
    for (const bad of ['0,0.5', '0,0.5,0.5', '0.1,0.5,1', '0,0.5,0.9', '0,0.7,0.3', '0,NaN,1', '0,0.5,1,1']) {
      const { state, notices } = read(`keys=0,0,0;1,1,1;2,2,2&times=${bad}`);
      expect(state.times, bad).toBeNull();
      expect(notices, bad).toEqual([{ kind: 'invalid', name: 'times', value: bad, used: '0,0.5,1' }]);
    }
    expect(evenTimes(4)).toEqual([0, 1 / 3, 2 / 3, 1]);
  });

  it('normalizes quaternion keys with a notice and refuses a zero one', () => {
    const scaled = read('quats=0,0,0,2;0,3,0,0');
    expect(scaled.state.quats).toEqual([
      [0, 0, 0, 1],
      [0, 1, 0, 0],
    ]);
    expect(scaled.notices).toMatchObject([{ kind: 'normalized', name: 'quats' }]);
    expect(read('quats=0,0,0,0;0,1,0,0').notices).toMatchObject([{ kind: 'invalid', name: 'quats' }]);
  });

  it('keeps a general quaternion as it is (zero included), clamping its components', () => {
    expect(read('p=0,0,0,0').state.p).toEqual(quat(0, 0, 0, 0));
    expect(read('p=0.5,-2,3,4').notices).toEqual([]);
    const big = read('p=2000,0,0,1');
    expect(big.state.p).toEqual(quat(1000, 0, 0, 1));
    expect(big.notices).toMatchObject([{ kind: 'clamped', name: 'p' }]);
  });

  it('clamps ranged vectors and number lists', () => {
    expect(read('from=190,0,-200').state.from).toEqual({ x: 180, y: 0, z: -180 });
    expect(read('pt=20,-3').state.pt).toEqual([10, -3]);
    expect(read('pt=20,-3').notices).toMatchObject([{ kind: 'clamped', name: 'pt', used: '10,-3' }]);
  });

  it('leaves an optional number out until it is given, then always writes it, even at 0', () => {
    expect(read('').state.rangle).toBeNull();
    const given = read('rangle=0');
    expect(given.state.rangle).toBe(0);
    expect(serializeParams(kf, given.state)).toEqual([['rangle', '0']]);
    expect(serializeParams(kf, read('').state)).toEqual([]);
  });

  it('round-trips every new kind', () => {
    const { state } = read(
      'keys=1.5,2,30;-3,4,-45.5&times=0,1&quats=0,0,0.707107,0.707107;0,1,0,0&p=1,0,0,0&from=10,20,30&pt=0.5,0.25&rangle=-30',
    );
    const again = parseParams(kf, new URLSearchParams(serializeParams(kf, state)));
    expect(again.notices).toEqual([]);
    expect(again.state).toEqual(state);
  });
});
