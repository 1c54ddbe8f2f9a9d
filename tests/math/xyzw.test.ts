/** The one conversion between the lecture's [s, x, y, z] and the [x, y, z, w] of the libraries. */
import fc from "fast-check";
import { Quaternion as ThreeQuaternion } from "three";
import { describe, expect, it } from "vitest";
import { Quaternion } from "../../src/math/quaternion";
import { fromXYZW, toXYZW } from "../../src/math/xyzw";
import { quaternionArb, RUNS } from "../test-utils";

describe("toXYZW / fromXYZW", () => {
  it("move the scalar to the end and back", () => {
    expect(toXYZW(new Quaternion(1, 2, 3, 4))).toEqual([2, 3, 4, 1]);
    expect(fromXYZW([2, 3, 4, 1]).toArray()).toEqual([1, 2, 3, 4]);
    expect(fromXYZW(new Float32Array([2, 3, 4, 1])).toArray()).toEqual([1, 2, 3, 4]);
  });

  it("round-trip exactly", () => {
    fc.assert(
      fc.property(quaternionArb(1e6), (q) => {
        expect(fromXYZW(toXYZW(q)).toArray()).toEqual(q.toArray());
      }),
      RUNS,
    );
  });

  it("three.js's identity (0, 0, 0, 1) is the lecture's 1 = [1, 0]", () => {
    expect(fromXYZW(new ThreeQuaternion().toArray()).toArray()).toEqual([1, 0, 0, 0]);
  });

  it("refuse non-finite input like the constructor", () => {
    expect(() => fromXYZW([0, 0, 0, Number.NaN])).toThrow(/component s/);
  });
});
