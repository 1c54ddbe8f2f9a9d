/**
 * Quaternions as in the lecture "Kwaterniony" (real-time graphics, University of Silesia).
 *
 * Conventions, fixed for the whole project:
 * - Scalar first. `new Quaternion(s, x, y, z)` is q = s + xi + yj + zk = [s, xi + yj + zk],
 *   and every array form is `[s, x, y, z]`. three.js and gl-matrix store `[x, y, z, w]`;
 *   the only conversion lives in `./xyzw.ts`.
 * - Hamilton's rules i² = j² = k² = ijk = −1, so ij = k and ji = −k (right-handed).
 * - `a.mul(b)` is the product ab: b acts first when the product rotates a vector, which is
 *   why "q1 then q2" is the product q2 q1 (lecture, composition of rotations).
 * - Angles are radians. A rotation by θ about v̂ is q = [cos ½θ, sin ½θ v̂], and p ↦ q p q⁻¹
 *   turns p counter-clockwise about v̂ when v̂ points at the viewer (right-hand rule).
 *
 * Every value is immutable and finite. Anything that would make a NaN or an Infinity (a
 * non-finite input, the inverse of zero, an overflowing result) throws a QuaternionError
 * instead, so no NaN ever leaves this module silently.
 *
 * For animation loops there are allocation-free functions at the bottom of the file
 * (`multiplyInto`, `rotateInto`) that work on plain arrays or Float64Arrays. Keep to one of
 * the two in a program's hot loop: V8 compiles a function for the kinds of array it has
 * seen, and multiplyInto fed both plain arrays and Float64Arrays ran at about half the speed
 * it reaches on either alone (measured on Node 20).
 */
import { QuaternionError } from "./errors";
import { formatComponents, parseComponents } from "./notation";
import { scaledHypot, type Vec3 } from "./vec3";

export { QuaternionError, type QuaternionErrorCode } from "./errors";
export type { Vec3 } from "./vec3";

/** Anything indexable as `[s, x, y, z]` or `[x, y, z]`: a plain array or a Float64Array. */
export type NumberArray = { [index: number]: number; readonly length: number };

const COMPONENT_NAMES = ["s", "x", "y", "z"] as const;

export class Quaternion {
  readonly s: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;

