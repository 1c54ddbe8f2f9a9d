/**
 * Shared pieces of the math tests: fast-check arbitraries, closeness with a relative
 * tolerance (as matchers and as plain functions), and small reference implementations
 * written independently of src/math (from Hamilton's multiplication table and Rodrigues'
 * rotation formula) to serve as oracles.
 */
import fc from "fast-check";
import { expect } from "vitest";
import { Quaternion, QuaternionError, type QuaternionErrorCode, type Vec3 } from "../src/math/quaternion";

// ---------------------------------------------------------------- arbitraries

/**
 * A component for algebra tests: finite doubles in [−max, max] (fast-check also produces
 * ±0, tiny and subnormal values there) mixed with small integers, which make exact cases.
 */
export function componentArb(max = 10): fc.Arbitrary<number> {
  return fc.oneof(
    { weight: 4, arbitrary: fc.double({ min: -max, max, noNaN: true, noDefaultInfinity: true }) },
    { weight: 1, arbitrary: fc.integer({ min: -max, max }) },
  );
}

export function quaternionArb(max = 10): fc.Arbitrary<Quaternion> {
  return fc
    .tuple(componentArb(max), componentArb(max), componentArb(max), componentArb(max))
    .map(([s, x, y, z]) => new Quaternion(s, x, y, z));
}

/** |q| ≥ 1e-3: far enough from zero that an inverse is well conditioned. */
export function nonZeroQuaternionArb(max = 10): fc.Arbitrary<Quaternion> {
  return quaternionArb(max).filter((q) => refNorm(q.toArray()) >= 1e-3);
}

/** |q| = 1 up to rounding, spread over the whole 3-sphere (both signs of s). */
export function unitQuaternionArb(): fc.Arbitrary<Quaternion> {
  const c = fc.double({ min: -1, max: 1, noNaN: true });
  return fc
    .tuple(c, c, c, c)
    .filter((a) => refNorm(a) >= 0.1)
    .map((a) => {
      const n = refNorm(a);
      return new Quaternion(a[0] / n, a[1] / n, a[2] / n, a[3] / n);
    });
}

export function vectorArb(max = 10): fc.Arbitrary<Vec3> {
  return fc.tuple(componentArb(max), componentArb(max), componentArb(max));
}

/** An axis for fromAxisAngle: ‖v‖ ≥ 1e-3, any length otherwise. */
export function axisArb(max = 10): fc.Arbitrary<Vec3> {
  return vectorArb(max).filter((v) => refNorm(v) >= 1e-3);
}

/** Angles in radians, [−2π, 2π]. */
export function angleArb(min = -2 * Math.PI, max = 2 * Math.PI): fc.Arbitrary<number> {
  return fc.double({ min, max, noNaN: true });
}

/** Enough random cases to matter, quick enough for every run. */
export const RUNS = { numRuns: 500 } as const;

// ---------------------------------------------------------------- closeness

export interface Tolerance {
  /** Relative tolerance; default 1e-12. */
  rel?: number;
  /** The magnitude the error is measured against; default the larger of the two values (at least 1). */
  scale?: number;
}

type Numbers = Quaternion | readonly number[] | ArrayLike<number>;

function numbers(v: Numbers): number[] {
  return v instanceof Quaternion ? v.toArray() : Array.from(v as ArrayLike<number>);
}

/** |a − b| ≤ rel · max(scale, |a|, |b|). */
export function isClose(a: number, b: number, { rel = 1e-12, scale = 1 }: Tolerance = {}): boolean {
  // Infinity is near nothing but itself (the relative bound would otherwise be infinite too).
  if (!Number.isFinite(a) || !Number.isFinite(b)) return Object.is(a, b);
  return Math.abs(a - b) <= rel * Math.max(scale, Math.abs(a), Math.abs(b));
}

/**
 * Componentwise closeness where the error is measured against the size of the whole
 * quaternion or vector (a component that cancels to nearly 0 is still judged by the others).
 */
export function isCloseAll(a: Numbers, b: Numbers, { rel = 1e-12, scale }: Tolerance = {}): boolean {
  const u = numbers(a);
  const v = numbers(b);
  if (u.length !== v.length) return false;
  const size = scale ?? Math.max(1, refNorm(u), refNorm(v));
  return u.every((x, n) => Number.isFinite(x) && Math.abs(x - v[n]) <= rel * size);
}

interface CloseMatchers<R = unknown> {
  /** A number within a relative tolerance. */
  toBeNear(expected: number, tolerance?: Tolerance): R;
  /** A quaternion, vector or array within a tolerance relative to its size. */
  toBeNearAll(expected: Numbers, tolerance?: Tolerance): R;
}

declare module "vitest" {
  // biome-ignore lint/suspicious/noExplicitAny: must match vitest's own declaration
  interface Matchers<T = any> extends CloseMatchers<T> {}
}

const show = (v: unknown) => (v instanceof Quaternion ? v.toString() : JSON.stringify(numbers(v as Numbers)));

