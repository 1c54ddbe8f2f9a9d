/**
 * The state of the rotation figure, shared with the matrix figure (the same axis, angle and
 * p), in a module of its own so the matrix figure does not load the rotation figure's code.
 */
import { isAngle, isUsableAxis, readVector } from "../input/domain";
import type { Vec3 } from "../math/vec3";

export interface RotationState {
  /** The axis as the reader typed it (any non-zero length); v̂ is its normalised form. */
  axis: Vec3;
  /** θ in degrees, −360..360. */
  angleDeg: number;
  p: Vec3;
  /** Show q⁻¹ p q (the rotation by −θ) instead of q p q⁻¹. */
  inverse: boolean;
}

export function defaultRotationState(): RotationState {
  // The lecture's simplest case, checkable by hand: i turned by 90° about k is j.
  return { axis: [0, 0, 1], angleDeg: 90, p: [1, 0, 0], inverse: false };
}

/**
 * `patch` merged over `base`, keeping each key of `base` whose new value is not valid in the
 * input domain (an axis that is not usable, an angle outside ±360°, a vector out of range, a
 * non-boolean flag). So a bad URL parameter or a broken message never breaks the figure.
 */
export function mergeRotationState(base: RotationState, patch: unknown): RotationState {
  if (typeof patch !== "object" || patch === null) return base;
  const { axis, angleDeg, p, inverse } = patch as Partial<Record<keyof RotationState, unknown>>;
  return {
    axis: isUsableAxis(axis) ? [axis[0], axis[1], axis[2]] : base.axis,
    angleDeg: isAngle(angleDeg) ? angleDeg : base.angleDeg,
    p: readVector(p) ?? base.p,
    inverse: typeof inverse === "boolean" ? inverse : base.inverse,
  };
}

/** Whether two states of the rotation or matrix figure show the same axis, angle and p. */
export function sameAxisAngleP(
  a: Pick<RotationState, "axis" | "angleDeg" | "p">,
  b: Pick<RotationState, "axis" | "angleDeg" | "p">,
): boolean {
  return (
    a.angleDeg === b.angleDeg && a.axis.every((c, n) => c === b.axis[n]) && a.p.every((c, n) => c === b.p[n])
  );
}
