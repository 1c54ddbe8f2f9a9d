/**
 * The algebra of the lecture (rows 2–19 of docs/lecture.md) checked on the Quaternion class: worked
 * examples by hand, and every stated property over many random quaternions.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import {
  angleArb,
  axisArb,
  isCloseAll,
  matVec,
  nonZeroQuaternionArb,
  quaternionArb,
  RUNS,
  refCross,
  refDot,
  refNorm,
  refProduct,
  rodrigues,
  sphereAngle,
  UNIT_PRODUCTS,
  unitQuaternionArb,
  vectorArb,
} from "../test-utils";

const q = (s: number, x: number, y: number, z: number) => new Quaternion(s, x, y, z);
/** The components with −0 read as 0 (x + 0 is +0 for x = ±0), for exact comparisons of values. */
const exact = (a: Quaternion) => a.toArray().map((c) => c + 0);
/** The error of a product is relative to |a||b|, not to the (possibly cancelled) result. */
const productScale = (...factors: Quaternion[]) => Math.max(1, ...factors.map((f) => refNorm(f.toArray())));
const sizeOf = (...factors: Quaternion[]) =>
  Math.max(
    1,
    factors.reduce((p, f) => p * refNorm(f.toArray()), 1),
  );

describe("construction and access", () => {
  it("keeps the scalar first: new Quaternion(s, x, y, z) = s + xi + yj + zk", () => {
    const a = q(2, -2, 3, -4);
    expect([a.s, a.x, a.y, a.z]).toEqual([2, -2, 3, -4]);
    expect(a.toArray()).toEqual([2, -2, 3, -4]);
    expect(a.vector).toEqual([-2, 3, -4]);
  });

  it("reads [s, x, y, z] from plain arrays and Float64Arrays", () => {
    expect(Quaternion.fromArray([1, 2, 3, 4]).toArray()).toEqual([1, 2, 3, 4]);
    expect(Quaternion.fromArray(new Float64Array([-1, 0.5, 0, 7])).toArray()).toEqual([-1, 0.5, 0, 7]);
  });

  it("has the units 1, i, j, k", () => {
    expect(Quaternion.ONE.toArray()).toEqual([1, 0, 0, 0]);
    expect(Quaternion.I.toArray()).toEqual([0, 1, 0, 0]);
    expect(Quaternion.J.toArray()).toEqual([0, 0, 1, 0]);
    expect(Quaternion.K.toArray()).toEqual([0, 0, 0, 1]);
  });

  it("makes the pure quaternion [0, v]", () => {
    expect(Quaternion.pure([3, -4, 5]).toArray()).toEqual([0, 3, -4, 5]);
  });

  it("is immutable: operations return new values and leave their operands alone", () => {
    const a = q(1, 2, 3, 4);
    const b = q(-1, 0.5, 2, -3);
    a.mul(b);
    a.add(b);
    a.scale(3);
    a.inverse();
    a.normalize();
    a.conjugate();
    expect(a.toArray()).toEqual([1, 2, 3, 4]);
    expect(b.toArray()).toEqual([-1, 0.5, 2, -3]);
  });
});

describe("the lecture's worked example (row 6)", () => {
  const qa = q(2, -2, 3, -4);
  const qb = q(1, -2, 5, -6);

  it("q_a q_b = [−41, −4i + 9j − 20k]", () => {
    expect(qa.mul(qb).toArray()).toEqual([-41, -4, 9, -20]);
  });

  it("q_b q_a = [−41, −8i + 17j − 12k]", () => {
    expect(qb.mul(qa).toArray()).toEqual([-41, -8, 17, -12]);
  });

  it("the products differ by 2(a × b), so multiplication is not commutative", () => {
    // a × b for a = (−2, 3, −4), b = (−2, 5, −6), by hand: (3·−6 − −4·5, −4·−2 − −2·−6, −2·5 − 3·−2) = (2, −4, −4)
    const diff = qa.mul(qb).sub(qb.mul(qa));
    expect(diff.toArray()).toEqual([0, 4, -8, -8]);
    expect(diff.toArray()).toEqual([0, ...refCross([-2, 3, -4], [-2, 5, -6]).map((c) => 2 * c)]);
  });

  it("prints in the lecture's notation", () => {
    expect(qa.toString()).toBe("[2, -2i + 3j - 4k]");
    expect(qa.mul(qb).toString()).toBe("[-41, -4i + 9j - 20k]");
    expect(qb.mul(qa).toString()).toBe("[-41, -8i + 17j - 12k]");
  });
});

