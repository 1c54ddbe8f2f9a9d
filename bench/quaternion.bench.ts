/**
 * `npm run bench`: the allocation-free hot path of the quaternion module (`multiplyInto`,
 * `rotateInto` per call, `rotateManyInto` over a batch of 10,000 points) against three.js,
 * gl-matrix and hand-inlined loops, in one process.
 *
 * Fairness:
 * - the same 1024 random unit quaternions and vectors for everyone, each library holding them
 *   in its own natural storage (ours: `[s, x, y, z]` arrays; three.js: Quaternion/Vector3
 *   objects; gl-matrix: `[x, y, z, w]` arrays from its own quat.create/fromValues, which after
 *   setMatrixArrayType(Array) are `new Array(n)`, i.e. holey arrays; the ceiling: ours with
 *   the call written out, over the same arrays; a reference: one flat Float64Array);
 * - the batch: one Float64Array of 10,000 packed points for everyone (three.js's in a
 *   BufferAttribute), rotated in place;
 * - the same number of operations per sample, warm-up first, then interleaved rounds (the
 *   order rotates each round) and the median sample per contender;
 * - results are stored into live arrays and summed after every sample (so the JIT cannot drop
 *   the work), and at the end every contender's results are checked against ours.
 * Each contender has its own loop function, so every call site stays monomorphic.
 *
 * Targets: per call, at least 0.95× the hand-inlined loop over the same arrays (the limit for
 * this API shape) and 0.9× the fastest library; for the batch, at least 0.9× a hand-inlined
 * loop that builds the 3×3 matrix once (9 multiplications and 6 additions a point) and 1.2×
 * the fastest library.
 *
 * What was found (Node 20): ours runs level with the hand-inlined loop and a few per cent
 * below three.js (0.89–1.05 across processes, lower when the machine is busy), and so does the
 * hand-inlined loop itself. The machine code of the rotate loop says why: ours and three.js do
 * the same 15 multiplications, 15 additions, 7 loads and 3 stores of doubles, but ours needs
 * 100 instructions with 18 compare-and-branch pairs, three.js 83 with 10. The 8 extra are one
 * bounds check per array element read (V8 checks each constant index against the array's
 * length; an object's field needs none) and one check that the imported function is still the
 * one inlined.
 * Reordering reads or the arithmetic, an early length check, and Float64Array storage did not
 * change that, so the module was not changed for it.
 *
 * The batch: rotateManyInto in place reads and writes one array in its own loop; through a
 * loop over two arrays (out and points, the same object) it ran at 0.85× the hand-inlined
 * matrix loop, with one at 1.0–1.1×. three.js's BufferGeometry.applyQuaternion goes through a
 * Matrix4 and BufferAttribute getters and setters per point, and gl-matrix's vec3.forEach
 * copies each point into a Float32Array scratch vector (made when gl-matrix loads, before it
 * can be switched to doubles), so its results agree with ours to single precision only.
 *
 * Ratios, not absolute figures, are the result: they are measured in the same run on the same
 * machine. `--quick` (or BENCH_QUICK=1) is a short smoke run for CI. A missed target is
 * printed, not fatal: this is a measurement.
 */
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import { glMatrix, quat, vec3 } from "gl-matrix";
import { BufferAttribute, BufferGeometry, Quaternion as ThreeQuaternion, Vector3 } from "three";
import { multiplyInto, Quaternion, rotateInto, rotateManyInto } from "../src/math/quaternion";
import { fromXYZW, toXYZW } from "../src/math/xyzw";
import { median } from "./page/report";

glMatrix.setMatrixArrayType(Array);

const QUICK = process.argv.includes("--quick") || process.env.BENCH_QUICK === "1";
/** Fresh Node processes measured one after the other (see "processes" below). */
const PROCESSES = QUICK ? 1 : 5;
const N = 1024;
const PASSES = QUICK ? 25 : 100; // passes over the pool per sample (short samples dodge preemption)
// Untimed samples per contender, as many in the quick run: with 5, one quick process in three
// measured ours 4–6× slower (0.17–0.28× three.js), before V8 had settled on its final code.
const WARMUP = 20;
const ROUNDS = QUICK ? 7 : 51; // timed samples per contender
/** The batch: one rotation applied to many packed points, as a mesh's vertices. */
const POINTS = 10_000;
const BATCH_PASSES = QUICK ? 3 : 10; // about as many points per sample as the per-call loops

