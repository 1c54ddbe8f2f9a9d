/**
 * Cross-checks against two independent implementations on random inputs: three.js and
 * gl-matrix 3.4. Both store quaternions as [x, y, z, w]; the only conversion used here is
 * src/math/xyzw.ts. gl-matrix creates Float32Arrays unless told otherwise, which would lose
 * precision, so it is switched to plain arrays (doubles) first. Its matrices are column-major.
 */
import fc from "fast-check";
import { mat3, quat, vec3 } from "gl-matrix";
import { Matrix3, Matrix4, Quaternion as ThreeQuaternion, Vector3 } from "three";
import { beforeAll, describe, expect, it } from "vitest";
import { multiplyInto, Quaternion, rotateInto, type Vec3 } from "../../src/math/quaternion";
import {
  angleArb,
  axisArb,
  nonZeroQuaternionArb,
  quaternionArb,
  RUNS,
  refNorm,
  unitQuaternionArb,
  vectorArb,
} from "../test-utils";
import { fromGl, fromThree, gl, rowMajor, three, useDoubles } from "./libraries";

beforeAll(useDoubles);

const unitAxis = (v: Vec3): Vec3 => {
  const n = refNorm(v);
  return [v[0] / n, v[1] / n, v[2] / n];
};
const sizeOf = (...qs: Quaternion[]) =>
  Math.max(
    1,
    qs.reduce((p, q) => p * refNorm(q.toArray()), 1),
  );

it("gl-matrix really works in doubles here", () => {
  expect(Array.isArray(quat.create())).toBe(true);
  expect(Array.isArray(mat3.create())).toBe(true);
});

