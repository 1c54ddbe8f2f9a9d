/** The vector pieces of the product formula (src/math/vec3.ts). */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { add3, cross3, dot3, norm3, scale3, scaledHypot, sub3 } from "../../src/math/vec3";
import { RUNS, refNorm, vectorArb } from "../test-utils";

describe("dot3, add3, sub3, scale3", () => {
  it("work componentwise on the worked example's vectors", () => {
    const a = [-2, 3, -4] as const;
    const b = [-2, 5, -6] as const;
    expect(dot3(a, b)).toBe(4 + 15 + 24);
    expect(add3(a, b)).toEqual([-4, 8, -10]);
    expect(sub3(a, b)).toEqual([0, -2, 2]);
    expect(scale3(a, -0.5)).toEqual([1, -1.5, 2]);
  });

  it("dot3 is symmetric and ‖a‖² = a·a", () => {
    fc.assert(
      fc.property(vectorArb(), vectorArb(), (a, b) => {
        expect(dot3(a, b)).toBe(dot3(b, a));
        // √(a·a) underflows for components below 1e-154, where norm3 does not: hence the floor.
        expect(Math.sqrt(dot3(a, a))).toBeNear(norm3(a), { rel: 1e-15, scale: 1e-140 });
      }),
      RUNS,
    );
  });
});

describe("cross3", () => {
  it("is right-handed, like ij = k: x × y = z, y × z = x, z × x = y", () => {
    expect(cross3([1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    expect(cross3([0, 1, 0], [0, 0, 1])).toEqual([1, 0, 0]);
    expect(cross3([0, 0, 1], [1, 0, 0])).toEqual([0, 1, 0]);
    expect(cross3([-2, 3, -4], [-2, 5, -6])).toEqual([2, -4, -4]);
  });

  it("is anti-commutative and perpendicular to both factors, with ‖a × b‖² = ‖a‖²‖b‖² − (a·b)²", () => {
    fc.assert(
      fc.property(vectorArb(), vectorArb(), (a, b) => {
        const c = cross3(a, b);
        const scale = Math.max(1, refNorm(a) * refNorm(b));
        expect(cross3(b, a)).toBeNearAll(
          c.map((v) => -v),
          { rel: 0, scale },
        );
        expect(dot3(c, a)).toBeNear(0, { scale: scale * Math.max(1, refNorm(a)) });
        expect(dot3(c, b)).toBeNear(0, { scale: scale * Math.max(1, refNorm(b)) });
        expect(dot3(c, c)).toBeNear(dot3(a, a) * dot3(b, b) - dot3(a, b) ** 2, { scale: scale * scale });
      }),
      RUNS,
    );
  });
});

describe("norm3 and scaledHypot neither overflow nor underflow", () => {
  it("agree with √Σx² for moderate values", () => {
    fc.assert(
      fc.property(vectorArb(), fc.double({ min: -10, max: 10, noNaN: true }), (v, d) => {
        // The textbook reference underflows below 1e-154 (scale is the floor for that).
        expect(norm3(v)).toBeNear(refNorm(v), { rel: 1e-15, scale: 1e-140 });
        expect(scaledHypot(v[0], v[1], v[2], d)).toBeNear(refNorm([...v, d]), { rel: 1e-15, scale: 1e-140 });
      }),
      RUNS,
    );
  });

  it("work at 1e±200 and at the ends of the doubles", () => {
    expect(norm3([1e200, 1e200, 0])).toBeNear(Math.SQRT2 * 1e200, { rel: 1e-15, scale: 0 });
    expect(norm3([3e-200, 0, -4e-200])).toBeNear(5e-200, { rel: 1e-15, scale: 0 });
    expect(scaledHypot(3e200, 4e200, 0, 0)).toBeNear(5e200, { rel: 1e-15, scale: 0 });
    expect(scaledHypot(-3e-200, 0, 4e-200, 0)).toBeNear(5e-200, { rel: 1e-15, scale: 0 });
    expect(scaledHypot(Number.MAX_VALUE, 0, 0, 0)).toBe(Number.MAX_VALUE);
    expect(scaledHypot(5e-324, 0, 0, 0)).toBe(5e-324);
    expect(scaledHypot(0, 0, 0, 0)).toBe(0);
    expect(Object.is(scaledHypot(-0, -0, -0, -0), 0)).toBe(true);
  });

  it("scale: ‖λv‖ = |λ|‖v‖ for λ = 10^±250", () => {
    fc.assert(
      fc.property(
        vectorArb().filter((v) => refNorm(v) > 1e-3),
        fc.constantFrom(1e250, -1e250, 1e-250),
        (v, k) => {
          expect(norm3(scale3(v, k))).toBeNear(Math.abs(k) * refNorm(v), { rel: 1e-14, scale: 0 });
        },
      ),
      RUNS,
    );
  });
});