// ---------------------------------------------------------------- the shared data
/** mulberry32: the same pseudo-random data on every run. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const rnd = random(20231016);
const uniform = () => 2 * rnd() - 1;

function randomUnitQuaternion(): Quaternion {
  for (;;) {
    const q = new Quaternion(uniform(), uniform(), uniform(), uniform());
    const n = q.norm();
    if (n > 0.1 && n <= 1) return q.normalize();
  }
}

const QA = Array.from({ length: N }, randomUnitQuaternion);
const QB = Array.from({ length: N }, randomUnitQuaternion);
const PV = Array.from({ length: N }, () => [uniform(), uniform(), uniform()] as const);
const BATCH_Q = randomUnitQuaternion();
const BATCH_POINTS = Float64Array.from({ length: 3 * POINTS }, uniform);

// ---------------------------------------------------------------- contenders
type Operation = "multiply" | "rotate" | "rotate many";
/** ceiling: the target's hand-inlined loop; reference: printed for comparison only. */
type Kind = "ours" | "library" | "ceiling" | "reference";

/** Operations a sample performs: quaternion products or rotated points. */
const OPS: Record<Operation, number> = {
  multiply: N * PASSES,
  rotate: N * PASSES,
  "rotate many": POINTS * BATCH_PASSES,
};

/** Ours ÷ the fastest library, and ours ÷ the hand-inlined loop, at least. */
const TARGETS: Record<Operation, { library: number; ceiling: number }> = {
  multiply: { library: 0.9, ceiling: 0.95 },
  rotate: { library: 0.9, ceiling: 0.95 },
  "rotate many": { library: 1.2, ceiling: 0.9 },
};

interface Contender {
  operation: Operation;
  name: string;
  kind: Kind;
  /** Largest difference from ours that still counts as agreement (single precision is looser). */
  tolerance?: number;
  run(passes: number): void;
  /** Every result, scalar first for quaternions, for the agreement check at the end. */
  results(): number[];
  /** A sum over the live results, read after every sample without allocating. */
  checksum(): number;
}

let sink = 0;

function sumFlat(values: ArrayLike<number>): number {
  let sum = 0;
  for (let n = 0; n < values.length; n++) sum += values[n];
  return sum;
}

function sumNested(rows: readonly ArrayLike<number>[]): number {
  let sum = 0;
  for (const row of rows) sum += sumFlat(row);
  return sum;
}

function oursMultiply(): Contender {
  const a = QA.map((q) => q.toArray() as number[]);
  const b = QB.map((q) => q.toArray() as number[]);
  const out = a.map(() => [0, 0, 0, 0]);
  return {
    operation: "multiply",
    name: "ours multiplyInto",
    kind: "ours",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) multiplyInto(out[i], a[i], b[i]);
      }
    },
    results: () => out.flat(),
    checksum: () => sumNested(out),
  };
}

function threeMultiply(): Contender {
  const a = QA.map((q) => new ThreeQuaternion(...toXYZW(q)));
  const b = QB.map((q) => new ThreeQuaternion(...toXYZW(q)));
  const out = a.map(() => new ThreeQuaternion());
  return {
    operation: "multiply",
    name: "three.js multiplyQuaternions",
    kind: "library",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) out[i].multiplyQuaternions(a[i], b[i]);
      }
    },
    results: () => out.flatMap((q) => fromXYZW(q.toArray()).toArray()),
    checksum() {
      let sum = 0;
      for (const q of out) sum += q.x + q.y + q.z + q.w;
      return sum;
    },
  };
}

function glMultiply(): Contender {
  const a = QA.map((q) => quat.fromValues(...toXYZW(q)));
  const b = QB.map((q) => quat.fromValues(...toXYZW(q)));
  const out = a.map(() => quat.create());
  return {
    operation: "multiply",
    name: "gl-matrix quat.multiply",
    kind: "library",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) quat.multiply(out[i], a[i], b[i]);
      }
    },
    results: () => out.flatMap((q) => fromXYZW(q).toArray()),
    checksum: () => sumNested(out),
  };
}

