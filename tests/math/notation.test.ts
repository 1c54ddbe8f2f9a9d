/**
 * Reading and writing the lecture's notation (src/math/parse.ts and src/math/notation.ts),
 * through parseQuaternion and toString, and the rounded form for the screen.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  formatComponents,
  formatRounded,
  formatVector,
  roundedNumber,
  signedTerms,
  texNumber,
  tinyNumber,
} from "../../src/math/notation";
import { parseComponents, parseQuaternion } from "../../src/math/parse";
import { Quaternion } from "../../src/math/quaternion";
import { expectQuaternionError } from "../test-utils";

const parsed = (text: string) => parseQuaternion(text).toArray();

describe("parse reads the lecture's forms", () => {
  const cases: [string, number[]][] = [
    // The slides' scalar–vector form
    ["[2, -2i + 3j - 4k]", [2, -2, 3, -4]],
    ["[1, -2i + 5j - 6k]", [1, -2, 5, -6]],
    ["[-41, -4i + 9j - 20k]", [-41, -4, 9, -20]],
    // Terms in any order, some left out
    ["[2, -4k + 3j - 2i]", [2, -2, 3, -4]],
    ["[0.5, 3j]", [0.5, 0, 3, 0]],
    ["[-1, k]", [-1, 0, 0, 1]],
    // [s, 0]: the zero vector part
    ["[2, 0]", [2, 0, 0, 0]],
    ["[-1.5, 0]", [-1.5, 0, 0, 0]],
    ["[ 7 ,0 ]", [7, 0, 0, 0]],
    // Hamilton's sum, any order, any term left out
    ["2 - 2i + 3j - 4k", [2, -2, 3, -4]],
    ["-4k + 3j + 2 - 2i", [2, -2, 3, -4]],
    ["3j - 2", [-2, 0, 3, 0]],
    ["5", [5, 0, 0, 0]],
    ["-5", [-5, 0, 0, 0]],
    ["+5", [5, 0, 0, 0]],
    // Bare units: the coefficient 1
    ["i", [0, 1, 0, 0]],
    ["-j", [0, 0, -1, 0]],
    ["k", [0, 0, 0, 1]],
    ["1 + i + j + k", [1, 1, 1, 1]],
    ["[0, i - j + k]", [0, 1, -1, 1]],
    // A * between number and unit
    ["2*i", [0, 2, 0, 0]],
    ["1 + 2 * j - 0.5*k", [1, 0, 2, -0.5]],
    ["[3, 2*i]", [3, 2, 0, 0]],
    // Unicode minus and en dash
    ["[2, −2i + 3j − 4k]", [2, -2, 3, -4]],
    ["−1 − i", [-1, -1, 0, 0]],
    ["[–3, –k]", [-3, 0, 0, -1]],
    // Free spacing, tabs and newlines
    ["  [ 2 ,-2i+3j  -   4 k ]  ", [2, -2, 3, -4]],
    ["2-2i+3j-4k", [2, -2, 3, -4]],
    ["\t1\n+\t2 i", [1, 2, 0, 0]],
    ["- 3 -  2 j", [-3, 0, -2, 0]],
    // Number forms
    ["1e-7 + 1.5E+21i", [1e-7, 1.5e21, 0, 0]],
    [".5j", [0, 0, 0.5, 0]],
    ["[3., 2.25e2k]", [3, 0, 0, 225]],
    ["[1E3, 1e-3i]", [1000, 0.001, 0, 0]],
    ["0.1 + 0.2i", [0.1, 0.2, 0, 0]],
  ];
  for (const [text, expected] of cases) {
    it(JSON.stringify(text), () => {
      expect(parsed(text)).toEqual(expected);
      expect(parseComponents(text)).toEqual(expected);
    });
  }

  it("keeps a negative zero", () => {
    expect(Object.is(parseQuaternion("-0").s, -0)).toBe(true);
    expect(Object.is(parseQuaternion("[1, -0i + 0j - 0k]").x, -0)).toBe(true);
    expect(Object.is(parseQuaternion("[1, -0i + 0j - 0k]").y, 0)).toBe(true);
    expect(Object.is(parseQuaternion("[1, -0i + 0j - 0k]").z, -0)).toBe(true);
  });
});

describe("parse refuses everything else, naming the unreadable part", () => {
  // [text, the detail (the part that could not be read)]
  const bad: [string, string][] = [
    ["", ""],
    ["   ", ""],
    ["[1, 2", "2"],
    ["1 + 2x", "x"],
    ["2i + 3i", "3i"],
    ["[1, 2 + 3i]", "2"],
    ["abc", "abc"],
    ["<script>alert(1)</script>", "<script>aler"],
    ["1e400", "1e400"],
    ["-1e400j", "1e400"],
    ["NaN", "NaN"],
    ["Infinity", "Infinity"],
    ["-Infinity", "Infinity"],
    ["]1, 2i[", "]1,"],
    ["[1, 2i", ""],
    ["[1, 2i]]", "]"],
    ["[1 2i]", "2i]"],
    ["[1, ]", "]"],
    ["[, 2i]", ","],
    ["[[1, 2i]]", "[1,"],
    ["1 + 2 + 3i", "2"],
    ["[1, 2i] + 3", "+"],
    ["2 3i", "3i"],
    ["ij", "ij"],
    ["2*", ""],
    ["2 * 3", "3"],
    ["i2", "2"],
    ["1 ++ 2i", "+"],
    ["1,5", ",5"],
    ["0x10", "x"],
  ];
  for (const [text, detail] of bad) {
    it(JSON.stringify(text), () => {
      const error = expectQuaternionError(() => parseQuaternion(text), "parse", detail);
      expect(error.message).toContain(detail === "" ? "" : `"${detail}"`);
      expect(typeof error.position).toBe("number");
      if (detail !== "") expect(text.slice(error.position).trimStart().startsWith(detail)).toBe(true);
    });
  }

  it("an empty text says so", () => {
    expectQuaternionError(() => parseQuaternion(""), "parse", "", ["empty"]);
  });

  it("text that ends too early says where", () => {
    expectQuaternionError(() => parseQuaternion("[1, 2i"), "parse", "", [
      "missing the closing ]",
      "at the end",
    ]);
  });

  it("each part may appear once", () => {
    expectQuaternionError(() => parseQuaternion("1 + 2"), "parse", "2", ["scalar part is given twice"]);
    expectQuaternionError(() => parseQuaternion("[1, k - 2k]"), "parse", "2k", ["k part is given twice"]);
  });

  it("quotes long input shortened, with the position", () => {
    const long = `${"1 + ".repeat(30)}x`;
    const error = expectQuaternionError(() => parseQuaternion(long), "parse", "1");
    expect(error.message).toContain("…");
    expect(error.message).toContain("position 5");
  });

  it("quotes a long unreadable part shortened too", () => {
    // A number too long to be a double's exact digits, so the reader names all of it.
    const digits = "1".repeat(5000);
    for (const text of [`[2, ${digits}i`, `[2, 3i + ${digits}]`]) {
      const error = expectQuaternionError(() => parseQuaternion(text), "parse", /^1+…$/);
      expect(error.message.length, text.slice(0, 12)).toBeLessThan(160);
      expect(error.detail.length).toBeLessThanOrEqual(25);
    }
  });

  it("never treats the input as anything but text", () => {
    const error = expectQuaternionError(
      () => parseQuaternion("<img src=x onerror=alert(1)>"),
      "parse",
      "<img",
    );
    expect(error.position).toBe(0);
  });
});

describe("toString writes the lecture's notation", () => {
  it("[s, xi + yj + zk] with every term shown", () => {
    expect(new Quaternion(2, -2, 3, -4).toString()).toBe("[2, -2i + 3j - 4k]");
    expect(new Quaternion(1, 0, 0, 0).toString()).toBe("[1, 0i + 0j + 0k]");
    expect(new Quaternion(0.5, 1e-7, -1.5e21, 0.1).toString()).toBe("[0.5, 1e-7i - 1.5e+21j + 0.1k]");
    expect(new Quaternion(-0, -0, -0, 0).toString()).toBe("[-0, -0i - 0j + 0k]");
    expect(formatComponents(2, -2, 3, -4)).toBe("[2, -2i + 3j - 4k]");
  });
});

describe("parse(format(q)) round-trips exactly", () => {
  const same = (a: number, b: number) => Object.is(a, b);

  it("for arbitrary finite doubles, −0 included", () => {
    const double = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(double, double, double, double, (s, x, y, z) => {
        const q = new Quaternion(s, x, y, z);
        const back = parseQuaternion(q.toString());
        expect([back.s, back.x, back.y, back.z].every((c, n) => same(c, [s, x, y, z][n]))).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });

  it("for the hard cases", () => {
    const values = [
      -0,
      0,
      1e-300,
      -1e-300,
      1.5e21,
      -1.5e21,
      5e-324,
      -5e-324,
      Number.MAX_VALUE,
      -Number.MAX_VALUE,
      Number.EPSILON,
      0.1 + 0.2,
      1 / 3,
      123456789012345680000,
      2 ** 53 + 2,
    ];
    for (const v of values) {
      for (let n = 0; n < 4; n++) {
        const c = [1, 2, 3, 4];
        c[n] = v;
        const back = parseQuaternion(new Quaternion(c[0], c[1], c[2], c[3]).toString()).toArray();
        expect(
          back.every((b, m) => same(b, c[m])),
          `${v} at ${n}: ${back}`,
        ).toBe(true);
      }
    }
  });
});

describe("formatRounded and roundedNumber, for the screen", () => {
  it("round to at most `digits` decimals and drop trailing zeros", () => {
    expect(roundedNumber(Math.SQRT1_2)).toBe("0.707");
    expect(roundedNumber(1.23456, 2)).toBe("1.23");
    expect(roundedNumber(1.2)).toBe("1.2");
    expect(roundedNumber(10)).toBe("10");
    expect(roundedNumber(-1.9999)).toBe("-2");
    expect(roundedNumber(2.5, 0)).toBe("3");
    expect(roundedNumber(0.0005)).toBe("0.001");
    expect(roundedNumber(123.4567)).toBe("123.457");
  });

  it("never write -0", () => {
    expect(roundedNumber(-0)).toBe("0");
    expect(roundedNumber(-0.0001)).toBe("0");
    expect(roundedNumber(-0.0004, 3)).toBe("0");
    expect(roundedNumber(-0.04, 1)).toBe("0");
    expect(roundedNumber(-1e-300)).toBe("0");
  });

  it("are within half a unit of the last digit, and never -0 (random values)", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.integer({ min: 0, max: 6 }),
        (n, digits) => {
          const text = roundedNumber(n, digits);
          expect(text).not.toBe("-0");
          expect(text).toMatch(/^-?\d+(\.\d*[1-9])?$/);
          expect(Math.abs(Number(text) - n)).toBeLessThanOrEqual(0.5 * 10 ** -digits * (1 + 1e-9) + 1e-9);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it("formatRounded writes [s, xi + yj + zk] with the signs between terms", () => {
    expect(formatRounded(Math.SQRT1_2, 0, -0.00001, Math.SQRT1_2)).toBe("[0.707, 0i + 0j + 0.707k]");
    expect(formatRounded(2, -2, 3, -4)).toBe("[2, -2i + 3j - 4k]");
    expect(formatRounded(-0.0004, -0.0004, -0.0004, -0.0004)).toBe("[0, 0i + 0j + 0k]");
    expect(formatRounded(1 / 3, -2 / 3, 0.5, -0.25, 1)).toBe("[0.3, -0.7i + 0.5j - 0.3k]");
  });

  it("formatRounded output reads back within half a unit of the last digit", () => {
    const c = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(c, c, c, c, (s, x, y, z) => {
        const text = formatRounded(s, x, y, z);
        expect(text).not.toMatch(/(^|[^\d.e])-0(?![.\d])/);
        const back = parseQuaternion(text).toArray();
        back.forEach((b, n) => {
          expect(Math.abs(b - [s, x, y, z][n])).toBeLessThanOrEqual(0.0005 + 1e-12);
        });
      }),
      { numRuns: 1000 },
    );
  });
});

describe("the writers", () => {
  it("join terms with their signs, every term present, whatever writes each number", () => {
    const units = ["i", "j", "k"];
    expect(signedTerms([-2, 3, -4], units, String)).toBe("-2i + 3j - 4k");
    expect(signedTerms([0, -0.5, 0], units, String)).toBe("0i - 0.5j + 0k");
    expect(signedTerms([0.5, 2, 3], units, (n) => `\\frac{${n}}{7}`)).toBe(
      "\\frac{0.5}{7}i + \\frac{2}{7}j + \\frac{3}{7}k",
    );
  });

  it("write a coefficient shown as 1 as the unit alone, as the lecture does (i - 2j + k)", () => {
    const units = ["i", "j", "k"];
    expect(signedTerms([1, -2, 1], units, String)).toBe("i - 2j + k");
    expect(signedTerms([-1, 0, -1], units, String)).toBe("-i + 0j - k");
    // What decides is the number as shown: 0.9999 rounded to three decimals is 1.
    expect(signedTerms([0.9999, 1.0004, -0.99995], units, (n) => roundedNumber(n, 3))).toBe("i + j - k");
    expect(signedTerms([1.5, 10, -11], units, String)).toBe("1.5i + 10j - 11k");
    expect(formatComponents(0, 1, -1, 0)).toBe("[0, i - j + 0k]");
    expect(formatRounded(0.5, 1, -1, 0.5)).toBe("[0.5, i - j + 0.5k]");
  });

  it("read back what they write, coefficients of 1 included", () => {
    fc.assert(
      fc.property(
        fc.constantFrom(-1, 0, 1, 2, -0.5),
        fc.constantFrom(-1, 0, 1, 3),
        fc.constantFrom(-1, 1, 0.25),
        (x, y, z) => {
          expect(parseComponents(formatComponents(1, x, y, z))).toEqual([1, x, y, z]);
        },
      ),
    );
  });

  it("write a vector and a number rounded, in plain text and TeX", () => {
    expect(formatVector([Math.SQRT1_2, -0.00001, 1])).toBe("(0.707, 0, 1)");
    expect(formatVector([1.25, 2, 3], 1)).toBe("(1.3, 2, 3)");
    expect(texNumber(-0.0001)).toBe("0");
  });
});

describe("tinyNumber: a difference that is rounding, as a power of ten", () => {
  it("writes two significant digits, a decimal point in either language and a superscript exponent", () => {
    expect(tinyNumber(2.2e-16)).toBe("2.2 × 10⁻¹⁶");
    expect(tinyNumber(9.96e-17)).toBe("1.0 × 10⁻¹⁶");
    expect(tinyNumber(3.4e5)).toBe("3.4 × 10⁵");
    expect(tinyNumber(0)).toBe("0");
  });

  it("reads back within the rounding of two digits, for any positive double", () => {
    const read = (text: string): number => {
      const digits: Record<string, string> = { "⁻": "-", "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4" };
      Object.assign(digits, { "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8", "⁹": "9" });
      const [mantissa, power] = text.split(" × 10");
      const exponent = [...(power ?? "")].map((c) => digits[c]).join("");
      return Number(`${mantissa}e${exponent}`);
    };
    fc.assert(
      fc.property(fc.double({ min: 1e-300, max: 1e300, noNaN: true }), (n) => {
        const written = tinyNumber(n);
        expect(written).toMatch(/^\d\.\d × 10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+$/);
        expect(Math.abs(read(written) - n) / n).toBeLessThanOrEqual(0.051);
      }),
    );
  });
});
