/**
 * exp, log and powers, the angle between orientations, and the two interpolations (nlerp,
 * and slerp's identity with powers and its exact ends).
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { toEuler } from "../../src/math/euler-angles";
import { normalizeInPlace, Quaternion, rotateManyInto, type Vec3 } from "../../src/math/quaternion";
import {
  angleArb,
  axisArb,
  expectQuaternionError,
  nonZeroQuaternionArb,
  RUNS,
  refNorm,
  sphereAngle,
  unitQuaternionArb,
} from "../test-utils";

const tArb = fc.double({ min: -2, max: 3, noNaN: true });
const ZERO = new Quaternion(0, 0, 0, 0);

describe("exp and log", () => {
  it("exp(log q) = q for every non-zero q", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (q) => {
        expect(q.log().exp()).toBeNearAll(q, { rel: 1e-13, scale: Math.max(1, refNorm(q.toArray())) });
      }),
      RUNS,
    );
  });

  it("exp of the pure [0, ½θ v̂] is the rotation by θ about v̂, and log gives it back", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(-Math.PI * 1.9, Math.PI * 1.9), (axis, angle) => {
        const n = refNorm(axis);
        const half: Vec3 = [
          (axis[0] / n) * (angle / 2),
          (axis[1] / n) * (angle / 2),
          (axis[2] / n) * (angle / 2),
        ];
        const q = Quaternion.fromAxisAngle(axis, angle);
        expect(Quaternion.pure(half).exp()).toBeNearAll(q, { rel: 1e-14 });
        // log returns the angle in [0, 2π]'s half, so a negative angle comes back about −v̂.
        expect(q.log().exp()).toBeNearAll(q, { rel: 1e-14 });
        expect(q.log().s).toBeNear(0, { scale: 1, rel: 1e-15 });
      }),
      RUNS,
    );
  });

  it("e^s for a real q; ln of a positive real is real, of −1 is π i", () => {
    expect(new Quaternion(2, 0, 0, 0).exp().toArray()).toEqual([Math.exp(2), 0, 0, 0]);
    expect(new Quaternion(3, 0, 0, 0).log().toArray()).toEqual([Math.log(3), 0, 0, 0]);
    expect(Quaternion.ONE.log().toArray()).toEqual([0, 0, 0, 0]);
    expect(new Quaternion(-1, 0, 0, 0).log().toArray()).toEqual([0, Math.PI, 0, 0]);
    expect(new Quaternion(-1, 0, 0, 0).log().exp()).toBeNearAll([-1, 0, 0, 0], { rel: 1e-15 });
  });

  it("log refuses zero; exp refuses an overflow", () => {
    expectQuaternionError(() => ZERO.log(), "zero-quaternion", "log");
    expectQuaternionError(() => new Quaternion(800, 0, 0, 0).exp(), "non-finite", "exp");
  });
});

describe("pow", () => {
  it("for a unit q, q^t is the rotation by tθ about the same axis", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(0, 2 * Math.PI), tArb, (axis, angle, t) => {
        const q = Quaternion.fromAxisAngle(axis, angle);
        expect(q.pow(t)).toBeNearAll(Quaternion.fromAxisAngle(axis, t * angle), { rel: 1e-12 });
      }),
      RUNS,
    );
  });

  it("q^0 = 1, q^1 = q, q^2 = q q, q^−1 = q⁻¹, q^a q^b = q^(a+b), for any non-zero q", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(3), fc.double({ min: -2, max: 2, noNaN: true }), (q, a) => {
        const size = Math.max(1, refNorm(q.toArray()));
        expect(q.pow(0)).toBeNearAll(Quaternion.ONE, { rel: 1e-15 });
        expect(q.pow(1)).toBeNearAll(q, { rel: 1e-13, scale: size });
        expect(q.pow(2)).toBeNearAll(q.mul(q), { rel: 1e-12, scale: size ** 2 });
        expect(q.pow(-1)).toBeNearAll(q.inverse(), { rel: 1e-12, scale: Math.max(1, 1 / size ** 2) });
        const sum = q.pow(a).mul(q.pow(0.5));
        expect(sum).toBeNearAll(q.pow(a + 0.5), { rel: 1e-11, scale: Math.max(1, refNorm(sum.toArray())) });
      }),
      RUNS,
    );
  });

  it("is defined for 1 and −1: 1^t = 1, and (−1)^½ is a half turn about i", () => {
    expect(Quaternion.ONE.pow(0.37).toArray()).toEqual([1, 0, 0, 0]);
    expect(new Quaternion(-1, 0, 0, 0).pow(0.5)).toBeNearAll([0, 1, 0, 0], { rel: 1e-15 });
    expect(new Quaternion(-1, 0, 0, 0).pow(2)).toBeNearAll([1, 0, 0, 0], { rel: 1e-15 });
  });

  it("refuses zero, a non-finite exponent, and an overflow", () => {
    expectQuaternionError(() => ZERO.pow(2), "zero-quaternion", "pow");
    expectQuaternionError(() => Quaternion.I.pow(Number.NaN), "non-finite", "exponent");
    expectQuaternionError(() => new Quaternion(1e200, 0, 0, 0).pow(2), "non-finite", "pow");
  });
});

describe("slerp and powers", () => {
  it("a.slerp(b, t) = a (a⁻¹ b)^t with b on the shorter arc", () => {
    fc.assert(
      fc.property(
        unitQuaternionArb(),
        unitQuaternionArb(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, t) => {
          const near = a.dot(b) < 0 ? b.negate() : b;
          // Not within 1e-6 of each other, where slerp switches to normalised lerp.
          fc.pre(sphereAngle(a, near) > 1e-6);
          expect(a.slerp(b, t)).toBeNearAll(a.mul(a.inverse().mul(near).pow(t)), { rel: 1e-12 });
        },
      ),
      RUNS,
    );
  });

  it("returns the ends exactly: a at t = 0, and the short end (b or −b) at t = 1", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), (a, b) => {
        expect(a.slerp(b, 0)).toBe(a);
        const end = a.slerp(b, 1);
        expect(end.toArray()).toEqual((a.dot(b) < 0 ? b.negate() : b).toArray());
      }),
      RUNS,
    );
  });
});

describe("angleTo", () => {
  it("is the angle of the relative rotation, in [0, π], symmetric, the same for −q", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), (a, b) => {
        const angle = a.angleTo(b);
        expect(angle).toBeGreaterThanOrEqual(0);
        expect(angle).toBeLessThanOrEqual(Math.PI);
        expect(b.angleTo(a)).toBeNear(angle, { rel: 1e-14, scale: 1 });
        expect(a.negate().angleTo(b)).toBeNear(angle, { rel: 1e-14, scale: 1 });
        // The angle of the relative rotation a⁻¹b, folded into [0, π].
        const relative = a.inverse().mul(b).toAxisAngle().angle;
        expect(angle).toBeNear(Math.min(relative, 2 * Math.PI - relative), { rel: 1e-12, scale: 1 });
      }),
      RUNS,
    );
  });

  it("never comes out past π: the pair of a random run that did (by one ulp), a quarter turn apart in 4D", () => {
    const a = new Quaternion(-0.5865642305229698, 0.5584664779035463, 0, 0.5865642305229705);
    const b = new Quaternion(-0.7071067811865479, 0, 0, -0.7071067811865471);
    expect(a.angleTo(b)).toBeLessThanOrEqual(Math.PI);
    expect(a.angleTo(b)).toBeNear(Math.PI, { rel: 1e-7, scale: 1 });
  });

  it("q and −q are 0 apart; a turn by θ is θ from 1 (2π − θ past π); lengths do not matter", () => {
    const q = Quaternion.fromAxisAngle([1, 2, 3], 0.8);
    expect(q.angleTo(q.negate())).toBe(0);
    expect(q.scale(5).angleTo(q.scale(0.01))).toBeNear(0, { rel: 1e-15, scale: 1 });
    for (const theta of [1e-9, 0.3, Math.PI - 1e-9, Math.PI, 4]) {
      const expected = theta <= Math.PI ? theta : 2 * Math.PI - theta;
      expect(Quaternion.fromAxisAngle([0, 1, 1], theta).angleTo(Quaternion.ONE)).toBeNear(expected, {
        rel: 1e-14,
        scale: 0,
      });
    }
  });

  it("refuses the zero quaternion", () => {
    expectQuaternionError(() => ZERO.angleTo(Quaternion.ONE), "zero-quaternion", "angleTo");
    expectQuaternionError(() => Quaternion.ONE.angleTo(ZERO), "zero-quaternion", "angleTo");
  });
});

describe("nlerp", () => {
  it("is the normalised (1 − t) a + t b on the shorter arc, and ends at a and the short end", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), nonZeroQuaternionArb(), tArb, (a, b, t) => {
        const u = a.normalize();
        const v0 = b.normalize();
        const v = u.dot(v0) < 0 ? v0.negate() : v0;
        const lerp = u.scale(1 - t).add(v.scale(t));
        fc.pre(refNorm(lerp.toArray()) > 1e-6);
        const r = a.nlerp(b, t);
        expect(r.norm()).toBeNear(1, { rel: 1e-15 });
        expect(r).toBeNearAll(lerp.normalize(), { rel: 1e-13 });
        expect(a.nlerp(b, 0)).toBeNearAll(u, { rel: 1e-15 });
        expect(a.nlerp(b, 1)).toBeNearAll(v, { rel: 1e-15 });
      }),
      RUNS,
    );
  });

  it("follows slerp's path: the same great circle, not at the same speed", () => {
    const a = Quaternion.ONE;
    const b = Quaternion.fromAxisAngle([0, 0, 1], 2);
    const r = a.nlerp(b, 0.25);
    const { axis } = r.toAxisAngle();
    expect(axis).toBeNearAll([0, 0, 1], { rel: 1e-15 });
    expect(r.toAxisAngle().angle).toBeLessThan(a.slerp(b, 0.25).toAxisAngle().angle);
    expect(a.nlerp(b, 0.5)).toBeNearAll(a.slerp(b, 0.5), { rel: 1e-15 });
  });

  it("refuses zero and a non-finite t", () => {
    expectQuaternionError(() => ZERO.nlerp(Quaternion.ONE, 0.5), "zero-quaternion", "nlerp");
    expectQuaternionError(
      () => Quaternion.ONE.nlerp(Quaternion.I, Number.POSITIVE_INFINITY),
      "non-finite",
      "t",
    );
  });
});

describe("components near the ends of the doubles", () => {
  // |q| overflows for components near 1e308 and loses digits for subnormal ones; every
  // operation that normalises works from the components scaled by the largest first.
  const huge = new Quaternion(1e308, 1e308, 1e308, 1e308);
  const tiny = new Quaternion(5e-324, 5e-324, 0, 0);
  const half = new Quaternion(0.5, 0.5, 0.5, 0.5);
  const eighth = Quaternion.fromAxisAngle([1, 0, 0], Math.PI / 2);

  it("normalise, rotate, toMatrix3 and toEuler as for the same direction at a moderate size", () => {
    expect(huge.normalize()).toBeNearAll(half, { rel: 1e-15 });
    expect(huge.rotate([1, 2, 3])).toBeNearAll(half.rotate([1, 2, 3]), { rel: 1e-15 });
    expect(huge.toMatrix3()).toBeNearAll(half.toMatrix3(), { rel: 1e-15 });
    expect(toEuler(huge, "XYZ")).toBeNearAll(toEuler(half, "XYZ"), { rel: 1e-15 });
    expect(tiny.normalize()).toBeNearAll(eighth, { rel: 1e-15 });
    expect(tiny.rotate([1, 2, 3])).toBeNearAll(eighth.rotate([1, 2, 3]), { rel: 1e-15 });
    expect(toEuler(tiny, "XYZ")).toBeNearAll([Math.PI / 2, 0, 0], { rel: 1e-15 });
  });

  it("measure angles and interpolate", () => {
    expect(huge.angleTo(Quaternion.ONE)).toBeNear(half.angleTo(Quaternion.ONE), { rel: 1e-15 });
    expect(huge.slerp(Quaternion.ONE, 0.5)).toBeNearAll(half.slerp(Quaternion.ONE, 0.5), { rel: 1e-15 });
    expect(huge.nlerp(Quaternion.ONE, 0.5)).toBeNearAll(half.nlerp(Quaternion.ONE, 0.5), { rel: 1e-15 });
  });

  it("take logarithms and powers without an overflowing |q|", () => {
    const log = huge.log();
    expect(log.s).toBeNear(Math.log(2) + Math.log(1e308), { rel: 1e-15 }); // ln |q|, |q| = 2e308
    expect(log.vector).toBeNearAll(half.log().vector, { rel: 1e-15 });
    // |q|^½ is finite even though |q| is not.
    const root = huge.pow(0.5);
    expect(root.norm()).toBeNear(Math.sqrt(2) * 1e154, { rel: 1e-14 });
    expect(root.normalize()).toBeNearAll(half.pow(0.5), { rel: 1e-14 });
    expect(tiny.log().vector).toBeNearAll(eighth.log().vector, { rel: 1e-15 });
  });

  it("rotate a batch and normalise in place", () => {
    const points = Float64Array.from([1, 2, 3, -4, 5, 6]);
    const expected = rotateManyInto(new Float64Array(6), half.toArray(), points);
    expect(rotateManyInto(new Float64Array(6), huge.toArray(), points)).toBeNearAll(expected, { rel: 1e-15 });
    expect(normalizeInPlace(huge.toArray())).toBeNearAll(half, { rel: 1e-15 });
    expect(normalizeInPlace(tiny.toArray())).toBeNearAll(eighth, { rel: 1e-15 });
  });
});
