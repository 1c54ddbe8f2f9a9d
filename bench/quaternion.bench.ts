/**
 * `npm run bench`: the allocation-free hot path of the quaternion module (`multiplyInto`,
 * `rotateInto`) against three.js, gl-matrix and a hand-inlined loop, in one process.
 *
 * Fairness:
 * - the same 1024 random unit quaternions and vectors for everyone, each library holding them
 *   in its own natural storage (ours: `[s, x, y, z]` arrays; three.js: Quaternion/Vector3
 *   objects; gl-matrix: `[x, y, z, w]` arrays from its own quat.create/fromValues, which after
 *   setMatrixArrayType(Array) are `new Array(n)`, i.e. holey arrays; the ceiling: one flat
 *   Float64Array);
 * - the same number of operations per sample, warm-up first, then interleaved rounds (the
 *   order rotates each round) and the median sample per contender;
 * - results are stored into live arrays and summed after every sample (so the JIT cannot drop
 *   the work), and at the end every contender's results are checked against ours.
 * Each contender has its own loop function, so every call site stays monomorphic.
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
 * Ratios, not absolute figures, are the result: they are measured in the same run on the same
 * machine. `--quick` (or BENCH_QUICK=1) is a short smoke run for CI. A missed target is
 * printed, not fatal: this is a measurement.
 */
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import { glMatrix, quat, vec3 } from "gl-matrix";
import { Quaternion as ThreeQuaternion, Vector3 } from "three";
import { multiplyInto, Quaternion, rotateInto } from "../src/math/quaternion";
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
const OPS = N * PASSES;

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

// ---------------------------------------------------------------- contenders
type Operation = "multiply" | "rotate";
type Kind = "ours" | "library" | "ceiling";

interface Contender {
  operation: Operation;
  name: string;
  kind: Kind;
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

function inlineMultiply(): Contender {
  const a = new Float64Array(QA.flatMap((q) => q.toArray()));
  const b = new Float64Array(QB.flatMap((q) => q.toArray()));
  const out = new Float64Array(4 * N);
  return {
    operation: "multiply",
    name: "hand-inlined, flat Float64Array",
    kind: "ceiling",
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

function inlineRotate(): Contender {
  const q = new Float64Array(QA.flatMap((u) => u.toArray()));
  const p = new Float64Array(PV.flat());
  return {
    operation: "rotate",
    name: "hand-inlined, flat Float64Array",
    kind: "ceiling",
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

// ---------------------------------------------------------------- measuring
const contenders: Contender[] = [
  oursMultiply(),
  threeMultiply(),
  glMultiply(),
  inlineMultiply(),
  oursRotate(),
  threeRotate(),
  glRotate(),
  inlineRotate(),
];

function sample(c: Contender): number {
  const start = performance.now();
  c.run(PASSES);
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
    result.mops[key(c)] = OPS / median(times.get(c) ?? []) / 1000;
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
    `quaternion hot path: ${N} unit quaternions, ${PASSES} passes per sample, ${WARMUP} warm-up + ${ROUNDS} rounds (median), ${runs.length} process${runs.length > 1 ? "es" : ""} (median)${QUICK ? " [quick]" : ""}`,
  );
  console.log(`node ${process.version}\n`);
  console.log(
    `${pad("operation", 10)}${pad("contender", 36)}${"Mops/s".padStart(8)}  ${"vs ours".padStart(8)}  agrees`,
  );

  let allMet = true;
  for (const operation of ["multiply", "rotate"] as const) {
    const group = contenders.filter((c) => c.operation === operation);
    const ours = group.find((c) => c.kind === "ours");
    const ceiling = group.find((c) => c.kind === "ceiling");
    if (!ours || !ceiling) throw new Error(`missing contenders for ${operation}`);
    for (const c of group) {
      const diff = Math.max(...runs.map((run) => run.disagreement[key(c)]));
      const agrees = diff <= 1e-9 ? "yes" : `NO (max diff ${diff.toExponential(1)})`;
      console.log(
        `${pad(operation, 10)}${pad(c.name, 36)}${num(mops(c), 1)}  ${num(mops(c) / mops(ours))}  ${agrees}`,
      );
    }
    const libraries = group.filter((c) => c.kind === "library");
    const fastest = libraries.reduce((best, c) => (mops(c) > mops(best) ? c : best));
    const vsLibrary = ratios(ours, fastest);
    const vsCeiling = ratios(ours, ceiling);
    const libraryMet = vsLibrary.median >= 1.0;
    const ceilingMet = vsCeiling.median >= 0.8;
    allMet &&= libraryMet && ceilingMet;
    console.log(
      `${pad("", 10)}ours / fastest library (${fastest.name}): ${vsLibrary.median.toFixed(2)}${range(vsLibrary)}  target >= 1.00: ${libraryMet ? "MET" : "MISSED"}`,
    );
    console.log(
      `${pad("", 10)}ours / hand-inlined: ${vsCeiling.median.toFixed(2)}${range(vsCeiling)}  target >= 0.80: ${ceilingMet ? "MET" : "MISSED"}`,
    );
    // Whether any array-stored code could reach the library: the flat loop has no call and no
    // per-quaternion array, so what it lacks against the library is storage, not our code.
    const ceilingVsLibrary = ratios(ceiling, fastest);
    console.log(
      `${pad("", 10)}hand-inlined / fastest library: ${ceilingVsLibrary.median.toFixed(2)}${range(ceilingVsLibrary)}\n`,
    );
  }
  console.log("gl-matrix holds its data in the arrays its own create/fromValues make (new Array(n)).");
  console.log(
    allMet ? "All targets met." : "Some targets MISSED (see above); this is a measurement, exit code 0.",
  );
  console.log(`(checksums ${runs.map((run) => run.checksum.toExponential(3)).join(", ")})`);
}
