/**
 * The new conversions and operations against three.js and gl-matrix on random inputs, each
 * library's conventions mapped in ./libraries.ts. Where a library is documented to lose
 * digits or to choose differently (near gimbal lock, near opposite directions), the
 * comparison is of rotations, or kept away from that case; our own behaviour there is tested
 * in euler.test.ts, conversions.test.ts and powers.test.ts.
 */
import fc from "fast-check";
import { quat } from "gl-matrix";
import { BufferAttribute, BufferGeometry, Euler, Quaternion as ThreeQuaternion, Vector3 } from "three";
import { beforeAll, describe, expect, it } from "vitest";
import { fromEuler, toEuler } from "../../src/math/euler-angles";
import { EULER_ORDERS, Quaternion, rotateManyInto, type Vec3 } from "../../src/math/quaternion";
import { fromMatrix3 } from "../../src/math/rotation-matrix";
import { isCloseAll, nonZeroQuaternionArb, RUNS, refNorm, unitQuaternionArb, vectorArb } from "../test-utils";
import {
  columnMajor,
  fromGl,
  fromThree,
  fromThreeEuler,
  gl,
  glFromEuler,
  three,
  threeEuler,
  threeMatrix4,
  useDoubles,
} from "./libraries";

beforeAll(useDoubles);

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const orderArb = fc.constantFrom(...EULER_ORDERS);
const sameSign = (a: Quaternion, b: Quaternion, rel: number) =>
  isCloseAll(a, b, { rel }) || isCloseAll(a, b.negate(), { rel });
const unit = (v: readonly number[]) => v.map((c) => c / refNorm(v)) as unknown as Vec3;
const directionPair = fc
  .tuple(vectorArb(), vectorArb())
  .filter(([a, b]) => refNorm(a) > 1e-3 && refNorm(b) > 1e-3);
/** cos of the angle between two vectors. */
const cosBetween = (a: Vec3, b: Vec3) =>
  (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (refNorm(a) * refNorm(b));

describe("three.js", () => {
  it("Quaternion.setFromEuler matches fromEuler, in every order", () => {
    fc.assert(
      fc.property(angle, angle, angle, orderArb, (a, b, c, order) => {
        const theirs = fromThree(new ThreeQuaternion().setFromEuler(threeEuler([a, b, c], order)));
        expect(fromEuler([a, b, c], order)).toBeNearAll(theirs, { rel: 1e-14 });
      }),
      RUNS,
    );
  });

  it("Euler.setFromQuaternion matches toEuler away from the lock", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), orderArb, (q, order) => {
        const theirs = fromThreeEuler(new Euler().setFromQuaternion(three(q), order));
        const ours = toEuler(q, order);
        // three.js takes asin of a matrix entry and treats |sin β| ≥ 0.9999999 (β within 0.026°
        // of ±90°) as locked, setting the third angle to 0: there its angles are off the
        // rotation by up to cos β ≈ 4.5e-4. Compare its rotation outside that band, the angles
        // well away from ±90° and from the ±π seam; ours give the rotation back everywhere.
        expect(sameSign(fromEuler(ours, order), q, 1e-12)).toBe(true);
        if (Math.abs(Math.sin(ours[1])) < 0.9999999) {
          expect(sameSign(fromEuler(theirs, order), q, 1e-6)).toBe(true);
        }
        const clear = Math.abs(ours[1]) < 1.5 && Math.abs(ours[0]) < 3.1 && Math.abs(ours[2]) < 3.1;
        if (clear) expect(ours).toBeNearAll(theirs, { rel: 1e-9 });
      }),
      RUNS,
    );
  });

  it("Quaternion.setFromRotationMatrix matches fromMatrix3 (up to sign)", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(), (q) => {
        const m = q.toMatrix3();
        const theirs = fromThree(new ThreeQuaternion().setFromRotationMatrix(threeMatrix4(m)));
        expect(sameSign(fromMatrix3(m), theirs, 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  it("Quaternion.setFromUnitVectors matches fromUnitVectors, away from opposite directions", () => {
    fc.assert(
      fc.property(directionPair, ([a, b]) => {
        // three.js switches to a fixed axis within 1e-8 of opposite, with its own choice.
        fc.pre(cosBetween(a, b) > -0.999);
        const theirs = fromThree(
          new ThreeQuaternion().setFromUnitVectors(new Vector3(...unit(a)), new Vector3(...unit(b))),
        );
        expect(Quaternion.fromUnitVectors(a, b)).toBeNearAll(theirs, { rel: 1e-12 });
      }),
      RUNS,
    );
  });

  it("Quaternion.angleTo matches angleTo, away from 0 where its acos loses digits", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), unitQuaternionArb(), (a, b) => {
        const theirs = three(a).angleTo(three(b));
        fc.pre(theirs > 1e-3);
        expect(a.angleTo(b)).toBeNear(theirs, { rel: 1e-9, scale: 1 });
      }),
      RUNS,
    );
  });

  it("BufferGeometry.applyQuaternion on a Float64Array matches rotateManyInto", () => {
    fc.assert(
      fc.property(
        unitQuaternionArb(),
        fc.array(vectorArb(), { minLength: 1, maxLength: 30 }),
        (q, points) => {
          const geometry = new BufferGeometry();
          geometry.setAttribute("position", new BufferAttribute(Float64Array.from(points.flat()), 3));
          geometry.applyQuaternion(three(q));
          const theirs = (geometry.getAttribute("position") as BufferAttribute).array;
          const ours = rotateManyInto(
            new Float64Array(theirs.length),
            q.toArray(),
            Float64Array.from(points.flat()),
          );
          expect(ours).toBeNearAll(theirs, { rel: 1e-14, scale: Math.max(1, ...points.map(refNorm)) });
        },
      ),
      RUNS,
    );
  });
});

