/**
 * The state of the rotation figure, shared with the matrix figure (the same axis, angle and
 * p), in a module of its own so the matrix figure does not load the rotation figure's code.
 */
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

export const MAX_ANGLE = 360;
/** The vector fields refuse larger components; state from elsewhere (URLs) is held to the same. */
const COMPONENT_LIMIT = 1e6;

export function defaultRotationState(): RotationState {
  // The lecture's simplest case, checkable by hand: i turned by 90° about k is j.
  return { axis: [0, 0, 1], angleDeg: 90, p: [1, 0, 0], inverse: false };
}

function isVector(value: unknown): value is Vec3 {
  return (
    Array.isArray(value) &&
    value.length === 3 &&
    value.every((c) => typeof c === "number" && Number.isFinite(c) && Math.abs(c) <= COMPONENT_LIMIT)
  );
}

/**
 * `patch` merged over `base`, keeping each key of `base` whose new value is not valid: a
 * zero or non-finite axis, an angle outside ±360°, a non-finite p, a non-boolean flag. So a
 * bad URL parameter or a broken message never breaks the figure, it is just ignored.
 */
export function mergeRotationState(base: RotationState, patch: unknown): RotationState {
  if (typeof patch !== "object" || patch === null) return base;
  const { axis, angleDeg, p, inverse } = patch as Partial<Record<keyof RotationState, unknown>>;
  return {
    axis: isVector(axis) && axis.some((c) => c !== 0) ? [axis[0], axis[1], axis[2]] : base.axis,
    angleDeg:
      typeof angleDeg === "number" && Number.isFinite(angleDeg) && Math.abs(angleDeg) <= MAX_ANGLE
        ? angleDeg
        : base.angleDeg,
    p: isVector(p) ? [p[0], p[1], p[2]] : base.p,
    inverse: typeof inverse === "boolean" ? inverse : base.inverse,
  };
}
