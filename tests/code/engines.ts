/**
 * Runs the code lens's snippets in tests: three.js snippets with three.js
 * itself, Unity (C#) snippets with a small interpreter of the C# they use,
 * whose Quaternion, Vector and Matrix4x4 follow Unity's documented behaviour
 * (Quaternion.Euler turns about z, then x, then y; Slerp clamps t and takes
 * the short way; AngleAxis normalizes its axis; q * v rotates v). Both return
 * every variable the snippet declares.
 */
import * as THREE from 'three';
import { renderCode, type CodeText } from '../../src/code/text';
import { translator } from '../../src/i18n';

/** A snippet as the English page shows it. */
export const englishText = (text: CodeText): string => renderCode(text, translator('en'));

/** Runs a three.js snippet (its import line dropped) and returns its `const`s by name. */
export function runThree(text: CodeText): Record<string, unknown> {
  const source = englishText(text)
    .split('\n')
    .filter((line) => !line.startsWith('import '))
    .join('\n');
  const names = [...source.matchAll(/\b(?:const|let)\s+([A-Za-z_$][\w$]*)\s*=/g)].map((m) => m[1]!);
  const body = `${source}\nreturn { ${names.join(', ')} };`;
  // The snippet is the app's own code lens text, run here on purpose to check that it does what the page shows.
  // eslint-disable-next-line @typescript-eslint/no-implied-eval
  const run = new Function('THREE', body) as (three: typeof THREE) => Record<string, unknown>;
  return run(THREE);
}

// --- Unity -------------------------------------------------------------------

export interface UQuat {
  readonly kind: 'Quaternion';
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}
export interface UVec {
  readonly kind: 'Vector2' | 'Vector3' | 'Vector4';
  readonly c: readonly number[];
}
/** Row-major 4×4 (Unity's m[row, column]). */
export interface UMatrix {
  readonly kind: 'Matrix4x4';
  readonly m: readonly number[];
}
export type UValue = number | UQuat | UVec | UMatrix | { readonly kind: 'type'; readonly name: string };

const DEG = Math.PI / 180;
const clamp01 = (t: number) => Math.min(1, Math.max(0, t));
const quat = (x: number, y: number, z: number, w: number): UQuat => ({ kind: 'Quaternion', x, y, z, w });
const vec = (kind: UVec['kind'], c: readonly number[]): UVec => ({ kind, c });
const v3 = (x: number, y: number, z: number) => vec('Vector3', [x, y, z]);