/** The same loop as ours with the product written out: what the call itself costs. */
function sameArraysMultiply(): Contender {
  const a = QA.map((q) => q.toArray() as number[]);
  const b = QB.map((q) => q.toArray() as number[]);
  const out = a.map(() => [0, 0, 0, 0]);
  return {
    operation: "multiply",
    name: "hand-inlined, the same arrays",
    kind: "ceiling",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) {
          const p = a[i];
          const q = b[i];
          const o = out[i];
          const as = p[0];
          const ax = p[1];
          const ay = p[2];
          const az = p[3];
          const bs = q[0];
          const bx = q[1];
          const by = q[2];
          const bz = q[3];
          o[0] = as * bs - ax * bx - ay * by - az * bz;
          o[1] = as * bx + ax * bs + ay * bz - az * by;
          o[2] = as * by - ax * bz + ay * bs + az * bx;
          o[3] = as * bz + ax * by - ay * bx + az * bs;
        }
      }
    },
    results: () => out.flat(),
    checksum: () => sumNested(out),
  };
}

function inlineMultiply(): Contender {
  const a = new Float64Array(QA.flatMap((q) => q.toArray()));
  const b = new Float64Array(QB.flatMap((q) => q.toArray()));
  const out = new Float64Array(4 * N);
  return {
    operation: "multiply",
    name: "hand-inlined, flat Float64Array",
    kind: "reference",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < 4 * N; i += 4) {
          const as = a[i];
          const ax = a[i + 1];
          const ay = a[i + 2];
          const az = a[i + 3];
          const bs = b[i];
          const bx = b[i + 1];
          const by = b[i + 2];
          const bz = b[i + 3];
          out[i] = as * bs - ax * bx - ay * by - az * bz;
          out[i + 1] = as * bx + ax * bs + ay * bz - az * by;
          out[i + 2] = as * by - ax * bz + ay * bs + az * bx;
          out[i + 3] = as * bz + ax * by - ay * bx + az * bs;
        }
      }
    },
    results: () => Array.from(out),
    checksum: () => sumFlat(out),
  };
}

// Rotation is in place (p ← q p q⁻¹) for everyone, because three.js's applyQuaternion only
// works in place; every contender runs the same number of passes, so the results still agree.
function oursRotate(): Contender {
  const q = QA.map((u) => u.toArray() as number[]);
  const p = PV.map((v) => [...v]);
  return {
    operation: "rotate",
    name: "ours rotateInto",
    kind: "ours",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) rotateInto(p[i], q[i], p[i]);
      }
    },
    results: () => p.flat(),
    checksum: () => sumNested(p),
  };
}

function threeRotate(): Contender {
  const q = QA.map((u) => new ThreeQuaternion(...toXYZW(u)));
  const p = PV.map((v) => new Vector3(...v));
  return {
    operation: "rotate",
    name: "three.js Vector3.applyQuaternion",
    kind: "library",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) p[i].applyQuaternion(q[i]);
      }
    },
    results: () => p.flatMap((v) => [v.x, v.y, v.z]),
    checksum() {
      let sum = 0;
      for (const v of p) sum += v.x + v.y + v.z;
      return sum;
    },
  };
}

function glRotate(): Contender {
  const q = QA.map((u) => quat.fromValues(...toXYZW(u)));
  const p = PV.map((v) => vec3.fromValues(...v));
  return {
    operation: "rotate",
    name: "gl-matrix vec3.transformQuat",
    kind: "library",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) vec3.transformQuat(p[i], p[i], q[i]);
      }
    },
    results: () => p.flatMap((v) => [v[0], v[1], v[2]]),
    checksum: () => sumNested(p),
  };
}

