/**
 * Euler angles (src/math/euler.ts and src/math/euler-angles.ts: fromEuler / toEuler): the convention in
 * every order, round trips over random rotations, and the gimbal lock, on it and near it.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { fromEuler, toEuler } from "../../src/math/euler-angles";
import {
  EULER_ORDERS,
  type EulerOrder,
  GIMBAL_LOCK_COS,
  lockedCombination,
  Quaternion,
  type Vec3,
} from "../../src/math/quaternion";
import { expectQuaternionError, isCloseAll, matVec, RUNS, unitQuaternionArb } from "../test-utils";

const AXES: Record<string, Vec3> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

/** The rotation matrix of a turn about a coordinate axis, written out (not from quaternions). */
function axisMatrix(letter: string, angle: number): number[] {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  if (letter === "X") return [1, 0, 0, 0, c, -s, 0, s, c];
  if (letter === "Y") return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function matMul(a: readonly number[], b: readonly number[]): number[] {
  return Array.from({ length: 9 }, (_, n) => {
    const r = Math.floor(n / 3);
    const c = n % 3;
    return a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
  });
}

/** R_A(a₀)·R_B(a₁)·R_C(a₂) for the order ABC: the documented convention, by matrices. */
const eulerMatrix = (angles: Vec3, order: EulerOrder) =>
  matMul(
    matMul(axisMatrix(order[0], angles[0]), axisMatrix(order[1], angles[1])),
    axisMatrix(order[2], angles[2]),
  );

/** q or −q, to a tolerance. */
const sameSign = (a: Quaternion, b: Quaternion, rel: number) =>
  isCloseAll(a, b, { rel }) || isCloseAll(a, b.negate(), { rel });

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const orderArb = fc.constantFrom(...EULER_ORDERS);

describe("fromEuler", () => {
  it("is the matrix product R_A(a₀)·R_B(a₁)·R_C(a₂) of the order's letters, in all six orders", () => {
    fc.assert(
      fc.property(angle, angle, angle, orderArb, (a, b, c, order) => {
        const angles: Vec3 = [a, b, c];
        expect(fromEuler(angles, order).toMatrix3()).toBeNearAll(eulerMatrix(angles, order), {
          rel: 1e-14,
        });
      }),
      RUNS,
    );
  });

  it("is the product of the three axis quaternions q_A q_B q_C", () => {
    const q = fromEuler([0.3, -1.1, 2.5], "ZYX");
    const product = Quaternion.fromAxisAngle(AXES.Z, 0.3)
      .mul(Quaternion.fromAxisAngle(AXES.Y, -1.1))
      .mul(Quaternion.fromAxisAngle(AXES.X, 2.5));
    expect(q).toBeNearAll(product, { rel: 1e-15 });
  });

  it("reads intrinsic turns: XYZ is x, then y about the body's new y, then z about its newest z", () => {
    // Extrinsically the same rotation is z first, then y, then x about the fixed axes.
    const [a, b, c] = [0.4, 0.9, -0.7];
    const q = fromEuler([a, b, c], "XYZ");
    const p: Vec3 = [0.2, -1.3, 0.8];
    const extrinsic = matVec(axisMatrix("X", a), matVec(axisMatrix("Y", b), matVec(axisMatrix("Z", c), p)));
    expect(q.rotate(p)).toBeNearAll(extrinsic, { rel: 1e-14 });
  });

  it("takes XYZ by default, and one axis alone is fromAxisAngle", () => {
    expect(fromEuler([0.1, 0.2, 0.3])).toEqual(fromEuler([0.1, 0.2, 0.3], "XYZ"));
    for (const order of EULER_ORDERS) {
      expect(fromEuler([0, 0.8, 0], order)).toBeNearAll(Quaternion.fromAxisAngle(AXES[order[1]], 0.8), {
        rel: 1e-15,
      });
    }
  });

  it("refuses non-finite angles, a wrong number of angles and an unknown order", () => {
    expectQuaternionError(() => fromEuler([0, Number.NaN, 0]), "non-finite", "angles", ["position 2"]);
    expectQuaternionError(() => fromEuler([0, 0] as unknown as Vec3), "wrong-length", "angles", ["three"]);
    expectQuaternionError(() => fromEuler([0, 0, 0], "XYX" as EulerOrder), "unknown-order", "XYX", ["ZYX"]);
    expectQuaternionError(() => toEuler(Quaternion.ONE, "xyz" as EulerOrder), "unknown-order", "xyz");
  });
});

describe("toEuler", () => {
  it("round trip over random rotations: fromEuler(toEuler(q, o), o) is q or −q, in every order", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), orderArb, (q, order) => {
        const back = fromEuler(toEuler(q, order), order);
        expect(sameSign(back, q, 1e-12), `${q} ${order} → ${back}`).toBe(true);
      }),
      RUNS,
    );
  });

  it("gives back the angles themselves within the ranges, away from the lock", () => {
    fc.assert(
      fc.property(
        angle,
        fc.double({ min: -Math.PI / 2 + 1e-3, max: Math.PI / 2 - 1e-3, noNaN: true }),
        angle,
        orderArb,
        (a, b, c, order) => {
          // ±π are one angle; keep away from the seam so the comparison is plain.
          fc.pre(Math.abs(a) < Math.PI - 1e-9 && Math.abs(c) < Math.PI - 1e-9);
          expect(toEuler(fromEuler([a, b, c], order), order)).toBeNearAll([a, b, c], {
            rel: 1e-11,
          });
        },
      ),
      RUNS,
    );
  });

  it("keeps the first and third angles in [−π, π] and the middle one in [−π/2, π/2]", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), orderArb, (q, order) => {
        const [a, b, c] = toEuler(q, order);
        expect(Math.abs(a)).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(b)).toBeLessThanOrEqual(Math.PI / 2);
        expect(Math.abs(c)).toBeLessThanOrEqual(Math.PI);
      }),
      RUNS,
    );
  });

  it("works for |q| ≠ 1 as for q/|q|, and never gives NaN", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), fc.constantFrom(1e-150, 1e-5, 3, 1e150), orderArb, (q, k, order) => {
        const angles = toEuler(q.scale(k), order);
        expect(angles.every(Number.isFinite)).toBe(true);
        // Compared as rotations: near ±π an angle may come out as π once and −π the next time.
        expect(sameSign(fromEuler(angles, order), q, 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  describe.each(EULER_ORDERS)("at and near gimbal lock, order %s", (order) => {
    const firsts = [-3, -1.2, 0, 0.7, 2.9];
    const thirds = [-2.5, 0, 0.4, 3.1];
    const offsets = [0, 1e-15, 1e-12, 1e-9, -1e-9, 1e-6];

    it("gives the same rotation back, with no NaN", () => {
      for (const sign of [1, -1]) {
        for (const offset of offsets) {
          for (const a of firsts) {
            for (const c of thirds) {
              const q = fromEuler([a, sign * (Math.PI / 2 - offset), c], order);
              const angles = toEuler(q, order);
              expect(angles.every(Number.isFinite)).toBe(true);
              const back = fromEuler(angles, order);
              expect(sameSign(back, q, 1e-12), `${angles} from ${[a, sign, offset, c]}`).toBe(true);
            }
          }
        }
      }
    });

    it("on the lock, sets the third angle to 0 and reports the middle one as ±90°", () => {
      for (const sign of [1, -1]) {
        for (const a of firsts) {
          for (const c of thirds) {
            const [first, middle, third] = toEuler(fromEuler([a, (sign * Math.PI) / 2, c], order), order);
            expect(third).toBe(0);
            expect(middle).toBeNear((sign * Math.PI) / 2, { rel: 1e-15 });
            expect(Number.isFinite(first)).toBe(true);
          }
        }
      }
    });

    it("turns the outer and the inner ring about one axis there: only their sum or difference counts", () => {
      // At the lock the first and third axes coincide. At +90° a cyclic order (XYZ, YZX, ZXY)
      // turns by a + c about it, so (a + d, c − d) is the same rotation and (a + d, c + d) is
      // not; at −90°, and for the other orders at +90°, the turn is a − c, so the reverse.
      const cyclic = ["XYZ", "YZX", "ZXY"].includes(order);
      for (const sign of [1, -1]) {
        const middle = (sign * Math.PI) / 2;
        const q = fromEuler([0.5, middle, 0.3], order);
        const keepSum = fromEuler([0.5 + 0.2, middle, 0.3 - 0.2], order);
        const keepDifference = fromEuler([0.5 + 0.2, middle, 0.3 + 0.2], order);
        const sumCounts = cyclic === sign > 0;
        expect(q.sameRotation(keepSum, 1e-12), `${order} at ${sign * 90}°`).toBe(sumCounts);
        expect(q.sameRotation(keepDifference, 1e-12), `${order} at ${sign * 90}°`).toBe(!sumCounts);
      }
    });
  });

  it("locks within GIMBAL_LOCK_COS of 90° (third angle exactly 0), not at 1e-9 from it", () => {
    for (const order of EULER_ORDERS) {
      const locked = toEuler(fromEuler([0.4, Math.PI / 2 - 1e-13, 0.3], order), order);
      expect(locked[2], order).toBe(0);
      const near = toEuler(fromEuler([0.4, Math.PI / 2 - 1e-9, 0.3], order), order);
      expect(near[2], order).toBeNear(0.3, { rel: 1e-6 });
    }
    expect(Math.cos(Math.PI / 2 - 1e-13)).toBeLessThan(GIMBAL_LOCK_COS);
  });

  it("refuses the zero quaternion", () => {
    expectQuaternionError(() => toEuler(new Quaternion(0, 0, 0, 0), "ZYX"), "zero-quaternion", "toEuler");
  });
});

describe("lockedCombination", () => {
  it("names what is left at the lock: moving a₀ and a₂ so that it stays keeps the rotation", () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(Math.PI / 2, -Math.PI / 2),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        (order, middle, a, c, shift) => {
          const q = fromEuler([a, middle, c], order);
          const third = lockedCombination(order, middle) === "sum" ? c - shift : c + shift;
          expect(fromEuler([a + shift, middle, third], order).sameRotation(q, 1e-12)).toBe(true);
        },
      ),
    );
    expect(lockedCombination("XYZ", Math.PI / 2)).toBe("sum");
    expect(lockedCombination("ZYX", Math.PI / 2)).toBe("difference");
    expect(lockedCombination("ZYX", -Math.PI / 2)).toBe("sum");
  });
});