describe("Hamilton's rules (rows 2–3)", () => {
  const one = q(1, 0, 0, 0);
  const i = q(0, 1, 0, 0);
  const j = q(0, 0, 1, 0);
  const k = q(0, 0, 0, 1);
  const minus = (u: Quaternion) => q(-u.s, -u.x, -u.y, -u.z);

  it("i² = j² = k² = ijk = −1", () => {
    for (const u of [i, j, k]) expect(exact(u.mul(u))).toEqual([-1, 0, 0, 0]);
    expect(exact(i.mul(j).mul(k))).toEqual([-1, 0, 0, 0]);
    expect(exact(i.mul(j.mul(k)))).toEqual([-1, 0, 0, 0]);
  });

  it("ij = k, jk = i, ki = j and ji = −k, kj = −i, ik = −j", () => {
    expect(exact(i.mul(j))).toEqual(exact(k));
    expect(exact(j.mul(k))).toEqual(exact(i));
    expect(exact(k.mul(i))).toEqual(exact(j));
    expect(exact(j.mul(i))).toEqual(exact(minus(k)));
    expect(exact(k.mul(j))).toEqual(exact(minus(i)));
    expect(exact(i.mul(k))).toEqual(exact(minus(j)));
  });

  it("gives the full 4×4 table of unit products", () => {
    const units = [one, i, j, k];
    // Row × column, as in a multiplication table.
    const table = [
      [one, i, j, k],
      [i, minus(one), k, minus(j)],
      [j, minus(k), minus(one), i],
      [k, j, minus(i), minus(one)],
    ];
    for (let m = 0; m < 4; m++) {
      for (let n = 0; n < 4; n++) {
        expect(exact(units[m].mul(units[n])), `unit ${m} × unit ${n}`).toEqual(exact(table[m][n]));
        // The reference used by the property tests encodes the same table.
        const [sign, c] = UNIT_PRODUCTS[m][n];
        const expected = [0, 0, 0, 0];
        expected[c] = sign;
        expect(expected).toEqual(exact(table[m][n]));
      }
    }
  });

  it("the constants multiply the same way", () => {
    expect(exact(Quaternion.I.mul(Quaternion.J))).toEqual(exact(Quaternion.K));
    expect(exact(Quaternion.ONE.mul(Quaternion.K))).toEqual(exact(Quaternion.K));
  });
});

describe("the product (rows 5 and 7)", () => {
  it("agrees with distributing over Hamilton's table", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        expect(a.mul(b)).toBeNearAll(refProduct(a.toArray(), b.toArray()), { scale: sizeOf(a, b) });
      }),
      RUNS,
    );
  });

  it("is [s_a s_b − a·b, s_a b + s_b a + a × b]", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const av = [a.x, a.y, a.z];
        const bv = [b.x, b.y, b.z];
        const cross = refCross(av, bv);
        const expected = [
          a.s * b.s - refDot(av, bv),
          ...[0, 1, 2].map((n) => a.s * bv[n] + b.s * av[n] + cross[n]),
        ];
        expect(a.mul(b)).toBeNearAll(expected, { scale: sizeOf(a, b) });
      }),
      RUNS,
    );
  });

  it("L(a)·(s_b, x_b, y_b, z_b)ᵀ = ab with L(a) row-major 4×4", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const L = a.leftMatrix();
        expect(L).toHaveLength(16);
        expect(matVec(L, b.toArray())).toBeNearAll(a.mul(b), { scale: sizeOf(a, b) });
      }),
      RUNS,
    );
  });

  it("L(a) is laid out as on the slide", () => {
    // biome-ignore format: rows of the slide's matrix
    expect(q(1, 2, 3, 4).leftMatrix()).toEqual([
      1, -2, -3, -4,
      2, 1, -4, 3,
      3, 4, 1, -2,
      4, -3, 2, 1,
    ]);
  });

  it("is not commutative: ab − ba = [0, 2 a × b]", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const cross = refCross(a.vector, b.vector);
        expect(a.mul(b).sub(b.mul(a))).toBeNearAll([0, ...cross.map((c) => 2 * c)], { scale: sizeOf(a, b) });
      }),
      RUNS,
    );
  });

  it("is associative: (ab)c = a(bc)", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), quaternionArb(), (a, b, c) => {
        expect(a.mul(b).mul(c)).toBeNearAll(a.mul(b.mul(c)), { scale: sizeOf(a, b, c) });
      }),
      RUNS,
    );
  });

  it("distributes over sums and commutes with real scalars", () => {
    fc.assert(
      fc.property(
        quaternionArb(),
        quaternionArb(),
        quaternionArb(),
        fc.double({ min: -10, max: 10, noNaN: true }),
        (a, b, c, k) => {
          const scale = sizeOf(a, b) + sizeOf(a, c) + sizeOf(b, c);
          expect(a.mul(b.add(c))).toBeNearAll(a.mul(b).add(a.mul(c)), { scale });
          expect(a.add(b).mul(c)).toBeNearAll(a.mul(c).add(b.mul(c)), { scale });
          expect(a.scale(k).mul(b)).toBeNearAll(a.mul(b).scale(k), {
            scale: scale * Math.max(1, Math.abs(k)),
          });
          expect(a.mul(b.scale(k))).toBeNearAll(a.mul(b).scale(k), {
            scale: scale * Math.max(1, Math.abs(k)),
          });
        },
      ),
      RUNS,
    );
  });

  it("has 1 as its identity", () => {
    fc.assert(
      fc.property(quaternionArb(), (a) => {
        expect(exact(a.mul(Quaternion.ONE))).toEqual(exact(a));
        expect(exact(Quaternion.ONE.mul(a))).toEqual(exact(a));
      }),
      RUNS,
    );
  });
});

