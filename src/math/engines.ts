/**
 * One rotation written out for the engines and libraries students paste it into.
 *
 * This site's world is right-handed with z up (the figures' axes). Libraries that fix no up
 * axis (three.js, gl-matrix, GLM, Eigen) take the same numbers, only in their own order. Two
 * formats fix a world of their own, so the rotation is carried over into it:
 * - glTF: right-handed, +y up. This site's (x, y, z) is glTF's (x, z, −y), a proper rotation
 *   of the axes, so the quaternion's vector part is carried over the same way.
 * - Unity: left-handed, +y up. This site's (x, y, z) is Unity's (x, z, y): a mirror (it swaps
 *   two axes), and a mirror turns every rotation the other way, so the vector part also
 *   changes sign.
 * CSS's rotate3d takes an axis and an angle in CSS's own axes (x right, y down, z toward the
 * viewer) with the same right-handed formula, so its matrix equals `toMatrix3`.
 *
 * Numbers are written to `DIGITS` decimals, enough for a rotation matrix that is orthonormal to
 * about 1e-6.
 */
import { roundedNumber } from "./notation";
import { Quaternion } from "./quaternion";
import { toXYZW } from "./xyzw";

export const ENGINES = ["three", "gl-matrix", "gltf", "glm", "eigen", "unity", "css"] as const;
export type Engine = (typeof ENGINES)[number];

const DIGITS = 6;

/** The same rotation in a right-handed y-up world (glTF): (x, y, z) → (x, z, −y). */
export function zUpToYUp(q: Quaternion): Quaternion {
  return new Quaternion(q.s, q.x, q.z, -q.y);
}

/** The same rotation in Unity's left-handed y-up world: (x, y, z) → (x, z, y), turned the other way. */
export function zUpToUnity(q: Quaternion): Quaternion {
  return new Quaternion(q.s, -q.x, -q.z, -q.y);
}

const plain = (n: number): string => roundedNumber(n, DIGITS);
/** A C# float literal (`0.707107f`, `1f`): C# refuses a double where a float is wanted. */
const csharpFloat = (n: number): string => `${plain(n)}f`;
/** A C++ float literal (`0.707107f`, `1.0f`): C++ reads `1f` as no number at all. */
const cppFloat = (n: number): string => {
  const text = plain(n);
  return `${text.includes(".") ? text : `${text}.0`}f`;
};

/** A line of code (or data) that builds the rotation of `q` (normalised first) in `engine`. */
export function engineLine(engine: Engine, q: Quaternion): string {
  const unit = q.normalize();
  const [x, y, z, w] = toXYZW(unit);
  switch (engine) {
    case "three":
      return `new THREE.Quaternion(${[x, y, z, w].map(plain).join(", ")})`;
    case "gl-matrix":
      return `quat.fromValues(${[x, y, z, w].map(plain).join(", ")})`;
    case "gltf":
      return `"rotation": [${toXYZW(zUpToYUp(unit)).map(plain).join(", ")}]`;
    case "glm":
      return `glm::quat(${[w, x, y, z].map(cppFloat).join(", ")})`;
    case "eigen":
      return `Eigen::Quaterniond(${[w, x, y, z].map(plain).join(", ")})`;
    case "unity":
      return `new Quaternion(${toXYZW(zUpToUnity(unit)).map(csharpFloat).join(", ")})`;
    case "css": {
      const { axis, angle } = unit.toAxisAngle();
      return `transform: rotate3d(${axis.map(plain).join(", ")}, ${roundedNumber((angle * 180) / Math.PI, 4)}deg);`;
    }
  }
}
