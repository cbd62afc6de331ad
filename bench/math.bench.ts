/**
 * Math throughput: src/math beside three.js and gl-matrix, measured in the same run.
 *
 *   npm run bench              print the table
 *   npm run bench -- --write   also write bench/RESULTS.md
 *
 * Method, so that the numbers mean something:
 * - inputs vary per iteration: arrays of N precomputed random inputs, cycled;
 * - every result escapes: one component of each result is added to a
 *   checksum, which is printed (an unused result could be optimized away);
 * - each variant is warmed up first (JIT), then all variants of all
 *   operations are run interleaved, ROUNDS times, each round a timed batch of
 *   about BATCH_MS of CPU time; the median round is reported (robust to a
 *   noisy neighbour), with the spread of the rounds;
 * - batches are timed by the process's CPU time, not wall time, so that
 *   other work on a shared machine does not count (it still disturbs caches);
 * - each library is used the way it is meant to be: three.js and gl-matrix
 *   write into a preallocated target, src/math returns a new immutable value.
 * Not a test: nothing here asserts a speed.
 */
import { execSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { mat3 as glMat3, mat4 as glMat4, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import * as THREE from 'three';
import { eulerToQuat, type EulerAngles } from '../src/math/euler';
import type { Mat3 } from '../src/math/matrix';
import {
  fromRotationMatrix,
  multiply,
  rotateVector,
  slerp,
  toMatrix4,
  type Quat,
  type Vec3,
} from '../src/math/quaternion';

const N = 1024; // inputs per operation (a power of two, cycled with & MASK)
const MASK = N - 1;
const WARMUP_MS = 150;
const BATCH_MS = 30;
const ROUNDS = 11;

// ---- inputs -----------------------------------------------------------------

let seed = 12345;
function random(): number {
  seed = (seed * 1103515245 + 12345) >>> 0;
  return seed / 4294967296;
}
function randomQuat(): Quat {
  const u1 = random(),
    u2 = 2 * Math.PI * random(),
    u3 = 2 * Math.PI * random();
  const a = Math.sqrt(1 - u1),
    b = Math.sqrt(u1);
  return { x: a * Math.sin(u2), y: a * Math.cos(u2), z: b * Math.sin(u3), w: b * Math.cos(u3) };
}

const qa: Quat[] = Array.from({ length: N }, randomQuat);
const qb: Quat[] = Array.from({ length: N }, randomQuat);
const ts: number[] = Array.from({ length: N }, random);
const vs: Vec3[] = Array.from({ length: N }, () => ({
  x: random() * 10 - 5,
  y: random() * 10 - 5,
  z: random() * 10 - 5,
}));
const eulers: EulerAngles[] = Array.from({ length: N }, () => ({
  x: (random() - 0.5) * 2 * Math.PI,
  y: (random() - 0.5) * 2 * Math.PI,
  z: (random() - 0.5) * 2 * Math.PI,
}));
const mats: Mat3[] = qa.map((q) => {
  const m = toMatrix4(q);
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
});

const tqa = qa.map((q) => new THREE.Quaternion(q.x, q.y, q.z, q.w));
const tqb = qb.map((q) => new THREE.Quaternion(q.x, q.y, q.z, q.w));
const tvs = vs.map((v) => new THREE.Vector3(v.x, v.y, v.z));
const teulers = eulers.map((e) => new THREE.Euler(e.x, e.y, e.z, 'XYZ'));
const tmats = mats.map((m) =>
  new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1),
);

// gl-matrix's default array type (Float32Array), as it is normally used.
const gqa = qa.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.w));
const gqb = qb.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.w));
const gvs = vs.map((v) => glVec3.fromValues(v.x, v.y, v.z));
const gdeg = eulers.map((e) => [(e.x * 180) / Math.PI, (e.y * 180) / Math.PI, (e.z * 180) / Math.PI] as const);
const gmats = mats.map((m) => glMat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8])); // column-major

// ---- variants ---------------------------------------------------------------

/** A variant runs `n` iterations and returns the sum of one component of each result. */
type Variant = (n: number) => number;
type Peer = 'src/math' | 'three.js' | 'gl-matrix';

