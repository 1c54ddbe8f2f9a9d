/**
 * Why an operation of the quaternion module refused its input.
 *
 * The message is English prose for developers and the console. Pages in other languages
 * translate from `code` and `detail` instead of the message, so the module itself never
 * needs to know which language the reader speaks.
 */
export type QuaternionErrorCode =
  /** A component, vector entry or result is NaN or ±Infinity. `detail` names which. */
  | "non-finite"
  /** The zero quaternion has no inverse, no direction and rotates nothing. `detail` is the operation. */
  | "zero-quaternion"
  /** An axis of length zero has no direction. */
  | "zero-axis"
  /** Text that `Quaternion.parse` could not read. `detail` is the unreadable part. */
  | "parse"
  /** A direction given as the zero vector (`fromUnitVectors`). `detail` is "from" or "to". */
  | "zero-vector"
  /**
   * An array of the wrong length: a vector not of 3 components, a matrix not of 9 entries,
   * points not in triples. `detail` names it ("axis", "matrix", "points", …).
   */
  | "wrong-length"
  /** A 3×3 matrix whose columns are not orthonormal within the stated tolerance. */
  | "not-orthonormal"
  /** An orthonormal 3×3 matrix with determinant −1: a mirror image, not a rotation. */
  | "reflection"
  /** An Euler order other than the six of `EulerOrder`. `detail` is the order given. */
  | "unknown-order";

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