describe("sum, difference, scalar multiple, negation (rows 8–9)", () => {
  it("[s_a ± s_b, a ± b]", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        expect(a.add(b).toArray()).toEqual([a.s + b.s, a.x + b.x, a.y + b.y, a.z + b.z]);
        expect(a.sub(b).toArray()).toEqual([a.s - b.s, a.x - b.x, a.y - b.y, a.z - b.z]);
        expect(a.add(b).sub(b)).toBeNearAll(a, { scale: productScale(a, b) });
      }),
      RUNS,
    );
  });

  it("λ[s, v] = [λs, λv], and −q = (−1)q", () => {
    fc.assert(
      fc.property(quaternionArb(), fc.double({ min: -1e3, max: 1e3, noNaN: true }), (a, k) => {
        expect(a.scale(k).toArray()).toEqual([k * a.s, k * a.x, k * a.y, k * a.z]);
        expect(a.negate().toArray()).toEqual([-a.s, -a.x, -a.y, -a.z]);
        expect(
          a
            .add(a.negate())
            .toArray()
            .every((c) => c === 0),
        ).toBe(true);
      }),
      RUNS,
    );
  });

  it("adds the worked example's quaternions", () => {
    expect(
      q(2, -2, 3, -4)
        .add(q(1, -2, 5, -6))
        .toArray(),
    ).toEqual([3, -4, 8, -10]);
    expect(
      q(2, -2, 3, -4)
        .sub(q(1, -2, 5, -6))
        .toArray(),
    ).toEqual([1, 0, -2, 2]);
    expect(q(2, -2, 3, -4).scale(-0.5).toArray()).toEqual([-1, 1, -1.5, 2]);
  });
});

describe("conjugate, norm, inverse (rows 12–15)", () => {
  it("q* = [s, −v]", () => {
    expect(q(2, -2, 3, -4).conjugate().toArray()).toEqual([2, 2, -3, 4]);
  });

  it("(q_a q_b)* = q_b* q_a*", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        expect(a.mul(b).conjugate()).toBeNearAll(b.conjugate().mul(a.conjugate()), { scale: sizeOf(a, b) });
      }),
      RUNS,
    );
  });

  it("q q* = q* q = |q|², a real number", () => {
    fc.assert(
      fc.property(quaternionArb(), (a) => {
        const squared = a.s ** 2 + a.x ** 2 + a.y ** 2 + a.z ** 2;
        const scale = Math.max(1, squared);
        expect(a.mul(a.conjugate())).toBeNearAll([squared, 0, 0, 0], { scale });
        expect(a.conjugate().mul(a)).toBeNearAll([squared, 0, 0, 0], { scale });
        expect(a.norm() ** 2).toBeNear(squared, { rel: 1e-14, scale: 1e-300 });
      }),
      RUNS,
    );
  });

  it("|q| = √(s² + ‖v‖²): |[2, −2i + 3j − 4k]| = √33, |[1, 2i + 2j + 4k]| = 5", () => {
    expect(q(2, -2, 3, -4).norm()).toBeNear(Math.sqrt(33), { rel: 1e-15 });
    expect(q(1, 2, 2, 4).norm()).toBe(5);
    expect(q(0, 0, 0, 0).norm()).toBe(0);
    expect(q(-0, -3, 0, 4).norm()).toBe(5);
  });

  it("|q_a q_b| = |q_a| |q_b|", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        expect(a.mul(b).norm()).toBeNear(a.norm() * b.norm(), { rel: 1e-13, scale: 1e-300 });
      }),
      RUNS,
    );
  });

  it("normalises to |q'| = 1 with the same direction", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (a) => {
        const u = a.normalize();
        expect(u.norm()).toBeNear(1, { rel: 1e-15 });
        const n = refNorm(a.toArray());
        expect(u).toBeNearAll(
          a.toArray().map((c) => c / n),
          { rel: 1e-14 },
        );
      }),
      RUNS,
    );
  });

  it("q⁻¹ = q* / |q|², and q q⁻¹ = q⁻¹ q = 1", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (a) => {
        const squared = a.s ** 2 + a.x ** 2 + a.y ** 2 + a.z ** 2;
        const inv = a.inverse();
        expect(inv).toBeNearAll([a.s / squared, -a.x / squared, -a.y / squared, -a.z / squared], {
          rel: 1e-13,
          scale: 1 / a.norm(),
        });
        expect(a.mul(inv)).toBeNearAll([1, 0, 0, 0], { rel: 1e-13 });
        expect(inv.mul(a)).toBeNearAll([1, 0, 0, 0], { rel: 1e-13 });
      }),
      RUNS,
    );
  });

  it("(q_a q_b)⁻¹ = q_b⁻¹ q_a⁻¹", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), nonZeroQuaternionArb(), (a, b) => {
        const scale = 1 / (a.norm() * b.norm());
        expect(a.mul(b).inverse()).toBeNearAll(b.inverse().mul(a.inverse()), { rel: 1e-12, scale });
      }),
      RUNS,
    );
  });

  it("the inverse of a unit quaternion is its conjugate", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (u) => {
        expect(u.inverse()).toBeNearAll(u.conjugate(), { rel: 1e-15 });
      }),
      RUNS,
    );
  });

  it("dot is the 4D dot product", () => {
    expect(q(1, 2, 3, 4).dot(q(-1, 0.5, 2, -3))).toBe(-1 + 1 + 6 - 12);
  });
});

