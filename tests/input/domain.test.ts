/** The input domain: one set of limits and one axis rule for fields, URLs, scenes and exercises. */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  degToRad,
  isAngle,
  isComponent,
  isUsableAxis,
  MAX_ANGLE_DEG,
  MAX_COMPONENT,
  MIN_AXIS_COMPONENT,
  radToDeg,
  readAxisAngle,
  readDecimal,
  readEntry,
  readVector,
  showsAsZeroVector,
} from "../../src/input/domain";
import { toQuaternion } from "../../src/input/rotation";
import { Quaternion } from "../../src/math/quaternion";

describe("one number as a field reads it", () => {
  it("reads a decimal point or a decimal comma, any minus and an exponent", () => {
    const cases: [string, number][] = [
      ["0.5", 0.5],
      ["0,5", 0.5],
      [" -0,25 ", -0.25],
      ["\u22122,5", -2.5],
      ["\u20133", -3],
      [",5", 0.5],
      ["+12.", 12],
      ["1e3", 1000],
      ["2,5e-1", 0.25],
      ["1e\u22123", 0.001],
    ];
    for (const [text, value] of cases) expect(readDecimal(text), text).toBe(value);
  });

  it("reads back every number the page writes, with a point or a comma", () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (n) => {
        const text = String(Number(n.toFixed(4)));
        expect(readDecimal(text)).toBe(Number(text));
        expect(readDecimal(text.replace(".", ","))).toBe(Number(text));
      }),
    );
  });

  it("refuses what is not one number", () => {
    const notOneNumber = [
      "",
      "abc",
      "1,2,3",
      "1.2.3",
      "0x10",
      "1/2",
      "√2",
      "Infinity",
      "NaN",
      "1 2",
      "--1",
      "1,",
    ];
    for (const text of notOneNumber) expect(readDecimal(text), text).toBeUndefined();
  });

  it("readEntry says which of empty, not a number and too large the text is", () => {
    const detail = (text: string, kind: "number" | "angle"): string | undefined => {
      try {
        readEntry(text, kind, "entry");
        return undefined;
      } catch (error) {
        return (error as { detail?: string }).detail;
      }
    };
    expect(readEntry("12,5", "angle", "angle 1")).toBe(12.5);
    expect(readEntry("-360", "angle", "angle 1")).toBe(-MAX_ANGLE_DEG);
    expect(readEntry("1e\u22123", "number", "x")).toBe(0.001);
    expect(readEntry("-1000000", "number", "x")).toBe(-MAX_COMPONENT);
    expect(detail("  ", "number")).toBe("empty");
    expect(detail("12°", "angle")).toBe("not-a-number");
    expect(detail("360,5", "angle")).toBe("angle-too-large");
    expect(detail("400", "number")).toBeUndefined();
    expect(detail("1000001", "number")).toBe("too-large");
    expect(detail("1e400", "number")).toBe("too-large");
  });
});

describe("the input domain", () => {
  it("converts degrees and radians both ways", () => {
    expect(degToRad(180)).toBe(Math.PI);
    expect(radToDeg(Math.PI / 2)).toBe(90);
    for (const d of [-360, -12.3, 0, 45, 359.9]) expect(radToDeg(degToRad(d))).toBeCloseTo(d, 12);
  });

  it("takes numbers up to MAX_COMPONENT and refuses the rest", () => {
    for (const ok of [0, -0, 1.5, MAX_COMPONENT, -MAX_COMPONENT]) expect(isComponent(ok)).toBe(true);
    for (const bad of [
      MAX_COMPONENT * 1.000001,
      Number.NaN,
      Number.POSITIVE_INFINITY,
      "1",
      null,
      undefined,
    ]) {
      expect(isComponent(bad)).toBe(false);
    }
  });

  it("takes angles within ±360° (or a narrower range)", () => {
    expect(isAngle(MAX_ANGLE_DEG)).toBe(true);
    expect(isAngle(-MAX_ANGLE_DEG)).toBe(true);
    expect(isAngle(360.1)).toBe(false);
    expect(isAngle(100, 90)).toBe(false);
    expect(isAngle(Number.NaN)).toBe(false);
  });

  it("refuses an axis that prints as (0, 0, 0), as the fields and the URL do", () => {
    expect(isUsableAxis([0, 0, 1])).toBe(true);
    expect(isUsableAxis([MIN_AXIS_COMPONENT, 0, 0])).toBe(true);
    expect(isUsableAxis([0.0004, 0, 0])).toBe(false);
    expect(isUsableAxis([0, 0, 0])).toBe(false);
    expect(showsAsZeroVector([0.0004, -0.0004, 0])).toBe(true);
    expect(isUsableAxis([0, 0, 2e6])).toBe(false);
    expect(isUsableAxis([1, 0])).toBe(false);
  });

  it("reads a rotation or a vector only when valid, as a fresh copy", () => {
    const axis = [0, 0, 2];
    const read = readAxisAngle({ axis, angleDeg: 90 });
    expect(read).toEqual({ axis: [0, 0, 2], angleDeg: 90 });
    expect(read?.axis).not.toBe(axis);
    expect(readAxisAngle({ axis: [0, 0, 0.0001], angleDeg: 90 })).toBeUndefined();
    expect(readAxisAngle({ axis: [0, 0, 1], angleDeg: 400 })).toBeUndefined();
    expect(readAxisAngle({ axis: [0, 0, 1], angleDeg: 100 }, 90)).toBeUndefined();
    expect(readAxisAngle("90° about z")).toBeUndefined();
    expect(readVector([1, 2, 3])).toEqual([1, 2, 3]);
    expect(readVector([1, 2, Number.NaN])).toBeUndefined();
  });

  it("makes the quaternion of a rotation in degrees", () => {
    const q = toQuaternion({ axis: [0, 0, 2], angleDeg: 90 });
    expect(q.equals(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2), 1e-15)).toBe(true);
  });
});
