/**
 * From other forms back to a quaternion: a rotation matrix (Shepperd's method) and a pair of
 * directions. Round trips, the singular cases (180° turns, opposite directions) on them and
 * within 1e-9 of them, and every refusal with its code.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import { fromMatrix3, ORTHONORMAL_TOLERANCE } from "../../src/math/rotation-matrix";
import {
  axisArb,
  expectQuaternionError,
  isCloseAll,
  nonZeroQuaternionArb,
  RUNS,
  refCross,
  refDot,
  refNorm,
  rodrigues,
  unitQuaternionArb,
  vectorArb,
} from "../test-utils";

/** v/‖v‖, scaled first so that 1e-200-sized vectors neither underflow nor overflow. */
function unit(v: readonly number[]): number[] {
  const m = Math.max(...v.map(Math.abs));
  const scaled = v.map((c) => c / m);
  return scaled.map((c) => c / refNorm(scaled));
}
const sameSign = (a: Quaternion, b: Quaternion, rel: number) =>
  isCloseAll(a, b, { rel }) || isCloseAll(a, b.negate(), { rel });
/** The rotation matrix by Rodrigues' formula: its columns are the images of i, j, k. */
function rodriguesMatrix(axis: Vec3, angle: number): number[] {
  const columns = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ].map((e) => rodrigues(axis, angle, e));
  return Array.from({ length: 9 }, (_, n) => columns[n % 3][Math.floor(n / 3)]);
}

describe("fromMatrix3", () => {
  it("round trip: fromMatrix3(q.toMatrix3()) is q/|q| or its negative", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (q) => {
        expect(sameSign(fromMatrix3(q.toMatrix3()), q.normalize(), 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  it("returns a unit quaternion with s ≥ 0 whose matrix is the one given", () => {
    fc.assert(
      fc.property(
        axisArb(),
        fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true }),
        (axis, angle) => {
          const m = rodriguesMatrix(axis, angle);
          const q = fromMatrix3(m);
          expect(q.norm()).toBeNear(1, { rel: 1e-15 });
          expect(q.s).toBeGreaterThanOrEqual(0);
          expect(q.toMatrix3()).toBeNearAll(m, { rel: 1e-13 });
        },
      ),
      RUNS,
    );
  });

  const halfTurnAxes: Vec3[] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 1, 0],
    [0, -1, 1],
    [1, -2, 3],
  ];
  for (const axis of halfTurnAxes) {
    for (const offset of [0, 1e-9, -1e-9, 1e-12]) {
      it(`keeps every digit for a turn by 180° − (${offset}) about (${axis})`, () => {
        const angle = Math.PI - offset;
        const q = fromMatrix3(rodriguesMatrix(axis, angle));
        expect(sameSign(q, Quaternion.fromAxisAngle(axis, angle), 1e-14)).toBe(true);
      });
    }
  }

  it("the identity and tiny turns", () => {
    expect(fromMatrix3([1, 0, 0, 0, 1, 0, 0, 0, 1]).toArray()).toEqual([1, 0, 0, 0]);
    const q = fromMatrix3(rodriguesMatrix([0, 0, 1], 1e-9));
    expect(q).toBeNearAll(Quaternion.fromAxisAngle([0, 0, 1], 1e-9), { rel: 1e-15 });
  });

  it("accepts any rotation matrix typed with six decimals, and still returns a unit quaternion", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (u) => {
        const m = u.toMatrix3().map((x) => Math.round(x * 1e6) / 1e6);
        const q = fromMatrix3(m);
        expect(q.norm()).toBeNear(1, { rel: 1e-15 });
        expect(q.toMatrix3()).toBeNearAll(m, { rel: 1e-5 });
        expect(sameSign(q, u, 1e-5)).toBe(true);
      }),
      RUNS,
    );
  });

  it("refuses a wrong number of entries", () => {
    for (const m of [[1, 0, 0, 0, 1, 0, 0, 0], [...Array(10).fill(0)], []]) {
      expectQuaternionError(() => fromMatrix3(m), "wrong-length", "matrix", ["9 entries", `${m.length}`]);
    }
    expectQuaternionError(() => fromMatrix3(undefined as unknown as number[]), "wrong-length", "matrix");
  });

  it("refuses non-finite entries, naming the row and column", () => {
    for (const bad of [Number.NaN, Number.POSITIVE_INFINITY]) {
      const m = [1, 0, 0, 0, 1, 0, 0, bad, 1];
      expectQuaternionError(() => fromMatrix3(m), "non-finite", "matrix", ["row 3, column 2"]);
    }
  });

  it("refuses a scaled, sheared or far-from-orthonormal matrix", () => {
    const scaled = [1.01, 0, 0, 0, 1.01, 0, 0, 0, 1.01];
    const sheared = [1, 0.1, 0, 0, 1, 0, 0, 0, 1];
    const zero = Array(9).fill(0);
    const justOutside = [1 + 2 * ORTHONORMAL_TOLERANCE, 0, 0, 0, 1, 0, 0, 0, 1];
    const barelyScaled = [1.002, 0, 0, 0, 1.002, 0, 0, 0, 1.002];
    for (const m of [scaled, sheared, zero, justOutside, barelyScaled]) {
      expectQuaternionError(() => fromMatrix3(m), "not-orthonormal", "matrix", [`${ORTHONORMAL_TOLERANCE}`]);
    }
  });

  it("takes a rotation matrix typed to three decimals, as the lecture writes one, to its rotation", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (q) => {
        const typed = q.toMatrix3().map((entry) => Number(entry.toFixed(3)));
        const read = fromMatrix3(typed);
        expect(read.norm()).toBeCloseTo(1, 12);
        expect(read.sameRotation(q, 2e-3)).toBe(true);
      }),
      RUNS,
    );
    const c = Math.round(Math.SQRT1_2 * 1000) / 1000; // ½√2 to three decimals: 0.707
    const turn45 = fromMatrix3([c, -c, 0, c, c, 0, 0, 0, 1]);
    expect(turn45.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 4), 1e-3)).toBe(true);
  });

  it("refuses reflections (determinant −1)", () => {
    const mirrorX = [-1, 0, 0, 0, 1, 0, 0, 0, 1];
    const negated = rodriguesMatrix([1, 2, 3], 0.7).map((x) => -x);
    for (const m of [mirrorX, negated]) {
      expectQuaternionError(() => fromMatrix3(m), "reflection", "matrix", ["determinant"]);
    }
  });
});

