/**
 * Every number and identity the lesson quotes, read back from its TeX and checked against the
 * Quaternion module (products by `mul`, inverses by `inverse`: the lecture's definitions) and,
 * for the worked example, against the lecture's own outline.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { FORMULAS } from "../../src/lesson/sections";
import { en } from "../../src/lesson/text/en";
import { pl } from "../../src/lesson/text/pl";
import { parseQuaternion } from "../../src/math/parse";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import { readOutline } from "./outline";
import { bmatrices, evaluate, lastQuaternionIn, quaternionsIn, texLines } from "./tex-reading";

const EPS = 1e-12;

function expectQuaternion(actual: Quaternion, expected: Quaternion, eps = EPS): void {
  expect(actual.equals(expected, eps), `${actual} ≠ ${expected}`).toBe(true);
}

/** The lecture's rotation, p ↦ q p q⁻¹, written with the module's product and inverse only. */
function sandwich(q: Quaternion, p: Vec3): Vec3 {
  return q.mul(Quaternion.pure(p)).mul(q.inverse()).vector;
}

function expectVector(actual: readonly number[], expected: readonly number[], eps = 1e-9): void {
  expect(actual.length).toBe(expected.length);
  for (let n = 0; n < expected.length; n++)
    expect(Math.abs(actual[n] - expected[n]), `${actual} vs ${expected}`).toBeLessThan(eps);
}

const finite = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const quaternion = fc
  .tuple(finite, finite, finite, finite)
  .filter(([s, x, y, z]) => Math.hypot(s, x, y, z) > 1e-3)
  .map(([s, x, y, z]) => new Quaternion(s, x, y, z));
const vector = fc.tuple(finite, finite, finite).map((v) => v as Vec3);
const axis = vector.filter((v) => Math.hypot(...v) > 1e-3);
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });

const unit = (v: Vec3): Vec3 => {
  const n = Math.hypot(...v);
  return [v[0] / n, v[1] / n, v[2] / n];
};
const scaled = (v: Vec3, k: number): Vec3 => [v[0] * k, v[1] * k, v[2] * k];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

// The lecture's worked example, as the outline (not this site) writes it.
const outlineRow6 = readOutline().find((row) => row.number === 6)?.formula ?? "";
const [lectureQa, lectureQb, lectureQaQb, lectureQbQa] = [...outlineRow6.matchAll(/\[[^\]]*\]/g)].map((m) =>
  parseQuaternion(m[0]),
);
const [qa, qb] = quaternionsIn(FORMULAS["worked-given"]);

describe("the worked example (row 6)", () => {
  it("quotes the lecture's q_a and q_b", () => {
    expect(outlineRow6).toContain("q_a");
    expectQuaternion(qa, lectureQa);
    expectQuaternion(qb, lectureQb);
  });

  it("shows the dot and cross product that the module's product of pure quaternions gives", () => {
    const lines = texLines(FORMULAS["worked-dot"]);
    const quotedDot = Number(lines.at(-1)?.replace(/^&=\s*/, ""));
    const pureProduct = Quaternion.pure(qa.vector).mul(Quaternion.pure(qb.vector)); // [−a·b, a×b]
    expect(quotedDot).toBe(-pureProduct.s);
    expect(dot(qa.vector, qb.vector)).toBe(quotedDot);
    const quotedCross =
      texLines(FORMULAS["worked-cross"])
        .at(-1)
        ?.replace(/^&=\s*/, "") ?? "";
    expectQuaternion(parseQuaternion(`[0, ${quotedCross}]`), Quaternion.pure(pureProduct.vector));
  });

  it("arrives at the lecture's q_a q_b and q_b q_a, which are the module's products", () => {
    const ab = lastQuaternionIn(FORMULAS["worked-ab"]);
    const ba = lastQuaternionIn(FORMULAS["worked-ba"]);
    expectQuaternion(ab, lectureQaQb);
    expectQuaternion(ba, lectureQbQa);
    expectQuaternion(ab, qa.mul(qb));
    expectQuaternion(ba, qb.mul(qa));
  });

  it("writes each step so that it adds up to the result", () => {
    // The middle terms of the written-out product: 2b, 1a and ±(a × b).
    for (const [id, first, second, sign] of [
      ["worked-ab", qb.scale(qa.s), qa.scale(qb.s), 1],
      ["worked-ba", qa.scale(qb.s), qb.scale(qa.s), -1],
    ] as const) {
      const terms = [...FORMULAS[id].matchAll(/&[+-]?\s*(\d*)\(([^()]*k)\)/g)].map((m) => {
        const coefficient = m[1] === "" ? 1 : Number(m[1]);
        const negative = /&-/.test(m[0]) ? -1 : 1;
        return parseQuaternion(`[0, ${m[2]}]`).scale(coefficient * negative);
      });
      expect(terms).toHaveLength(3);
      expectQuaternion(terms[0], Quaternion.pure(first.vector));
      expectQuaternion(terms[1], Quaternion.pure(second.vector));
      expectQuaternion(terms[2], Quaternion.pure(cross(qa.vector, qb.vector)).scale(sign));
    }
  });

  it("gives the commutator as twice the cross product", () => {
    const quoted = lastQuaternionIn(FORMULAS["worked-difference"]);
    expectQuaternion(quoted, qa.mul(qb).sub(qb.mul(qa)));
    expectQuaternion(quoted, Quaternion.pure(cross(qa.vector, qb.vector)).scale(2));
  });
});

