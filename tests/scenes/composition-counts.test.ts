import { describe, expect, it } from "vitest";
import { Quaternion } from "../../src/math/quaternion";
import {
  compositionCosts,
  countingArithmetic,
  countOperations,
  matrix3Product,
  quaternionProduct,
  quaternionToMatrix3,
} from "../../src/scenes/composition-counts";
import { matrix3MultiplyInto } from "../../src/scenes/composition-timing";

const plain = () => countingArithmetic().arithmetic;

function closeAll(actual: readonly number[], expected: readonly number[], eps = 1e-12): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((value, n) => {
    expect(Math.abs(value - expected[n])).toBeLessThanOrEqual(eps);
  });
}

describe("the counted formulas compute the right values", () => {
  it("the quaternion product gives the lecture's worked example (row 6) both ways round", () => {
    const qa = [2, -2, 3, -4];
    const qb = [1, -2, 5, -6];
    expect(quaternionProduct(plain(), qa, qb)).toEqual([-41, -4, 9, -20]);
    expect(quaternionProduct(plain(), qb, qa)).toEqual([-41, -8, 17, -12]);
  });

  it("the quaternion product follows Hamilton's rules: ij = k, ji = −k, i² = −1", () => {
    const [one, i, j, k] = [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ];
    closeAll(quaternionProduct(plain(), i, j), k);
    closeAll(
      quaternionProduct(plain(), j, i),
      k.map((c) => -c),
    );
    closeAll(
      quaternionProduct(plain(), i, i),
      one.map((c) => -c),
    );
  });

  it("the economical conversion gives the lecture's rotation matrix (row 18)", () => {
    const q = Quaternion.fromAxisAngle([1, 2, -3], 1.1);
    closeAll(quaternionToMatrix3(plain(), q.toArray()), q.toMatrix3());
    // 90° about z takes i to j: the first column of R is (0, 1, 0).
    const r = quaternionToMatrix3(plain(), Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2).toArray());
    closeAll([r[0], r[3], r[6]], [0, 1, 0]);
  });

  it("the matrix product composes rotations: R(q2) R(q1) = R(q2 q1)", () => {
    const q1 = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    const q2 = Quaternion.fromAxisAngle([1, 0, 0], Math.PI / 2);
    closeAll(matrix3Product(plain(), q2.toMatrix3(), q1.toMatrix3()), q2.mul(q1).toMatrix3());
  });

  it("the timed matrix product computes the same as the counted one, even in place", () => {
    const a = [1, 2, 3, 4, 5, 6, 7, 8, 10];
    const b = [-2, 0.5, 1, 3, -1, 2, 0, 4, -3];
    const expected = matrix3Product(plain(), a, b);
    const out = b.slice();
    matrix3MultiplyInto(out, a, out);
    expect(out).toEqual(expected);
    // Row 1 of a times column 1 of b, by hand: 1·(−2) + 2·3 + 3·0 = 4.
    expect(expected[0]).toBe(4);
  });
});

describe("operation counts, by running the formulas (lecture outline, row 20)", () => {
  it("a quaternion product is 16 multiplications and 12 additions", () => {
    const counts = countOperations((m) => quaternionProduct(m, [1, 2, 3, 4], [5, 6, 7, 8]));
    expect(counts).toEqual({ multiplications: 16, additions: 12, doublings: 0 });
  });

  it("a 3×3 matrix product is 27 multiplications and 18 additions", () => {
    const counts = countOperations((m) =>
      matrix3Product(m, [1, 2, 3, 4, 5, 6, 7, 8, 9], [9, 8, 7, 6, 5, 4, 3, 2, 1]),
    );
    expect(counts).toEqual({ multiplications: 27, additions: 18, doublings: 0 });
  });

  it("a quaternion to a matrix is 9 multiplications after 3 doublings, and 12 additions", () => {
    const counts = countOperations((m) => quaternionToMatrix3(m, [0.5, 0.5, 0.5, 0.5]));
    expect(counts).toEqual({ multiplications: 9, additions: 12, doublings: 3 });
  });

  it("the counts depend on the formula, not on the numbers", () => {
    const a = countOperations((m) => quaternionProduct(m, [0, 0, 0, 0], [0, 0, 0, 0]));
    const b = countOperations((m) => quaternionProduct(m, [-1e9, 3, 0.5, 7], [2, -4, 1e-9, 0]));
    expect(a).toEqual(b);
  });

  it("composing two rotations into one matrix: the lecture's way is cheaper than the tempting one", () => {
    const costs = compositionCosts();
    // q2 q1 then one conversion: 16 + 9 multiplications, 12 + 12 additions, 3 doublings.
    expect(costs.viaQuaternions).toEqual({ multiplications: 25, additions: 24, doublings: 3 });
    // Two conversions then R2 R1: 2·9 + 27 multiplications, 2·12 + 18 additions, 6 doublings.
    expect(costs.viaMatrices).toEqual({ multiplications: 45, additions: 42, doublings: 6 });
    expect(costs.quaternionProduct.multiplications).toBeLessThan(costs.matrixProduct.multiplications);
  });
});
