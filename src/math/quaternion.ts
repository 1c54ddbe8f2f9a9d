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
 * Conversions that only some code needs are functions in modules of their own, so that a
 * bundle carries only those it calls (a class's methods cannot be left out of a bundle):
 * `parseQuaternion` in `./parse.ts`, `fromEuler` and `toEuler` in `./euler-angles.ts` (the
 * conventions of Euler angles in `./euler.ts`), `fromMatrix3` in `./rotation-matrix.ts` and
 * the engines' lines in `./engines.ts`. Matrices are row-major 3×3 arrays with R·p = q p q⁻¹.
 *
 * For animation loops and batches of points there are allocation-free functions on plain
 * arrays or Float64Arrays (`multiplyInto`, `rotateInto`, `slerpInto`, `rotateManyInto`, …),
 * in `./arrays.ts` and re-exported here.
 */
import { type NumberArray, rotateInto, slerpInto, unitComponents } from "./arrays";
import { checkVector, describeValue, QuaternionError } from "./errors";
import { formatComponents } from "./notation";
import { cross3, dot3, scaledHypot, type Vec3 } from "./vec3";

export {
  multiplyInto,
  type NumberArray,
  normalizeInPlace,
  rotateInto,
  rotateManyInto,
  slerpInto,
  stepRotationInto,
} from "./arrays";
export { QuaternionError, type QuaternionErrorCode } from "./errors";
export {
  AXIS_UNITS,
  AXIS_VECTORS,
  EULER_ORDERS,
  type EulerOrder,
  GIMBAL_LOCK_COS,
  lockedCombination,
} from "./euler";
export type { Vec3 } from "./vec3";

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
    checkNumber(angle, "angle", "The rotation angle");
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
   * The shortest rotation that turns the direction of `from` into the direction of `to`
   * (three.js's `setFromUnitVectors`, but the vectors may have any non-zero length). Its axis
   * is from × to and its angle the one between them, from atan2, so it keeps its digits near
   * 0° and 180°. For opposite directions, where every axis perpendicular to them gives a
   * shortest rotation (180°), it takes from × e for the coordinate axis e least aligned with
   * `from`. Throws "zero-vector" (detail "from" or "to") for a zero vector.
   */
  static fromUnitVectors(from: Vec3, to: Vec3): Quaternion {
    checkVector(from, "from");
    checkVector(to, "to");
    const u = nonZeroDirection(from, "from");
    const v = nonZeroDirection(to, "to");
    const cross = cross3(u, v);
    const sin = scaledHypot(cross[0], cross[1], cross[2], 0);
    const angle = Math.atan2(sin, dot3(u, v));
    // The axis from the cross product, made exactly perpendicular to u again: near 180° the
    // cross product is tiny, and its rounding would tilt the axis out of the plane ⊥ u.
    let axis: Vec3 = sin > 0 ? [cross[0] / sin, cross[1] / sin, cross[2] / sin] : leastAlignedCross(u);
    const along = dot3(axis, u);
    axis = direction(axis[0] - along * u[0], axis[1] - along * u[1], axis[2] - along * u[2]);
    const half = Math.sin(angle / 2);
    return new Quaternion(Math.cos(angle / 2), axis[0] * half, axis[1] * half, axis[2] * half);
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
    checkNumber(k, "factor", "The scale factor");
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
   * e^q = e^s [cos ‖v‖, sin ‖v‖ v̂] for q = [s, v] (e^s for a real q). For a pure q = [0, ½θ v̂]
   * it is the rotation by θ about v̂. Throws when the result overflows (s above about 709).
   */
  exp(): Quaternion {
    const length = scaledHypot(this.x, this.y, this.z, 0);
    const scale = Math.exp(this.s);
    const factor = length === 0 ? scale : (scale * Math.sin(length)) / length;
    return result(scale * Math.cos(length), this.x * factor, this.y * factor, this.z * factor, "exp");
  }

  /**
   * ln q = [ln |q|, φ v̂] with φ = atan2(‖v‖, s) in [0, π]: the inverse of `exp`, so
   * exp(log q) = q. For a unit rotation quaternion that is [0, ½θ v̂]. A real q has no v̂: for
   * q > 0 the vector part is 0, and for q < 0 (q = −1 among them) it is π i, one of the many
   * logarithms. Throws for the zero quaternion.
   */
  log(): Quaternion {
    const { m, n, angle, axis } = this.polar("log");
    return new Quaternion(Math.log(m) + Math.log(n), axis[0] * angle, axis[1] * angle, axis[2] * angle);
  }

  /**
   * q^t = exp(t ln q) = |q|^t [cos tφ, sin tφ v̂], φ = atan2(‖v‖, s). For a unit
   * q = [cos ½θ, sin ½θ v̂] it is the rotation by tθ about v̂. q = 1 gives 1 for every t, and
   * q = −1 turns about i (see `log`). Throws for the zero quaternion, a non-finite t and on
   * overflow.
   */
  pow(t: number): Quaternion {
    checkNumber(t, "exponent", "The exponent");
    const { m, n, angle, axis } = this.polar("pow");
    const [ax, ay, az] = axis;
    // |q|^t as m^t n^t: |q| itself may overflow while |q|^t does not (t < 1).
    const scale = m ** t * n ** t;
    const sin = scale * Math.sin(t * angle);
    return result(scale * Math.cos(t * angle), ax * sin, ay * sin, az * sin, "pow");
  }

  /**
   * The angle in [0, π] of the rotation that takes the orientation q to the orientation b:
   * q and −q are 0 apart, a turn by θ about any axis is θ away from 1 (θ ≤ π). It is twice
   * the angle Ω between q and the nearer of ±b on the 3-sphere, Ω = 2 atan2(|u − v|, |u + v|)
   * for the unit u, v: digits kept near 0 and π (where acos of the dot product loses them),
   * and exactly 0 for b = ±q. The lengths of q and b do not matter.
   */
  angleTo(b: Quaternion): number {
    const u = this.unit("angleTo");
    let v = b.unit("angleTo");
    if (u.dot(v) < 0) v = v.negate();
    const apart = u.sub(v).norm();
    const together = u.add(v).norm();
    // At π (u ⟂ v) the two norms are equal and 4 atan2 can round one ulp past π.
    return Math.min(Math.PI, 4 * Math.atan2(apart, together));
  }

  /**
   * Normalised linear interpolation: ((1 − t) q + t b)/|…| on the shorter arc (b is replaced
   * by −b when they are more than 90° apart in 4D). Cheaper than slerp, the same path, but not
   * at constant speed. Both ends are normalised first.
   */
  nlerp(b: Quaternion, t: number): Quaternion {
    checkNumber(t, "t", "The nlerp parameter");
    const u = this.unit("nlerp");
    let v = b.unit("nlerp");
    if (u.dot(v) < 0) v = v.negate();
    return u
      .scale(1 - t)
      .add(v.scale(t))
      .normalize();
  }

  /**
   * Spherical linear interpolation from this (t = 0) to b (t = 1) along the shorter arc, at
   * constant angular speed. Both ends are normalised first; if they are more than 90° apart
   * in 4D, b is replaced by −b (the same rotation) so the path is the short one. The result
   * has unit norm. At t = 0 it is this end exactly, and at t = 1 the short arc's end exactly,
   * b or −b (normalised if its norm is not 1), as three.js and gl-matrix end.
   * It equals q (q⁻¹b)^t with b on the short side; `slerpInto` is the same on arrays.
   */
  slerp(b: Quaternion, t: number): Quaternion {
    checkNumber(t, "t", "The slerp parameter");
    const u = this.unit("slerp");
    const v = b.unit("slerp");
    if (t === 0) return this.asUnit("slerp");
    if (t === 1) return u.dot(v) < 0 ? b.asUnit("slerp").negate() : b.asUnit("slerp");
    return Quaternion.fromArray(slerpInto([0, 0, 0, 0], u.toArray(), v.toArray(), t)).normalize();
  }

  /** The lecture's notation, `[2, -2i + 3j - 4k]`, exact enough that `parseQuaternion` gives back q. */
  toString(): string {
    return formatComponents(this.s, this.x, this.y, this.z);
  }

  /** This quaternion when its norm is 1 to the last bits, else q/|q|. */
  private asUnit(operation: ZeroOperation): Quaternion {
    return Math.abs(this.norm() - 1) <= 4 * Number.EPSILON ? this : this.unit(operation);
  }

  /** q/|q|; for the zero quaternion an error that names the operation the caller asked for. */
  private unit(operation: ZeroOperation): Quaternion {
    const [s, x, y, z] = unitComponents(this.s, this.x, this.y, this.z);
    if (Number.isNaN(s)) throw zeroError(operation);
    return new Quaternion(s, x, y, z);
  }

  /**
   * |q| as m·n (m the largest magnitude, n the norm of q/m, in [1, 2]), φ = atan2(‖v‖, s)
   * and v̂, all from the scaled components, so that none overflows or loses digits.
   */
  private polar(operation: ZeroOperation): { m: number; n: number; angle: number; axis: Vec3 } {
    const m = Math.max(Math.abs(this.s), Math.abs(this.x), Math.abs(this.y), Math.abs(this.z));
    if (m === 0) throw zeroError(operation);
    const [s, x, y, z] = [this.s / m, this.x / m, this.y / m, this.z / m];
    const length = scaledHypot(x, y, z, 0);
    return {
      m,
      n: Math.sqrt(s * s + length * length),
      angle: Math.atan2(length, s),
      // A real q has no v̂; i stands in (see `log`).
      axis: length === 0 ? [1, 0, 0] : direction(x, y, z),
    };
  }

  private nonZeroNorm(operation: ZeroOperation): number {
    const n = this.norm();
    if (n === 0) throw zeroError(operation);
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
  log: "the zero quaternion has no logarithm (ln 0)",
  pow: "the zero quaternion has no powers here (they need ln q)",
  angleTo: "the zero quaternion is not an orientation",
  nlerp: "cannot interpolate to or from the zero quaternion",
} as const;
type ZeroOperation = keyof typeof ZERO_MESSAGES;

function zeroError(operation: ZeroOperation): QuaternionError {
  return new QuaternionError("zero-quaternion", operation, `${operation}(): ${ZERO_MESSAGES[operation]}`);
}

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

function checkNumber(value: number, detail: string, what: string): void {
  if (!Number.isFinite(value)) {
    throw new QuaternionError(
      "non-finite",
      detail,
      `${what} must be a finite number, got ${describeValue(value)}`,
    );
  }
}

/** v/‖v‖, or "zero-vector" naming which vector was zero. */
function nonZeroDirection(v: Vec3, what: "from" | "to"): Vec3 {
  if (scaledHypot(v[0], v[1], v[2], 0) === 0) {
    throw new QuaternionError("zero-vector", what, `The direction "${what}" must not be the zero vector`);
  }
  return direction(v[0], v[1], v[2]);
}

/** u × e for the coordinate axis e least aligned with u: a vector perpendicular to u. */
function leastAlignedCross(u: Vec3): Vec3 {
  const a = u.map(Math.abs);
  const e: Vec3 = a[0] <= a[1] && a[0] <= a[2] ? [1, 0, 0] : a[1] <= a[2] ? [0, 1, 0] : [0, 0, 1];
  return cross3(u, e);
}

function checkResult(v: [number, number, number]): Vec3 {
  checkVector(v, "rotated vector");
  return v;
}