  /**
   * q = s + xi + yj + zk. Throws QuaternionError("non-finite") for NaN, ±Infinity or a value
   * that is not a number; `detail` names the component.
   */
  constructor(s: number, x: number, y: number, z: number) {
    // Number.isFinite is false for non-numbers too. The fast path allocates nothing, because
    // every product and sum of the class goes through here.
    if (!(Number.isFinite(s) && Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) {
      const values = [s, x, y, z];
      const n = values.findIndex((value) => !Number.isFinite(value));
      throw new QuaternionError(
        "non-finite",
        COMPONENT_NAMES[n],
        `Quaternion component ${COMPONENT_NAMES[n]} must be a finite number, got ${describeValue(values[n])}`,
      );
    }
    this.s = s;
    this.x = x;
    this.y = y;
    this.z = z;
  }

  static readonly ONE = new Quaternion(1, 0, 0, 0);
  static readonly I = new Quaternion(0, 1, 0, 0);
  static readonly J = new Quaternion(0, 0, 1, 0);
  static readonly K = new Quaternion(0, 0, 0, 1);

  /** From `[s, x, y, z]`. */
  static fromArray(a: NumberArray): Quaternion {
    return new Quaternion(a[0], a[1], a[2], a[3]);
  }

  /**
   * The rotation by `angle` radians about `axis`: [cos ½θ, sin ½θ v̂] with v̂ = axis/‖axis‖.
   * The axis may have any non-zero length. Throws for a zero or non-finite axis and for a
   * non-finite angle.
   */
  static fromAxisAngle(axis: Vec3, angle: number): Quaternion {
    checkVector(axis, "axis");
    if (!Number.isFinite(angle)) {
      throw new QuaternionError(
        "non-finite",
        "angle",
        `The rotation angle must be a finite number, got ${describeValue(angle)}`,
      );
    }
    const length = scaledHypot(axis[0], axis[1], axis[2], 0);
    if (length === 0) {
      throw new QuaternionError("zero-axis", "axis", "The rotation axis must not be the zero vector");
    }
    // Normalise the axis before scaling by sin ½θ: sin ½θ / length would overflow for an axis
    // as short as 1e-310, which is still a direction.
    const [ux, uy, uz] = direction(axis[0], axis[1], axis[2]);
    const sin = Math.sin(angle / 2);
    return new Quaternion(Math.cos(angle / 2), ux * sin, uy * sin, uz * sin);
  }

  /** The pure quaternion [0, v] that carries the vector v. */
  static pure(v: Vec3): Quaternion {
    checkVector(v, "vector");
    return new Quaternion(0, v[0], v[1], v[2]);
  }

  /**
   * Reads `[2, -2i + 3j - 4k]`, `2 - 2i + 3j - 4k`, the Unicode minus and free spacing
   * (see ./notation.ts). `Quaternion.parse(q.toString())` equals q exactly. Throws
   * QuaternionError("parse") whose `detail` is the part of the text it could not read.
   */
  static parse(text: string): Quaternion {
    const [s, x, y, z] = parseComponents(text);
    return new Quaternion(s, x, y, z);
  }

  /** The vector part v of [s, v]. */
  get vector(): Vec3 {
    return [this.x, this.y, this.z];
  }

  toArray(): [number, number, number, number] {
    return [this.s, this.x, this.y, this.z];
  }

  /** [s_a ± s_b, a ± b] */
  add(b: Quaternion): Quaternion {
    return result(this.s + b.s, this.x + b.x, this.y + b.y, this.z + b.z, "add");
  }

  sub(b: Quaternion): Quaternion {
    return result(this.s - b.s, this.x - b.x, this.y - b.y, this.z - b.z, "sub");
  }

  /** λ[s, v] = [λs, λv]. Throws for a non-finite λ (`detail` "factor") and on overflow. */
  scale(k: number): Quaternion {
    if (!Number.isFinite(k)) {
      throw new QuaternionError(
        "non-finite",
        "factor",
        `The scale factor must be a finite number, got ${describeValue(k)}`,
      );
    }
    return result(this.s * k, this.x * k, this.y * k, this.z * k, "scale");
  }

  negate(): Quaternion {
    return new Quaternion(-this.s, -this.x, -this.y, -this.z);
  }

  /**
   * The Hamilton product this·b:
   *   [s_a, a][s_b, b] = [s_a s_b − a·b, s_a b + s_b a + a × b].
   * Written out per component this is the 4×4 product L(this)·(s_b, x_b, y_b, z_b)ᵀ of
   * `leftMatrix`: 16 multiplications and 12 additions. Not commutative: ab − ba = [0, 2 a × b].
   */
  mul(b: Quaternion): Quaternion {
    const { s, x, y, z } = this;
    return result(
      s * b.s - x * b.x - y * b.y - z * b.z,
      s * b.x + x * b.s + y * b.z - z * b.y,
      s * b.y - x * b.z + y * b.s + z * b.x,
      s * b.z + x * b.y - y * b.x + z * b.s,
      "mul",
    );
  }

  /** q* = [s, −v] */
  conjugate(): Quaternion {
    return new Quaternion(this.s, -this.x, -this.y, -this.z);
  }

  /** |q| = √(s² + ‖v‖²), scaled so that components near 1e±200 neither overflow nor underflow. */
  norm(): number {
    return scaledHypot(this.s, this.x, this.y, this.z);
  }

  /** s_a s_b + a·b, the 4D dot product; for unit quaternions cos of half the angle between them. */
  dot(b: Quaternion): number {
    const d = this.s * b.s + this.x * b.x + this.y * b.y + this.z * b.z;
    if (!Number.isFinite(d)) throw overflow("dot");
    return d;
  }

  /** q' = q / |q|. Throws for the zero quaternion, which has no direction. */
  normalize(): Quaternion {
    return this.unit("normalize");
  }

  /**
   * q⁻¹ = q* / |q|². Divided by |q| twice rather than by |q|² once, so that the square of a
   * tiny or huge norm does not underflow or overflow on the way.
   */
  inverse(): Quaternion {
    const n = this.nonZeroNorm("inverse");
    // Finite unless |q| is subnormal (below about 1e-308), where 1/|q| itself overflows.
    return result(this.s / n / n, -this.x / n / n, -this.y / n / n, -this.z / n / n, "inverse");
  }

  /**
   * True when every component differs by at most `eps`, measured relative to the larger
   * magnitude once that exceeds 1 (so 1e200-sized values compare sensibly).
   * Note that q and −q are different quaternions even though they rotate alike; see
   * `sameRotation`.
   */
  equals(b: Quaternion, eps = 1e-12): boolean {
    return (
      close(this.s, b.s, eps) && close(this.x, b.x, eps) && close(this.y, b.y, eps) && close(this.z, b.z, eps)
    );
  }

  /** True when q and b rotate every vector alike: b = λq for some λ ≠ 0 (this includes −q). */
  sameRotation(b: Quaternion, eps = 1e-12): boolean {
    const u = this.unit("sameRotation");
    const v = b.unit("sameRotation");
    return u.equals(v, eps) || u.equals(v.negate(), eps);
  }

  /**
   * p rotated by q: the vector part of q [0, p] q⁻¹. Correct for any non-zero q, the same as
   * for q/|q|, because the scale of q cancels against q⁻¹.
   *
   * Expanding q p q* for a unit q = [s, v] gives p + 2s (v × p) + 2 v × (v × p); with
   * t = 2 (v × p) that is p + s t + v × t: two cross products instead of two full Hamilton
   * products (the comparison lives in the tests).
   */
  rotate(p: Vec3): Vec3 {
    checkVector(p, "vector");
    const out: [number, number, number] = [0, 0, 0];
    rotateInto(out, this.unit("rotate").toArray(), p);
    return checkResult(out);
  }

  /** q⁻¹ p q: the rotation the other way, by −θ about the same axis. */
  rotateInverse(p: Vec3): Vec3 {
    checkVector(p, "vector");
    const out: [number, number, number] = [0, 0, 0];
    rotateInto(out, this.unit("rotateInverse").conjugate().toArray(), p);
    return checkResult(out);
  }

  /**
   * The lecture's 3×3 rotation matrix R of q/|q|, row-major, so R·p = q p q⁻¹:
   *   [1 − 2(y² + z²)   2(xy − sz)       2(xz + sy)    ]
   *   [2(xy + sz)       1 − 2(x² + z²)   2(yz − sx)    ]
   *   [2(xz − sy)       2(yz + sx)       1 − 2(x² + y²)]
   * Its columns are the images of the basis vectors i, j, k.
   */
  toMatrix3(): number[] {
    const { s, x, y, z } = this.unit("toMatrix3");
    // biome-ignore format: the rows of the matrix as on the slide
    return [
      1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y),
      2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x),
      2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y),
    ];
  }

  /**
   * The lecture's 4×4 product matrix L(q), row-major, with L(a)·(s_b, x_b, y_b, z_b)ᵀ = ab:
   *   [s  −x  −y  −z]
   *   [x   s  −z   y]
   *   [y   z   s  −x]
   *   [z  −y   x   s]
   */
  leftMatrix(): number[] {
    const { s, x, y, z } = this;
    // biome-ignore format: the rows of the matrix as on the slide
    return [
      s, -x, -y, -z,
      x, s, -z, y,
      y, z, s, -x,
      z, -y, x, s,
    ];
  }

  /**
   * The axis v̂ and angle θ with q/|q| = [cos ½θ, sin ½θ v̂], θ in [0, 2π].
   * θ = 2·atan2(‖v‖, s) stays accurate near 0 and π, where acos would not. Without a vector
   * part the axis is arbitrary and reported as (1, 0, 0): angle 0 for q = [1, 0] and 2π for
   * q = [−1, 0]. −q gives 2π − θ about −v̂: the same rotation (the double cover).
   */
  toAxisAngle(): { axis: Vec3; angle: number } {
    const { s, x, y, z } = this.unit("toAxisAngle");
    const length = scaledHypot(x, y, z, 0);
    const angle = 2 * Math.atan2(length, s);
    if (length === 0) return { axis: [1, 0, 0], angle };
    return { axis: direction(x, y, z), angle };
  }

  /**
   * Spherical linear interpolation from this (t = 0) to b (t = 1) along the shorter arc, at
   * constant angular speed. Both ends are normalised first; if they are more than 90° apart
   * in 4D, b is replaced by −b (the same rotation) so the path is the short one. The result
   * has unit norm.
   */
  slerp(b: Quaternion, t: number): Quaternion {
    if (!Number.isFinite(t)) {
      throw new QuaternionError(
        "non-finite",
        "t",
        `The slerp parameter must be a finite number, got ${describeValue(t)}`,
      );
    }
    const u = this.unit("slerp");
    let v = b.unit("slerp");
    let cos = u.dot(v);
    if (cos < 0) {
      v = v.negate();
      cos = -cos;
    }
    let wu: number;
    let wv: number;
    if (cos > 1 - 1e-9) {
      // Nearly the same rotation: sin Ω ≈ 0, so the slerp weights degenerate into lerp ones.
      wu = 1 - t;
      wv = t;
    } else {
      const omega = Math.acos(cos);
      const sinOmega = Math.sin(omega);
      wu = Math.sin((1 - t) * omega) / sinOmega;
      wv = Math.sin(t * omega) / sinOmega;
    }
    return u.scale(wu).add(v.scale(wv)).normalize();
  }

  /** The lecture's notation, `[2, -2i + 3j - 4k]`, exact enough that `parse` gives back q. */
  toString(): string {
    return formatComponents(this.s, this.x, this.y, this.z);
  }

  /** q/|q|; for the zero quaternion an error that names the operation the caller asked for. */
  private unit(operation: ZeroOperation): Quaternion {
    const n = this.nonZeroNorm(operation);
    return new Quaternion(this.s / n, this.x / n, this.y / n, this.z / n);
  }

  private nonZeroNorm(operation: ZeroOperation): number {
    const n = this.norm();
    if (n === 0) {
      throw new QuaternionError("zero-quaternion", operation, `${operation}(): ${ZERO_MESSAGES[operation]}`);
    }
    return n;
  }
}