function sameArraysRotate(): Contender {
  const q = QA.map((u) => u.toArray() as number[]);
  const p = PV.map((v) => [...v]);
  return {
    operation: "rotate",
    name: "hand-inlined, the same arrays",
    kind: "ceiling",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < N; i++) {
          const u = q[i];
          const v = p[i];
          const s = u[0];
          const x = u[1];
          const y = u[2];
          const z = u[3];
          const px = v[0];
          const py = v[1];
          const pz = v[2];
          const tx = 2 * (y * pz - z * py);
          const ty = 2 * (z * px - x * pz);
          const tz = 2 * (x * py - y * px);
          v[0] = px + s * tx + (y * tz - z * ty);
          v[1] = py + s * ty + (z * tx - x * tz);
          v[2] = pz + s * tz + (x * ty - y * tx);
        }
      }
    },
    results: () => p.flat(),
    checksum: () => sumNested(p),
  };
}

function inlineRotate(): Contender {
  const q = new Float64Array(QA.flatMap((u) => u.toArray()));
  const p = new Float64Array(PV.flat());
  return {
    operation: "rotate",
    name: "hand-inlined, flat Float64Array",
    kind: "reference",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0, j = 0; i < 4 * N; i += 4, j += 3) {
          const s = q[i];
          const x = q[i + 1];
          const y = q[i + 2];
          const z = q[i + 3];
          const px = p[j];
          const py = p[j + 1];
          const pz = p[j + 2];
          const tx = 2 * (y * pz - z * py);
          const ty = 2 * (z * px - x * pz);
          const tz = 2 * (x * py - y * px);
          p[j] = px + s * tx + (y * tz - z * ty);
          p[j + 1] = py + s * ty + (z * tx - x * tz);
          p[j + 2] = pz + s * tz + (x * ty - y * tx);
        }
      }
    },
    results: () => Array.from(p),
    checksum: () => sumFlat(p),
  };
}

// The batch rotates 10,000 points in place by one unit quaternion, BATCH_PASSES times per
// sample, each contender on its own copy of the same Float64Array.
function oursRotateMany(): Contender {
  const q = BATCH_Q.toArray();
  const p = BATCH_POINTS.slice();
  return {
    operation: "rotate many",
    name: "ours rotateManyInto",
    kind: "ours",
    run(passes) {
      for (let r = 0; r < passes; r++) rotateManyInto(p, q, p);
    },
    results: () => Array.from(p),
    checksum: () => sumFlat(p),
  };
}

function threeGeometryRotateMany(): Contender {
  const q = new ThreeQuaternion(...toXYZW(BATCH_Q));
  const geometry = new BufferGeometry();
  const position = new BufferAttribute(BATCH_POINTS.slice(), 3);
  geometry.setAttribute("position", position);
  const p = position.array as Float64Array;
  return {
    operation: "rotate many",
    name: "three.js BufferGeometry.applyQuaternion",
    kind: "library",
    run(passes) {
      for (let r = 0; r < passes; r++) geometry.applyQuaternion(q);
    },
    results: () => Array.from(p),
    checksum: () => sumFlat(p),
  };
}

function threeLoopRotateMany(): Contender {
  const q = new ThreeQuaternion(...toXYZW(BATCH_Q));
  const position = new BufferAttribute(BATCH_POINTS.slice(), 3);
  const v = new Vector3();
  const p = position.array as Float64Array;
  return {
    operation: "rotate many",
    name: "three.js loop of Vector3.applyQuaternion",
    kind: "library",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        for (let i = 0; i < POINTS; i++) {
          v.fromBufferAttribute(position, i).applyQuaternion(q);
          position.setXYZ(i, v.x, v.y, v.z);
        }
      }
    },
    results: () => Array.from(p),
    checksum: () => sumFlat(p),
  };
}

function glRotateMany(): Contender {
  const q = quat.fromValues(...toXYZW(BATCH_Q));
  const p = BATCH_POINTS.slice();
  return {
    operation: "rotate many",
    name: "gl-matrix vec3.forEach(transformQuat)",
    kind: "library",
    // vec3.forEach copies each point into a scratch vec3 made when gl-matrix loads, before it
    // can be switched to doubles: a Float32Array, so its results agree to single precision.
    tolerance: 1e-4,
    run(passes) {
      for (let r = 0; r < passes; r++) vec3.forEach(p, 0, 0, 0, vec3.transformQuat, q);
    },
    results: () => Array.from(p),
    checksum: () => sumFlat(p),
  };
}