describe("the product and its matrix (rows 3, 5, 7)", () => {
  it("lists Hamilton's six products of units as the module computes them", () => {
    const units = { i: Quaternion.I, j: Quaternion.J, k: Quaternion.K } as const;
    const rules = [...FORMULAS["units-table"].matchAll(/([ijk])([ijk]) = (-?)([ijk])/g)];
    expect(rules).toHaveLength(6);
    for (const [, a, b, minus, c] of rules) {
      const expected = units[c as keyof typeof units].scale(minus === "-" ? -1 : 1);
      expectQuaternion(units[a as keyof typeof units].mul(units[b as keyof typeof units]), expected);
    }
    for (const u of Object.values(units)) expectQuaternion(u.mul(u), Quaternion.ONE.negate());
    expectQuaternion(Quaternion.I.mul(Quaternion.J).mul(Quaternion.K), Quaternion.ONE.negate());
  });

  it("states the product of pure quaternions as [−a·b, a×b]", () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        const product = Quaternion.pure(a).mul(Quaternion.pure(b));
        expect(product.s).toBeCloseTo(-dot(a, b), 9);
        expectVector(product.vector, cross(a, b));
      }),
    );
  });

  it("prints the 4×4 matrix L(q_a) whose product with q_b is q_a q_b", () => {
    const [column, L] = bmatrices(FORMULAS["matrix-L"]);
    expect(column.flat()).toEqual(["s_b", "x_b", "y_b", "z_b"]);
    fc.assert(
      fc.property(quaternion, quaternion, (a, b) => {
        const variables = { s_a: a.s, x_a: a.x, y_a: a.y, z_a: a.z };
        const matrix = L.map((row) => row.map((cell) => evaluate(cell, variables)));
        const product = matrix.map((row) => row[0] * b.s + row[1] * b.x + row[2] * b.y + row[3] * b.z);
        expectVector(product, a.mul(b).toArray(), 1e-9);
      }),
    );
  });

  it("multiplies out L(q_a) q_b for the worked example correctly", () => {
    const [L, column, result] = bmatrices(FORMULAS["matrix-L-example"]).map((m) =>
      m.map((row) => row.map(Number)),
    );
    expect(L.flat()).toEqual(qa.leftMatrix());
    expect(column.flat()).toEqual(qb.toArray());
    expect(result.flat()).toEqual(qa.mul(qb).toArray());
  });

  it("quotes 16 multiplications and 12 additions for a product: a 4×4 matrix times a column", () => {
    const [products, sums] = [4 * 4, 4 * 3];
    for (const table of [pl, en]) {
      expect(table.sections["product-matrix"].paragraphs.cost).toMatch(
        new RegExp(`\\b${products}\\b.*\\b${sums}\\b`),
      );
    }
  });
});