const tq = new THREE.Quaternion(),
  tv = new THREE.Vector3(),
  tm = new THREE.Matrix4();
const gq = glQuat.create(),
  gv = glVec3.create(),
  gm = glMat4.create();
let cursor = 0; // advances across batches, so consecutive batches see different inputs

function loop(body: (i: number) => number): Variant {
  return (n) => {
    let sum = 0;
    let i = cursor;
    for (let k = 0; k < n; k++) {
      sum += body(i & MASK);
      i++;
    }
    cursor = i & MASK;
    return sum;
  };
}

const operations: Record<string, Record<Peer, Variant>> = {
  multiply: {
    'src/math': loop((i) => multiply(qa[i]!, qb[i]!).x),
    'three.js': loop((i) => tq.multiplyQuaternions(tqa[i]!, tqb[i]!).x),
    'gl-matrix': loop((i) => glQuat.multiply(gq, gqa[i]!, gqb[i]!)[0]),
  },
  slerp: {
    'src/math': loop((i) => slerp(qa[i]!, qb[i]!, ts[i]!).x),
    'three.js': loop((i) => tq.slerpQuaternions(tqa[i]!, tqb[i]!, ts[i]!).x),
    'gl-matrix': loop((i) => glQuat.slerp(gq, gqa[i]!, gqb[i]!, ts[i]!)[0]),
  },
  rotateVector: {
    'src/math': loop((i) => rotateVector(qa[i]!, vs[i]!).x),
    'three.js': loop((i) => tv.copy(tvs[i]!).applyQuaternion(tqa[i]!).x),
    'gl-matrix': loop((i) => glVec3.transformQuat(gv, gvs[i]!, gqa[i]!)[0]),
  },
  eulerToQuat: {
    'src/math': loop((i) => eulerToQuat(eulers[i]!, 'XYZ').x),
    'three.js': loop((i) => tq.setFromEuler(teulers[i]!).x),
    'gl-matrix': loop((i) => {
      const d = gdeg[i]!;
      return glQuat.fromEuler(gq, d[0], d[1], d[2], 'xyz')[0];
    }),
  },
  toMatrix4: {
    'src/math': loop((i) => toMatrix4(qa[i]!)[1]),
    'three.js': loop((i) => tm.makeRotationFromQuaternion(tqa[i]!).elements[4]),
    'gl-matrix': loop((i) => glMat4.fromQuat(gm, gqa[i]!)[4]),
  },
  fromRotationMatrix: {
    'src/math': loop((i) => Math.abs(fromRotationMatrix(mats[i]!).x)),
    'three.js': loop((i) => Math.abs(tq.setFromRotationMatrix(tmats[i]!).x)),
    'gl-matrix': loop((i) => Math.abs(glQuat.fromMat3(gq, gmats[i]!)[0])),
  },
};

// ---- measurement ------------------------------------------------------------

let checksum = 0;
/**
 * Milliseconds of CPU time this process has used. Batches are timed by CPU
 * time, not wall time, so that other work sharing the machine (a descheduled
 * batch) does not land in the figures; GC threads count, as they should for
 * code that allocates.
 */
const cpuNow = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
const now = () => performance.now();

/** Iterations that take about `ms`, found by doubling; also the warm-up. */
function calibrate(v: Variant, ms: number): number {
  let n = 1000;
  for (;;) {
    const t0 = cpuNow();
    checksum += v(n);
    const dt = cpuNow() - t0;
    if (dt >= ms / 4) return Math.max(1000, Math.round((n * ms) / dt));
    n *= 2;
  }
}

const peers: Peer[] = ['src/math', 'three.js', 'gl-matrix'];
const names = Object.keys(operations);
const batch = new Map<string, number>();
const samples = new Map<string, number[]>();
const key = (op: string, peer: Peer) => `${op}|${peer}`;

