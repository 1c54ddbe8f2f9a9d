/**
 * How many scalar operations composing rotations costs (lecture, row 20), found by running the
 * formulas rather than by quoting numbers: each formula is written once over an `Arithmetic`,
 * and running it on a counting arithmetic tallies every multiplication, addition or
 * subtraction and doubling it performs, while still computing the true values (so a test can
 * check that the counted formula is the right formula).
 */
import type { NumberArray } from "../math/quaternion";

export interface Arithmetic {
  mul(a: number, b: number): number;
  add(a: number, b: number): number;
  sub(a: number, b: number): number;
  /** 2a, counted apart: a doubling is an addition a + a or a shift, not a general product. */
  twice(a: number): number;
}

export interface OperationCounts {
  multiplications: number;
  /** Additions and subtractions together, as the lecture's outline counts them. */
  additions: number;
  doublings: number;
}

/** An arithmetic that computes normally and counts what it was asked to do. */
export function countingArithmetic(): { arithmetic: Arithmetic; counts: OperationCounts } {
  const counts: OperationCounts = { multiplications: 0, additions: 0, doublings: 0 };
  const arithmetic: Arithmetic = {
    mul(a, b) {
      counts.multiplications++;
      return a * b;
    },
    add(a, b) {
      counts.additions++;
      return a + b;
    },
    sub(a, b) {
      counts.additions++;
      return a - b;
    },
    twice(a) {
      counts.doublings++;
      return a + a;
    },
  };
  return { arithmetic, counts };
}

/**
 * The Hamilton product ab on `[s, x, y, z]`, term by term as in the 4×4 form L(a)·b of the
 * lecture (row 7).
 */
export function quaternionProduct(m: Arithmetic, a: NumberArray, b: NumberArray): number[] {
  const [as, ax, ay, az] = [a[0], a[1], a[2], a[3]];
  const [bs, bx, by, bz] = [b[0], b[1], b[2], b[3]];
  return [
    m.sub(m.sub(m.sub(m.mul(as, bs), m.mul(ax, bx)), m.mul(ay, by)), m.mul(az, bz)),
    m.sub(m.add(m.add(m.mul(as, bx), m.mul(ax, bs)), m.mul(ay, bz)), m.mul(az, by)),
    m.add(m.add(m.sub(m.mul(as, by), m.mul(ax, bz)), m.mul(ay, bs)), m.mul(az, bx)),
    m.add(m.sub(m.add(m.mul(as, bz), m.mul(ax, by)), m.mul(ay, bx)), m.mul(az, bs)),
  ];
}

/** The product AB of two row-major 3×3 matrices: each entry a row times a column. */
export function matrix3Product(m: Arithmetic, a: NumberArray, b: NumberArray): number[] {
  const out: number[] = [];
  for (let row = 0; row < 3; row++) {
    for (let column = 0; column < 3; column++) {
      const first = m.mul(a[3 * row], b[column]);
      const second = m.mul(a[3 * row + 1], b[3 + column]);
      const third = m.mul(a[3 * row + 2], b[6 + column]);
      out.push(m.add(m.add(first, second), third));
    }
  }
  return out;
}

/**
 * The lecture's rotation matrix of a unit quaternion (row 18), row-major, computed the usual
 * economical way: double x, y, z once, form the nine products xx, xy, …, sz from them, and
 * each entry is then one or two additions: 1 − 2(y² + z²) = 1 − (y·2y + z·2z).
 */
export function quaternionToMatrix3(m: Arithmetic, q: NumberArray): number[] {
  const [s, x, y, z] = [q[0], q[1], q[2], q[3]];
  const x2 = m.twice(x);
  const y2 = m.twice(y);
  const z2 = m.twice(z);
  const xx = m.mul(x, x2);
  const xy = m.mul(x, y2);
  const xz = m.mul(x, z2);
  const yy = m.mul(y, y2);
  const yz = m.mul(y, z2);
  const zz = m.mul(z, z2);
  const sx = m.mul(s, x2);
  const sy = m.mul(s, y2);
  const sz = m.mul(s, z2);
  // biome-ignore format: the rows of the matrix as on the slide
  return [
    m.sub(1, m.add(yy, zz)), m.sub(xy, sz), m.add(xz, sy),
    m.add(xy, sz), m.sub(1, m.add(xx, zz)), m.sub(yz, sx),
    m.sub(xz, sy), m.add(yz, sx), m.sub(1, m.add(xx, yy)),
  ];
}

/** What one run of `formula` costs, counted on sample inputs. */
export function countOperations(formula: (m: Arithmetic) => unknown): OperationCounts {
  const { arithmetic, counts } = countingArithmetic();
  formula(arithmetic);
  return { ...counts };
}

function plus(a: OperationCounts, b: OperationCounts, times = 1): OperationCounts {
  return {
    multiplications: a.multiplications + times * b.multiplications,
    additions: a.additions + times * b.additions,
    doublings: a.doublings + times * b.doublings,
  };
}

const NONE: OperationCounts = { multiplications: 0, additions: 0, doublings: 0 };
const SAMPLE_Q1 = [0.5, 0.5, 0.5, 0.5];
const SAMPLE_Q2 = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];

export interface CompositionCosts {
  quaternionProduct: OperationCounts;
  matrixProduct: OperationCounts;
  toMatrix: OperationCounts;
  /** Two rotations to one matrix for the GPU, the lecture's way: q₂q₁, then one conversion. */
  viaQuaternions: OperationCounts;
  /** The tempting way: convert q₁ and q₂ to matrices, then multiply R₂R₁. */
  viaMatrices: OperationCounts;
}

/** Every figure of the comparison, counted by running the formulas above. */
export function compositionCosts(): CompositionCosts {
  const product = countOperations((m) => quaternionProduct(m, SAMPLE_Q2, SAMPLE_Q1));
  const toMatrix = countOperations((m) => quaternionToMatrix3(m, SAMPLE_Q1));
  const r1 = quaternionToMatrix3(countingArithmetic().arithmetic, SAMPLE_Q1);
  const r2 = quaternionToMatrix3(countingArithmetic().arithmetic, SAMPLE_Q2);
  const matrixProduct = countOperations((m) => matrix3Product(m, r2, r1));
  return {
    quaternionProduct: product,
    matrixProduct,
    toMatrix,
    viaQuaternions: plus(plus(NONE, product), toMatrix),
    viaMatrices: plus(plus(NONE, toMatrix, 2), matrixProduct),
  };
}