describe("sum, scalar multiple, pure and unit quaternions (rows 8–11)", () => {
  it("adds, subtracts and scales the worked example correctly", () => {
    const [sum, difference, double] = quaternionsIn(FORMULAS["addition-example"]);
    expectQuaternion(sum, qa.add(qb));
    expectQuaternion(difference, qa.sub(qb));
    expectQuaternion(double, qa.scale(2));
  });

  it("splits [0, 3i + 4k] into its length times a pure unit quaternion", () => {
    const [whole, direction] = quaternionsIn(FORMULAS["pure-example"]);
    const length = Number(/=\s*(\d+)\\,/.exec(FORMULAS["pure-example"])?.[1]);
    expect(length).toBe(whole.norm());
    expect(direction.norm()).toBeCloseTo(1, 12);
    expectQuaternion(direction.scale(length), whole, 1e-12);
  });

  it("is right that a pure unit quaternion squares to −1 and a rotation quaternion has norm 1", () => {
    fc.assert(
      fc.property(axis, angle, (v, theta) => {
        const pureUnit = Quaternion.pure(unit(v));
        expectQuaternion(pureUnit.mul(pureUnit), Quaternion.ONE.negate(), 1e-12);
        const half = theta / 2;
        const rotation = new Quaternion(Math.cos(half), ...scaled(unit(v), Math.sin(half)));
        expect(rotation.norm()).toBeCloseTo(1, 12);
      }),
    );
  });
});

describe("conjugate, norm, normalised, inverse (rows 12–15)", () => {
  it("quotes the conjugate, norms, normalised form and inverse of the worked example", () => {
    expectQuaternion(quaternionsIn(FORMULAS["conjugate-example"])[0], qa.conjugate());
    const [qaSquared, qbSquared] = texLines(FORMULAS["norm-example"])
      .slice(0, 2)
      .map((line) => Number(/= (\d+),$/.exec(line)?.[1]));
    expect(qaSquared).toBeCloseTo(qa.norm() ** 2, 10);
    expect(qbSquared).toBeCloseTo(qb.norm() ** 2, 10);
    const product = Math.round(qa.mul(qb).norm() ** 2);
    expect(product).toBe(qaSquared * qbSquared);
    expect(FORMULAS["norm-example"]).toContain(`= ${product} = ${qaSquared} \\cdot ${qbSquared}`);

    const [normalisedTimesRoot] = quaternionsIn(FORMULAS["normalised-example"]);
    expect(FORMULAS["normalised-example"]).toContain(`\\frac{1}{\\sqrt{${qaSquared}}}`);
    expectQuaternion(normalisedTimesRoot.scale(1 / Math.sqrt(qaSquared)), qa.normalize(), 1e-15);

    const [inverseTimesSquare] = quaternionsIn(FORMULAS["inverse-example"]);
    expect(FORMULAS["inverse-example"]).toContain(`\\frac{1}{${qaSquared}}`);
    expectQuaternion(inverseTimesSquare.scale(1 / qaSquared), qa.inverse(), 1e-15);
    for (const table of [pl, en])
      expect(table.sections.inverse.paragraphs.example).toContain(`= ${qaSquared}`);
  });

  it("holds the properties it lists", () => {
    fc.assert(
      fc.property(quaternion, quaternion, (a, b) => {
        const scale = Math.max(1, a.norm() * b.norm()) ** 2;
        expectQuaternion(a.mul(a.conjugate()), a.conjugate().mul(a), 1e-12);
        expectQuaternion(a.mul(b).conjugate(), b.conjugate().mul(a.conjugate()), 1e-12);
        expectQuaternion(a.mul(a.conjugate()), new Quaternion(a.norm() ** 2, 0, 0, 0), 1e-12);
        expect(Math.abs(a.mul(b).norm() - a.norm() * b.norm())).toBeLessThan(1e-12 * scale);
        expect(a.normalize().norm()).toBeCloseTo(1, 12);
        expectQuaternion(a.mul(a.inverse()), Quaternion.ONE, 1e-12);
        expectQuaternion(a.mul(b).inverse(), b.inverse().mul(a.inverse()), 1e-9);
        const u = a.normalize();
        expectQuaternion(u.inverse(), u.conjugate(), 1e-12);
      }),
    );
  });
});