function qmul(a: UQuat, b: UQuat): UQuat {
  return quat(
    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z,
    a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x,
    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  );
}
function angleAxis(degrees: number, axis: UVec): UQuat {
  const [x, y, z] = axis.c as [number, number, number];
  const n = Math.hypot(x, y, z);
  const s = Math.sin((degrees * DEG) / 2) / n;
  return quat(x * s, y * s, z * s, Math.cos((degrees * DEG) / 2));
}
function rotateVector(q: UQuat, v: UVec): UVec {
  const p = quat(v.c[0]!, v.c[1]!, v.c[2]!, 0);
  const r = qmul(qmul(q, p), quat(-q.x, -q.y, -q.z, q.w));
  return v3(r.x, r.y, r.z);
}
const qdot = (a: UQuat, b: UQuat) => a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
function qnormalize(q: UQuat): UQuat {
  const n = Math.sqrt(qdot(q, q));
  return quat(q.x / n, q.y / n, q.z / n, q.w / n);
}
function slerp(a: UQuat, bIn: UQuat, tIn: number): UQuat {
  const t = clamp01(tIn);
  let b = bIn;
  let c = qdot(a, b);
  if (c < 0) {
    b = quat(-b.x, -b.y, -b.z, -b.w);
    c = -c;
  }
  if (c > 0.9995) {
    return qnormalize(quat(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t, a.w + (b.w - a.w) * t));
  }
  const phi = Math.acos(c);
  const l1 = Math.sin((1 - t) * phi) / Math.sin(phi),
    l2 = Math.sin(t * phi) / Math.sin(phi);
  return quat(l1 * a.x + l2 * b.x, l1 * a.y + l2 * b.y, l1 * a.z + l2 * b.z, l1 * a.w + l2 * b.w);
}
function rotate(q: UQuat): UMatrix {
  const { x, y, z, w } = q;
  // prettier-ignore
  const m = [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0,
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0,
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0,
    0, 0, 0, 1,
  ];
  return { kind: 'Matrix4x4', m };
}
/** Matrix4x4.rotation: the quaternion of the rotation part (either sign). */
function matrixRotation({ m }: UMatrix): UQuat {
  const e = (i: number, j: number) => m[4 * i + j]!;
  const trace = e(0, 0) + e(1, 1) + e(2, 2);
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    return quat((e(2, 1) - e(1, 2)) * s, (e(0, 2) - e(2, 0)) * s, (e(1, 0) - e(0, 1)) * s, 0.25 / s);
  }
  if (e(0, 0) > e(1, 1) && e(0, 0) > e(2, 2)) {
    const s = 2 * Math.sqrt(1 + e(0, 0) - e(1, 1) - e(2, 2));
    return quat(0.25 * s, (e(0, 1) + e(1, 0)) / s, (e(0, 2) + e(2, 0)) / s, (e(2, 1) - e(1, 2)) / s);
  }
  if (e(1, 1) > e(2, 2)) {
    const s = 2 * Math.sqrt(1 + e(1, 1) - e(0, 0) - e(2, 2));
    return quat((e(0, 1) + e(1, 0)) / s, 0.25 * s, (e(1, 2) + e(2, 1)) / s, (e(0, 2) - e(2, 0)) / s);
  }
  const s = 2 * Math.sqrt(1 + e(2, 2) - e(0, 0) - e(1, 1));
  return quat((e(0, 2) + e(2, 0)) / s, (e(1, 2) + e(2, 1)) / s, 0.25 * s, (e(1, 0) - e(0, 1)) / s);
}

const isNum = (v: UValue): v is number => typeof v === 'number';
const isQuat = (v: UValue): v is UQuat => typeof v === 'object' && v.kind === 'Quaternion';
const isVec = (v: UValue): v is UVec =>
  typeof v === 'object' && (v.kind === 'Vector2' || v.kind === 'Vector3' || v.kind === 'Vector4');
function need<T extends UValue>(value: UValue, test: (v: UValue) => v is T, what: string): T {
  if (!test(value)) throw new Error(`Unity: expected ${what}, got ${JSON.stringify(value)}`);
  return value;
}
const num = (v: UValue) => need(v, isNum, 'a float');
const q4 = (v: UValue) => need(v, isQuat, 'a Quaternion');
const vv = (v: UValue) => need(v, isVec, 'a vector');

const STATICS: Record<string, Record<string, UValue | ((...args: UValue[]) => UValue)>> = {
  Quaternion: {
    identity: quat(0, 0, 0, 1),
    Euler: (x, y, z) =>
      qmul(qmul(angleAxis(num(y), v3(0, 1, 0)), angleAxis(num(x), v3(1, 0, 0))), angleAxis(num(z), v3(0, 0, 1))),
    AngleAxis: (a, axis) => angleAxis(num(a), vv(axis)),
    Slerp: (a, b, t) => slerp(q4(a), q4(b), num(t)),
    Dot: (a, b) => qdot(q4(a), q4(b)),
  },
  Vector3: {
    right: v3(1, 0, 0),
    up: v3(0, 1, 0),
    forward: v3(0, 0, 1),
    zero: v3(0, 0, 0),
    Lerp: (a, b, t) =>
      vec(
        'Vector3',
        vv(a).c.map((c, i) => c + (vv(b).c[i]! - c) * clamp01(num(t))),
      ),
  },
  Vector2: {
    Lerp: (a, b, t) =>
      vec(
        'Vector2',
        vv(a).c.map((c, i) => c + (vv(b).c[i]! - c) * clamp01(num(t))),
      ),
  },
  Mathf: {
    PI: Math.PI,
    Deg2Rad: DEG,
    Rad2Deg: 1 / DEG,
    Sin: (x) => Math.sin(num(x)),
    Cos: (x) => Math.cos(num(x)),
    Acos: (x) => Math.acos(num(x)),
    Sqrt: (x) => Math.sqrt(num(x)),
    Clamp: (x, lo, hi) => Math.min(num(hi), Math.max(num(lo), num(x))),
    Lerp: (a, b, t) => num(a) + (num(b) - num(a)) * clamp01(num(t)),
  },
  Matrix4x4: {
    Rotate: (q) => rotate(q4(q)),
  },
};

