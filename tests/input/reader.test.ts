/**
 * The answer reader: every spelling of the lecture's notation a student might type, with
 * fractions and roots inside components, the tolerance, −q for rotations only, and
 * unreadable answers that say which part could not be read. Expected values come from the
 * Quaternion module (and its own notation reader) or from plain arithmetic, never from the
 * reader under test.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { checkAnswers, checkPart, TOLERANCE } from "../../src/exercises/check";
import { TEXT as EXERCISE_TEXT } from "../../src/exercises/text";
import type { PartSpec } from "../../src/exercises/types";
import { describeError } from "../../src/i18n/errors";
import {
  type AnswerShape,
  describeReadProblem,
  MAX_ANSWER_LENGTH,
  ReadError,
  readAnswer,
  readAs,
  readQuaternionText,
} from "../../src/input/reader";
import { parseQuaternion } from "../../src/math/parse";
import { Quaternion } from "../../src/math/quaternion";

const SHAPES: readonly AnswerShape[] = ["quaternion", "vector", "number", "row"];

function values(text: string, shape: AnswerShape): readonly number[] {
  const result = readAs(text, shape);
  if (!result.ok)
    throw new Error(`could not read ${JSON.stringify(text)}: ${describeReadProblem(result.problem, "en")}`);
  return result.values;
}

function problemOf(text: string, shape: AnswerShape = "quaternion") {
  const result = readAs(text, shape);
  if (result.ok) throw new Error(`${JSON.stringify(text)} was read as ${JSON.stringify(result.values)}`);
  return result.problem;
}

function expectClose(got: readonly number[], expected: readonly number[], eps = 1e-12): void {
  expect(got).toHaveLength(expected.length);
  got.forEach((g, n) => {
    expect(Math.abs(g - expected[n]), `component ${n}: ${g} vs ${expected[n]}`).toBeLessThanOrEqual(eps);
  });
}

function part(expected: readonly number[], shape: PartSpec["shape"], rotation = false): PartSpec {
  return { id: "p", shape, expected, rotation, labelTex: "q =", name: { en: "q", pl: "q" } };
}

describe("the lecture's notation", () => {
  it("reads every spelling of [1, 2i + 3j + 4k] as the same quaternion", () => {
    const forms = [
      "[1, 2i + 3j + 4k]",
      "1 + 2i + 3j + 4k",
      "1+2i+3j+4k",
      "  [ 1 ,2i+3j+4k ]  ",
      "[1, 4k + 2i + 3j]",
      "4k + 3j + 1 + 2i",
      "2i + 1 + 4k + 3j",
      "[1,2i+3j+4k]",
      "1 + 2*i + 3*j + 4*k",
      "1 + 2·i + 3 × j + 4k",
      "1 + 2I + 3J + 4K",
      "[1, (2, 3, 4)]",
    ];
    for (const form of forms) expect(values(form, "quaternion"), form).toEqual([1, 2, 3, 4]);
  });

  it("reads the Unicode minus and dashes as minus signs", () => {
    const expected = parseQuaternion("[2, -2i + 3j - 4k]").toArray();
    for (const form of ["[2, −2i + 3j − 4k]", "2 − 2i + 3j − 4k", "[2, –2i + 3j – 4k]", "2 - 2i + 3j - 4k"]) {
      expect(values(form, "quaternion"), form).toEqual(expected);
    }
  });

  it("agrees with the Quaternion module's own reader on everything that reader writes", () => {
    const component = fc.oneof(
      fc.integer({ min: -50, max: 50 }),
      fc.double({ min: -1000, max: 1000, noNaN: true, noDefaultInfinity: true }),
    );
    fc.assert(
      fc.property(fc.tuple(component, component, component, component), (c) => {
        const q = new Quaternion(c[0], c[1], c[2], c[3]);
        const read = values(q.toString(), "quaternion");
        // Exactly the same doubles (−0 aside: the reader does not keep the sign of zero).
        expect(read.map((x) => x + 0)).toEqual(q.toArray().map((x) => x + 0));
      }),
      { numRuns: 300 },
    );
  });

  it("takes missing terms as 0, [s, 0] as a zero vector part, and a bare unit as 1", () => {
    expect(values("[3, 0]", "quaternion")).toEqual([3, 0, 0, 0]);
    expect(values("3", "quaternion")).toEqual([3, 0, 0, 0]);
    expect(values("-k", "quaternion")).toEqual([0, 0, 0, -1]);
    expect(values("[0, j]", "quaternion")).toEqual([0, 0, 1, 0]);
    expect(values("i - j", "quaternion")).toEqual([0, 1, -1, 0]);
  });

  it("adds up repeated parts instead of refusing them", () => {
    expect(values("1/2 + 1/2 + i + i", "quaternion")).toEqual([1, 2, 0, 0]);
  });

  it("reads vectors as (x, y, z), [x, y, z] or the pure quaternion that carries them", () => {
    for (const form of ["(1, -2, 3)", "[1, -2, 3]", "( 1 ,−2, 3 )", "[0, i - 2j + 3k]", "i - 2j + 3k"]) {
      expect(values(form, "vector"), form).toEqual([1, -2, 3]);
    }
    expect(values("(2, 2, -3, 4)", "row")).toEqual([2, 2, -3, 4]);
  });

  it("reads plain numbers, and a quaternion with zero vector part as a number", () => {
    expect(values("-41", "number")).toEqual([-41]);
    expect(values("[5, 0]", "number")).toEqual([5]);
    expect(values(".5", "number")).toEqual([0.5]);
    expect(values("1e-3", "number")).toEqual([0.001]);
  });
});

describe("components are small expressions", () => {
  it("reads fractions", () => {
    expect(values("1/2", "number")).toEqual([0.5]);
    expect(values("-3/4", "number")).toEqual([-0.75]);
    expect(values("[1/2, -3/4i + 5/8j - k/4]", "quaternion")).toEqual([0.5, -0.75, 0.625, -0.25]);
    expect(values("(1/3, -2/3, 2/3)", "vector")).toEqual([1 / 3, -2 / 3, 2 / 3]);
  });

  it("reads roots written with √ or sqrt, with or without brackets", () => {
    const half = Math.sqrt(2) / 2;
    for (const form of ["√2/2", "sqrt(2)/2", "√(2)/2", "sqrt 2 / 2", "(√2)/2", "1/√2", "√(1/2)", "√0.5"]) {
      expectClose(values(form, "number"), [half], 1e-15);
    }
  });

  it("reads products with roots: 2√3, 2*√3, 3√2/4, √2/2 i", () => {
    expectClose(values("2√3", "number"), [2 * Math.sqrt(3)]);
    expectClose(values("2*√3", "number"), [2 * Math.sqrt(3)]);
    expectClose(values("3√2/4", "number"), [(3 * Math.sqrt(2)) / 4]);
    expectClose(values("-2√3i", "quaternion"), [0, -2 * Math.sqrt(3), 0, 0]);
    expectClose(values("√2/2 i", "quaternion"), [0, Math.SQRT1_2, 0, 0]);
    expectClose(values("i√3/2", "quaternion"), [0, Math.sqrt(3) / 2, 0, 0]);
  });

  it("reads a quarter turn about k as the module's quaternion for it", () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2).toArray();
    for (const form of [
      "[√2/2, √2/2k]",
      "√2/2 + √2/2 k",
      "[sqrt(2)/2, 0i + 0j + sqrt(2)/2 k]",
      "√2/2 (1 + k)",
      "1/√2 [1, k]",
    ]) {
      expectClose(values(form, "quaternion"), q, 1e-15);
    }
  });

  it("reads a number in front of a quaternion, as the lesson writes inverses", () => {
    const inverse = parseQuaternion("[2, -2i + 3j - 4k]").inverse().toArray();
    for (const form of [
      "1/33 [2, 2i - 3j + 4k]",
      "(1/33)(2 + 2i - 3j + 4k)",
      "[2/33, 2/33i - 3/33j + 4/33k]",
    ]) {
      expectClose(values(form, "quaternion"), inverse, 1e-15);
    }
    expectClose(
      values("1/√3 (1, 1, 1)", "vector"),
      [1, 1, 1].map((c) => c / Math.sqrt(3)),
      1e-15,
    );
  });

  it("reads products left to right, so 1/2√3 is ½·√3", () => {
    expectClose(values("1/2√3", "number"), [Math.sqrt(3) / 2]);
    expectClose(values("1/(2√3)", "number"), [1 / (2 * Math.sqrt(3))]);
  });

  it("reads powers of numbers and nested brackets", () => {
    expect(values("2^2 + 3²", "number")).toEqual([13]);
    expectClose(values("√(2^2 + 3^2 + 6^2)", "number"), [7]);
    expect(values("-(1 - 3)", "number")).toEqual([2]);
    expect(values("2^-1", "number")).toEqual([0.5]);
  });
});

describe("checking against the expected answer", () => {
  it("accepts answers within the tolerance and refuses those outside it", () => {
    const p = part([Math.SQRT1_2], "number");
    const check = (text: string) => checkPart(p, values(text, "number")).correct;
    expect(check("√2/2")).toBe(true);
    expect(check("0.7071")).toBe(true);
    expect(check("0.707")).toBe(true);
    expect(check("0.71")).toBe(false);
    expect(check("0.70")).toBe(false);
    // Relative above 1: 41 ± 0.041.
    const big = part([-41], "number");
    expect(checkPart(big, [-41 + 0.9 * TOLERANCE * 41]).correct).toBe(true);
    expect(checkPart(big, [-41 + 1.1 * TOLERANCE * 41]).correct).toBe(false);
  });

  it("does what its hint says: right within one thousandth, of the value above 1 (both edges)", () => {
    // The hint under every answer says "one thousandth" in both languages.
    expect(TOLERANCE).toBe(1e-3);
    expect(EXERCISE_TEXT.en.tolerance).toContain("within one thousandth of the exact value");
    expect(EXERCISE_TEXT.pl.tolerance).toContain("najwyżej o jedną tysięczną");
    // √45 = 6.7082…: right from 6.7015 to 6.7149, not 6.703 to 6.713 "to three places".
    const root = part([Math.sqrt(45)], "number");
    const at = (n: number) => checkPart(root, [n]).correct;
    expect(at(Math.sqrt(45) + 0.999 * TOLERANCE * Math.sqrt(45))).toBe(true);
    expect(at(Math.sqrt(45) - 0.999 * TOLERANCE * Math.sqrt(45))).toBe(true);
    expect(at(Math.sqrt(45) + 1.001 * TOLERANCE * Math.sqrt(45))).toBe(false);
    expect(at(Math.sqrt(45) - 1.001 * TOLERANCE * Math.sqrt(45))).toBe(false);
    // Below 1, one thousandth of 1: √2/2 = 0.70711 is right from 0.70611 to 0.70811.
    const half = part([Math.SQRT1_2], "number");
    expect(checkPart(half, [Math.SQRT1_2 + 0.999 * TOLERANCE]).correct).toBe(true);
    expect(checkPart(half, [Math.SQRT1_2 - 1.001 * TOLERANCE]).correct).toBe(false);
  });

  it("judges each component on its own", () => {
    const expected = parseQuaternion("[-41, -4i + 9j - 20k]").toArray();
    const verdict = checkPart(part(expected, "quaternion"), values("[-41, -4i + 8j - 20k]", "quaternion"));
    expect(verdict.correct).toBe(false);
    expect(verdict.components).toEqual([true, true, false, true]);
  });

  it("accepts −q for a rotation quaternion, and says it was −q", () => {
    const q = Quaternion.fromAxisAngle([1, 1, 1], (2 * Math.PI) / 3);
    const rotation = part(q.toArray(), "quaternion", true);
    const direct = checkPart(rotation, values("[1/2, 1/2i + 1/2j + 1/2k]", "quaternion"));
    expect(direct).toMatchObject({ correct: true, negated: false });
    const negated = checkPart(rotation, values("[-1/2, -1/2i - 1/2j - 1/2k]", "quaternion"));
    expect(negated).toMatchObject({ correct: true, negated: true });
    // −q with one slip: the components are judged against −q, so only the slip is wrong.
    const slip = checkPart(rotation, values("[-1/2, -1/2i + 1/2j - 1/2k]", "quaternion"));
    expect(slip.correct).toBe(false);
    expect(slip.components).toEqual([true, true, false, true]);
  });

  it("does not accept −q where the question is not a rotation", () => {
    const product = parseQuaternion("[2, -2i + 3j - 4k]").mul(parseQuaternion("[1, -2i + 5j - 6k]"));
    const p = part(product.toArray(), "quaternion");
    expect(checkPart(p, product.toArray()).correct).toBe(true);
    expect(checkPart(p, product.negate().toArray()).correct).toBe(false);
  });

  it("does not judge anything when one part cannot be read", () => {
    const parts = [
      { ...part([1, 0, 0, 0], "quaternion"), id: "a" },
      { ...part([1], "choice"), id: "b" },
    ];
    const outcome = checkAnswers(parts, { a: "[1, 0i + 0q]", b: true });
    expect(outcome.readable).toBe(false);
    if (!outcome.readable) {
      expect([...outcome.problems.keys()]).toEqual(["a"]);
    }
    const unchosen = checkAnswers(parts, { a: "1", b: undefined });
    expect(unchosen.readable).toBe(false);
    if (!unchosen.readable) expect(unchosen.problems.get("b")).toBe("choose");
    const fine = checkAnswers(parts, { a: "1", b: true });
    expect(fine.readable && fine.verdict.correct).toBe(true);
  });
});

describe("unreadable answers", () => {
  const cases: readonly [string, AnswerShape, string, string][] = [
    // text, shape, code, the fragment the message must name
    ["[1, 2i + 3q]", "quaternion", "unknown-word", "q"],
    ["1 + 2x", "quaternion", "unknown-word", "x"],
    ["Infinity", "number", "unknown-word", "Infinity"],
    ["NaN", "number", "unknown-word", "NaN"],
    ["<script>alert(1)</script>", "quaternion", "unexpected", "<script>alert(1)</script>"],
    ["[1, 2i", "quaternion", "unclosed", "["],
    ["(1, 2, 3", "vector", "unclosed", "("],
    ["1 + 2i)", "quaternion", "unmatched", ")"],
    ["2 +", "quaternion", "missing-term", "+"],
    ["√", "number", "missing-term", "√"],
    ["(1, , 2)", "vector", "missing-term", ","],
    ["ij", "quaternion", "quaternion-product", "ij"],
    ["(2i)(3j)", "quaternion", "quaternion-product", "(2i)(3j)"],
    ["1/i", "quaternion", "quaternion-divisor", "1/i"],
    ["1/0", "number", "division-by-zero", "1/0"],
    ["√-2", "number", "negative-root", "√-2"],
    ["√i", "number", "quaternion-root", "√i"],
    ["i^2", "quaternion", "quaternion-power", "i^2"],
    ["2^x", "number", "bad-exponent", "^x"],
    ["1e999", "number", "too-large", "1e999"],
    ["[2i, 3j]", "quaternion", "scalar-part", "2i"],
    ["[1, 2i + 3]", "quaternion", "vector-part", "2i + 3"],
    ["[5]", "quaternion", "bracket-form", "[5]"],
    ["1, 2, 3, 4", "quaternion", "unbracketed-list", "1, 2, 3, 4"],
    [" 0.5,-1,2 ", "vector", "unbracketed-list", "0.5,-1,2"],
    ["(1, i, 2)", "vector", "list-entry", "i"],
    ["2 3", "number", "unexpected", "3"],
    ["2,5", "number", "decimal-comma", "2,5"],
  ];

  for (const [text, shape, code, fragment] of cases) {
    it(`${JSON.stringify(text)}: ${code}, naming “${fragment}” in both languages`, () => {
      const problem = problemOf(text, shape);
      expect(problem.code).toBe(code);
      expect(problem.fragment).toBe(fragment);
      for (const lang of ["pl", "en"] as const) {
        const message = describeReadProblem(problem, lang);
        expect(message).toContain(code === "decimal-comma" ? "2.5" : fragment);
      }
    });
  }

  it("a list without brackets is told to put them on, and reads once it has them", () => {
    const problem = problemOf("0,0,0,0", "quaternion");
    expect(problem.code).toBe("unbracketed-list");
    expect(describeReadProblem(problem, "pl")).toBe("Listę liczb zapisujemy w nawiasach: [0,0,0,0].");
    expect(describeReadProblem(problem, "en")).toBe("A list of numbers goes in brackets: [0,0,0,0].");
    expect(readAs("[0,0,0,0]", "quaternion")).toMatchObject({ ok: true, values: [0, 0, 0, 0] });
    // One number alone is no list: "2" reads, "2,5" is a decimal comma.
    expect(readAs("2", "quaternion").ok).toBe(true);
    expect(problemOf("2,5", "quaternion").code).toBe("decimal-comma");
  });

  it("a decimal comma in a quaternion that does not read is named as such, with its first number", () => {
    for (const [text, fragment] of [
      ["[0,5, 0,5i + 0,5j + 0,5k]", "0,5"],
      ["1,5", "1,5"],
      ["[1,5, 0i+0j+0k]", "1,5"],
      ["[-2,25, i]", "-2,25"],
    ] as const) {
      const problem = problemOf(text, "quaternion");
      expect(problem, text).toMatchObject({ code: "decimal-comma", fragment });
      expect(describeReadProblem(problem, "pl")).toContain(
        `${fragment.replace(",", ".")} zamiast ${fragment}`,
      );
    }
    // Commas between digits that read (a list of four, [s, v]) are left as they read.
    expect(readAs("[1,0,0,0]", "quaternion")).toMatchObject({ ok: true, values: [1, 0, 0, 0] });
    expect(readAs("[1,2i]", "quaternion")).toMatchObject({ ok: true, values: [1, 2, 0, 0] });
    // A list of the wrong length is a wrong shape, not a decimal comma; nor is text that would
    // not read with decimal points either.
    expect(problemOf("[1,2,3]", "quaternion").code).toBe("expected-quaternion");
    expect(problemOf("[1,0,0,0", "quaternion").code).toBe("unclosed");
    expect(problemOf("(1,2,3", "vector").code).toBe("unclosed");
    expect(problemOf("[0.5,0.5i 0.5j 0.5k]", "quaternion").code).not.toBe("decimal-comma");
  });

  it("says what shape was expected when the answer reads but does not fit the question", () => {
    expect(problemOf("(1, 2)", "vector")).toMatchObject({ code: "wrong-count" });
    expect(describeReadProblem(problemOf("(1, 2)", "vector"), "en")).toContain("3");
    expect(problemOf("(1, 2, 3)", "quaternion").code).toBe("expected-quaternion");
    expect(problemOf("[1, 2, 3, 4, 5]", "quaternion").code).toBe("expected-quaternion");
    expect(problemOf("1 + i", "number").code).toBe("expected-number");
    expect(problemOf("[1, i]", "vector").code).toBe("expected-vector");
    expect(problemOf("7", "row").code).toBe("expected-row");
  });

  it("refuses empty, overlong and too deeply nested answers without reading them", () => {
    expect(problemOf("").code).toBe("empty");
    expect(problemOf("   ").code).toBe("empty");
    expect(problemOf("1+".repeat(MAX_ANSWER_LENGTH)).code).toBe("too-long");
    expect(problemOf(`${"(".repeat(100)}1${")".repeat(100)}`).code).toBe("too-deep");
    expect(problemOf(`${"√".repeat(120)}2`, "number").code).toBe("too-deep");
    // Signs are read in a loop, not recursively: many of them are fine.
    expect(values(`${"-".repeat(100)}1`, "number")).toEqual([1]);
  });

  it("writes messages in the page's language", () => {
    const problem = problemOf("[1, 2i + 3q]");
    expect(describeReadProblem(problem, "pl")).toBe("„q” nie jest liczbą ani jedną z jednostek i, j, k.");
    expect(describeReadProblem(problem, "en")).toBe("“q” is not a number or one of the units i, j, k.");
  });
});

describe("fuzz: any text gives a value or a message, never an exception", () => {
  const alphabet = [
    ..."0123456789.,+-−*/^²()[]√ ijkIJKsqrtxe∞<>&\"'\\|{}\n\t–·×",
    "sqrt",
    "√(",
    "[0, ",
    "1/",
    "e9",
    "Infinity",
  ];
  const text = fc.oneof(
    fc.string({ maxLength: 60 }),
    fc.array(fc.constantFrom(...alphabet), { maxLength: 40 }).map((pieces) => pieces.join("")),
    fc.string({ unit: "grapheme", maxLength: 30 }),
  );

  // Generous timeout: the machine running the tests may be busy; the property is what matters.
  it("over 2000 random strings, for every shape", { timeout: 60_000 }, () => {
    fc.assert(
      fc.property(text, (input) => {
        const raw = readAnswer(input);
        if (raw.ok) {
          const numbers =
            raw.value.type === "real"
              ? [raw.value.value]
              : raw.value.type === "list"
                ? raw.value.values
                : raw.value.q;
          expect(numbers.every(Number.isFinite)).toBe(true);
        }
        for (const shape of SHAPES) {
          const result = readAs(input, shape);
          if (result.ok) {
            expect(result.values.every(Number.isFinite)).toBe(true);
            expect(result.values).toHaveLength(shape === "vector" ? 3 : shape === "number" ? 1 : 4);
          } else {
            for (const lang of ["pl", "en"] as const) {
              const message = describeReadProblem(result.problem, lang);
              expect(typeof message).toBe("string");
              expect(message.length).toBeGreaterThan(5);
            }
          }
        }
      }),
      { numRuns: 2000 },
    );
  });
});