describe("norm and inverse far from 1 (no overflow, no underflow)", () => {
  it("norm of (3e200, 4e200, 0, 0) is 5e200 and of (3e-200, 4e-200, 0, 0) is 5e-200", () => {
    expect(q(3e200, 4e200, 0, 0).norm()).toBeNear(5e200, { rel: 1e-15, scale: 0 });
    expect(q(3e-200, 4e-200, 0, 0).norm()).toBeNear(5e-200, { rel: 1e-15, scale: 0 });
    expect(q(0, 0, -3e-200, 4e-200).norm()).toBeNear(5e-200, { rel: 1e-15, scale: 0 });
    expect(q(1e300, 1e300, 1e300, 1e300).norm()).toBeNear(2e300, { rel: 1e-15, scale: 0 });
    expect(q(5e-324, 5e-324, 5e-324, 5e-324).norm()).toBe(1e-323);
    expect(q(Number.MAX_VALUE, 0, 0, 0).norm()).toBe(Number.MAX_VALUE);
  });

  it("keeps |q| correct at any scale: |λq| = |λ| |q| for λ = 10^±200", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), fc.constantFrom(1e200, -1e200, 1e-200, 1e-250, 1e250), (a, k) => {
        expect(a.scale(k).norm()).toBeNear(Math.abs(k) * a.norm(), { rel: 1e-14, scale: 0 });
      }),
      RUNS,
    );
  });

  it("inverts tiny and huge quaternions to finite values with q q⁻¹ ≈ 1", () => {
    for (const a of [
      q(3e200, 4e200, 0, 0),
      q(3e-200, 4e-200, 0, 0),
      q(1e200, -2e200, 3e200, -4e200),
      q(-1e-200, 2e-200, -3e-200, 4e-200),
      q(1e-300, 0, 0, 0),
    ]) {
      const inv = a.inverse();
      expect(inv.toArray().every(Number.isFinite)).toBe(true);
      expect(inv.norm()).toBeNear(1 / a.norm(), { rel: 1e-14, scale: 0 });
      expect(a.mul(inv)).toBeNearAll([1, 0, 0, 0], { rel: 1e-14 });
      expect(inv.mul(a)).toBeNearAll([1, 0, 0, 0], { rel: 1e-14 });
      expect(a.normalize().norm()).toBeNear(1, { rel: 1e-15 });
    }
  });

  it("rotates by tiny and huge quaternions as by their unit versions", () => {
    const p: Vec3 = [1, -2, 3];
    const u = q(1, 2, 3, 4).normalize();
    for (const k of [1e-200, 1e200, 1e-300, 1e300]) {
      expect(u.scale(k).rotate(p)).toBeNearAll(u.rotate(p), { rel: 1e-14 });
    }
  });
});