function inlineRotateMany(): Contender {
  const [s, x, y, z] = BATCH_Q.toArray();
  const p = BATCH_POINTS.slice();
  return {
    operation: "rotate many",
    name: "hand-inlined matrix loop",
    kind: "ceiling",
    run(passes) {
      for (let r = 0; r < passes; r++) {
        const m00 = 1 - 2 * (y * y + z * z);
        const m01 = 2 * (x * y - s * z);
        const m02 = 2 * (x * z + s * y);
        const m10 = 2 * (x * y + s * z);
        const m11 = 1 - 2 * (x * x + z * z);
        const m12 = 2 * (y * z - s * x);
        const m20 = 2 * (x * z - s * y);
        const m21 = 2 * (y * z + s * x);
        const m22 = 1 - 2 * (x * x + y * y);
        for (let i = 0; i < 3 * POINTS; i += 3) {
          const px = p[i];
          const py = p[i + 1];
          const pz = p[i + 2];
          p[i] = m00 * px + m01 * py + m02 * pz;
          p[i + 1] = m10 * px + m11 * py + m12 * pz;
          p[i + 2] = m20 * px + m21 * py + m22 * pz;
        }
      }
    },
    results: () => Array.from(p),
    checksum: () => sumFlat(p),
  };
}

// ---------------------------------------------------------------- measuring
const contenders: Contender[] = [
  oursMultiply(),
  threeMultiply(),
  glMultiply(),
  sameArraysMultiply(),
  inlineMultiply(),
  oursRotate(),
  threeRotate(),
  glRotate(),
  sameArraysRotate(),
  inlineRotate(),
  oursRotateMany(),
  threeGeometryRotateMany(),
  threeLoopRotateMany(),
  glRotateMany(),
  inlineRotateMany(),
];

const passesOf = (c: Contender): number => (c.operation === "rotate many" ? BATCH_PASSES : PASSES);

function sample(c: Contender): number {
  const start = performance.now();
  c.run(passesOf(c));
  const ms = performance.now() - start;
  sink += c.checksum();
  return ms;
}

/** One process's measurement: Mops/s per contender (median sample) and its disagreement with ours. */
interface ProcessResult {
  mops: Record<string, number>;
  disagreement: Record<string, number>;
  checksum: number;
}

/** Contenders are keyed by operation and name: the hand-inlined loops share a name. */
const key = (c: Contender): string => `${c.operation}: ${c.name}`;

function measure(): ProcessResult {
  for (let w = 0; w < WARMUP; w++) for (const c of contenders) sample(c);
  const times = new Map<Contender, number[]>(contenders.map((c) => [c, []]));
  for (let round = 0; round < ROUNDS; round++) {
    for (let k = 0; k < contenders.length; k++) {
      const c = contenders[(k + round) % contenders.length];
      times.get(c)?.push(sample(c));
    }
  }
  const result: ProcessResult = { mops: {}, disagreement: {}, checksum: sink };
  for (const c of contenders) {
    result.mops[key(c)] = OPS[c.operation] / median(times.get(c) ?? []) / 1000;
    const ours = contenders.find((o) => o.operation === c.operation && o.kind === "ours");
    result.disagreement[key(c)] = ours ? disagreement(c, ours) : Number.NaN;
  }
  return result;
}

/** Largest difference from ours; every contender did the same work on the same data. */
function disagreement(c: Contender, ours: Contender): number {
  const a = c.results();
  const b = ours.results();
  let worst = a.length === b.length ? 0 : Number.POSITIVE_INFINITY;
  for (let n = 0; n < b.length; n++) worst = Math.max(worst, Math.abs(a[n] - b[n]));
  return worst;
}

// ---------------------------------------------------------------- processes
// A ratio moves by a few per cent from one Node process to the next (where the JIT places
// code and objects), more than from one round to the next inside a process. So the bench
// runs PROCESSES fresh processes one after the other and reports, per contender, the median
// of their figures, with the range of the ratios across processes.
if (process.argv.includes("--child")) {
  process.stdout.write(`${JSON.stringify(measure())}\n`);
} else {
  const runs: ProcessResult[] = [];
  const script = fileURLToPath(import.meta.url);
  for (let n = 0; n < PROCESSES; n++) {
    const output = execFileSync(process.execPath, [script, "--child", ...process.argv.slice(2)], {
      encoding: "utf8",
    });
    runs.push(JSON.parse(output) as ProcessResult);
  }
  report(runs);
}

