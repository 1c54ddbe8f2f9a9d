/**
 * The allocation-free functions of arrays.ts (multiplyInto, rotateInto, slerpInto,
 * rotateManyInto, normalizeInPlace): plain arrays and Float64Arrays, outputs that alias
 * inputs, and agreement with the direct q·[0, p]·q̄ of two Hamilton products (the comparison
 * Quaternion.js's tests make) and with the Quaternion class.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  multiplyInto,
  type NumberArray,
  normalizeInPlace,
  Quaternion,
  rotateInto,
  rotateManyInto,
  slerpInto,
  type Vec3,
} from "../../src/math/quaternion";
import {
  expectQuaternionError,
  quaternionArb,
  RUNS,
  refNorm,
  refProduct,
  unitQuaternionArb,
  vectorArb,
} from "../test-utils";

type Storage = { name: string; make: (values: readonly number[]) => NumberArray };
const STORAGES: Storage[] = [
  { name: "plain array", make: (values) => [...values] },
  { name: "Float64Array", make: (values) => Float64Array.from(values) },
];

const scaleOf = (a: Quaternion, b: Quaternion) => Math.max(1, refNorm(a.toArray()) * refNorm(b.toArray()));

describe.each(STORAGES)("multiplyInto on a $name", ({ make }) => {
  it("writes a·b into out and returns out, matching mul and the unit table", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const out = make([9, 9, 9, 9]);
        const returned = multiplyInto(out, make(a.toArray()), make(b.toArray()));
        expect(returned).toBe(out);
        expect(Array.from(out)).toEqual(a.mul(b).toArray());
        expect(out).toBeNearAll(refProduct(a.toArray(), b.toArray()), { scale: scaleOf(a, b) });
      }),
      RUNS,
    );
  });

  it("gives the lecture's worked example", () => {
    const out = make([0, 0, 0, 0]);
    multiplyInto(out, make([2, -2, 3, -4]), make([1, -2, 5, -6]));
    expect(Array.from(out)).toEqual([-41, -4, 9, -20]);
    multiplyInto(out, make([1, -2, 5, -6]), make([2, -2, 3, -4]));
    expect(Array.from(out)).toEqual([-41, -8, 17, -12]);
  });

  it("is right when out is a (a ← a·b), out is b (b ← a·b), or all three are one array (a ← a²)", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const expected = a.mul(b).toArray();

        const intoA = make(a.toArray());
        multiplyInto(intoA, intoA, make(b.toArray()));
        expect(Array.from(intoA)).toEqual(expected);

        const intoB = make(b.toArray());
        multiplyInto(intoB, make(a.toArray()), intoB);
        expect(Array.from(intoB)).toEqual(expected);

        const square = make(a.toArray());
        multiplyInto(square, square, square);
        expect(Array.from(square)).toEqual(a.mul(a).toArray());
      }),
      RUNS,
    );
  });

  it("leaves its inputs unchanged", () => {
    const a = make([1, 2, 3, 4]);
    const b = make([5, 6, 7, 8]);
    multiplyInto(make([0, 0, 0, 0]), a, b);
    expect(Array.from(a)).toEqual([1, 2, 3, 4]);
    expect(Array.from(b)).toEqual([5, 6, 7, 8]);
  });
});

describe.each(STORAGES)("rotateInto on a $name", ({ make }) => {
  it("equals the direct q·[0, p]·q̄ and rotate() for unit q", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(), (u, p) => {
        const size = Math.max(1, refNorm(p));
        const direct = u.mul(Quaternion.pure(p)).mul(u.conjugate());
        const out = make([9, 9, 9]);
        const returned = rotateInto(out, make(u.toArray()), make(p));
        expect(returned).toBe(out);
        expect(out).toHaveLength(3);
        expect(direct.s).toBeNear(0, { scale: size });
        expect(out).toBeNearAll(direct.vector, { rel: 1e-13, scale: size });
        expect(out).toBeNearAll(u.rotate(p), { rel: 1e-14, scale: size });
      }),
      RUNS,
    );
  });

  it("is right when out is p (p ← q p q⁻¹)", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(), (u, p) => {
        const expected = make([0, 0, 0]);
        rotateInto(expected, make(u.toArray()), make(p));
        const inPlace = make(p);
        rotateInto(inPlace, make(u.toArray()), inPlace);
        expect(Array.from(inPlace)).toEqual(Array.from(expected));
        expect(inPlace).toBeNearAll(u.rotate(p), { rel: 1e-14, scale: Math.max(1, refNorm(p)) });
      }),
      RUNS,
    );
  });

  it("turns i to j by 90° about k", () => {
    const h = Math.SQRT1_2;
    const out = make([0, 0, 0]);
    rotateInto(out, make([h, 0, 0, h]), make([1, 0, 0]));
    expect(out).toBeNearAll([0, 1, 0], { rel: 1e-15 });
  });

  it("keeps |p| over a long chain of in-place rotations", () => {
    const u = Quaternion.fromAxisAngle([1, 2, 3], 0.01).toArray();
    const q = make(u);
    const p = make([3, -4, 12]);
    for (let n = 0; n < 10_000; n++) rotateInto(p, q, p);
    expect(refNorm(Array.from(p))).toBeNear(13, { rel: 1e-11 });
    // 10 000 steps of 0.01 rad is the same as one rotation by 100 rad.
    const once = Quaternion.fromAxisAngle([1, 2, 3], 100).rotate([3, -4, 12]);
    expect(p).toBeNearAll(once, { rel: 1e-10, scale: 13 });
  });
});

describe.each(STORAGES)("normalizeInPlace on a $name", ({ make }) => {
  it("scales q to unit length in place and returns it", () => {
    fc.assert(
      fc.property(
        quaternionArb().filter((a) => a.norm() > 1e-3),
        (a) => {
          const arr = make(a.toArray());
          expect(normalizeInPlace(arr)).toBe(arr);
          expect(refNorm(Array.from(arr))).toBeNear(1, { rel: 1e-15 });
          const n = refNorm(a.toArray());
          expect(arr).toBeNearAll(
            a.toArray().map((c) => c / n),
            { rel: 1e-15 },
          );
        },
      ),
      RUNS,
    );
  });

  it("handles 1e±200 components and leaves a zero array untouched", () => {
    const big = make([3e200, 4e200, 0, 0]);
    normalizeInPlace(big);
    expect(big).toBeNearAll([0.6, 0.8, 0, 0], { rel: 1e-15 });
    const tiny = make([0, 0, -3e-200, 4e-200]);
    normalizeInPlace(tiny);
    expect(tiny).toBeNearAll([0, 0, -0.6, 0.8], { rel: 1e-15 });
    const zero = make([0, 0, 0, 0]);
    normalizeInPlace(zero);
    expect(Array.from(zero)).toEqual([0, 0, 0, 0]);
  });
});

describe("both storages agree", () => {
  it("a plain array and a Float64Array give bit-identical results", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), vectorArb(), (a, b, p) => {
        const m1 = multiplyInto([0, 0, 0, 0], a.toArray(), b.toArray());
        const m2 = multiplyInto(
          new Float64Array(4),
          Float64Array.from(a.toArray()),
          Float64Array.from(b.toArray()),
        );
        expect(Array.from(m2)).toEqual(Array.from(m1));
        const r1 = rotateInto([0, 0, 0], a.toArray(), p as Vec3);
        const r2 = rotateInto(new Float64Array(3), Float64Array.from(a.toArray()), Float64Array.from(p));
        expect(Array.from(r2)).toEqual(Array.from(r1));
      }),
      RUNS,
    );
  });
});

describe.each(STORAGES)("slerpInto on a $name", ({ make }) => {
  const tArb = fc.double({ min: 0, max: 1, noNaN: true });

  it("writes slerp's result into out and returns out", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), tArb, (a, b, t) => {
        const out = make([9, 9, 9, 9]);
        expect(slerpInto(out, make(a.toArray()), make(b.toArray()), t)).toBe(out);
        expect(out).toBeNearAll(a.slerp(b, t), { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("copies a at t = 0 and the short end at t = 1, exactly", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), (a, b) => {
        expect(Array.from(slerpInto(make([0, 0, 0, 0]), make(a.toArray()), make(b.toArray()), 0))).toEqual(
          a.toArray(),
        );
        const end = a.dot(b) < 0 ? b.negate() : b;
        expect(Array.from(slerpInto(make([0, 0, 0, 0]), make(a.toArray()), make(b.toArray()), 1))).toEqual(
          end.toArray(),
        );
      }),
      RUNS,
    );
  });

  it("is right when out is a or b", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), tArb, (a, b, t) => {
        const expected = Array.from(slerpInto(make([0, 0, 0, 0]), make(a.toArray()), make(b.toArray()), t));
        const intoA = make(a.toArray());
        slerpInto(intoA, intoA, make(b.toArray()), t);
        expect(Array.from(intoA)).toEqual(expected);
        const intoB = make(b.toArray());
        slerpInto(intoB, make(a.toArray()), intoB, t);
        expect(Array.from(intoB)).toEqual(expected);
      }),
      RUNS,
    );
  });

  it("interpolates nearly equal rotations linearly, still of unit length", () => {
    const a = Quaternion.fromAxisAngle([1, 2, 3], 0.5);
    const b = Quaternion.fromAxisAngle([1, 2, 3], 0.5 + 1e-10);
    const out = slerpInto(make([0, 0, 0, 0]), make(a.toArray()), make(b.toArray()), 0.5);
    expect(out).toBeNearAll(Quaternion.fromAxisAngle([1, 2, 3], 0.5 + 5e-11), { rel: 1e-14 });
    expect(refNorm(Array.from(out))).toBeNear(1, { rel: 1e-15 });
  });
});

describe("rotateManyInto", () => {
  const pointsArb = fc.array(vectorArb(), { minLength: 0, maxLength: 20 });
  const packed = (points: readonly Vec3[]) => Float64Array.from(points.flat());

  it("rotates every packed triple as rotate() does, for unit and non-unit q", () => {
    fc.assert(
      fc.property(
        fc.oneof(
          unitQuaternionArb(),
          quaternionArb().filter((q) => q.norm() > 1e-3),
        ),
        pointsArb,
        (q, points) => {
          const out = new Float64Array(3 * points.length);
          expect(rotateManyInto(out, q.toArray(), packed(points))).toBe(out);
          points.forEach((p, n) => {
            expect(out.subarray(3 * n, 3 * n + 3)).toBeNearAll(q.rotate(p), {
              rel: 1e-13,
              scale: Math.max(1, refNorm(p)),
            });
          });
        },
      ),
      RUNS,
    );
  });

  it("rotates in place when out is points, with the same numbers", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), pointsArb, (q, points) => {
        const expected = rotateManyInto(new Float64Array(3 * points.length), q.toArray(), packed(points));
        const inPlace = packed(points);
        rotateManyInto(inPlace, q.toArray(), inPlace);
        expect(Array.from(inPlace)).toEqual(Array.from(expected));
      }),
      RUNS,
    );
  });

  it("takes q as a plain array or a Float64Array, and leaves points unchanged when out differs", () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    const points = Float64Array.from([1, 0, 0, 0, 2, 0, 0, 0, 3]);
    const a = rotateManyInto(new Float64Array(9), q.toArray(), points);
    const b = rotateManyInto(new Float64Array(9), Float64Array.from(q.toArray()), points);
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(a).toBeNearAll([0, 1, 0, -2, 0, 0, 0, 0, 3], { rel: 1e-15 });
    expect(Array.from(points)).toEqual([1, 0, 0, 0, 2, 0, 0, 0, 3]);
  });

  it("refuses points not in triples, an output of another length, a zero or non-finite q", () => {
    const q = Quaternion.ONE.toArray();
    for (const length of [1, 2, 4, 10]) {
      expectQuaternionError(
        () => rotateManyInto(new Float64Array(length), q, new Float64Array(length)),
        "wrong-length",
        "points",
        [`${length}`, "multiple of 3"],
      );
    }
    expectQuaternionError(
      () => rotateManyInto(new Float64Array(3), q, new Float64Array(6)),
      "wrong-length",
      "out",
      ["6"],
    );
    expectQuaternionError(
      () => rotateManyInto(new Float64Array(3), [0, 0, 0, 0], new Float64Array(3)),
      "zero-quaternion",
      "rotateManyInto",
    );
    expectQuaternionError(
      () => rotateManyInto(new Float64Array(3), [1, Number.NaN, 0, 0], new Float64Array(3)),
      "non-finite",
      "rotateManyInto",
    );
  });

  it("handles no points at all", () => {
    const empty = new Float64Array(0);
    expect(rotateManyInto(empty, Quaternion.I.toArray(), empty)).toHaveLength(0);
  });
});
