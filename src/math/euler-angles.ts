/**
 * Euler angles ⇄ quaternions, in the conventions of ./euler.ts (three.js's `Euler` for all
 * six orders, the angles in the order of the letters).
 */
import { multiplyInto, unitComponents } from "./arrays";
import { checkVector, describeValue, QuaternionError } from "./errors";
import { EULER_ORDERS, type EulerOrder, eulerAxes, GIMBAL_LOCK_COS, parityOf } from "./euler";
import { Quaternion } from "./quaternion";
import type { Vec3 } from "./vec3";

/**
 * The rotation by `angles` (radians) in the given order. `angles[n]` turns about the axis
 * named by the n-th letter of `order`: "XYZ" is Rx·Ry·Rz, the product qx(α) qy(β) qz(γ), the
 * same rotation as three.js's `setFromEuler(new Euler(α, β, γ, "XYZ"))`. Throws for a
 * non-finite angle or an unknown order.
 */
export function fromEuler(angles: Vec3, order: EulerOrder = "XYZ"): Quaternion {
  checkVector(angles, "angles");
  checkOrder(order);
  return Quaternion.fromArray(fromEulerAngles(angles, order));
}

/**
 * The angles of q/|q| in the given order (see `fromEuler`): the first and third in
 * [−π, π], the middle one in [−π/2, π/2]. `fromEuler(toEuler(q, o), o)` is q/|q| or its
 * negative. At gimbal lock (the middle angle within about 1e-12 rad of ±90°,
 * GIMBAL_LOCK_COS) only the sum or the difference of the other two is determined: the third
 * is then 0, as in three.js, and the angles still give the same rotation. Never NaN; throws
 * "zero-quaternion" for q = 0 and "unknown-order".
 */
export function toEuler(q: Quaternion, order: EulerOrder = "XYZ"): Vec3 {
  checkOrder(order);
  const u = unitComponents(q.s, q.x, q.y, q.z);
  if (Number.isNaN(u[0])) {
    throw new QuaternionError(
      "zero-quaternion",
      "toEuler",
      "toEuler(): the zero quaternion has no Euler angles",
    );
  }
  return toEulerAngles(u, order);
}

function checkOrder(order: EulerOrder): void {
  if (!EULER_ORDERS.includes(order)) {
    throw new QuaternionError(
      "unknown-order",
      String(order),
      `Unknown Euler order ${describeValue(order)}: expected one of ${EULER_ORDERS.join(", ")}`,
    );
  }
}

/** The unit quaternion q_A(a₀) q_B(a₁) q_C(a₂) of the order's axes A, B, C. */
export function fromEulerAngles(angles: Vec3, order: EulerOrder): [number, number, number, number] {
  const out: [number, number, number, number] = [1, 0, 0, 0];
  const turn = [0, 0, 0, 0];
  const axes = eulerAxes(order);
  for (let n = 0; n < 3; n++) {
    axisTurn(turn, axes[n], angles[n]);
    multiplyInto(out, out, turn);
  }
  return out;
}

/**
 * The angles [a₀, a₁, a₂] of a unit quaternion u in the given order, with a₀ and a₂ in
 * [−π, π] and the middle angle a₁ in [−π/2, π/2].
 *
 * The middle angle comes from the rotation matrix by atan2 (exact near ±90°, where asin is
 * not). The first comes from the matrix too, and the third from what is left of u once the
 * first two turns are undone, so that the three always give u back: near the lock, where the
 * first angle loses digits, the third makes up for them.
 *
 * At gimbal lock (cos a₁ below GIMBAL_LOCK_COS) only a₀ + a₂ or a₀ − a₂ is determined; as
 * three.js does, the third angle is then 0 and the first carries the whole turn.
 */
export function toEulerAngles(u: readonly number[], order: EulerOrder): Vec3 {
  const [i, j, k] = eulerAxes(order);
  const parity = parityOf(order);
  const m = (row: number, column: number) => matrixEntry(u, row, column);
  const cosMiddle = Math.hypot(m(i, i), m(i, j));
  const middle = Math.atan2(parity * m(i, k), cosMiddle);
  const middleTurn = [0, 0, 0, 0];
  axisTurn(middleTurn, j, middle);
  const rest = [0, 0, 0, 0];
  if (cosMiddle < GIMBAL_LOCK_COS) {
    // u = q_A(first) q_B(middle), so q_A(first) = u q_B(middle)*.
    multiplyInto(rest, u, conjugate(middleTurn));
    return [halfTurnAngle(rest, i), middle, 0];
  }
  const first = Math.atan2(-parity * m(j, k), m(k, k));
  // q_C(third) = (q_A(first) q_B(middle))* u.
  const firstTwo = [0, 0, 0, 0];
  axisTurn(firstTwo, i, first);
  multiplyInto(firstTwo, firstTwo, middleTurn);
  multiplyInto(rest, conjugate(firstTwo), u);
  return [first, middle, halfTurnAngle(rest, k)];
}

/** out = the turn by `angle` about coordinate axis `axis` (0, 1, 2 for x, y, z). */
function axisTurn(out: number[], axis: number, angle: number): void {
  out[0] = Math.cos(angle / 2);
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[1 + axis] = Math.sin(angle / 2);
}

function conjugate(q: readonly number[]): number[] {
  return [q[0], -q[1], -q[2], -q[3]];
}

/** The angle in [−π, π] of q, a turn about coordinate axis `axis`, up to its sign. */
function halfTurnAngle(q: readonly number[], axis: number): number {
  const sign = q[0] < 0 ? -1 : 1;
  return 2 * Math.atan2(sign * q[1 + axis], sign * q[0]);
}

/** Entry (row, column) of the lecture's rotation matrix R of the unit quaternion u. */
function matrixEntry(u: readonly number[], row: number, column: number): number {
  const s = u[0];
  const v = [u[1], u[2], u[3]];
  if (row === column) {
    const a = v[(row + 1) % 3];
    const b = v[(row + 2) % 3];
    return 1 - 2 * (a * a + b * b);
  }
  // R[r][c] = 2(v_r v_c − s v_k) when (r, c, k) is cyclic, 2(v_r v_c + s v_k) otherwise.
  const other = 3 - row - column;
  const cyclic = (column - row + 3) % 3 === 1;
  return 2 * (v[row] * v[column] + (cyclic ? -1 : 1) * s * v[other]);
}
