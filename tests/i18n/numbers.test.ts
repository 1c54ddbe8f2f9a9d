import { describe, expect, it } from "vitest";
import { proseNumber } from "../../src/i18n/numbers";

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
