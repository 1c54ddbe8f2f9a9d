/**
 * Euler angles: an orientation as three turns about coordinate axes, one after another.
 * The conversions are `fromEuler` and `toEuler` in ./euler-angles.ts.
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
import type { Vec3 } from "./vec3";

/** The six orders of three different axes (Tait–Bryan angles), three.js's names. */
export type EulerOrder = "XYZ" | "YXZ" | "ZXY" | "ZYX" | "YZX" | "XZY";

export const EULER_ORDERS: readonly EulerOrder[] = ["XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"];

/**
 * Below this cos β (|β| within about 1e-12 rad of 90°) the first and third axes coincide to
 * the last digits and `toEuler` treats the gimbal as locked.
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
export function parityOf(order: EulerOrder): 1 | -1 {
  const [i, j] = eulerAxes(order);
  return (j - i + 3) % 3 === 1 ? 1 : -1;
}

/** The axes of an order as indices 0, 1, 2 for x, y, z. */
export function eulerAxes(order: EulerOrder): [number, number, number] {
  return [axisIndex(order[0]), axisIndex(order[1]), axisIndex(order[2])];
}

function axisIndex(letter: string): number {
  return letter === "X" ? 0 : letter === "Y" ? 1 : 2;
}