describe("equality", () => {
  it("equals compares every component with a tolerance, relative once values exceed 1", () => {
    expect(q(1, 2, 3, 4).equals(q(1, 2, 3, 4 + 1e-13))).toBe(true);
    expect(q(1, 2, 3, 4).equals(q(1, 2, 3, 4.001))).toBe(false);
    expect(q(1e200, 0, 0, 0).equals(q(1e200 * (1 + 1e-14), 0, 0, 0))).toBe(true);
    expect(q(1e200, 0, 0, 0).equals(q(1.001e200, 0, 0, 0))).toBe(false);
    expect(q(1, 2, 3, 4).equals(q(1, 2, 3, 4.001), 1e-2)).toBe(true);
    expect(q(1, 0, 0, 0).equals(q(-1, 0, 0, 0))).toBe(false);
  });

  it("sameRotation holds for λq with λ ≠ 0 (including −q) and fails for other rotations", () => {
    fc.assert(
      fc.property(
        nonZeroQuaternionArb(),
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        fc.boolean(),
        (a, k, neg) => {
          expect(a.sameRotation(a.scale(neg ? -k : k), 1e-12)).toBe(true);
        },
      ),
      RUNS,
    );
    expect(q(1, 0, 0, 0).sameRotation(q(0, 1, 0, 0))).toBe(false);
    expect(
      Quaternion.fromAxisAngle([0, 0, 1], 0.1).sameRotation(Quaternion.fromAxisAngle([0, 0, 1], 0.2)),
    ).toBe(false);
  });
});

// ---------------------------------------------------------------- rotation

/** q [0, p] q⁻¹ computed directly with two Hamilton products (rows 16–17). */
const sandwich = (a: Quaternion, p: Vec3) => a.mul(Quaternion.pure(p)).mul(a.inverse());

describe("rotation q p q⁻¹ (row 16)", () => {
  it("turns i to j by 90° about k (counter-clockwise, right-handed)", () => {
    const r = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    expect(r.toArray()).toBeNearAll([Math.SQRT1_2, 0, 0, Math.SQRT1_2], { rel: 1e-15 });
    expect(r.rotate([1, 0, 0])).toBeNearAll([0, 1, 0], { rel: 1e-15 });
    expect(r.rotate([0, 1, 0])).toBeNearAll([-1, 0, 0], { rel: 1e-15 });
    expect(r.rotate([0, 0, 1])).toBeNearAll([0, 0, 1], { rel: 1e-15 });
    expect(Quaternion.fromAxisAngle([1, 0, 0], Math.PI / 2).rotate([0, 1, 0])).toBeNearAll([0, 0, 1], {
      rel: 1e-15,
    });
    expect(Quaternion.fromAxisAngle([0, 1, 0], Math.PI / 2).rotate([0, 0, 1])).toBeNearAll([1, 0, 0], {
      rel: 1e-15,
    });
  });

  it("fromAxisAngle is [cos ½θ, sin ½θ v̂] for an axis of any length", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(), (axis, angle) => {
        const n = refNorm(axis);
        const expected = [Math.cos(angle / 2), ...axis.map((c) => (Math.sin(angle / 2) * c) / n)];
        expect(Quaternion.fromAxisAngle(axis, angle)).toBeNearAll(expected, { rel: 1e-14 });
        expect(Quaternion.fromAxisAngle(axis, angle).norm()).toBeNear(1, { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("q p q⁻¹ computed with mul is pure, keeps |p|, and equals rotate(p)", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), vectorArb(), (a, p) => {
        const direct = sandwich(a, p);
        const size = Math.max(1, refNorm(p));
        expect(direct.s).toBeNear(0, { rel: 1e-12, scale: size });
        expect(refNorm(direct.vector)).toBeNear(refNorm(p), { rel: 1e-12, scale: size });
        expect(a.rotate(p)).toBeNearAll(direct.vector, { rel: 1e-12, scale: size });
      }),
      RUNS,
    );
  });

  it("rotates as Rodrigues' formula says, by θ about v̂", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(), vectorArb(), (axis, angle, p) => {
        const size = Math.max(1, refNorm(p));
        expect(Quaternion.fromAxisAngle(axis, angle).rotate(p)).toBeNearAll(rodrigues(axis, angle, p), {
          rel: 1e-13,
          scale: size,
        });
      }),
      RUNS,
    );
  });

  it("rotate() for a non-unit q equals rotate() for q/|q| and the direct q p q⁻¹", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), vectorArb(), (a, p) => {
        const size = Math.max(1, refNorm(p));
        const n = refNorm(a.toArray());
        const unit = new Quaternion(a.s / n, a.x / n, a.y / n, a.z / n);
        expect(a.rotate(p)).toBeNearAll(unit.rotate(p), { rel: 1e-13, scale: size });
        expect(a.rotate(p)).toBeNearAll(sandwich(unit, p).vector, { rel: 1e-12, scale: size });
      }),
      RUNS,
    );
  });

  it("leaves the axis fixed and keeps angles between vectors", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(), vectorArb(), vectorArb(), (axis, angle, p, r) => {
        const rot = Quaternion.fromAxisAngle(axis, angle);
        expect(rot.rotate(axis)).toBeNearAll(axis, { rel: 1e-13 });
        const scale = Math.max(1, refNorm(p) * refNorm(r));
        expect(refDot(rot.rotate(p), rot.rotate(r))).toBeNear(refDot(p, r), { rel: 1e-12, scale });
        // A rotation keeps handedness: R(p × r) = Rp × Rr.
        expect(rot.rotate(refCross(p, r) as unknown as Vec3)).toBeNearAll(
          refCross(rot.rotate(p), rot.rotate(r)),
          {
            rel: 1e-12,
            scale,
          },
        );
      }),
      RUNS,
    );
  });

  it("q and −q give the same rotation (the double cover)", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), vectorArb(), (a, p) => {
        const size = Math.max(1, refNorm(p));
        expect(a.negate().rotate(p)).toBeNearAll(a.rotate(p), { rel: 1e-13, scale: size });
        expect(a.negate().toMatrix3()).toBeNearAll(a.toMatrix3(), { rel: 1e-14, scale: 1 });
        expect(sandwich(a.negate(), p)).toBeNearAll(sandwich(a, p), { rel: 1e-12, scale: size });
      }),
      RUNS,
    );
  });

  it("a full turn 2π is −1, the same rotation as the identity", () => {
    const full = Quaternion.fromAxisAngle([1, 2, 3], 2 * Math.PI);
    expect(full).toBeNearAll([-1, 0, 0, 0], { rel: 1e-15 });
    expect(full.rotate([4, 5, 6])).toBeNearAll([4, 5, 6], { rel: 1e-15 });
  });
});