describe("rotation (rows 16–18)", () => {
  const quarterTurnAboutK = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);

  it("turns i to j and j to −i by a quarter turn about k (the right-hand rule)", () => {
    const tex = FORMULAS["rotation-example"];
    expectQuaternion(quaternionsIn(tex.replace(/\\left\[\\cos[^\]]*\]/, ""))[0], quarterTurnAboutK, 1e-15);
    expect(tex).toContain(String.raw`q\,i\,q^{-1} &= j`);
    expect(tex).toContain(String.raw`q\,j\,q^{-1} = -i`);
    expectVector(sandwich(quarterTurnAboutK, [1, 0, 0]), [0, 1, 0], 1e-15);
    expectVector(sandwich(quarterTurnAboutK, [0, 1, 0]), [-1, 0, 0], 1e-15);
  });

  it("is right about the half turns of q p and about the sandwich (Rodrigues' formula)", () => {
    fc.assert(
      fc.property(axis, angle, vector, (rawAxis, theta, p) => {
        const v = unit(rawAxis);
        const q = Quaternion.fromAxisAngle(v, theta);
        const [c, s] = [Math.cos(theta / 2), Math.sin(theta / 2)];
        // p ⊥ v̂: q p = [0, cos ½θ p + sin ½θ (v̂ × p)]
        const perpendicular = cross(v, p);
        const halfTurn = q.mul(Quaternion.pure(perpendicular));
        const vxp = cross(v, perpendicular);
        expect(Math.abs(halfTurn.s)).toBeLessThan(1e-9);
        expectVector(
          halfTurn.vector,
          perpendicular.map((pc, n) => c * pc + s * vxp[n]),
        );
        // q [0, v̂] = [−sin ½θ, cos ½θ v̂]
        expectQuaternion(q.mul(Quaternion.pure(v)), new Quaternion(-s, c * v[0], c * v[1], c * v[2]), 1e-12);
        // q p q⁻¹ = [0, p∥ + cos θ p⊥ + sin θ (v̂ × p)]
        const parallel = v.map((vc) => dot(v, p) * vc);
        const across = p.map((pc, n) => pc - parallel[n]);
        const turned = cross(v, p);
        const rodrigues = parallel.map(
          (pc, n) => pc + Math.cos(theta) * across[n] + Math.sin(theta) * turned[n],
        );
        const full = q.mul(Quaternion.pure(p)).mul(q.inverse());
        expect(Math.abs(full.s)).toBeLessThan(1e-9);
        expectVector(full.vector, rodrigues);
        // λq rotates alike; q⁻¹ p q is the rotation by −θ and undoes q p q⁻¹.
        expectVector(sandwich(q.scale(3.5), p), full.vector);
        expectVector(
          q.inverse().mul(Quaternion.pure(p)).mul(q).vector,
          sandwich(Quaternion.fromAxisAngle(v, -theta), p),
        );
        expectVector(q.inverse().mul(full).mul(q).vector, p);
        expectQuaternion(
          q.inverse(),
          new Quaternion(Math.cos(-theta / 2), ...scaled(v, Math.sin(-theta / 2))),
          1e-12,
        );
      }),
    );
  });

  it("prints the rotation matrix R whose columns are where i, j, k go", () => {
    const [R] = bmatrices(FORMULAS["rm-R"]);
    fc.assert(
      fc.property(quaternion, (raw) => {
        const { s, x, y, z } = raw.normalize();
        const matrix = R.map((row) => row.map((cell) => evaluate(cell, { s, x, y, z })));
        const columns = [sandwich(raw, [1, 0, 0]), sandwich(raw, [0, 1, 0]), sandwich(raw, [0, 0, 1])];
        for (let row = 0; row < 3; row++)
          expectVector(
            matrix[row],
            columns.map((column) => column[row]),
          );
        const negated = raw.negate().normalize();
        const sameMatrix = R.map((r) => r.map((cell) => evaluate(cell, { ...negated })));
        expectVector(sameMatrix.flat(), matrix.flat());
      }),
    );
  });

  it("quotes the matrix of the quarter turn about k", () => {
    const [block, column] = bmatrices(FORMULAS["rm-block"]);
    expect(block[0]).toEqual(["1", "0", "0", "0"]);
    expect(column.flat()).toEqual(["0", "x_p", "y_p", "z_p"]);
    const [R] = bmatrices(FORMULAS["rm-example"]).map((m) => m.map((row) => row.map(Number)));
    const columns = [
      sandwich(quarterTurnAboutK, [1, 0, 0]),
      sandwich(quarterTurnAboutK, [0, 1, 0]),
      sandwich(quarterTurnAboutK, [0, 0, 1]),
    ];
    for (let row = 0; row < 3; row++)
      expectVector(
        R[row],
        columns.map((column) => column[row]),
        1e-15,
      );
    expect(FORMULAS["rm-example"]).toContain(String.raw`s = z = \tfrac{\sqrt2}{2},\ x = y = 0`);
    expect(quarterTurnAboutK.s).toBeCloseTo(Math.SQRT1_2, 15);
    expect(quarterTurnAboutK.z).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it("quotes 9 multiplications and 6 additions for a 3×3 matrix times a point", () => {
    for (const table of [pl, en]) {
      expect(table.sections["rotation-matrix"].paragraphs.notes).toMatch(
        new RegExp(`\\b${3 * 3}\\b.*\\b${3 * 2}\\b`),
      );
    }
  });
});

