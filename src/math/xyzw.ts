/**
 * The one place where the lecture's scalar-first order meets the `[x, y, z, w]` order of
 * three.js (`THREE.Quaternion`) and gl-matrix (`quat`). Everything else in the project
 * speaks `[s, x, y, z]`; convert only through these two functions.
 */
import { Quaternion } from "./quaternion";

/** [s, x, y, z] → [x, y, z, w] */
export function toXYZW(q: Quaternion): [number, number, number, number] {
  return [q.x, q.y, q.z, q.s];
}

/** [x, y, z, w] → Quaternion(s = w, x, y, z) */
export function fromXYZW(a: { [index: number]: number }): Quaternion {
  return new Quaternion(a[3], a[0], a[1], a[2]);
}
