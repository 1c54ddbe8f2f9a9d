/**
 * The quaternion of a rotation as the reader gives it. Apart from ./domain.ts, which every
 * page loads (its limits and messages), so that a page without a 3D figure or an exercise
 * does not load the quaternion class for it.
 */
import { Quaternion } from "../math/quaternion";
import { type AxisAngle, degToRad } from "./domain";

/** The rotation quaternion [cos ½θ, sin ½θ v̂]. */
export function toQuaternion(rotation: AxisAngle): Quaternion {
  return Quaternion.fromAxisAngle(rotation.axis, degToRad(rotation.angleDeg));
}
