/**
 * Why an operation of the quaternion module refused its input.
 *
 * The message is English prose for developers and the console. Pages in other languages
 * translate from `code` and `detail` instead of the message, so the module itself never
 * needs to know which language the reader speaks.
 */
import type { Vec3 } from "./vec3";

export type QuaternionErrorCode =
  /** A component, vector entry or result is NaN or ±Infinity. `detail` names which. */
  | "non-finite"
  /** The zero quaternion has no inverse, no direction and rotates nothing. `detail` is the operation. */
  | "zero-quaternion"
  /** An axis of length zero has no direction. */
  | "zero-axis"
  /** Text that `parseQuaternion` could not read. `detail` is the unreadable part. */
  | "parse"
  /** A direction given as the zero vector (`fromUnitVectors`). `detail` is "from" or "to". */
  | "zero-vector"
  /**
   * An array of the wrong length: a vector not of 3 components, a matrix not of 9 entries,
   * points not in triples. `detail` names it ("axis", "matrix", "points", …).
   */
  | "wrong-length"
  /** A 3×3 matrix whose columns are not orthonormal within ORTHONORMAL_TOLERANCE. */
  | "not-orthonormal"
  /** An orthonormal 3×3 matrix with determinant −1: a mirror image, not a rotation. */
  | "reflection"
  /** An Euler order other than the six of `EulerOrder`. `detail` is the order given. */
  | "unknown-order";

/**
 * How far MᵀM may be (in `fromMatrix3`, ./rotation-matrix.ts) from the identity, entry by entry, for M to count as a rotation: loose
 * enough for a matrix typed to three decimals, as the lecture and the exercises write its
 * entries (0.707 for ½√2: rounding each entry by up to 5e-4 moves MᵀM by up to about 1.8e-3),
 * tight enough that a matrix scaled by 1.002 or visibly sheared is refused. What is accepted
 * still gives a unit quaternion, as the result is normalised.
 */
export const ORTHONORMAL_TOLERANCE = 2e-3;

export class QuaternionError extends Error {
  override readonly name = "QuaternionError";
  readonly code: QuaternionErrorCode;
  /** The part of the input the message is about: a component name, an operation, a fragment. */
  readonly detail: string;
  /** For `parse`: the 0-based position in the text where reading failed. */
  readonly position: number | undefined;

  constructor(code: QuaternionErrorCode, detail: string, message: string, position?: number) {
    super(message);
    this.code = code;
    this.detail = detail;
    this.position = position;
  }
}

/** A value for a message: strings quoted (so "1" is not mistaken for 1), never throwing. */
export function describeValue(value: unknown): string {
  if (typeof value === "string") return JSON.stringify(value);
  try {
    return String(value);
  } catch {
    return typeof value;
  }
}

/** Throws "wrong-length" or "non-finite", naming `what`, unless v is three finite numbers. */
export function checkVector(v: Vec3, what: string): void {
  if (v?.length !== 3) {
    throw new QuaternionError("wrong-length", what, `The ${what} must have three components`);
  }
  for (let n = 0; n < 3; n++) {
    if (!Number.isFinite(v[n])) {
      throw new QuaternionError(
        "non-finite",
        what,
        `The ${what} must have finite components, got ${describeValue(v[n])} at position ${n + 1}`,
      );
    }
  }
}
