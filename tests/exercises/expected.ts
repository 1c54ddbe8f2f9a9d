/**
 * The answer to every exercise kind, computed from the problem's published data (the JSON in
 * `data-problem`) with the Quaternion module, the way a student with a calculator would: read
 * the inputs, apply the lecture's formula. Independent of the kinds' own code, so the unit
 * tests can compare the two and the browser test can answer problems it reads off the page.
 *
 * No vitest imports here: the Playwright test imports this file too.
 */

import { fromEuler } from "../../src/math/euler-angles";
import { EULER_ORDERS, Quaternion, type Vec3 } from "../../src/math/quaternion";
import { fromMatrix3 } from "../../src/math/rotation-matrix";

export type ProblemData = Record<string, number | number[]>;
/** Part id → numbers ([s, x, y, z], [x, y, z], [v], a matrix row) or a yes/no answer. */
export type Answers = Record<string, number[] | boolean>;

const BASIS = [Quaternion.ONE, Quaternion.I, Quaternion.J, Quaternion.K];

function q(data: ProblemData, key: string): Quaternion {
  return Quaternion.fromArray(data[key] as number[]);
}
function vec(data: ProblemData, key: string): Vec3 {
  const v = data[key] as number[];
  return [v[0], v[1], v[2]];
}
function rotation(data: ProblemData, axis = "axis", angle = "angle"): Quaternion {
  return Quaternion.fromAxisAngle(vec(data, axis), ((data[angle] as number) * Math.PI) / 180);
}

export function expectedAnswers(kind: string, data: ProblemData): Answers {
  switch (kind) {
    case "unit-chain": {
      let value = Quaternion.ONE.scale(data.coefficient as number);
      for (const u of data.units as number[]) value = value.mul(BASIS[u]);
      return { value: value.toArray() };
    }
    case "unit-product": {
      const left = BASIS[data.u as number].scale(data.a as number);
      const right = BASIS[data.w as number].scale(data.b as number);
      return { value: left.mul(right).toArray() };
    }
    case "vector-part": {
      const c = data.q as number[];
      return { s: [c[0]], v: c.slice(1) };
    }
    case "product":
      return { ab: q(data, "qa").mul(q(data, "qb")).toArray() };
    case "product-reversed":
      return {
        ab: q(data, "qa").mul(q(data, "qb")).toArray(),
        ba: q(data, "qb").mul(q(data, "qa")).toArray(),
      };
    case "product-matrix": {
      const r = (data.row as number) - 1;
      return {
        row: q(data, "qa")
          .leftMatrix()
          .slice(4 * r, 4 * r + 4),
        entry: [q(data, "qa").mul(q(data, "qb")).toArray()[r]],
      };
    }
    case "sum-difference":
      return {
        sum: q(data, "qa").add(q(data, "qb")).toArray(),
        difference: q(data, "qa").sub(q(data, "qb")).toArray(),
      };
    case "scalar-multiple":
      return {
        value: q(data, "q")
          .scale(data.lambda as number)
          .toArray(),
      };
    case "pure-split": {
      const p = Quaternion.pure(vec(data, "v"));
      return { length: [p.norm()], direction: p.normalize().vector.slice() };
    }
    case "pure-or-unit": {
      const value = q(data, "q");
      return { pure: Math.abs(value.s) < 1e-12, unit: Math.abs(value.norm() - 1) < 1e-9 };
    }
    case "conjugate": {
      const value = q(data, "q");
      return { conjugate: value.conjugate().toArray(), product: value.mul(value.conjugate()).toArray() };
    }
    case "norm":
      return { norm: [q(data, "q").norm()] };
    case "normalise":
      return { unit: q(data, "q").normalize().toArray() };
    case "inverse":
      return { inverse: q(data, "q").inverse().toArray() };
    case "rotation-q":
      return { q: rotation(data).toArray() };
    case "rotate-vector":
      return { image: rotation(data).rotate(vec(data, "p")).slice() };
    case "inverse-rotation": {
      const value = rotation(data);
      return { inverse: value.inverse().toArray(), image: value.rotateInverse(vec(data, "p")).slice() };
    }
    case "matrix-entry": {
      const n = 3 * ((data.row as number) - 1) + ((data.column as number) - 1);
      return { entry: [rotation(data).toMatrix3()[n]] };
    }
    case "composition": {
      const q1 = rotation(data, "axis1", "angle1");
      const q2 = rotation(data, "axis2", "angle2");
      return { composed: q2.mul(q1).toArray(), order: !q2.mul(q1).sameRotation(q1.mul(q2), 1e-9) };
    }
    case "euler-quaternion": {
      const [a, b, c] = (data.angles as number[]).map((deg) => (deg * Math.PI) / 180);
      return { q: fromEuler([a, b, c], EULER_ORDERS[data.order as number]).toArray() };
    }
    case "gimbal-lock":
      // Only the middle angle locks, at ±90°.
      return { locked: Math.abs((data.angles as number[])[1]) === 90 };
    case "q-power":
      return {
        power: rotation(data)
          .pow((data.tNumerator as number) / (data.tDenominator as number))
          .toArray(),
      };
    case "between-q":
      return { q: Quaternion.fromUnitVectors(vec(data, "a"), vec(data, "b")).toArray() };
    case "matrix-quaternion":
      return { q: fromMatrix3(data.matrix as number[]).toArray() };
    default:
      throw new Error(`no expected answers for ${kind}`);
  }
}

/** An answer as the lecture's notation with plain decimals: [s, xi + yj + zk] or (x, y, z). */
export function typedAnswer(
  values: readonly number[],
  shape: "quaternion" | "vector" | "number" | "row",
): string {
  if (shape === "quaternion") return Quaternion.fromArray(values).toString();
  if (shape === "number") return String(values[0]);
  return `(${values.map(String).join(", ")})`;
}