describe("gl-matrix", () => {
  it("quat.fromEuler matches fromEuler, in every order (its angles in degrees, about x first)", () => {
    fc.assert(
      fc.property(angle, angle, angle, orderArb, (a, b, c, order) => {
        expect(fromEuler([a, b, c], order)).toBeNearAll(glFromEuler([a, b, c], order), {
          rel: 1e-14,
        });
      }),
      RUNS,
    );
  });

  it("quat.fromMat3 matches fromMatrix3 (up to sign; gl-matrix's mat3 is column-major)", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (q) => {
        const m = q.toMatrix3();
        const theirs = fromGl(quat.fromMat3(quat.create(), columnMajor(m)));
        expect(sameSign(fromMatrix3(m), theirs, 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });

  it("quat.rotationTo matches fromUnitVectors, away from where it switches to its fixed cases", () => {
    fc.assert(
      fc.property(directionPair, ([a, b]) => {
        fc.pre(Math.abs(cosBetween(a, b)) < 0.999);
        const theirs = fromGl(quat.rotationTo(quat.create(), unit(a), unit(b)));
        // rotationTo keeps a × b in a scratch vec3 made when gl-matrix loads, before it can be
        // switched to doubles: a Float32Array, so it agrees to single precision only.
        expect(Quaternion.fromUnitVectors(a, b)).toBeNearAll(theirs, { rel: 1e-7 });
      }),
      RUNS,
    );
  });

  it("quat.exp, quat.ln and quat.pow match exp, log and pow", () => {
    fc.assert(
      fc.property(nonZeroQuaternionArb(3), fc.double({ min: -2, max: 2, noNaN: true }), (q, t) => {
        const size = (x: Quaternion) => ({ rel: 1e-13, scale: Math.max(1, refNorm(x.toArray())) });
        // For a negative real q, quat.ln returns the real ln |q|, whose exp is |q|, not q; our
        // log returns ln |q| + π i, whose exp is q (powers.test.ts). gl-matrix squares ‖v‖, so
        // with s < 0 a vector part below 1e-100 loses its digits (or vanishes) there, and the
        // angle π with it. Compare the others.
        fc.pre(q.s > 0 || refNorm(q.vector) > 1e-100);
        expect(q.exp()).toBeNearAll(fromGl(quat.exp(quat.create(), gl(q))), size(q.exp()));
        expect(q.log()).toBeNearAll(fromGl(quat.ln(quat.create(), gl(q))), size(q.log()));
        // quat.pow of a unit quaternion: its documented use; ours is the same exp(t ln q) for any q.
        const u = q.normalize();
        expect(u.pow(t)).toBeNearAll(fromGl(quat.pow(quat.create(), gl(u), t)), { rel: 1e-13 });
      }),
      RUNS,
    );
  });
});