// ---------------------------------------------------------------- report
function report(runs: ProcessResult[]): void {
  const pad = (text: string, width: number) => text.padEnd(width);
  const num = (x: number, digits = 2) => x.toFixed(digits).padStart(8);
  const mops = (c: Contender) => median(runs.map((run) => run.mops[key(c)]));
  /** a ÷ b in each process: median and range. */
  const ratios = (a: Contender, b: Contender) => {
    const each = runs.map((run) => run.mops[key(a)] / run.mops[key(b)]);
    return { median: median(each), min: Math.min(...each), max: Math.max(...each) };
  };
  const range = (r: { min: number; max: number }) =>
    runs.length > 1 ? ` (${r.min.toFixed(2)}–${r.max.toFixed(2)} across processes)` : "";

  console.log(
    `quaternion hot path: ${N} unit quaternions, ${PASSES} passes per sample; batch: ${POINTS} points, ${BATCH_PASSES} passes per sample; ${WARMUP} warm-up + ${ROUNDS} rounds (median), ${runs.length} process${runs.length > 1 ? "es" : ""} (median)${QUICK ? " [quick]" : ""}`,
  );
  console.log(`node ${process.version}\n`);
  console.log(
    `${pad("operation", 12)}${pad("contender", 42)}${"Mops/s".padStart(8)}  ${"vs ours".padStart(8)}  agrees`,
  );

  let allMet = true;
  for (const operation of ["multiply", "rotate", "rotate many"] as const) {
    const targets = TARGETS[operation];
    const group = contenders.filter((c) => c.operation === operation);
    const ours = group.find((c) => c.kind === "ours");
    const ceiling = group.find((c) => c.kind === "ceiling");
    if (!ours || !ceiling) throw new Error(`missing contenders for ${operation}`);
    for (const c of group) {
      const diff = Math.max(...runs.map((run) => run.disagreement[key(c)]));
      const agrees = diff <= (c.tolerance ?? 1e-9) ? "yes" : `NO (max diff ${diff.toExponential(1)})`;
      console.log(
        `${pad(operation, 12)}${pad(c.name, 42)}${num(mops(c), 1)}  ${num(mops(c) / mops(ours))}  ${agrees}`,
      );
    }
    const libraries = group.filter((c) => c.kind === "library");
    const fastest = libraries.reduce((best, c) => (mops(c) > mops(best) ? c : best));
    const vsLibrary = ratios(ours, fastest);
    const vsCeiling = ratios(ours, ceiling);
    const libraryMet = vsLibrary.median >= targets.library;
    const ceilingMet = vsCeiling.median >= targets.ceiling;
    allMet &&= libraryMet && ceilingMet;
    console.log(
      `${pad("", 12)}ours / fastest library (${fastest.name}): ${vsLibrary.median.toFixed(2)}${range(vsLibrary)}  target >= ${targets.library.toFixed(2)}: ${libraryMet ? "MET" : "MISSED"}`,
    );
    console.log(
      `${pad("", 12)}ours / ${ceiling.name}: ${vsCeiling.median.toFixed(2)}${range(vsCeiling)}  target >= ${targets.ceiling.toFixed(2)}: ${ceilingMet ? "MET" : "MISSED"}`,
    );
    // Whether any array-stored code could reach the library: the flat loop has no call and no
    // per-quaternion array, so what it lacks against the library is storage, not our code.
    const reference = group.find((c) => c.kind === "reference") ?? ceiling;
    const referenceVsLibrary = ratios(reference, fastest);
    console.log(
      `${pad("", 12)}${reference.name} / fastest library: ${referenceVsLibrary.median.toFixed(2)}${range(referenceVsLibrary)}\n`,
    );
  }
  console.log("gl-matrix holds its data in the arrays its own create/fromValues make (new Array(n)).");
  console.log(
    allMet ? "All targets met." : "Some targets MISSED (see above); this is a measurement, exit code 0.",
  );
  console.log(`(checksums ${runs.map((run) => run.checksum.toExponential(3)).join(", ")})`);
}
