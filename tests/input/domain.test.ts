/** The input domain: one set of limits and one axis rule for fields, URLs, scenes and exercises. */
import { describe, expect, it } from "vitest";
import {
  degToRad,
  isAngle,
  isComponent,
  isUsableAxis,
  MAX_ANGLE_DEG,
  MAX_COMPONENT,
  MIN_AXIS_COMPONENT,
  radToDeg,
  readAxisAngle,
  readVector,
  showsAsZeroVector,
} from "../../src/input/domain";
import { toQuaternion } from "../../src/input/rotation";
import { Quaternion } from "../../src/math/quaternion";

describe("the input domain", () => {
  it("converts degrees and radians both ways", () => {
    expect(degToRad(180)).toBe(Math.PI);
    expect(radToDeg(Math.PI / 2)).toBe(90);
    for (const d of [-360, -12.3, 0, 45, 359.9]) expect(radToDeg(degToRad(d))).toBeCloseTo(d, 12);
  });

  it("takes numbers up to MAX_COMPONENT and refuses the rest", () => {
    for (const ok of [0, -0, 1.5, MAX_COMPONENT, -MAX_COMPONENT]) expect(isComponent(ok)).toBe(true);
    for (const bad of [
      MAX_COMPONENT * 1.000001,
      Number.NaN,
      Number.POSITIVE_INFINITY,
      "1",
      null,
      undefined,
    ]) {
      expect(isComponent(bad)).toBe(false);
    }
  });

  it("takes angles within ±360° (or a narrower range)", () => {
    expect(isAngle(MAX_ANGLE_DEG)).toBe(true);
    expect(isAngle(-MAX_ANGLE_DEG)).toBe(true);
    expect(isAngle(360.1)).toBe(false);
    expect(isAngle(100, 90)).toBe(false);
    expect(isAngle(Number.NaN)).toBe(false);
  });

  it("refuses an axis that prints as (0, 0, 0), as the fields and the URL do", () => {
    expect(isUsableAxis([0, 0, 1])).toBe(true);
    expect(isUsableAxis([MIN_AXIS_COMPONENT, 0, 0])).toBe(true);
    expect(isUsableAxis([0.0004, 0, 0])).toBe(false);
    expect(isUsableAxis([0, 0, 0])).toBe(false);
    expect(showsAsZeroVector([0.0004, -0.0004, 0])).toBe(true);
    expect(isUsableAxis([0, 0, 2e6])).toBe(false);
    expect(isUsableAxis([1, 0])).toBe(false);
  });

  it("reads a rotation or a vector only when valid, as a fresh copy", () => {
    const axis = [0, 0, 2];
    const read = readAxisAngle({ axis, angleDeg: 90 });
    expect(read).toEqual({ axis: [0, 0, 2], angleDeg: 90 });
    expect(read?.axis).not.toBe(axis);
    expect(readAxisAngle({ axis: [0, 0, 0.0001], angleDeg: 90 })).toBeUndefined();
    expect(readAxisAngle({ axis: [0, 0, 1], angleDeg: 400 })).toBeUndefined();
    expect(readAxisAngle({ axis: [0, 0, 1], angleDeg: 100 }, 90)).toBeUndefined();
    expect(readAxisAngle("90° about z")).toBeUndefined();
    expect(readVector([1, 2, 3])).toEqual([1, 2, 3]);
    expect(readVector([1, 2, Number.NaN])).toBeUndefined();
  });

  it("makes the quaternion of a rotation in degrees", () => {
    const q = toQuaternion({ axis: [0, 0, 2], angleDeg: 90 });
    expect(q.equals(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2), 1e-15)).toBe(true);
  });
});