/** What each operation says about the zero quaternion; `detail` is the operation's name. */
const ZERO_MESSAGES = {
  inverse: "the zero quaternion has no inverse",
  normalize: "the zero quaternion has no direction to normalise",
  rotate: "the zero quaternion is not a rotation (q p q⁻¹ needs q⁻¹)",
  rotateInverse: "the zero quaternion is not a rotation (q⁻¹ p q needs q⁻¹)",
  toMatrix3: "the zero quaternion has no rotation matrix",
  toAxisAngle: "the zero quaternion has no axis and angle",
  slerp: "cannot interpolate to or from the zero quaternion",
  sameRotation: "the zero quaternion is not a rotation",
} as const;
type ZeroOperation = keyof typeof ZERO_MESSAGES;

/** A computed quaternion, or a "non-finite" error naming the operation that overflowed. */
function result(s: number, x: number, y: number, z: number, operation: string): Quaternion {
  if (!(Number.isFinite(s) && Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) {
    throw overflow(operation);
  }
  return new Quaternion(s, x, y, z);
}

function overflow(operation: string): QuaternionError {
  return new QuaternionError(
    "non-finite",
    operation,
    `The result of ${operation} is too large to represent: a component overflows past ±1.8e308`,
  );
}

/** A value for a message: strings quoted (so "1" is not mistaken for 1), never throwing. */
function describeValue(value: unknown): string {
  if (typeof value === "string") return JSON.stringify(value);
  try {
    return String(value);
  } catch {
    return typeof value;
  }
}

function close(a: number, b: number, eps: number): boolean {
  return Math.abs(a - b) <= eps * Math.max(1, Math.abs(a), Math.abs(b));
}

/**
 * v/‖v‖ for a non-zero v. Scaled by the largest component first: dividing by ‖v‖ directly
 * gives a vector that is not of unit length when ‖v‖ is subnormal and so rounded coarsely.
 */
function direction(x: number, y: number, z: number): Vec3 {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  const a = x / m;
  const b = y / m;
  const c = z / m;
  const n = Math.sqrt(a * a + b * b + c * c);
  return [a / n, b / n, c / n];
}

function checkVector(v: Vec3, what: string): void {
  if (v?.length !== 3) {
    throw new QuaternionError("non-finite", what, `The ${what} must have three components`);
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

function checkResult(v: [number, number, number]): Vec3 {
  checkVector(v, "rotated vector");
  return v;
}

/**
 * out = a·b on `[s, x, y, z]` arrays, without allocating. `out` may be `a` or `b`: every
 * input is read before anything is written. No validation: this is the animation-loop path.
 */
export function multiplyInto(out: NumberArray, a: NumberArray, b: NumberArray): NumberArray {
  const as = a[0];
  const ax = a[1];
  const ay = a[2];
  const az = a[3];
  const bs = b[0];
  const bx = b[1];
  const by = b[2];
  const bz = b[3];
  out[0] = as * bs - ax * bx - ay * by - az * bz;
  out[1] = as * bx + ax * bs + ay * bz - az * by;
  out[2] = as * by - ax * bz + ay * bs + az * bx;
  out[3] = as * bz + ax * by - ay * bx + az * bs;
  return out;
}

/**
 * out = q p q⁻¹ for a unit quaternion q `[s, x, y, z]` and a vector p `[x, y, z]`, without
 * allocating. Assumes |q| = 1 (q⁻¹ = q*). `out` may be `p`.
 *
 * Derivation: q p q* = p + 2s (v × p) + 2 v × (v × p) for q = [s, v] with |q| = 1. Let
 * t = 2 (v × p); then q p q* = p + s t + v × t: 18 multiplications, 12 additions.
 */
export function rotateInto(out: NumberArray, q: NumberArray, p: NumberArray): NumberArray {
  const s = q[0];
  const x = q[1];
  const y = q[2];
  const z = q[3];
  const px = p[0];
  const py = p[1];
  const pz = p[2];
  const tx = 2 * (y * pz - z * py);
  const ty = 2 * (z * px - x * pz);
  const tz = 2 * (x * py - y * px);
  out[0] = px + s * tx + (y * tz - z * ty);
  out[1] = py + s * ty + (z * tx - x * tz);
  out[2] = pz + s * tz + (x * ty - y * tx);
  return out;
}

/**
 * q ← q/|q| in place: the step that keeps a long chain of small incremental rotations on the
 * unit sphere, where rounding would otherwise let |q| drift. Leaves a zero array untouched.
 */
export function normalizeInPlace(q: NumberArray): NumberArray {
  const n = scaledHypot(q[0], q[1], q[2], q[3]);
  if (n > 0) {
    q[0] /= n;
    q[1] /= n;
    q[2] /= n;
    q[3] /= n;
  }
  return q;
}

/**
 * out = (step·q)/|step·q|: one increment of an animation that turns an orientation q by a
 * small rotation `step` every frame. Rounding in a million products would let |q| wander off
 * 1 (and the rotation pick up a scale); renormalising after each product keeps it within a
 * few ulps. `out` may be `q`.
 */
export function stepRotationInto(out: NumberArray, step: NumberArray, q: NumberArray): NumberArray {
  return normalizeInPlace(multiplyInto(out, step, q));
}
