/**
 * Pieces the exercise kinds share: small-integer quaternions, the rotations with "nice"
 * numbers, and the slide-style worked product [s_a s_b − a·b, s_a b + s_b a + a × b].
 */

import type { Bilingual } from "../../i18n/lang";
import { type AxisAngle, degToRad } from "../../input/domain";
import { toQuaternion } from "../../input/rotation";
import { Quaternion } from "../../math/quaternion";
import { cross3, dot3, scale3, type Vec3 } from "../../math/vec3";
import { tex, texFactor, texQuat, texTerms } from "../notation";
import type { Random } from "../random";
import type { Block } from "../types";

/** The same text in both languages (names made of symbols). */
export function same(text: string): Bilingual<string> {
  return { en: text, pl: text };
}

/**
 * A quaternion with integer components in [−max, max] and at least `minVector` non-zero
 * vector components (so the vector part is never trivially zero).
 */
export function intQuaternion(random: Random, max: number, minVector = 2): Quaternion {
  for (;;) {
    const c = [random.int(-max, max), random.int(-max, max), random.int(-max, max), random.int(-max, max)];
    if (c.slice(1).filter((n) => n !== 0).length >= minVector) return Quaternion.fromArray(c);
  }
}

/** Integer quaternions whose vector parts are not parallel, so that a × b ≠ 0. */
export function intPair(random: Random, max: number): [Quaternion, Quaternion] {
  for (;;) {
    const a = intQuaternion(random, max);
    const b = intQuaternion(random, max);
    const [x, y, z] = cross3(a.vector, b.vector);
    if (x !== 0 || y !== 0 || z !== 0) return [a, b];
  }
}

/** The data-problem form of a quaternion: [s, x, y, z]. */
export function arrayOf(q: Quaternion): number[] {
  return q.toArray();
}

// ------------------------------------------------------------------ rotations

export const COORDINATE_AXES: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
const NEGATIVE_AXES: readonly Vec3[] = [
  [-1, 0, 0],
  [0, -1, 0],
  [0, 0, -1],
];
/** (±1, ±1, ±1): a rotation by 120° about one of them permutes the coordinate axes. */
export const DIAGONALS: readonly Vec3[] = [
  [1, 1, 1],
  [-1, 1, 1],
  [1, -1, 1],
  [1, 1, -1],
];
/** The axes through the midpoints of a cube's edges. */
export const EDGE_AXES: readonly Vec3[] = [
  [1, 1, 0],
  [1, 0, 1],
  [0, 1, 1],
  [1, -1, 0],
];

export function quaternionOf(rotation: AxisAngle): Quaternion {
  return toQuaternion(rotation);
}

/**
 * Rotations whose quaternion has nice components: about a coordinate axis by 60°, 90°, 120°,
 * 180° or 270°; about a cube diagonal by 120°, 180° or 240°; about an edge axis by 90° or 180°.
 */
export function niceRotation(random: Random): AxisAngle {
  const family = random.int(0, 9);
  if (family < 6) {
    const axis = random.chance(0.8) ? random.pick(COORDINATE_AXES) : random.pick(NEGATIVE_AXES);
    return { axis, angleDeg: random.pick([60, 90, 90, 120, 180, 270]) };
  }
  if (family < 8) return { axis: random.pick(DIAGONALS), angleDeg: random.pick([120, 120, 240, 180]) };
  return { axis: random.pick(EDGE_AXES), angleDeg: random.pick([90, 180]) };
}

/**
 * A rotation and a vector p whose image under it has nice components, and whose
 * intermediate products q p and (q p) q⁻¹ do too (each component a single fraction times at
 * most one root). About a coordinate axis by 60° or 120° that needs p to have only one
 * component across the axis; every other case here works for any integer p.
 */
export function niceRotationAndVector(random: Random): { rotation: AxisAngle; p: Vec3 } {
  const family = random.int(0, 9);
  let rotation: AxisAngle;
  if (family < 5) {
    rotation = { axis: random.pick(COORDINATE_AXES), angleDeg: random.pick([90, 90, 180, 270]) };
  } else if (family < 7) {
    rotation = { axis: random.pick(COORDINATE_AXES), angleDeg: random.pick([60, 120]) };
  } else if (family < 9) {
    rotation = { axis: random.pick(DIAGONALS), angleDeg: random.pick([120, 240]) };
  } else {
    rotation = { axis: random.pick(EDGE_AXES), angleDeg: 180 };
  }
  for (;;) {
    const p: [number, number, number] = [random.int(-3, 3), random.int(-3, 3), random.int(-3, 3)];
    if (rotation.angleDeg === 60 || rotation.angleDeg === 120) {
      const along = rotation.axis.findIndex((c) => c !== 0);
      if (rotation.axis.filter((c) => c !== 0).length === 1) {
        // Keep one of the two components across the axis.
        const across = [0, 1, 2].filter((n) => n !== along);
        p[random.pick(across)] = 0;
      }
    }
    const [cx, cy, cz] = cross3(rotation.axis, p);
    // p must not lie along the axis, or the rotation would leave it where it is.
    if (cx !== 0 || cy !== 0 || cz !== 0) return { rotation, p };
  }
}