describe("fields and addresses", () => {
  it("read a quaternion in every form an answer may take, and the four components [s, x, y, z]", () => {
    expect(readQuaternionText("[3, 1, -2, 1]")).toEqual([3, 1, -2, 1]);
    expect(readQuaternionText("[1/2, √2 i]")).toEqual([0.5, Math.SQRT2, 0, 0]);
    expect(readQuaternionText("3 + i - 2j + k")).toEqual([3, 1, -2, 1]);
    expect(readQuaternionText("[2, -2i + 3j - 4k]")).toEqual([2, -2, 3, -4]);
    expect(readQuaternionText("−0.5")).toEqual([-0.5, 0, 0, 0]);
  });

  it("throw a ReadError that describeError words for a field, in each language", () => {
    const problem = (text: string): ReadError => {
      try {
        readQuaternionText(text);
      } catch (error) {
        if (error instanceof ReadError) return error;
      }
      throw new Error(`${text} was read`);
    };
    expect(describeError(problem(""), "en")).toBe("Type a quaternion, e.g. [2, -2i + 3j - 4k].");
    expect(describeError(problem(""), "pl")).toBe("Wpisz kwaternion, np. [2, -2i + 3j - 4k].");
    expect(describeError(problem("[1, 2"), "pl")).toBe("Nawias „[” nie został zamknięty.");
    expect(describeError(problem("2 +"), "en")).toMatch(/^Something is missing/);
    expect(describeError(problem("1e400"), "en")).toBe(
      "“1e400” is too large: each number can be at most 1,000,000,000 in size.",
    );
    expect(describeError(problem("<b>"), "en")).toBe(
      "Cannot read a quaternion at “<b>”. Expected e.g. [2, -2i + 3j - 4k] or 2 - 2i + 3j - 4k.",
    );
    expect(describeError(problem("(1, 2, 3)"), "pl")).toMatch(/^Tu oczekiwany jest kwaternion/);
  });
});