const loadBefore = (() => {
  try {
    return readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
  } catch {
    return '?';
  }
})();
const started = now();
for (const op of names) {
  for (const peer of peers) {
    const v = operations[op]![peer];
    calibrate(v, WARMUP_MS); // warm-up: JIT the variant on its real inputs
    batch.set(key(op, peer), calibrate(v, BATCH_MS));
    samples.set(key(op, peer), []);
  }
}
for (let r = 0; r < ROUNDS; r++) {
  for (const op of names) {
    // Rotate which peer goes first, so none always runs right after another's garbage.
    for (let p = 0; p < peers.length; p++) {
      const peer = peers[(p + r) % peers.length]!;
      const n = batch.get(key(op, peer))!;
      const t0 = cpuNow();
      checksum += operations[op]![peer](n);
      const dt = (cpuNow() - t0) / 1000;
      samples.get(key(op, peer))!.push(n / dt);
    }
  }
}
const elapsed = (now() - started) / 1000;

const quantile = (xs: number[], q: number) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.round(q * (s.length - 1))]!;
};
const median = (xs: number[]) => quantile(xs, 0.5);
/** The interquartile range relative to the median: how much the rounds disagreed. */
const spread = (xs: number[]) => (quantile(xs, 0.75) - quantile(xs, 0.25)) / median(xs);
const fmt = (opsPerSec: number) => `${(opsPerSec / 1e6).toFixed(1)} M`;

/** Correctness check of the peers on the same inputs: the sums of one component agree. */
function agreement(op: string): string {
  const sums = peers.map((peer) => {
    cursor = 0;
    return operations[op]![peer](N);
  });
  const spread = Math.max(...sums) - Math.min(...sums);
  checksum += sums[0]!;
  return spread < 1e-3 ? 'agree' : `DIFFER by ${spread.toExponential(1)}`;
}

const header =
  '| operation | src/math (ops/s) | three.js (ops/s) | gl-matrix (ops/s) | src/math ÷ fastest peer | round-to-round spread | results |';
const rule = '|---|---:|---:|---:|---:|---:|---|';
const rows = names.map((op) => {
  const m = peers.map((peer) => median(samples.get(key(op, peer))!));
  const best = Math.max(m[1]!, m[2]!);
  const noise = Math.max(...peers.map((peer) => spread(samples.get(key(op, peer))!)));
  return `| ${op} | ${fmt(m[0]!)} | ${fmt(m[1]!)} | ${fmt(m[2]!)} | ${(m[0]! / best).toFixed(2)} | ±${(50 * noise).toFixed(0)} % | ${agreement(op)} |`;
});
const table = [header, rule, ...rows].join('\n');

const sh = (cmd: string) => {
  try {
    return execSync(cmd, { encoding: 'utf8' }).trim();
  } catch {
    return '?';
  }
};
const cpuModel = (() => {
  try {
    return /model name\s*:\s*(.*)/.exec(readFileSync('/proc/cpuinfo', 'utf8'))?.[1]?.trim() ?? cpus()[0]?.model ?? '?';
  } catch {
    return cpus()[0]?.model ?? '?';
  }
})();
const machine = [
  `- date: ${sh('date')}`,
  `- machine: ${cpuModel}, ${sh('nproc')} CPUs (nproc), Node ${sh('node -v')}, three ${THREE.REVISION}, gl-matrix 3.4`,
  `- load average (1, 5, 15 min) when the run started: ${loadBefore} on ${sh('nproc')} CPUs (other work was sharing the machine when this is above 0)`,
  `- method: ${N} varied inputs cycled, every result feeds a checksum, warm-up ${WARMUP_MS} ms per variant, ` +
    `${ROUNDS} interleaved rounds of ~${BATCH_MS} ms CPU time (process.cpuUsage), median reported (spread: half the interquartile range of the rounds, worst of the row); ` +
    `total ${elapsed.toFixed(1)} s`,
].join('\n');

console.log(table);
console.log();
console.log(machine);
console.log(`- checksum: ${checksum}`);

if (process.argv.includes('--write')) {
  const path = new URL('./RESULTS.md', import.meta.url);
  const previous = (() => {
    try {
      return readFileSync(path, 'utf8');
    } catch {
      return '';
    }
  })();
  // Keep the hand-written notes below the marker; replace the measured part above it.
  const marker = '<!-- notes -->';
  const notes = previous.includes(marker) ? previous.slice(previous.indexOf(marker)) : `${marker}\n`;
  writeFileSync(path, `# Math benchmark (npm run bench)\n\n${table}\n\n${machine}\n\n${notes}`);
  console.log(`wrote ${path.pathname}`);
}
