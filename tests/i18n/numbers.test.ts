import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { proseNumber, tinyNumber } from "../../src/i18n/numbers";

/** Polish groups with a no-break space; compare with plain spaces. */
const spaced = (text: string): string => text.replace(/\s/g, " ");

describe("proseNumber: a number in a sentence, as each language writes it", () => {
  it("groups thousands and marks decimals the language's way", () => {
    expect(spaced(proseNumber(5_000_000, "pl"))).toBe("5 000 000");
    expect(proseNumber(5_000_000, "en")).toBe("5,000,000");
    expect(proseNumber(0.002, "pl", { significant: 6 })).toBe("0,002");
    expect(proseNumber(0.002, "en", { significant: 6 })).toBe("0.002");
  });

  it("writes exactly the decimals asked for, rounding", () => {
    expect(proseNumber(2, "pl", { decimals: 2 })).toBe("2,00");
    expect(proseNumber(12.345, "en", { decimals: 1 })).toBe("12.3");
  });
});

describe("tinyNumber: a difference that is rounding, as a power of ten", () => {
  it("writes two significant digits, the language's decimal mark and a superscript exponent", () => {
    expect(tinyNumber(2.2e-16, "en")).toBe("2.2 × 10⁻¹⁶");
    expect(tinyNumber(2.2e-16, "pl")).toBe("2,2 × 10⁻¹⁶");
    expect(tinyNumber(3.4e5, "en")).toBe("3.4 × 10⁵");
    expect(tinyNumber(0, "pl")).toBe("0");
  });

  it("reads back within the rounding of two digits, for any positive double", () => {
    const read = (text: string): number => {
      const digits: Record<string, string> = { "⁻": "-", "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4" };
      Object.assign(digits, { "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8", "⁹": "9" });
      const [mantissa, power] = text.split(" × 10");
      const exponent = [...(power ?? "")].map((c) => digits[c]).join("");
      return Number(`${mantissa?.replace(",", ".")}e${exponent}`);
    };
    fc.assert(
      fc.property(
        fc.double({ min: 1e-300, max: 1e300, noNaN: true }),
        fc.constantFrom("pl", "en"),
        (n, lang) => {
          const written = tinyNumber(n, lang as "pl" | "en");
          expect(written).toMatch(/^\d[.,]\d × 10⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+$/);
          expect(Math.abs(read(written) - n) / n).toBeLessThanOrEqual(0.051);
        },
      ),
    );
  });
});