function construct(type: string, args: readonly UValue[]): UValue {
  switch (type) {
    case 'Quaternion':
      return quat(num(args[0]!), num(args[1]!), num(args[2]!), num(args[3]!));
    case 'Vector2':
    case 'Vector3':
    case 'Vector4':
      return vec(type, args.map(num));
    case 'Matrix4x4': {
      // Unity's constructor takes the four columns.
      const columns = args.map((a) => vv(a).c);
      return { kind: 'Matrix4x4', m: Array.from({ length: 16 }, (_, k) => columns[k % 4]![Math.floor(k / 4)]!) };
    }
  }
  throw new Error(`Unity: no constructor for ${type}`);
}

function member(value: UValue, name: string): UValue {
  if (typeof value === 'object' && value.kind === 'type') {
    const found = STATICS[value.name]?.[name];
    if (found === undefined || typeof found === 'function') throw new Error(`Unity: no ${value.name}.${name}`);
    return found;
  }
  if (isQuat(value)) {
    if (name === 'x' || name === 'y' || name === 'z' || name === 'w') return value[name];
    if (name === 'normalized') return qnormalize(value);
  }
  if (isVec(value)) {
    const index = ['x', 'y', 'z', 'w'].indexOf(name);
    if (index >= 0 && index < value.c.length) return value.c[index]!;
    if (name === 'normalized') {
      const n = Math.hypot(...value.c);
      return vec(
        value.kind,
        value.c.map((c) => c / n),
      );
    }
  }
  if (typeof value === 'object' && value.kind === 'Matrix4x4' && name === 'rotation') return matrixRotation(value);
  throw new Error(`Unity: no member ${name} of ${JSON.stringify(value)}`);
}

function binary(op: string, a: UValue, b: UValue): UValue {
  if (isNum(a) && isNum(b)) return op === '*' ? a * b : op === '/' ? a / b : op === '+' ? a + b : a - b;
  if (op === '*' && isQuat(a) && isQuat(b)) return qmul(a, b);
  if (op === '*' && isQuat(a) && isVec(b)) return rotateVector(a, b);
  if (op === '*' && isNum(a) && isVec(b))
    return vec(
      b.kind,
      b.c.map((c) => a * c),
    );
  if ((op === '*' || op === '/') && isVec(a) && isNum(b))
    return vec(
      a.kind,
      a.c.map((c) => (op === '*' ? c * b : c / b)),
    );
  if ((op === '+' || op === '-') && isVec(a) && isVec(b) && a.kind === b.kind)
    return vec(
      a.kind,
      a.c.map((c, i) => (op === '+' ? c + b.c[i]! : c - b.c[i]!)),
    );
  throw new Error(`Unity: no operator ${op} for ${JSON.stringify(a)} and ${JSON.stringify(b)}`);
}

const TYPES = new Set(['Quaternion', 'Vector2', 'Vector3', 'Vector4', 'Matrix4x4', 'float', 'var']);

