/**
 * Every bad input of the Quaternion class ends in a QuaternionError with a code, a detail and
 * a message that says what was wrong; no NaN or Infinity ever comes out.
 */
import { describe, expect, it } from "vitest";
import { parseQuaternion } from "../../src/math/parse";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import { expectQuaternionError } from "../test-utils";

const ZERO = new Quaternion(0, 0, 0, 0);
const anyValue = (v: unknown) => v as number;

describe("the constructor refuses non-finite components", () => {
  const names = ["s", "x", "y", "z"] as const;
  const bad: [unknown, string][] = [
    [Number.NaN, "NaN"],
    [Number.POSITIVE_INFINITY, "Infinity"],
    [Number.NEGATIVE_INFINITY, "-Infinity"],
    ["1", '"1"'],
    [undefined, "undefined"],
    [null, "null"],
    [{}, "[object Object]"],
    [10n, "10"],
    [Object.create(null), "object"],
  ];
  for (const [value, shown] of bad) {
    for (let n = 0; n < 4; n++) {
      it(`${names[n]} = ${shown}`, () => {
        const args = [1, 2, 3, 4].map(anyValue);
        args[n] = anyValue(value);
        expectQuaternionError(
          () => new Quaternion(args[0], args[1], args[2], args[3]),
          "non-finite",
          names[n],
          [`component ${names[n]}`, shown],
        );
      });
    }
  }

  it("names the first bad component", () => {
    expectQuaternionError(
      () => new Quaternion(1, Number.NaN, Number.POSITIVE_INFINITY, 0),
      "non-finite",
      "x",
    );
  });

  it("fromArray with a missing component", () => {
    expectQuaternionError(() => Quaternion.fromArray([1, 2, 3]), "non-finite", "z", ["undefined"]);
  });

  it("accepts the extremes of the finite doubles", () => {
    const a = new Quaternion(Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, -0);
    expect(a.toArray()).toEqual([Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, -0]);
  });
});

describe("the zero quaternion has no inverse, direction or rotation", () => {
  const cases: [string, () => unknown, string][] = [
    ["inverse", () => ZERO.inverse(), "inverse"],
    ["normalize", () => ZERO.normalize(), "direction"],
    ["rotate", () => ZERO.rotate([1, 2, 3]), "q p q⁻¹"],
    ["rotateInverse", () => ZERO.rotateInverse([1, 2, 3]), "q⁻¹ p q"],
    ["toMatrix3", () => ZERO.toMatrix3(), "matrix"],
    ["toAxisAngle", () => ZERO.toAxisAngle(), "axis"],
    ["slerp", () => ZERO.slerp(Quaternion.ONE, 0.5), "interpolate"],
    ["slerp", () => Quaternion.ONE.slerp(ZERO, 0.5), "interpolate"],
    ["sameRotation", () => ZERO.sameRotation(Quaternion.ONE), "rotation"],
  ];
  for (const [operation, action, word] of cases) {
    it(`${operation} names the operation`, () => {
      expectQuaternionError(action, "zero-quaternion", operation, [
        `${operation}()`,
        "zero quaternion",
        word,
      ]);
    });
  }

  it("negative zeros are zero too", () => {
    expectQuaternionError(() => new Quaternion(-0, -0, 0, -0).inverse(), "zero-quaternion", "inverse");
  });

  it("still multiplies, adds and conjugates (those are defined for 0)", () => {
    expect(ZERO.mul(new Quaternion(1, 2, 3, 4)).norm()).toBe(0);
    expect(ZERO.add(Quaternion.ONE).toArray()).toEqual([1, 0, 0, 0]);
    expect(ZERO.conjugate().norm()).toBe(0);
  });
});