/** "(0, 0, 1)" as TeX, for the axis as the problem gives it. */
export function texAxis(axis: Vec3): string {
  return `(${axis.map((c) => tex(c)).join(", ")})`;
}

/**
 * An angle in degrees after cos or sin in TeX, written as the half angle before it is (22.5°, not
 * 45/2): cos(−45°) in brackets, not cos −45°, which reads as a difference.
 */
export function trigArgument(degrees: number): string {
  return degrees < 0 ? String.raw`(${degrees}^\circ)` : String.raw` ${degrees}^\circ`;
}

/**
 * The steps from axis and angle to q = [cos ½θ, sin ½θ v̂], numbers filled in: the unit
 * axis (when the given one is not unit), the half angle's cosine and sine, and q. `name` is
 * the quaternion's TeX, `angle` the angle's (q^t's is tθ, so that θ keeps meaning q's angle).
 */
export function rotationQuaternionBlocks(
  rotation: AxisAngle,
  name = "q",
  angle = String.raw`\theta`,
): Block[] {
  const q = quaternionOf(rotation);
  const length = Math.hypot(...rotation.axis);
  const unit = scale3(rotation.axis, 1 / length);
  const half = rotation.angleDeg / 2;
  const cos = Math.cos(degToRad(half));
  const sin = Math.sin(degToRad(half));
  const blocks: Block[] = [];
  if (Math.abs(length - 1) > 1e-12) {
    blocks.push({
      math: String.raw`\hat{\mathbf{v}} = \frac{${texAxis(rotation.axis)}}{${tex(length)}} = (${unit.map(tex).join(", ")})`,
    });
  } else {
    blocks.push({ math: String.raw`\hat{\mathbf{v}} = ${texAxis(rotation.axis)}` });
  }
  const of = trigArgument(half);
  blocks.push({
    math: String.raw`\begin{gathered} \tfrac12 ${angle} = ${half}^\circ: \\ \cos${of} = ${tex(cos)},\quad \sin${of} = ${tex(sin)} \end{gathered}`,
  });
  blocks.push({
    math: String.raw`\begin{aligned} ${name} &= \left[\cos\tfrac12 ${angle},\ \sin\tfrac12 ${angle}\,\hat{\mathbf{v}}\right] \\ &= ${texQuat(q)} \end{aligned}`,
  });
  return blocks;
}

// ------------------------------------------------------------------ the worked product

/** How the factors are named in TeX: q_a with scalar s_a and vector a. */
export interface FactorNames {
  readonly q: string;
  readonly s: string;
  readonly v: string;
}

export const NAMES_A: FactorNames = { q: "q_a", s: "s_a", v: String.raw`\mathbf{a}` };
export const NAMES_B: FactorNames = { q: "q_b", s: "s_b", v: String.raw`\mathbf{b}` };

/**
 * The slides' worked product for left·right: the formula, the dot product and the cross
 * product written out with the numbers, the four terms, and the result (from Quaternion.mul).
 */
export function productBlocks(left: Quaternion, right: Quaternion, l: FactorNames, r: FactorNames): Block[] {
  const a = left.vector;
  const b = right.vector;
  const f = texFactor;
  const dot = dot3(a, b);
  const cross = cross3(a, b);
  const result = left.mul(right);
  const formula = String.raw`\begin{aligned} ${l.q}${r.q} = [\,&${l.s}${r.s} - ${l.v}\cdot${r.v}, \\ &${l.s}${r.v} + ${r.s}${l.v} + ${l.v}\times${r.v}\,] \end{aligned}`;
  const dotTex = String.raw`\begin{aligned} ${l.v}\cdot${r.v} &= ${f(a[0])}\cdot ${f(b[0])} + ${f(a[1])}\cdot ${f(b[1])} \\ &\quad + ${f(a[2])}\cdot ${f(b[2])} \\ &= ${tex(dot)} \end{aligned}`;
  const crossTex = String.raw`\begin{aligned} ${l.v}\times${r.v} &= (${f(a[1])}\cdot ${f(b[2])} - ${f(a[2])}\cdot ${f(b[1])})\,i \\ &\quad - (${f(a[0])}\cdot ${f(b[2])} - ${f(a[2])}\cdot ${f(b[0])})\,j \\ &\quad + (${f(a[0])}\cdot ${f(b[1])} - ${f(a[1])}\cdot ${f(b[0])})\,k \\ &= ${texTerms(cross)} \end{aligned}`;
  const sa = scale3(b, left.s);
  const sb = scale3(a, right.s);
  const resultTex = String.raw`\begin{aligned} ${l.q}${r.q} = [\,&${f(left.s)}\cdot ${f(right.s)} - ${f(dot)}, \\ &${f(left.s)}(${texTerms(b)}) \\ &+ ${f(right.s)}(${texTerms(a)}) \\ &+ (${texTerms(cross)})\,] \\ = [\,&${tex(left.s * right.s - dot)}, \\ &(${texTerms(sa)}) \\ &+ (${texTerms(sb)}) \\ &+ (${texTerms(cross)})\,] \\ = \,&${texQuat(result)} \end{aligned}`;
  return [{ math: formula }, { math: dotTex }, { math: crossTex }, { math: resultTex }];
}
