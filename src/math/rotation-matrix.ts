/**
 * From a 3×3 rotation matrix back to a quaternion (`fromMatrix3`). The matrix is row-major,
 * as `q.toMatrix3()` gives it, so that R·p = q p q⁻¹.
 */
import { ORTHONORMAL_TOLERANCE, QuaternionError } from "./errors";
import { Quaternion } from "./quaternion";
import { scaledHypot } from "./vec3";

export { ORTHONORMAL_TOLERANCE };

/**
 * The unit quaternion (s ≥ 0) of a row-major 3×3 rotation matrix, as `toMatrix3` gives it,
 * robust at every angle including 180° (Shepperd's method, see `quaternionOfMatrix3`).
 * Throws QuaternionError "wrong-length" for other than 9 entries, "non-finite",
 * "not-orthonormal" when MᵀM is more than ORTHONORMAL_TOLERANCE from the identity in any
 * entry, and "reflection" for determinant −1.
 */
export function fromMatrix3(m: readonly number[]): Quaternion {
  return Quaternion.fromArray(quaternionOfMatrix3(m));
}

/**
 * The unit quaternion [s, x, y, z] of a rotation matrix, with s ≥ 0.
 *
 * Shepperd's method: of 4s², 4x², 4y², 4z² (each 1 plus a signed sum of the diagonal), it
 * takes the square root of the largest, which is at least 1, and divides the other three
 * sums of off-diagonal pairs by it. Using only the trace (4s² = 1 + tr R) loses every digit
 * near 180°, where s → 0. The result is normalised, so a matrix that is orthonormal only to
 * within the tolerance still gives a unit quaternion.
 */
export function quaternionOfMatrix3(m: readonly number[]): [number, number, number, number] {
  checkRotation(m);
  const q = shepperdComponents(m);
  const sign = q[0] < 0 ? -1 : 1;
  const n = scaledHypot(q[0], q[1], q[2], q[3]);
  return [(sign * q[0]) / n, (sign * q[1]) / n, (sign * q[2]) / n, (sign * q[3]) / n];
}

/** Two entries off the diagonal, as row-major indices, and the sign between them. */
type OffDiagonalPair = readonly [first: number, second: number, sign: 1 | -1];

const SX: OffDiagonalPair = [7, 5, -1]; // 4sx = r₃₂ − r₂₃
const SY: OffDiagonalPair = [2, 6, -1]; // 4sy = r₁₃ − r₃₁
const SZ: OffDiagonalPair = [3, 1, -1]; // 4sz = r₂₁ − r₁₂
const XY: OffDiagonalPair = [1, 3, 1]; // 4xy = r₁₂ + r₂₁
const XZ: OffDiagonalPair = [2, 6, 1]; // 4xz = r₁₃ + r₃₁
const YZ: OffDiagonalPair = [5, 7, 1]; // 4yz = r₂₃ + r₃₂

/** By the two components' indices (0 s, 1 x, 2 y, 3 z), in either order. */
const PAIRS: readonly (readonly (OffDiagonalPair | undefined)[])[] = [
  [undefined, SX, SY, SZ],
  [SX, undefined, XY, XZ],
  [SY, XY, undefined, YZ],
  [SZ, XZ, YZ, undefined],
];

/**
 * For two different components of the unit quaternion (0 s, 1 x, 2 y, 3 z), the two entries
 * off the diagonal that give four times their product: 4ab = m[first] + sign · m[second].
 */
export function offDiagonalPair(a: number, b: number): OffDiagonalPair {
  const pair = PAIRS[a]?.[b];
  if (!pair) throw new RangeError(`no off-diagonal pair for components ${a} and ${b}`);
  return pair;
}

/**
 * [s, x, y, z] as Shepperd's method reads them off a rotation matrix, before the sign is made
 * s ≥ 0 and before normalising: the component of the largest square is ½√(that square) > 0,
 * the other three are sums or differences of off-diagonal pairs (offDiagonalPair) divided
 * by 4 times it. The matrix is not checked here (quaternionOfMatrix3 checks it).
 */
export function shepperdComponents(m: readonly number[]): [number, number, number, number] {
  const squares = squaresOfMatrix3(m);
  const largest = largestSquare(squares);
  const r = Math.sqrt(squares[largest]); // 2|component|
  const f = 0.5 / r;
  const q: [number, number, number, number] = [0, 0, 0, 0];
  for (let n = 0; n < 4; n++) {
    if (n === largest) {
      q[n] = 0.5 * r;
      continue;
    }
    const [first, second, sign] = offDiagonalPair(n, largest);
    q[n] = (m[first] + sign * m[second]) * f;
  }
  return q;
}

/**
 * [4s², 4x², 4y², 4z²] of the unit quaternion of a rotation matrix, each read off the diagonal:
 * 1 + r₀₀ + r₁₁ + r₂₂, 1 + r₀₀ − r₁₁ − r₂₂, 1 − r₀₀ + r₁₁ − r₂₂, 1 − r₀₀ − r₁₁ + r₂₂. They sum
 * to 4, so the largest is at least 1. The matrix is not checked here.
 */
export function squaresOfMatrix3(m: readonly number[]): [number, number, number, number] {
  const [m00, , , , m11, , , , m22] = m;
  return [1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22];
}

/** Which of the four squares Shepperd's method takes the root of: the largest (the first of equals). */
export function largestSquare(squares: readonly number[]): 0 | 1 | 2 | 3 {
  let largest: 0 | 1 | 2 | 3 = 0;
  for (const n of [1, 2, 3] as const) if (squares[n] > squares[largest]) largest = n;
  return largest;
}

function checkRotation(m: readonly number[]): void {
  if (m?.length !== 9) {
    throw new QuaternionError(
      "wrong-length",
      "matrix",
      `A 3×3 matrix has 9 entries (row-major), got ${describeLength(m)}`,
    );
  }
  for (let n = 0; n < 9; n++) {
    if (!Number.isFinite(m[n])) {
      throw new QuaternionError(
        "non-finite",
        "matrix",
        `The matrix entries must be finite numbers, got ${String(m[n])} at row ${Math.floor(n / 3) + 1}, column ${(n % 3) + 1}`,
      );
    }
  }
  let worst = 0;
  for (let a = 0; a < 3; a++) {
    for (let b = a; b < 3; b++) {
      const dot = m[a] * m[b] + m[3 + a] * m[3 + b] + m[6 + a] * m[6 + b];
      worst = Math.max(worst, Math.abs(dot - (a === b ? 1 : 0)));
    }
  }
  if (!(worst <= ORTHONORMAL_TOLERANCE)) {
    throw new QuaternionError(
      "not-orthonormal",
      "matrix",
      `The matrix is not a rotation: its columns are not orthonormal (MᵀM differs from the identity by ${worst.toExponential(2)}, more than ${ORTHONORMAL_TOLERANCE})`,
    );
  }
  const det =
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (det < 0) {
    throw new QuaternionError(
      "reflection",
      "matrix",
      "The matrix is a reflection (determinant −1), not a rotation: no quaternion mirrors space",
    );
  }
}

function describeLength(m: unknown): string {
  return Array.isArray(m) || ArrayBuffer.isView(m) ? `${(m as ArrayLike<unknown>).length}` : typeof m;
}