describe("inverse rotation q⁻¹ p q (row 17)", () => {
  it("equals the direct q⁻¹ p q and the rotation by −θ", () => {
    fc.assert(
      fc.property(
        axisArb(),
        angleArb(),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        vectorArb(),
        (axis, angle, k, p) => {
          const size = Math.max(1, refNorm(p));
          const a = Quaternion.fromAxisAngle(axis, angle).scale(k);
          const direct = a.inverse().mul(Quaternion.pure(p)).mul(a);
          expect(a.rotateInverse(p)).toBeNearAll(direct.vector, { rel: 1e-12, scale: size });
          expect(a.rotateInverse(p)).toBeNearAll(rodrigues(axis, -angle, p), { rel: 1e-12, scale: size });
          expect(a.rotateInverse(p)).toBeNearAll(Quaternion.fromAxisAngle(axis, -angle).rotate(p), {
            rel: 1e-13,
            scale: size,
          });
        },
      ),
      RUNS,
    );
  });

  it("undoes rotate", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), vectorArb(), (a, p) => {
        const size = Math.max(1, refNorm(p));
        expect(a.rotateInverse(a.rotate(p))).toBeNearAll(p, { rel: 1e-13, scale: size });
        expect(a.rotate(a.rotateInverse(p))).toBeNearAll(p, { rel: 1e-13, scale: size });
      }),
      RUNS,
    );
  });
});

