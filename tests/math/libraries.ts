/**
 * The conventions of the two oracle libraries, mapped to ours in one place.
 *
 * - Both store quaternions as [x, y, z, w]; the conversion is src/math/xyzw.ts.
 * - gl-matrix makes Float32Arrays unless told otherwise: `useDoubles()` switches it to plain
 *   arrays. Its 3×3 matrices are column-major, its Euler angles degrees, its orders
 *   lower-case ("zyx"), and its `fromEuler(out, x, y, z, order)` takes the angle about X first.
 * - three.js matrices are column-major in `elements` (`Matrix4.set` takes rows). Its
 *   `Euler(x, y, z, order)` holds the angle about X first too, whatever the order; ours hold
 *   the angles in the order of the letters (src/math/euler.ts).
 */
import { glMatrix, quat } from "gl-matrix";
import { Euler, Matrix4, Quaternion as ThreeQuaternion } from "three";
import type { EulerOrder, Quaternion, Vec3 } from "../../src/math/quaternion";
import { fromXYZW, toXYZW } from "../../src/math/xyzw";

export function useDoubles(): void {
  glMatrix.setMatrixArrayType(Array);
}

export const three = (q: Quaternion) => new ThreeQuaternion(...toXYZW(q));
export const fromThree = (q: ThreeQuaternion) => fromXYZW(q.toArray());
export const gl = (q: Quaternion) => quat.fromValues(...toXYZW(q));
export const fromGl = (q: ArrayLike<number>) => fromXYZW(q);

/** The row-major entry (row r, column c) of a column-major 3×3 array. */
export const rowMajor = (columnMajor: ArrayLike<number>) =>
  Array.from({ length: 9 }, (_, n) => columnMajor[(n % 3) * 3 + Math.floor(n / 3)]);

/** A row-major 3×3 array as column-major, gl-matrix's mat3. */
export const columnMajor = (rows: readonly number[]) =>
  Array.from({ length: 9 }, (_, n) => rows[(n % 3) * 3 + Math.floor(n / 3)]);

/** Our row-major 3×3 matrix as three.js's Matrix4 (the rotation block, no translation). */
export function threeMatrix4(m: readonly number[]): Matrix4 {
  // biome-ignore format: rows
  return new Matrix4().set(
    m[0], m[1], m[2], 0,
    m[3], m[4], m[5], 0,
    m[6], m[7], m[8], 0,
    0, 0, 0, 1,
  );
}

const AXIS = { X: 0, Y: 1, Z: 2 } as const;
const axisOf = (order: EulerOrder, n: number) => AXIS[order[n] as keyof typeof AXIS];

/** Angles in the order of the letters → the angles about x, y and z. */
export function anglesByAxis(angles: Vec3, order: EulerOrder): [number, number, number] {
  const byAxis: [number, number, number] = [0, 0, 0];
  for (let n = 0; n < 3; n++) byAxis[axisOf(order, n)] = angles[n];
  return byAxis;
}

/** The angles about x, y and z → in the order of the letters. */
export function anglesInOrder(byAxis: readonly number[], order: EulerOrder): Vec3 {
  return [byAxis[axisOf(order, 0)], byAxis[axisOf(order, 1)], byAxis[axisOf(order, 2)]];
}

export function threeEuler(angles: Vec3, order: EulerOrder): Euler {
  const [x, y, z] = anglesByAxis(angles, order);
  return new Euler(x, y, z, order);
}

export function fromThreeEuler(euler: Euler): Vec3 {
  return anglesInOrder([euler.x, euler.y, euler.z], euler.order as EulerOrder);
}

/** gl-matrix's quat.fromEuler, given our angles in radians. */
export function glFromEuler(angles: Vec3, order: EulerOrder): Quaternion {
  const [x, y, z] = anglesByAxis(angles, order).map((a) => (a * 180) / Math.PI);
  const order3 = order.toLowerCase() as Parameters<typeof quat.fromEuler>[4];
  return fromGl(quat.fromEuler(quat.create(), x, y, z, order3));
}
