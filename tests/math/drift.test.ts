/**
 * Long animations must not drift: an orientation turned by a million small steps stays a unit
 * quaternion and lands where one rotation by the summed angle lands.
 */
import { describe, expect, test } from "vitest";
import { multiplyInto, Quaternion, stepRotationInto } from "../../src/math/quaternion";

const STEPS = 1_000_000;
const AXIS = [1, 2, 3] as const;
const STEP_ANGLE = 0.000_731; // radians; not a divisor of 2π, so no lucky cancellation

function normOf(q: Float64Array): number {
  return Math.hypot(q[0], q[1], q[2], q[3]);
}

describe("a million incremental steps", () => {
  const step = Float64Array.from(Quaternion.fromAxisAngle(AXIS, STEP_ANGLE).toArray());

  test("with renormalisation |q| stays within 1e-12 of 1 at every step", () => {
    const q = Float64Array.of(1, 0, 0, 0);
    let worst = 0;
    for (let n = 0; n < STEPS; n++) {
      stepRotationInto(q, step, q);
      worst = Math.max(worst, Math.abs(normOf(q) - 1));
    }
    expect(worst).toBeLessThanOrEqual(1e-12);
    // ...and the orientation is the single rotation by the whole angle.
    const expected = Quaternion.fromAxisAngle(AXIS, STEPS * STEP_ANGLE);
    expect(Quaternion.fromArray(q).sameRotation(expected, 1e-7)).toBe(true);
  });

  test("the renormalisation is what keeps it there: plain products drift further", () => {
    const q = Float64Array.of(1, 0, 0, 0);
    for (let n = 0; n < STEPS; n++) multiplyInto(q, step, q);
    const plainDrift = Math.abs(normOf(q) - 1);
    const r = Float64Array.of(1, 0, 0, 0);
    for (let n = 0; n < STEPS; n++) stepRotationInto(r, step, r);
    expect(Math.abs(normOf(r) - 1)).toBeLessThan(plainDrift);
  });
});