describe("rotation matrix (row 18)", () => {
  it("R·p (row-major) equals q p q⁻¹", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), vectorArb(), (a, p) => {
        const R = a.toMatrix3();
        expect(R).toHaveLength(9);
        expect(matVec(R, p)).toBeNearAll(sandwich(a, p).vector, {
          rel: 1e-12,
          scale: Math.max(1, refNorm(p)),
        });
      }),
      RUNS,
    );
  });

  it("is orthogonal with determinant 1", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (a) => {
        const R = a.toMatrix3();
        const rows = [R.slice(0, 3), R.slice(3, 6), R.slice(6, 9)];
        for (let m = 0; m < 3; m++) {
          for (let n = 0; n < 3; n++) {
            expect(refDot(rows[m], rows[n])).toBeNear(m === n ? 1 : 0, { rel: 1e-14 });
          }
        }
        expect(refDot(rows[0], refCross(rows[1], rows[2]))).toBeNear(1, { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("has the images of i, j, k as columns: 90° about z", () => {
    // Rotating 90° about z: i → j, j → −i, k → k; columns (0,1,0), (−1,0,0), (0,0,1).
    // biome-ignore format: matrix rows
    expect(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2).toMatrix3()).toBeNearAll([
      0, -1, 0,
      1, 0, 0,
      0, 0, 1,
    ], { rel: 1e-15 });
  });
});

describe("composition (row 19)", () => {
  it("first q1, then q2: q2 (q1 p q1⁻¹) q2⁻¹ = (q2 q1) p (q2 q1)⁻¹", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), nonZeroQuaternionArb(), vectorArb(), (q1, q2, p) => {
        const size = Math.max(1, refNorm(p));
        const stepwise = sandwich(q2, sandwich(q1, p).vector);
        const combined = sandwich(q2.mul(q1), p);
        expect(combined).toBeNearAll(stepwise, { rel: 1e-11, scale: size });
        expect(q2.mul(q1).rotate(p)).toBeNearAll(q2.rotate(q1.rotate(p)), { rel: 1e-12, scale: size });
      }),
      RUNS,
    );
  });

  it("the matrix of q2 q1 is R(q2)·R(q1)", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), nonZeroQuaternionArb(), (q1, q2) => {
        const A = q2.toMatrix3();
        const B = q1.toMatrix3();
        const product = Array.from({ length: 9 }, (_, n) => {
          const [r, c] = [Math.floor(n / 3), n % 3];
          return A[r * 3] * B[c] + A[r * 3 + 1] * B[3 + c] + A[r * 3 + 2] * B[6 + c];
        });
        expect(q2.mul(q1).toMatrix3()).toBeNearAll(product, { rel: 1e-13 });
      }),
      RUNS,
    );
  });

  it("90° about z then 90° about x takes i to k", () => {
    const first = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2); // i → j
    const second = Quaternion.fromAxisAngle([1, 0, 0], Math.PI / 2); // j → k
    expect(second.mul(first).rotate([1, 0, 0])).toBeNearAll([0, 0, 1], { rel: 1e-15 });
    // The other order takes i to j (x leaves i alone, then z turns it to j).
    expect(first.mul(second).rotate([1, 0, 0])).toBeNearAll([0, 1, 0], { rel: 1e-15 });
  });
});

describe("axis and angle", () => {
  it("toAxisAngle round-trips fromAxisAngle for angles in [0, 2π]", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(0, 2 * Math.PI), (axis, angle) => {
        const back = Quaternion.fromAxisAngle(axis, angle).toAxisAngle();
        expect(back.angle).toBeGreaterThanOrEqual(0);
        expect(back.angle).toBeLessThanOrEqual(2 * Math.PI);
        expect(back.angle).toBeNear(angle, { rel: 1e-13, scale: 1 });
        expect(refNorm(back.axis)).toBeNear(1, { rel: 1e-15 });
        // The axis is only determined when sin ½θ is not tiny.
        if (Math.sin(angle / 2) > 1e-6) {
          const n = refNorm(axis);
          expect(back.axis).toBeNearAll(
            axis.map((c) => c / n),
            { rel: 1e-15 / Math.sin(angle / 2) + 1e-14 },
          );
        }
      }),
      RUNS,
    );
  });

  it("fromAxisAngle(toAxisAngle(q)) gives back q/|q| with its sign", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (a) => {
        const { axis, angle } = a.toAxisAngle();
        expect(Quaternion.fromAxisAngle(axis, angle)).toBeNearAll(a.normalize(), { rel: 1e-13 });
      }),
      RUNS,
    );
  });

  it("−q gives 2π − θ about −v̂", () => {
    const a = Quaternion.fromAxisAngle([0, 0, 2], 1);
    const b = a.negate().toAxisAngle();
    expect(b.angle).toBeNear(2 * Math.PI - 1, { rel: 1e-15 });
    expect(b.axis).toBeNearAll([0, 0, -1], { rel: 1e-15 });
  });

  it("the identity is angle 0 and −1 is angle 2π; both report the axis (1, 0, 0)", () => {
    expect(Quaternion.ONE.toAxisAngle()).toEqual({ axis: [1, 0, 0], angle: 0 });
    expect(q(3, 0, 0, 0).toAxisAngle()).toEqual({ axis: [1, 0, 0], angle: 0 });
    expect(q(-1, 0, 0, 0).toAxisAngle()).toEqual({ axis: [1, 0, 0], angle: 2 * Math.PI });
    expect(q(-2, 0, 0, 0).toAxisAngle()).toEqual({ axis: [1, 0, 0], angle: 2 * Math.PI });
  });

  it("is accurate near θ = π and for tiny angles", () => {
    expect(Quaternion.fromAxisAngle([0, 1, 0], Math.PI).toAxisAngle().angle).toBeNear(Math.PI, {
      rel: 1e-15,
    });
    expect(Quaternion.fromAxisAngle([0, 1, 0], 1e-10).toAxisAngle().angle).toBeNear(1e-10, {
      rel: 1e-12,
      scale: 0,
    });
  });

  it("accepts an axis as short as 1e-310 or as long as 1e300", () => {
    const cases: [Vec3, number[], number][] = [
      [[1e-310, 0, 0], [1, 0, 0], 1e-15],
      // Subnormal components carry only about 14 significant digits.
      [[0, -3e-310, 4e-310], [0, -0.6, 0.8], 1e-13],
      [[1e300, 1e300, 0], [Math.SQRT1_2, Math.SQRT1_2, 0], 1e-15],
    ];
    for (const [axis, direction, rel] of cases) {
      const expected = [Math.cos(0.5), ...direction.map((c) => c * Math.sin(0.5))];
      expect(Quaternion.fromAxisAngle(axis, 1)).toBeNearAll(expected, { rel });
    }
  });
});