describe("fromUnitVectors", () => {
  const direction = fc
    .tuple(vectorArb(), vectorArb())
    .filter(([a, b]) => refNorm(a) > 1e-3 && refNorm(b) > 1e-3);

  /** The rotation takes `from`'s direction to `to`'s: rotate(from)/|from| = to/|to|. */
  function expectTakes(q: Quaternion, from: Vec3, to: Vec3, rel = 1e-12): void {
    expect(q.norm()).toBeNear(1, { rel: 1e-15 });
    expect(unit(q.rotate(from))).toBeNearAll(unit(to), { rel });
  }

  it("round trip: fromUnitVectors(a, b).rotate(a) points along b, for any non-zero lengths", () => {
    fc.assert(
      fc.property(direction, ([a, b]) => expectTakes(Quaternion.fromUnitVectors(a, b), a, b)),
      RUNS,
    );
  });

  it("is the shortest such rotation: about a × b, by the angle between a and b", () => {
    fc.assert(
      fc.property(direction, ([a, b]) => {
        const cross = refCross(a, b);
        fc.pre(refNorm(cross) > 1e-6 * refNorm(a) * refNorm(b));
        const between = Math.atan2(refNorm(cross), refDot(a, b));
        const expected = Quaternion.fromAxisAngle(cross as unknown as Vec3, between);
        expect(Quaternion.fromUnitVectors(a, b)).toBeNearAll(expected, { rel: 1e-12 });
      }),
      RUNS,
    );
  });

  it("opposite directions: a 180° turn about an axis perpendicular to both", () => {
    const cases: Vec3[] = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
      [1, 1, 0],
      [1, -2, 3],
      [1e-200, 0, 3e-200],
      [1e200, 1e200, 1e200],
    ];
    for (const a of cases) {
      for (const k of [-1, -3.5]) {
        const b: Vec3 = [a[0] * k, a[1] * k, a[2] * k];
        const q = Quaternion.fromUnitVectors(a, b);
        expect(q.s).toBeNear(0, { scale: 1, rel: 1e-15 });
        expect(Math.abs(refDot(q.vector, unit(a)))).toBeLessThan(1e-15);
        expectTakes(q, a, b);
      }
    }
  });

  it("directions 1e-9 from opposite: still exact, and the turn is 180° less 1e-9", () => {
    fc.assert(
      fc.property(
        vectorArb().filter((v) => refNorm(v) > 1e-3),
        vectorArb(),
        (a, side) => {
          const u = unit(a);
          // A unit vector perpendicular to a, tilting −a by 1e-9 radians.
          const perp = refCross(u, side);
          fc.pre(refNorm(perp) > 1e-3);
          const w = unit(perp);
          const b: Vec3 = [0, 1, 2].map(
            (n) => -u[n] * Math.cos(1e-9) + w[n] * Math.sin(1e-9),
          ) as unknown as Vec3;
          const q = Quaternion.fromUnitVectors(a, b);
          expectTakes(q, a, b);
          expect(q.toAxisAngle().angle).toBeNear(Math.PI - 1e-9, { rel: 1e-12 });
        },
      ),
      RUNS,
    );
  });

  it("the same direction gives the identity; nearly the same, a tiny turn", () => {
    expect(Quaternion.fromUnitVectors([1, 2, 3], [2, 4, 6]).equals(Quaternion.ONE, 0)).toBe(true);
    const q = Quaternion.fromUnitVectors([1, 0, 0], [1, 1e-9, 0]);
    expect(q).toBeNearAll(Quaternion.fromAxisAngle([0, 0, 1], 1e-9), { rel: 1e-15 });
  });

  it("refuses a zero vector, naming which, and non-finite components", () => {
    expectQuaternionError(() => Quaternion.fromUnitVectors([0, 0, 0], [1, 0, 0]), "zero-vector", "from");
    expectQuaternionError(() => Quaternion.fromUnitVectors([1, 0, 0], [-0, 0, 0]), "zero-vector", "to");
    expectQuaternionError(
      () => Quaternion.fromUnitVectors([1, Number.NaN, 0], [1, 0, 0]),
      "non-finite",
      "from",
    );
    expectQuaternionError(
      () => Quaternion.fromUnitVectors([1, 0, 0], [Number.POSITIVE_INFINITY, 0, 0]),
      "non-finite",
      "to",
    );
  });
});

describe("toMatrix3 and fromMatrix3 agree with the lecture's matrix on every rotation", () => {
  it("R·p = q p q⁻¹ for the quaternion read back from R", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(), (q, p) => {
        const back = fromMatrix3(q.toMatrix3());
        expect(back.rotate(p)).toBeNearAll(q.rotate(p), { rel: 1e-12, scale: Math.max(1, refNorm(p)) });
      }),
      RUNS,
    );
  });
});