/** Runs a Unity snippet (statements `Type name = expression;` of the C# above) and returns its variables. */
export function runUnity(text: CodeText): Record<string, UValue> {
  const source = englishText(text).replace(/\/\/[^\n]*/g, '');
  const tokens = [...source.matchAll(/\d+(?:\.\d+)?f?|[A-Za-z_]\w*|[().,;=*/+-]|\S/g)].map((m) => m[0]);
  let at = 0;
  const peek = () => tokens[at];
  const take = (expected?: string) => {
    const token = tokens[at++];
    if (token === undefined || (expected !== undefined && token !== expected))
      throw new Error(`Unity: expected ${expected ?? 'a token'} at token ${at - 1}, got ${token}`);
    return token;
  };
  const variables: Record<string, UValue> = {};

  const args = (): UValue[] => {
    take('(');
    const list: UValue[] = [];
    while (peek() !== ')') {
      list.push(expression());
      if (peek() === ',') take(',');
    }
    take(')');
    return list;
  };
  function primary(): UValue {
    const token = take();
    if (/^\d/.test(token)) {
      if (!token.endsWith('f') && token.includes('.')) throw new Error(`Unity: ${token} is a double, not a float`);
      return Number(token.replace(/f$/, ''));
    }
    if (token === '(') {
      const value = expression();
      take(')');
      return value;
    }
    if (token === 'new') return construct(take(), args());
    if (token in STATICS) return { kind: 'type', name: token };
    if (token in variables) return variables[token]!;
    throw new Error(`Unity: unknown name ${token}`);
  }
  function postfix(): UValue {
    let value = primary();
    while (peek() === '.') {
      take('.');
      const name = take();
      if (peek() === '(' && typeof value === 'object' && value.kind === 'type') {
        const fn = STATICS[value.name]?.[name];
        if (typeof fn !== 'function') throw new Error(`Unity: no method ${value.name}.${name}`);
        value = fn(...args());
      } else value = member(value, name);
    }
    return value;
  }
  function unary(): UValue {
    if (peek() === '-') {
      take('-');
      const value = unary();
      if (isNum(value)) return -value;
      if (isVec(value))
        return vec(
          value.kind,
          value.c.map((c) => -c),
        );
      throw new Error('Unity: unary minus of a non-number');
    }
    return postfix();
  }
  function term(): UValue {
    let value = unary();
    while (peek() === '*' || peek() === '/') value = binary(take(), value, unary());
    return value;
  }
  function expression(): UValue {
    let value = term();
    while (peek() === '+' || peek() === '-') value = binary(take(), value, term());
    return value;
  }

  while (at < tokens.length) {
    const type = take();
    if (!TYPES.has(type)) throw new Error(`Unity: a statement starts with a type, not ${type}`);
    const name = take();
    take('=');
    const value = expression();
    take(';');
    if (type === 'float' && !isNum(value)) throw new Error(`Unity: ${name} is not a float`);
    if (type !== 'float' && type !== 'var' && (typeof value !== 'object' || value.kind !== type))
      throw new Error(`Unity: ${name} is declared ${type} but holds ${JSON.stringify(value)}`);
    variables[name] = value;
  }
  return variables;
}

// --- Reading results back ------------------------------------------------------

/** A three.js Quaternion as our Quat. */
export function quatOf(value: unknown): { x: number; y: number; z: number; w: number } {
  if (value instanceof THREE.Quaternion) return { x: value.x, y: value.y, z: value.z, w: value.w };
  const u = value as UQuat;
  if (u?.kind === 'Quaternion') return { x: u.x, y: u.y, z: u.z, w: u.w };
  throw new Error(`not a quaternion: ${JSON.stringify(value)}`);
}

/** A three.js Vector3 or a Unity Vector3 as our Vec3. */
export function vecOf(value: unknown): { x: number; y: number; z: number } {
  if (value instanceof THREE.Vector3) return { x: value.x, y: value.y, z: value.z };
  const u = value as UVec;
  if (u?.kind === 'Vector3') return { x: u.c[0]!, y: u.c[1]!, z: u.c[2]! };
  throw new Error(`not a vector: ${JSON.stringify(value)}`);
}

/** The row-major 3×3 rotation part of a three.js Matrix4 (column-major elements) or a Unity Matrix4x4. */
export function mat3Of(value: unknown): number[] {
  if (value instanceof THREE.Matrix4) {
    const e = value.elements;
    return [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => e[4 * j + i]!));
  }
  const u = value as UMatrix;
  if (u?.kind === 'Matrix4x4') return [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => u.m[4 * i + j]!));
  throw new Error(`not a matrix: ${JSON.stringify(value)}`);
}