describe("three.js", () => {
  it("Quaternion.multiply / multiplyQuaternions give the same product as mul and multiplyInto", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const scale = sizeOf(a, b);
        expect(a.mul(b)).toBeNearAll(fromThree(three(a).multiply(three(b))), { scale });
        const theirs = fromThree(new ThreeQuaternion().multiplyQuaternions(three(a), three(b)));
        expect(multiplyInto([0, 0, 0, 0], a.toArray(), b.toArray())).toBeNearAll(theirs, { scale });
      }),
      RUNS,
    );
  });

  it("Vector3.applyQuaternion rotates as rotate and rotateInto", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(), (u, p) => {
        const theirs = new Vector3(...p).applyQuaternion(three(u)).toArray();
        const scale = Math.max(1, refNorm(p));
        expect(u.rotate(p)).toBeNearAll(theirs, { rel: 1e-14, scale });
        expect(rotateInto([0, 0, 0], u.toArray(), p)).toBeNearAll(theirs, { rel: 1e-14, scale });
      }),
      RUNS,
    );
  });

  it("applyQuaternion with a normalised q matches rotate for a non-unit q", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), vectorArb(), (a, p) => {
        const theirs = new Vector3(...p).applyQuaternion(three(a).normalize()).toArray();
        expect(a.rotate(p)).toBeNearAll(theirs, { rel: 1e-13, scale: Math.max(1, refNorm(p)) });
      }),
      RUNS,
    );
  });

  it("Matrix4.makeRotationFromQuaternion and its Matrix3 match toMatrix3 (three.js is column-major)", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (u) => {
        const m4 = new Matrix4().makeRotationFromQuaternion(three(u));
        const m3 = new Matrix3().setFromMatrix4(m4);
        expect(u.toMatrix3()).toBeNearAll(rowMajor(m3.elements), { rel: 1e-14 });
        // The 3×3 block of the 4×4 column-major matrix, read directly.
        const e = m4.elements;
        const block = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
        expect(u.toMatrix3()).toBeNearAll(block, { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("Quaternion.setFromAxisAngle matches fromAxisAngle", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(), (axis, angle) => {
        const theirs = fromThree(
          new ThreeQuaternion().setFromAxisAngle(new Vector3(...unitAxis(axis)), angle),
        );
        expect(Quaternion.fromAxisAngle(axis, angle)).toBeNearAll(theirs, { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("Quaternion.slerp matches slerp (both take the short way)", () => {
    fc.assert(
      fc.property(
        unitQuaternionArb(),
        unitQuaternionArb(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, t) => {
          // three.js takes sin Ω as √(1 − cos² Ω), which loses digits for close pairs (1e-7
          // at Ω = 2°): compare only pairs more than ~8° apart. Close pairs are checked against
          // slerp's definition in tests/scenes/slerp.test.ts. At cos Ω ≈ 0 both ways are 90°
          // and the libraries' rounding of the dot product picks either: skip that tie too.
          fc.pre(Math.abs(a.dot(b)) < 0.99 && Math.abs(a.dot(b)) > 1e-9);
          const theirs = fromThree(three(a).slerp(three(b), t));
          expect(a.slerp(b, t)).toBeNearAll(theirs, { rel: 1e-12 });
        },
      ),
      RUNS,
    );
  });

  it("invert and conjugate match inverse and conjugate for unit quaternions", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (u) => {
        expect(u.conjugate()).toBeNearAll(fromThree(three(u).conjugate()), { rel: 0 });
        expect(u.inverse()).toBeNearAll(fromThree(three(u).invert()), { rel: 1e-15 });
      }),
      RUNS,
    );
  });
});

describe("gl-matrix", () => {
  it("quat.multiply gives the same product as mul and multiplyInto", () => {
    fc.assert(
      fc.property(quaternionArb(), quaternionArb(), (a, b) => {
        const theirs = fromGl(quat.multiply(quat.create(), gl(a), gl(b)));
        const scale = sizeOf(a, b);
        expect(a.mul(b)).toBeNearAll(theirs, { scale });
        expect(multiplyInto([0, 0, 0, 0], a.toArray(), b.toArray())).toBeNearAll(theirs, { scale });
      }),
      RUNS,
    );
  });

  it("vec3.transformQuat rotates as rotate and rotateInto", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(), (u, p) => {
        const theirs = Array.from(vec3.transformQuat(vec3.create(), vec3.fromValues(...p), gl(u)));
        const scale = Math.max(1, refNorm(p));
        expect(u.rotate(p)).toBeNearAll(theirs, { rel: 1e-14, scale });
        expect(rotateInto([0, 0, 0], u.toArray(), p)).toBeNearAll(theirs, { rel: 1e-14, scale });
      }),
      RUNS,
    );
  });

  it("mat3.fromQuat (column-major) matches toMatrix3 (row-major)", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (u) => {
        const theirs = mat3.fromQuat(mat3.create(), gl(u));
        expect(u.toMatrix3()).toBeNearAll(rowMajor(theirs), { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("quat.setAxisAngle matches fromAxisAngle", () => {
    fc.assert(
      fc.property(axisArb(), angleArb(), (axis, angle) => {
        const theirs = fromGl(quat.setAxisAngle(quat.create(), unitAxis(axis), angle));
        expect(Quaternion.fromAxisAngle(axis, angle)).toBeNearAll(theirs, { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("quat.slerp matches slerp (both take the short way)", () => {
    fc.assert(
      fc.property(
        unitQuaternionArb(),
        unitQuaternionArb(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, t) => {
          // gl-matrix switches to an unnormalised lerp within 1e-6 of cos Ω = 1, and loses digits
          // near it as three.js does: compare pairs more than ~8° apart, and not the 90° tie
          // (cos Ω ≈ 0), where either way is the short one.
          fc.pre(Math.abs(a.dot(b)) < 0.99 && Math.abs(a.dot(b)) > 1e-9);
          const theirs = fromGl(quat.slerp(quat.create(), gl(a), gl(b), t));
          expect(a.slerp(b, t)).toBeNearAll(theirs, { rel: 1e-12 });
        },
      ),
      RUNS,
    );
  });

  it("quat.invert and quat.conjugate match inverse and conjugate for any non-zero q", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (a) => {
        const inverse = fromGl(quat.invert(quat.create(), gl(a)));
        expect(a.inverse()).toBeNearAll(inverse, { rel: 1e-14, scale: Math.max(1, 1 / a.norm()) });
        expect(a.conjugate().toArray()).toEqual(fromGl(quat.conjugate(quat.create(), gl(a))).toArray());
      }),
      RUNS,
    );
  });
});

describe("the two libraries agree with each other on the lecture's example", () => {
  it("q_a q_b = [−41, −4i + 9j − 20k] in all three", () => {
    const qa = new Quaternion(2, -2, 3, -4);
    const qb = new Quaternion(1, -2, 5, -6);
    expect(fromThree(three(qa).multiply(three(qb))).toArray()).toEqual([-41, -4, 9, -20]);
    expect(fromGl(quat.multiply(quat.create(), gl(qa), gl(qb))).toArray()).toEqual([-41, -4, 9, -20]);
    expect(qa.mul(qb).toArray()).toEqual([-41, -4, 9, -20]);
  });
});
