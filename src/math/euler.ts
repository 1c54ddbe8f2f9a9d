/**
 * Euler angles: an orientation as three turns about coordinate axes, one after another.
 * Used through `Quaternion.fromEuler` and `q.toEuler`; quaternions here are `[s, x, y, z]`.
 *
 * Convention (three.js's `Euler`, for all six orders). The order names the axes of the
 * three turns, and `angles[n]` is the angle in radians about the axis named by the order's
 * n-th letter. The rotation is the matrix product of the three turns in the order of the
 * letters: "XYZ" with angles [α, β, γ] is R = Rx(α)·Ry(β)·Rz(γ), the quaternion
 * qx(α) qy(β) qz(γ). Read as turns of a body, that is intrinsic X, then Y about the body's
 * new y axis, then Z about its newest z axis; read as turns about the fixed world axes, the
 * same R is extrinsic Z first, then Y, then X.
 *
 * Note the indexing: three.js's `new Euler(x, y, z, order)` always takes the angle about X
 * first, whatever the order; here the angles follow the order's letters, so the middle
 * angle, the one whose ±90° locks the gimbal, is `angles[1]` in every order.
 */
import { multiplyInto } from "./arrays";
import type { Vec3 } from "./vec3";

/** The six orders of three different axes (Tait–Bryan angles), three.js's names. */
export type EulerOrder = "XYZ" | "YXZ" | "ZXY" | "ZYX" | "YZX" | "XZY";

export const EULER_ORDERS: readonly EulerOrder[] = ["XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"];

/**
 * Below this cos β (|β| within about 1e-12 rad of 90°) the first and third axes coincide to
 * the last digits and `toEulerAngles` treats the gimbal as locked.
 */
export const GIMBAL_LOCK_COS = 1e-12;

/** The unit vector of each axis letter, and the unit i, j or k that names it in [s, xi + yj + zk]. */
export const AXIS_VECTORS: Readonly<Record<string, Vec3>> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
export const AXIS_UNITS: Readonly<Record<string, string>> = { X: "i", Y: "j", Z: "k" };

/**
 * What is left of the first and third angles at gimbal lock (middle angle ±90°): "sum" when
 * only a₀ + a₂ matters, "difference" when only a₀ − a₂ does. The sum for the cyclic orders
 * (XYZ, YZX, ZXY) at +90° and the others at −90°; the difference otherwise.
 */
export function lockedCombination(order: EulerOrder, middle: number): "sum" | "difference" {
  return parityOf(order) > 0 === middle > 0 ? "sum" : "difference";
}

/** +1 for the cyclic orders XYZ, YZX, ZXY; −1 for the others. */
function parityOf(order: EulerOrder): 1 | -1 {
  const [i, j] = eulerAxes(order);
  return (j - i + 3) % 3 === 1 ? 1 : -1;
}

/** The axes of an order as indices 0, 1, 2 for x, y, z. */
function eulerAxes(order: EulerOrder): [number, number, number] {
  return [axisIndex(order[0]), axisIndex(order[1]), axisIndex(order[2])];
}

function axisIndex(letter: string): number {
  return letter === "X" ? 0 : letter === "Y" ? 1 : 2;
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
