/** describeError: a reader-facing sentence in Polish and in English for every error code. */
import { describe, expect, it } from "vitest";
import { describeError } from "../../src/i18n/errors";
import { LANGS } from "../../src/i18n/lang";
import { QuaternionError, type QuaternionErrorCode } from "../../src/math/errors";
import { fromEuler } from "../../src/math/euler-angles";
import { parseQuaternion } from "../../src/math/parse";
import { type EulerOrder, Quaternion } from "../../src/math/quaternion";
import { fromMatrix3 } from "../../src/math/rotation-matrix";

/** Every code, checked by the compiler: adding a code to errors.ts without one here is a type error. */
const EXAMPLES = {
  parse: () => parseQuaternion("1 + 2x"),
  "zero-quaternion": () => new Quaternion(0, 0, 0, 0).inverse(),
  "zero-axis": () => Quaternion.fromAxisAngle([0, 0, 0], 1),
  "non-finite": () => new Quaternion(Number.NaN, 0, 0, 0),
  "zero-vector": () => Quaternion.fromUnitVectors([0, 0, 0], [1, 0, 0]),
  "wrong-length": () => fromMatrix3([1, 0, 0, 0, 1, 0, 0, 0]),
  "not-orthonormal": () => fromMatrix3([2, 0, 0, 0, 1, 0, 0, 0, 1]),
  reflection: () => fromMatrix3([-1, 0, 0, 0, 1, 0, 0, 0, 1]),
  "unknown-order": () => fromEuler([0, 0, 0], "XXY" as EulerOrder),
} satisfies Record<QuaternionErrorCode, () => unknown>;

function thrown(action: () => unknown): QuaternionError {
  try {
    action();
  } catch (error) {
    if (error instanceof QuaternionError) return error;
    throw error;
  }
  throw new Error("expected a QuaternionError");
}

const POLISH = /[ąćęłńóśźż]/i;

describe("describeError", () => {
  for (const [code, action] of Object.entries(EXAMPLES)) {
    it(`has a Polish and an English sentence for "${code}"`, () => {
      const error = thrown(action);
      expect(error.code).toBe(code);
      const pl = describeError(error, "pl");
      const en = describeError(error, "en");
      for (const text of [pl, en]) {
        expect(typeof text).toBe("string");
        expect(text.length).toBeGreaterThan(10);
        expect(text).not.toContain("undefined");
        // Not the fallback for unknown errors, and not the developer message.
        expect(text).not.toBe(describeError(new Error("x"), "pl"));
        expect(text).not.toBe(describeError(new Error("x"), "en"));
        expect(text).not.toBe(error.message);
      }
      expect(pl).not.toBe(en);
      expect(pl).toMatch(POLISH);
      expect(en).not.toMatch(POLISH);
    });
  }

  it("each code gets its own sentence in each language", () => {
    for (const lang of LANGS) {
      const sentences = Object.values(EXAMPLES).map((action) => describeError(thrown(action), lang));
      expect(new Set(sentences).size).toBe(sentences.length);
    }
  });

  it("quotes the unreadable part of a parse error, in either language", () => {
    const error = thrown(() => parseQuaternion("[1, 2 + 3q]"));
    expect(error.detail).toBe("2");
    for (const lang of LANGS)
      expect(
        describeError(
          thrown(() => parseQuaternion("2 + 3q")),
          lang,
        ),
      ).toContain("q");
    expect(
      describeError(
        thrown(() => parseQuaternion("abc")),
        "pl",
      ),
    ).toContain("„abc”");
    expect(
      describeError(
        thrown(() => parseQuaternion("abc")),
        "en",
      ),
    ).toContain("“abc”");
  });

  it("says the text is empty or ends too early when there is no fragment", () => {
    expect(
      describeError(
        thrown(() => parseQuaternion("")),
        "pl",
      ),
    ).toMatch(/pusty/);
    expect(
      describeError(
        thrown(() => parseQuaternion("[1, 2i")),
        "en",
      ),
    ).toMatch(/empty or ends too early/);
  });

  it("has a generic sentence for anything that is not a QuaternionError", () => {
    const pl = describeError(new TypeError("boom"), "pl");
    const en = describeError("not even an error", "en");
    expect(pl).toMatch(POLISH);
    expect(en).toMatch(/could not be computed/);
    expect(pl).not.toContain("boom");
  });
});
