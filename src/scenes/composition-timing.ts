/**
 * A live measurement, in the reader's own browser, of the lecture's claim (row 20): chaining
 * rotations as quaternions is cheaper than chaining them as 3×3 matrices.
 *
 * Fairness:
 * - both sides compose the same pool of random unit rotations in the same order, each held in
 *   its natural form (quaternions `[s, x, y, z]`, row-major matrices), converted before the
 *   clock starts, so only the compositions are timed;
 * - the quaternion side is the project's own `multiplyInto`; the matrix side is the plain
 *   unrolled row-times-column product, written in the same style (inputs read into locals
 *   first, so the result may overwrite an input);
 * - an untimed warm-up round first, then rounds that alternate which side goes first, with a
 *   pause for the page after every chunk so that it stays responsive;
 * - medians over the rounds, and the ratio as the median of each round's own ratio, so that a
 *   round slowed down by something else on the machine (a busy tab, a GC) does not decide;
 * - at the end the two chains must describe the same rotation: proof that both did the
 *   same work, and that the JIT could not skip it (the results are read).
 * The result is a ratio measured in one run; the absolute nanoseconds depend on the machine.
 */
import { multiplyInto, type NumberArray, Quaternion } from "../math/quaternion";

/** out = AB for row-major 3×3 matrices: 27 multiplications, 18 additions. `out` may be `b`. */
export function matrix3MultiplyInto(out: NumberArray, a: NumberArray, b: NumberArray): NumberArray {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const a6 = a[6];
  const a7 = a[7];
  const a8 = a[8];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const b4 = b[4];
  const b5 = b[5];
  const b6 = b[6];
  const b7 = b[7];
  const b8 = b[8];
  out[0] = a0 * b0 + a1 * b3 + a2 * b6;
  out[1] = a0 * b1 + a1 * b4 + a2 * b7;
  out[2] = a0 * b2 + a1 * b5 + a2 * b8;
  out[3] = a3 * b0 + a4 * b3 + a5 * b6;
  out[4] = a3 * b1 + a4 * b4 + a5 * b7;
  out[5] = a3 * b2 + a4 * b5 + a5 * b8;
  out[6] = a6 * b0 + a7 * b3 + a8 * b6;
  out[7] = a6 * b1 + a7 * b4 + a8 * b7;
  out[8] = a6 * b2 + a7 * b5 + a8 * b8;
  return out;
}

/** A chain of quaternions: acc ← pool[i] · acc, "then pool[i]", `count` times from `start`. */
export function chainQuaternions(
  acc: Float64Array,
  pool: Float64Array[],
  start: number,
  count: number,
): void {
  const n = pool.length;
  for (let k = 0; k < count; k++) multiplyInto(acc, pool[(start + k) % n], acc);
}

/** The same chain as matrices: acc ← R[i] · acc. */
export function chainMatrices(acc: Float64Array, pool: Float64Array[], start: number, count: number): void {
  const n = pool.length;
  for (let k = 0; k < count; k++) matrix3MultiplyInto(acc, pool[(start + k) % n], acc);
}

export interface TimingOptions {
  /** Compositions per side per round. */
  chunk: number;
  /** Timed rounds (plus one untimed warm-up round). */
  rounds: number;
  poolSize?: number;
  now?: () => number;
  /** Lets the page breathe between chunks; a resolved promise in tests. */
  pause?: () => Promise<void>;
  signal?: AbortSignal;
  /** Fraction done, 0..1, after every chunk. */
  onProgress?: (fraction: number) => void;
}

export interface TimingResult {
  /** Timed compositions on each side. */
  compositions: number;
  /** Median over the rounds of the time per composition. */
  quaternionNs: number;
  matrixNs: number;
  /** Median over the rounds of matrix time / quaternion time: how many times longer matrices took. */
  ratio: number;
  /** Largest entry of |R(quaternion chain) − matrix chain|. */
  maxDifference: number;
}

/** mulberry32: the same pseudo-random rotations on every run. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomRotations(count: number): Quaternion[] {
  const next = random(16101843);
  const rotations: Quaternion[] = [];
  while (rotations.length < count) {
    const q = new Quaternion(2 * next() - 1, 2 * next() - 1, 2 * next() - 1, 2 * next() - 1);
    const n = q.norm();
    // Inside the unit ball and away from zero: uniform directions, well-conditioned norms.
    if (n > 0.1 && n <= 1) rotations.push(q.normalize());
  }
  return rotations;
}

function median(values: readonly number[]): number {
  if (values.length === 0) return Number.NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 === 1 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
}

const defaultPause = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

/**
 * Times `rounds × chunk` compositions each way. Resolves undefined if `signal` aborts (the
 * figure was closed) before the end.
 */
export async function timeCompositions(options: TimingOptions): Promise<TimingResult | undefined> {
  const now = options.now ?? (() => performance.now());
  const pause = options.pause ?? defaultPause;
  const rotations = randomRotations(options.poolSize ?? 256);
  const quaternions = rotations.map((q) => Float64Array.from(q.toArray()));
  const matrices = rotations.map((q) => Float64Array.from(q.toMatrix3()));
  const quaternionChain = Float64Array.of(1, 0, 0, 0);
  const matrixChain = Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
  const quaternionMs: number[] = [];
  const matrixMs: number[] = [];
  let position = 0;
  const totalRounds = options.rounds + 1;

  for (let round = 0; round < totalRounds; round++) {
    const timed = round > 0;
    const sides = round % 2 === 0 ? (["quaternion", "matrix"] as const) : (["matrix", "quaternion"] as const);
    for (const side of sides) {
      if (options.signal?.aborted) return undefined;
      const started = now();
      if (side === "quaternion") chainQuaternions(quaternionChain, quaternions, position, options.chunk);
      else chainMatrices(matrixChain, matrices, position, options.chunk);
      const elapsed = now() - started;
      if (timed) (side === "quaternion" ? quaternionMs : matrixMs).push(elapsed);
      await pause();
    }
    position = (position + options.chunk) % quaternions.length;
    options.onProgress?.((round + 1) / totalRounds);
  }
  if (options.signal?.aborted) return undefined;

  const expected = Quaternion.fromArray(quaternionChain).toMatrix3();
  let maxDifference = 0;
  for (let n = 0; n < 9; n++) maxDifference = Math.max(maxDifference, Math.abs(expected[n] - matrixChain[n]));
  // A round the clock could not resolve (0 ms on a side) says nothing about the ratio.
  const ratios = matrixMs.map((m, n) => m / quaternionMs[n]).filter((r) => Number.isFinite(r) && r > 0);
  return {
    compositions: options.rounds * options.chunk,
    quaternionNs: (median(quaternionMs) * 1e6) / options.chunk,
    matrixNs: (median(matrixMs) * 1e6) / options.chunk,
    ratio: ratios.length > 0 ? median(ratios) : Number.NaN,
    maxDifference,
  };
}