expect.extend({
  toBeNear(received: number, expected: number, tolerance?: Tolerance) {
    const pass = typeof received === "number" && isClose(received, expected, tolerance);
    return {
      pass,
      message: () =>
        `expected ${received} ${pass ? "not " : ""}to be within rel ${tolerance?.rel ?? 1e-12} of ${expected} (diff ${Math.abs(received - expected)})`,
    };
  },
  toBeNearAll(received: Numbers, expected: Numbers, tolerance?: Tolerance) {
    const pass = isCloseAll(received, expected, tolerance);
    return {
      pass,
      message: () =>
        `expected ${show(received)} ${pass ? "not " : ""}to be within rel ${tolerance?.rel ?? 1e-12} of ${show(expected)}`,
    };
  },
});

// ---------------------------------------------------------------- independent references

/** √Σa², the textbook way (fine for the moderate magnitudes of the property tests). */
export function refNorm(a: ArrayLike<number>): number {
  let sum = 0;
  for (let n = 0; n < a.length; n++) sum += a[n] * a[n];
  return Math.sqrt(sum);
}

/**
 * Hamilton's rules as a table: UNIT_PRODUCTS[a][b] = [sign, c] with e_a e_b = sign·e_c for the
 * basis e = (1, i, j, k). Derived from i² = j² = k² = ijk = −1 (ij = k, jk = i, ki = j and the
 * reversed products negated).
 */
export const UNIT_PRODUCTS: readonly (readonly (readonly [number, number])[])[] = [
  //  1         i         j         k
  [
    [1, 0],
    [1, 1],
    [1, 2],
    [1, 3],
  ], // 1
  [
    [1, 1],
    [-1, 0],
    [1, 3],
    [-1, 2],
  ], // i: i1 = i, ii = −1, ij = k, ik = −j
  [
    [1, 2],
    [-1, 3],
    [-1, 0],
    [1, 1],
  ], // j: j1 = j, ji = −k, jj = −1, jk = i
  [
    [1, 3],
    [1, 2],
    [-1, 1],
    [-1, 0],
  ], // k: k1 = k, ki = j, kj = −i, kk = −1
];

/** The product of two `[s, x, y, z]` arrays by distributing over the unit table. */
export function refProduct(a: readonly number[], b: readonly number[]): number[] {
  const out = [0, 0, 0, 0];
  for (let m = 0; m < 4; m++) {
    for (let n = 0; n < 4; n++) {
      const [sign, c] = UNIT_PRODUCTS[m][n];
      out[c] += sign * a[m] * b[n];
    }
  }
  return out;
}

/** Row-major matrix (rows × cols) times a column vector. */
export function matVec(m: readonly number[], v: readonly number[]): number[] {
  const rows = m.length / v.length;
  return Array.from({ length: rows }, (_, r) => v.reduce((sum, x, c) => sum + m[r * v.length + c] * x, 0));
}

export function refCross(a: readonly number[], b: readonly number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function refDot(a: readonly number[], b: readonly number[]): number {
  return a.reduce((sum, x, n) => sum + x * b[n], 0);
}

/**
 * Rodrigues' formula: v rotated by θ about the unit vector k, counter-clockwise when k points
 * at the viewer: v cos θ + (k × v) sin θ + k (k·v)(1 − cos θ).
 */
export function rodrigues(axis: readonly number[], angle: number, v: readonly number[]): number[] {
  const n = refNorm(axis);
  const k = axis.map((c) => c / n);
  const kxv = refCross(k, v);
  const kv = refDot(k, v);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return [0, 1, 2].map((i) => v[i] * c + kxv[i] * s + k[i] * kv * (1 - c));
}

/** The angle between two rotations' unit quaternions on the 3-sphere, accurate near 0 and π. */
export function sphereAngle(a: Quaternion, b: Quaternion): number {
  const u = a.toArray().map((c) => c / refNorm(a.toArray()));
  const v = b.toArray().map((c) => c / refNorm(b.toArray()));
  const diff = refNorm(u.map((c, n) => c - v[n]));
  const sum = refNorm(u.map((c, n) => c + v[n]));
  return 2 * Math.atan2(diff, sum);
}

// ---------------------------------------------------------------- errors

/**
 * Runs `action`, which must throw a QuaternionError with this code and detail, and a message
 * that quotes the detail and contains every one of `mentions`. Returns the error.
 */
export function expectQuaternionError(
  action: () => unknown,
  code: QuaternionErrorCode,
  detail: string | RegExp,
  mentions: readonly string[] = [],
): QuaternionError {
  let caught: unknown;
  try {
    action();
  } catch (error) {
    caught = error;
  }
  expect(caught, "expected a QuaternionError to be thrown").toBeInstanceOf(QuaternionError);
  const error = caught as QuaternionError;
  expect(error).toBeInstanceOf(Error);
  expect(error.name).toBe("QuaternionError");
  expect(error.code).toBe(code);
  if (typeof detail === "string") expect(error.detail).toBe(detail);
  else expect(error.detail).toMatch(detail);
  expect(error.message).toContain(error.detail);
  for (const text of mentions) expect(error.message).toContain(text);
  return error;
}