describe("composition and its cost (rows 19–20)", () => {
  const q1 = Quaternion.fromAxisAngle([1, 0, 0], Math.PI / 2);
  const q2 = Quaternion.fromAxisAngle([0, 1, 0], Math.PI / 2);

  it("first q1, then q2 is the single rotation q2 q1", () => {
    fc.assert(
      fc.property(quaternion, quaternion, vector, (a, b, p) => {
        expectVector(
          sandwich(b, sandwich(a, p)),
          sandwich(b.mul(a), p),
          1e-8 * Math.max(1, Math.hypot(...p)),
        );
      }),
    );
  });

  it("quotes q2 q1 and q1 q2 for quarter turns about i and j", () => {
    expect(FORMULAS["comp-example-q"]).toMatch(/q_1 &= .*90\^\\circ,\\ .*90\^\\circ\\, i/);
    expect(FORMULAS["comp-example-q"]).toMatch(/q_2 &= .*90\^\\circ,\\ .*90\^\\circ\\, j/);
    const [q2q1, q1q2] = quaternionsIn(FORMULAS["comp-example-products"]);
    expectQuaternion(q2q1, q2.mul(q1), 1e-15);
    expectQuaternion(q1q2, q1.mul(q2), 1e-15);
  });

  it("describes both as 120° turns about (1, 1, −1) and (1, 1, 1), sending i to −k and to j", () => {
    const cases: [Quaternion, Vec3][] = [
      [q2.mul(q1), [1, 1, -1]],
      [q1.mul(q2), [1, 1, 1]],
    ];
    for (const [product, direction] of cases) {
      const { axis: a, angle: theta } = product.toAxisAngle();
      expect(theta).toBeCloseTo((2 * Math.PI) / 3, 12);
      expectVector(a, unit(direction), 1e-12);
    }
    for (const table of [pl, en]) {
      expect(table.sections.composition.paragraphs.result).toMatch(/120\^\\circ.*\(1, 1, -1\).*\(1, 1, 1\)/);
    }
    const [first, second] = texLines(FORMULAS["comp-example-i"]).map((line) =>
      parseQuaternion(line.replace(/^.*&= /, "").replace(/,$/, "")),
    );
    expectVector(sandwich(q2.mul(q1), [1, 0, 0]), first.vector, 1e-15);
    expectVector(sandwich(q1.mul(q2), [1, 0, 0]), second.vector, 1e-15);
    // And step by step, as the reader would do it.
    expectVector(sandwich(q2, sandwich(q1, [1, 0, 0])), first.vector, 1e-15);
  });

  it("gives the operation counts of a quaternion product and a 3×3 matrix product", () => {
    const quaternionProduct = { multiplications: 4 * 4, additions: 4 * 3 }; // L(q) times a column
    const matrixProduct = { multiplications: 3 ** 3, additions: 3 * 3 * 2 }; // 9 entries, 3 products each
    const tex = FORMULAS["eff-counts"];
    expect(tex).toContain(
      `${quaternionProduct.multiplications}\\,{\\times},\\ ${quaternionProduct.additions}\\,{+}`,
    );
    expect(tex).toContain(`${matrixProduct.multiplications}\\,{\\times},\\ ${matrixProduct.additions}\\,{+}`);
    for (const table of [pl, en]) {
      const counts = table.sections.efficiency.paragraphs.counts;
      for (const n of [quaternionProduct, matrixProduct].flatMap((c) => [c.multiplications, c.additions])) {
        expect(counts).toMatch(new RegExp(`\\b${n}\\b`));
      }
    }
  });

  it("counts the conversion of a quaternion to R as 3 doublings, 9 multiplications, 12 additions", () => {
    // From the entries of R: 2x, 2y, 2z once; then the nine products xx, yy, zz, xy, xz, yz,
    // sx, sy, sz of a component with a doubled one; each diagonal entry takes two
    // subtractions (1 − a − b) and each off-diagonal one a single sum or difference.
    const doublings = 3;
    const products = 3 + 3 + 3;
    const additions = 3 * 2 + 6 * 1;
    for (const table of [pl, en]) {
      expect(table.sections.efficiency.paragraphs.conversion).toMatch(
        new RegExp(`\\b${doublings}\\b.*\\b${products}\\b.*\\b${additions}\\b`),
      );
    }
  });

  it("is right that combining first and converting once gives the same matrix", () => {
    const [R] = bmatrices(FORMULAS["rm-R"]);
    const matrixOf = (q: Quaternion) => {
      const { s, x, y, z } = q.normalize();
      return R.map((row) => row.map((cell) => evaluate(cell, { s, x, y, z })));
    };
    fc.assert(
      fc.property(quaternion, quaternion, (a, b) => {
        const [A, B, AB] = [matrixOf(b), matrixOf(a), matrixOf(b.mul(a))];
        const product = A.map((row) =>
          [0, 1, 2].map((col) => row.reduce((sum, value, k) => sum + value * B[k][col], 0)),
        );
        expectVector(product.flat(), AB.flat(), 1e-9);
      }),
    );
  });
});

