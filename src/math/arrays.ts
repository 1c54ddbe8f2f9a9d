/**
 * The allocation-free side of the module: functions that write into arrays the caller owns,
 * for animation loops and batches of points. Quaternions are `[s, x, y, z]`, vectors
 * `[x, y, z]`, exactly as in `quaternion.ts`, which re-exports all of them but the internal
 * `unitComponents`.
 *
 * These functions check nothing per element (no NaN check, no length check) beyond what the
 * doc comment says: that is the price of the speed. Keep to one kind of array (plain arrays
 * or Float64Arrays) in a program's hot loop: V8 compiles a function for the kinds of array it
 * has seen, and multiplyInto fed both kinds ran at about half the speed it reaches on either
 * alone (measured on Node 20).
 */
import { QuaternionError } from "./errors";

/** Anything indexable as `[s, x, y, z]` or `[x, y, z]`: a plain array or a Float64Array. */
export type NumberArray = { [index: number]: number; readonly length: number };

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
 * Rotates every packed point `[x, y, z, x, y, z, …]` of `points` by q and writes the results
 * into `out`, which may be `points` itself. Returns `out`.
 *
 * The lecture's rotation matrix is built once, so each point costs 9 multiplications and 6
 * additions, against 18 and 12 for q p q⁻¹ done point by point (`rotateInto`). The matrix is
 * that of q/|q| (q is normalised once, first), so q need not be exactly unit. `out` and
 * `points` must be the same array or not overlap at all: overlapping subarrays of one buffer
 * would read points already overwritten.
 *
 * Checked once per call, not per point: q must be finite and non-zero (QuaternionError
 * "non-finite" or "zero-quaternion"), `points.length` a multiple of 3 and `out` as long as
 * `points` ("wrong-length"). The points themselves are not checked: a NaN in gives a NaN out.
 */
export function rotateManyInto(out: Float64Array, q: NumberArray, points: Float64Array): Float64Array {
  const n = points.length;
  if (n % 3 !== 0) {
    throw new QuaternionError(
      "wrong-length",
      "points",
      `The points must be packed triples [x, y, z, …]: a length of ${n} is not a multiple of 3`,
    );
  }
  if (out.length !== n) {
    throw new QuaternionError(
      "wrong-length",
      "out",
      `The output must be as long as the points (${n} numbers), got ${out.length}`,
    );
  }
  const s = q[0];
  const x = q[1];
  const y = q[2];
  const z = q[3];
  if (!(Number.isFinite(s) && Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) {
    throw new QuaternionError(
      "non-finite",
      "rotateManyInto",
      "rotateManyInto(): q must have finite components",
    );
  }
  const [us, ux, uy, uz] = unitComponents(s, x, y, z);
  if (Number.isNaN(us)) {
    throw new QuaternionError(
      "zero-quaternion",
      "rotateManyInto",
      "rotateManyInto(): the zero quaternion is not a rotation",
    );
  }
  const m00 = 1 - 2 * (uy * uy + uz * uz);
  const m01 = 2 * (ux * uy - us * uz);
  const m02 = 2 * (ux * uz + us * uy);
  const m10 = 2 * (ux * uy + us * uz);
  const m11 = 1 - 2 * (ux * ux + uz * uz);
  const m12 = 2 * (uy * uz - us * ux);
  const m20 = 2 * (ux * uz - us * uy);
  const m21 = 2 * (uy * uz + us * ux);
  const m22 = 1 - 2 * (ux * ux + uy * uy);
  if (out === points) {
    // The same loop on one array: V8 then keeps one array's length and storage in registers,
    // not two, and the in-place batch (the common case: a mesh's vertices) runs about 1.3×
    // faster than through the two-array loop below (Node 20, `npm run bench`).
    const p = points;
    for (let i = 0; i < n; i += 3) {
      const px = p[i];
      const py = p[i + 1];
      const pz = p[i + 2];
      p[i] = m00 * px + m01 * py + m02 * pz;
      p[i + 1] = m10 * px + m11 * py + m12 * pz;
      p[i + 2] = m20 * px + m21 * py + m22 * pz;
    }
    return p;
  }
  for (let i = 0; i < n; i += 3) {
    const px = points[i];
    const py = points[i + 1];
    const pz = points[i + 2];
    out[i] = m00 * px + m01 * py + m02 * pz;
    out[i + 1] = m10 * px + m11 * py + m12 * pz;
    out[i + 2] = m20 * px + m21 * py + m22 * pz;
  }
  return out;
}

/**
 * out = slerp from a (t = 0) to b (t = 1) along the shorter arc, for unit quaternions a and
 * b, without allocating. `out` may be `a` or `b`.
 *
 * At t = 0 it copies a exactly, and at t = 1 the short arc's end exactly: b, or −b when a and
 * b are more than 90° apart in 4D (as three.js and gl-matrix end). When a and b are within about 0.003° of each
 * other, where sin Ω in the slerp weights loses its digits, it interpolates linearly and
 * normalises. No validation: a, b and t must be finite, |a| = |b| = 1.
 */
export function slerpInto(out: NumberArray, a: NumberArray, b: NumberArray, t: number): NumberArray {
  const as = a[0];
  const ax = a[1];
  const ay = a[2];
  const az = a[3];
  let bs = b[0];
  let bx = b[1];
  let by = b[2];
  let bz = b[3];
  if (t === 0) return copy4(out, as, ax, ay, az);
  let cos = as * bs + ax * bx + ay * by + az * bz;
  if (cos < 0) {
    bs = -bs;
    bx = -bx;
    by = -by;
    bz = -bz;
    cos = -cos;
  }
  if (t === 1) return copy4(out, bs, bx, by, bz);
  if (cos > 1 - 1e-9) {
    copy4(out, as + t * (bs - as), ax + t * (bx - ax), ay + t * (by - ay), az + t * (bz - az));
    return normalizeInPlace(out);
  }
  const omega = Math.acos(cos);
  const sinOmega = Math.sin(omega);
  const wa = Math.sin((1 - t) * omega) / sinOmega;
  const wb = Math.sin(t * omega) / sinOmega;
  return copy4(out, wa * as + wb * bs, wa * ax + wb * bx, wa * ay + wb * by, wa * az + wb * bz);
}

function copy4(out: NumberArray, s: number, x: number, y: number, z: number): NumberArray {
  out[0] = s;
  out[1] = x;
  out[2] = y;
  out[3] = z;
  return out;
}

/**
 * q ← q/|q| in place: the step that keeps a long chain of small incremental rotations on the
 * unit sphere, where rounding would otherwise let |q| drift. Leaves a zero array untouched.
 */
export function normalizeInPlace(q: NumberArray): NumberArray {
  const [s, x, y, z] = unitComponents(q[0], q[1], q[2], q[3]);
  if (!Number.isNaN(s)) copy4(q, s, x, y, z);
  return q;
}

/**
 * q/|q|, divided by the largest magnitude first so that |q| neither overflows (components near
 * 1e308) nor loses digits (subnormal ones). NaNs for the zero quaternion. The one normaliser of
 * the module: the Quaternion class uses it too.
 */
export function unitComponents(s: number, x: number, y: number, z: number): [number, number, number, number] {
  const m = Math.max(Math.abs(s), Math.abs(x), Math.abs(y), Math.abs(z));
  const a = s / m;
  const b = x / m;
  const c = y / m;
  const d = z / m;
  const n = Math.sqrt(a * a + b * b + c * c + d * d);
  return [a / n, b / n, c / n, d / n];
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