describe("slerp", () => {
  const ts = Array.from({ length: 11 }, (_, n) => n / 10);
  /** b, or −b when it is on the far side of the 3-sphere from a: the short way's end. */
  const nearEnd = (a: Quaternion, b: Quaternion) => (a.normalize().dot(b.normalize()) < 0 ? b.negate() : b);

  it("starts at a/|a| and ends at b/|b| (or −b/|b| when that is nearer)", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), nonZeroQuaternionArb(), (a, b) => {
        const u = a.normalize();
        const v = b.normalize();
        expect(a.slerp(b, 0)).toBeNearAll(u, { rel: 1e-14 });
        const end = a.slerp(b, 1);
        if (Math.abs(u.dot(v)) > 1e-12) {
          expect(end).toBeNearAll(nearEnd(u, v), { rel: 1e-13 });
        } else {
          // 90° apart in 4D: b and −b are equally near, either is the short way.
          expect(isCloseAll(end, v, { rel: 1e-13 }) || isCloseAll(end, v.negate(), { rel: 1e-13 })).toBe(
            true,
          );
        }
        expect(end.sameRotation(b, 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  it("stays on the unit sphere, including for t outside [0, 1]", () => {
    fc.assert(
      fc.property(
        nonZeroQuaternionArb(),
        nonZeroQuaternionArb(),
        fc.double({ min: -1, max: 2, noNaN: true }),
        (a, b, t) => {
          expect(a.slerp(b, t).norm()).toBeNear(1, { rel: 1e-14 });
        },
      ),
      RUNS,
    );
  });

  it("takes the shorter arc: never more than 90° from either end", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), (a, b) => {
        const end = nearEnd(a, b);
        for (const t of ts) {
          const r = a.slerp(b, t);
          expect(r.dot(a)).toBeGreaterThanOrEqual(-1e-15);
          expect(r.dot(end)).toBeGreaterThanOrEqual(-1e-15);
        }
      }),
      RUNS,
    );
  });

  it("moves at constant angular speed along the great circle", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), (a, b) => {
        const end = nearEnd(a, b);
        const omega = sphereAngle(a, end);
        expect(omega).toBeLessThanOrEqual(Math.PI / 2 + 1e-12);
        let previous = a.slerp(b, 0);
        for (const t of ts) {
          const r = a.slerp(b, t);
          // Distance from each end is proportional to t: the point is on the arc, at speed Ω.
          expect(sphereAngle(a, r)).toBeNear(t * omega, { rel: 1e-9, scale: 1 });
          expect(sphereAngle(r, end)).toBeNear((1 - t) * omega, { rel: 1e-9, scale: 1 });
          if (t > 0) expect(sphereAngle(previous, r)).toBeNear(omega / 10, { rel: 1e-9, scale: 1 });
          previous = r;
        }
      }),
      RUNS,
    );
  });

  it("halfway between the identity and 90° about z is 45° about z", () => {
    const r = Quaternion.ONE.slerp(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2), 0.5);
    expect(r).toBeNearAll(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 4), { rel: 1e-15 });
    // From 170° to −170° about z the short way passes 180°, not 0°.
    const across = Quaternion.fromAxisAngle([0, 0, 1], (170 * Math.PI) / 180).slerp(
      Quaternion.fromAxisAngle([0, 0, 1], (-170 * Math.PI) / 180),
      0.5,
    );
    expect(across.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], Math.PI), 1e-12)).toBe(true);
  });

  it("interpolates between nearly equal rotations without dividing by sin Ω ≈ 0", () => {
    const a = Quaternion.fromAxisAngle([1, 2, 3], 0.5);
    const b = Quaternion.fromAxisAngle([1, 2, 3], 0.5 + 1e-10);
    const r = a.slerp(b, 0.5);
    expect(r.toArray().every(Number.isFinite)).toBe(true);
    expect(r).toBeNearAll(Quaternion.fromAxisAngle([1, 2, 3], 0.5 + 5e-11), { rel: 1e-14 });
    expect(a.slerp(a, 0.3)).toBeNearAll(a, { rel: 1e-15 });
  });
});