describe("beyond the lecture: double cover and slerp", () => {
  it("q and −q rotate alike, and a full turn is −1", () => {
    fc.assert(
      fc.property(quaternion, vector, (q, p) => {
        expectVector(sandwich(q.negate(), p), sandwich(q, p), 1e-9 * Math.max(1, Math.hypot(...p)));
      }),
    );
    const fullTurn = lastQuaternionIn(FORMULAS["dc-full-turn"]);
    expectQuaternion(Quaternion.fromAxisAngle([0.3, -0.4, 0.5], 2 * Math.PI), fullTurn, 1e-15);
    expect(FORMULAS["dc-full-turn"]).toContain("360^\\circ");
  });

  it("−q is the rotation by θ + 360°", () => {
    fc.assert(
      fc.property(axis, angle, (v, theta) => {
        const q = Quaternion.fromAxisAngle(v, theta);
        expectQuaternion(q.negate(), Quaternion.fromAxisAngle(v, theta + 2 * Math.PI), 1e-12);
      }),
    );
  });

  it("states slerp as the module computes it", () => {
    fc.assert(
      fc.property(quaternion, quaternion, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const qa1 = a.normalize();
        let qb1 = b.normalize();
        if (qa1.dot(qb1) < 0) qb1 = qb1.negate(); // the shorter-arc rule of the text
        const omega = Math.acos(Math.min(1, qa1.dot(qb1)));
        fc.pre(Math.sin(omega) > 1e-3); // below that the module switches to lerp on purpose
        const quoted = qa1
          .scale(Math.sin((1 - t) * omega) / Math.sin(omega))
          .add(qb1.scale(Math.sin(t * omega) / Math.sin(omega)));
        expectQuaternion(quoted, a.slerp(b, t), 1e-9);
      }),
    );
  });

  it("halfway from no rotation to a quarter turn about k is an eighth turn", () => {
    const quarter = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    expectQuaternion(
      Quaternion.ONE.slerp(quarter, 0.5),
      Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 4),
      1e-15,
    );
    expect(FORMULAS["slerp-example"]).toContain(
      String.raw`\operatorname{slerp}(1, q_b; \tfrac12) = \left[\cos\tfrac12 45^\circ`,
    );
    expect(FORMULAS["slerp-example"]).toContain(
      String.raw`q_b = \left[\cos\tfrac12 90^\circ,\ \sin\tfrac12 90^\circ\,k\right]`,
    );
  });
});

describe("history (row 1)", () => {
  it("multiplies by cos θ + i sin θ as the complex numbers inside ℍ do", () => {
    fc.assert(
      fc.property(angle, finite, finite, (theta, x, y) => {
        const product = new Quaternion(Math.cos(theta), Math.sin(theta), 0, 0).mul(
          new Quaternion(x, y, 0, 0),
        );
        expect(product.s).toBeCloseTo(x * Math.cos(theta) - y * Math.sin(theta), 9);
        expect(product.x).toBeCloseTo(x * Math.sin(theta) + y * Math.cos(theta), 9);
      }),
    );
    expect(FORMULAS["history-complex"]).toContain(String.raw`(x\cos\theta - y\sin\theta)`);
    expect(FORMULAS["history-complex"]).toContain(String.raw`i\,(x\sin\theta + y\cos\theta)`);
  });

  it("dates Hamilton's walk as the lecture does", () => {
    expect(en.sections.history.paragraphs.search).toContain("16 October 1843");
    expect(pl.sections.history.paragraphs.search).toContain("16 października 1843");
    expect(readOutline()[0].idea).toContain("16 October 1843");
  });
});