describe("fromAxisAngle", () => {
  it("refuses the zero axis", () => {
    expectQuaternionError(() => Quaternion.fromAxisAngle([0, 0, 0], 1), "zero-axis", "axis", ["zero vector"]);
    expectQuaternionError(() => Quaternion.fromAxisAngle([-0, 0, -0], 0), "zero-axis", "axis");
  });

  for (const angle of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
    it(`refuses the angle ${angle}`, () => {
      expectQuaternionError(() => Quaternion.fromAxisAngle([0, 0, 1], angle), "non-finite", "angle", [
        "angle",
        String(angle),
      ]);
    });
  }

  it("refuses an angle that is not a number", () => {
    expectQuaternionError(() => Quaternion.fromAxisAngle([0, 0, 1], anyValue("1")), "non-finite", "angle", [
      '"1"',
    ]);
  });

  for (const [axis, position] of [
    [[Number.NaN, 0, 1], 1],
    [[0, Number.POSITIVE_INFINITY, 1], 2],
    [[0, 1, Number.NEGATIVE_INFINITY], 3],
  ] as const) {
    it(`refuses a non-finite axis component at position ${position}`, () => {
      expectQuaternionError(
        () => Quaternion.fromAxisAngle(axis as unknown as Vec3, 1),
        "non-finite",
        "axis",
        [`position ${position}`],
      );
    });
  }

  it("refuses an axis without three components", () => {
    expectQuaternionError(
      () => Quaternion.fromAxisAngle([1, 2] as unknown as Vec3, 1),
      "wrong-length",
      "axis",
      ["three components"],
    );
  });
});

describe("vectors to rotate", () => {
  it("refuses non-finite components and wrong lengths", () => {
    const r = Quaternion.fromAxisAngle([0, 0, 1], 1);
    expectQuaternionError(() => r.rotate([1, Number.NaN, 0]), "non-finite", "vector", ["NaN", "position 2"]);
    expectQuaternionError(() => r.rotateInverse([Number.POSITIVE_INFINITY, 0, 0]), "non-finite", "vector");
    expectQuaternionError(() => r.rotate([1, 2] as unknown as Vec3), "wrong-length", "vector", ["three"]);
    expectQuaternionError(() => Quaternion.pure([0, 0, Number.NaN]), "non-finite", "vector");
  });

  it("refuses a rotation whose result overflows", () => {
    const r = Quaternion.fromAxisAngle([1, 1, 1], 2);
    expectQuaternionError(() => r.rotate([1.7e308, -1.7e308, 1.7e308]), "non-finite", "rotated vector");
  });
});

describe("arithmetic that would overflow throws instead of returning Infinity or NaN", () => {
  it("mul of components 1e200 (squared: 1e400)", () => {
    const big = new Quaternion(1e200, 1e200, 0, 0);
    expectQuaternionError(() => big.mul(big), "non-finite", "mul", ["too large"]);
    expectQuaternionError(
      () => new Quaternion(0, 0, 1e200, 0).mul(new Quaternion(0, 0, 0, 1e200)),
      "non-finite",
      "mul",
    );
  });

  it("add, sub and scale", () => {
    const max = new Quaternion(Number.MAX_VALUE, 0, 0, 0);
    expectQuaternionError(() => max.add(max), "non-finite", "add", ["too large"]);
    expectQuaternionError(() => max.sub(max.negate()), "non-finite", "sub");
    expectQuaternionError(() => max.scale(2), "non-finite", "scale");
  });

  it("dot", () => {
    const big = new Quaternion(1e200, 0, 0, 0);
    expectQuaternionError(() => big.dot(big), "non-finite", "dot", ["too large"]);
  });

  it("the inverse of a quaternion with a subnormal norm (1/|q| overflows)", () => {
    expectQuaternionError(() => new Quaternion(5e-324, 0, 0, 0).inverse(), "non-finite", "inverse");
  });
});

describe("non-finite parameters", () => {
  for (const k of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
    it(`scale by ${k}`, () => {
      expectQuaternionError(() => new Quaternion(1, 2, 3, 4).scale(k), "non-finite", "factor", [
        "scale factor",
        String(k),
      ]);
      // Even 0·∞ would be NaN: zero does not get a pass.
      expectQuaternionError(() => new Quaternion(0, 0, 0, 0).scale(k), "non-finite", "factor");
    });

    it(`slerp with t = ${k}`, () => {
      expectQuaternionError(() => Quaternion.ONE.slerp(Quaternion.I, k), "non-finite", "t", [
        "slerp",
        String(k),
      ]);
    });
  }
});

describe("text that is not a quaternion", () => {
  it("parse throws a QuaternionError with code parse", () => {
    expectQuaternionError(() => parseQuaternion("[1, 2"), "parse", /\S/);
    expectQuaternionError(() => parseQuaternion(anyValue(42) as unknown as string), "parse", /.*/, [
      "expected text",
    ]);
  });

  it("parse refuses a number too large to be finite", () => {
    expectQuaternionError(() => parseQuaternion("[1e400, 0]"), "parse", "1e400", ["too large"]);
  });
});
