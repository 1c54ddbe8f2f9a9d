/**
 * The copy-out lines of src/math/engines.ts, read back the way each library would read them:
 * the numbers are parsed out of the line and given to three.js and gl-matrix, which must then
 * turn vectors as the module does. glTF's and Unity's lines live in other worlds, so they are
 * checked against the change of axes itself (and Unity's against a case worked by hand).
 */
import fc from "fast-check";
import { quat, vec3 } from "gl-matrix";
import { Matrix4, Quaternion as ThreeQuaternion, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { ENGINES, engineLine, zUpToUnity, zUpToYUp } from "../../src/math/engines";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import { unitQuaternionArb, vectorArb } from "../test-utils";
import { useDoubles } from "./libraries";

useDoubles();

/** The numbers of a line, in the order written: "new X(0.5, -0.5f, 1e-7)" → [0.5, -0.5, 1e-7]. */
function numbersIn(line: string): number[] {
  return [...line.matchAll(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g)].map((m) => Number(m[0]));
}

/** Within the 6 decimals the lines are written with. */
const LINE_TOLERANCE = 5e-6;

function expectVectorsClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tolerance: number): void {
  for (let n = 0; n < 3; n++) expect(Math.abs(actual[n] - expected[n])).toBeLessThanOrEqual(tolerance);
}

/** this site (x, y, z) → glTF (x, z, −y) */
const toYUp = (p: Vec3): Vec3 => [p[0], p[2], -p[1]];
/** this site (x, y, z) → Unity (x, z, y) */
const toUnity = (p: Vec3): Vec3 => [p[0], p[2], p[1]];

/** The standard (right-handed) formula p ↦ q p q⁻¹ in whatever axes q's numbers are given in. */
function rotateBy(x: number, y: number, z: number, w: number, p: Vec3): Vec3 {
  return new Quaternion(w, x, y, z).rotate(p);
}

describe("the copy-out lines", () => {
  it("three.js: the numbers of the line make a THREE.Quaternion that turns vectors as q does", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(1), (q, p) => {
        const line = engineLine("three", q);
        expect(line.startsWith("new THREE.Quaternion(")).toBe(true);
        const turned = new Vector3(...p).applyQuaternion(new ThreeQuaternion(...numbersIn(line)));
        expectVectorsClose([turned.x, turned.y, turned.z], q.rotate(p), 4 * LINE_TOLERANCE);
      }),
    );
  });

  it("gl-matrix: quat.fromValues with the line's numbers turns vectors as q does", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(1), (q, p) => {
        const line = engineLine("gl-matrix", q);
        expect(line.startsWith("quat.fromValues(")).toBe(true);
        const [x, y, z, w] = numbersIn(line);
        const out = vec3.transformQuat([0, 0, 0], p, quat.fromValues(x, y, z, w));
        expectVectorsClose(out, q.rotate(p), 4 * LINE_TOLERANCE);
      }),
    );
  });

  it("GLM and Eigen take w first, the same numbers as three.js's in another order", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (q) => {
        const [x, y, z, w] = numbersIn(engineLine("three", q));
        const glm = engineLine("glm", q);
        expect(numbersIn(glm)).toEqual([w, x, y, z]);
        // Each a C++ float literal: digits, a point, digits, f (`1f` does not compile).
        const literals = glm.slice("glm::quat(".length, -1).split(", ");
        for (const literal of literals) expect(literal).toMatch(/^-?\d+\.\d+f$/);
        expect(numbersIn(engineLine("eigen", q))).toEqual([w, x, y, z]);
      }),
    );
    expect(engineLine("glm", Quaternion.ONE)).toBe("glm::quat(1.0f, 0.0f, 0.0f, 0.0f)");
    expect(engineLine("eigen", Quaternion.ONE)).toBe("Eigen::Quaterniond(1, 0, 0, 0)");
  });

  it("glTF: the rotation carried into y-up axes turns each vector's image to the image of the turned vector", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(1), (q, p) => {
        const line = engineLine("gltf", q);
        expect(line.startsWith('"rotation": [')).toBe(true);
        const [x, y, z, w] = numbersIn(line);
        expectVectorsClose(rotateBy(x, y, z, w, toYUp(p)), toYUp(q.rotate(p)), 4 * LINE_TOLERANCE);
      }),
    );
    // A quarter turn about this site's up (z) is a quarter turn about glTF's up (y).
    const up = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    expect(zUpToYUp(up).equals(Quaternion.fromAxisAngle([0, 1, 0], Math.PI / 2), 1e-15)).toBe(true);
  });

  it("Unity, by hand: a quarter turn about this site's up is (0, −0.707107, 0, 0.707107)", () => {
    // This site: 90° about z (up) turns x to y. In Unity's axes, x stays x and this site's y
    // is Unity's z (forward), so the turn must take Unity's x to Unity's z. Unity's formula
    // is the usual one in its own axes, where +90° about y takes z to x and x to −z; taking x
    // to +z is therefore −90° about y: (x, y, z, w) = (0, −sin 45°, 0, cos 45°).
    const line = engineLine("unity", Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2));
    expect(line).toBe("new Quaternion(0f, -0.707107f, 0f, 0.707107f)");
    const [x, y, z, w] = numbersIn(line);
    expectVectorsClose(rotateBy(x, y, z, w, [1, 0, 0]), [0, 0, 1], LINE_TOLERANCE);
  });

  it("Unity: the mirrored rotation turns each vector's image to the image of the turned vector", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), vectorArb(1), (q, p) => {
        const [x, y, z, w] = numbersIn(engineLine("unity", q));
        expectVectorsClose(rotateBy(x, y, z, w, toUnity(p)), toUnity(q.rotate(p)), 4 * LINE_TOLERANCE);
        const exact = zUpToUnity(q);
        expectVectorsClose(exact.rotate(toUnity(p)), toUnity(q.rotate(p)), 1e-12);
      }),
    );
  });

  it("CSS: rotate3d's axis and angle give three.js's matrix for that axis and angle, which is q's", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (q) => {
        const line = engineLine("css", q);
        const match = /^transform: rotate3d\(([^,]+), ([^,]+), ([^,]+), ([^)]+)deg\);$/.exec(line);
        expect(match).not.toBeNull();
        const [ax, ay, az, angle] = (match ?? []).slice(1).map(Number);
        const m = new Matrix4().makeRotationAxis(
          new Vector3(ax, ay, az).normalize(),
          (angle * Math.PI) / 180,
        );
        const e = m.elements;
        const rows = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
        q.toMatrix3().forEach((entry, n) => {
          expect(Math.abs(rows[n] - entry)).toBeLessThanOrEqual(1e-4);
        });
      }),
    );
  });

  it("every line is built from q/|q|, and a line for each engine", () => {
    const q = new Quaternion(2, 0, 0, 2);
    for (const engine of ENGINES) expect(engineLine(engine, q)).toBe(engineLine(engine, q.normalize()));
    expect(engineLine("three", q)).toBe("new THREE.Quaternion(0, 0, 0.707107, 0.707107)");
    expect(engineLine("css", q)).toBe("transform: rotate3d(0, 0, 1, 90deg);");
  });
});
