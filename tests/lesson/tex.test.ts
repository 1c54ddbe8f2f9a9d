/** Every formula on the page parses with KaTeX in strict mode (texToHtml throws otherwise). */
import { describe, expect, it } from "vitest";
import { inlineMath } from "../../src/lesson/inline";
import { FORMULAS, type FormulaId, SECTIONS, WIDE_FORMULAS } from "../../src/lesson/sections";
import { en } from "../../src/lesson/text/en";
import { pl } from "../../src/lesson/text/pl";
import { texToHtml } from "../../src/ui/tex";

function strings(value: unknown): string[] {
  if (typeof value === "string") return [value];
  return Object.values(value as object).flatMap(strings);
}

describe("lesson TeX", () => {
  it.each(Object.entries(FORMULAS))("display formula %s parses", (_id, tex) => {
    expect(() => texToHtml(tex, true)).not.toThrow();
  });

  it("parses every inline $…$ in both languages", () => {
    let count = 0;
    for (const table of [pl, en]) {
      for (const text of strings(table)) {
        expect(text.split("$").length % 2, `unbalanced $ in ${JSON.stringify(text)}`).toBe(1);
        for (const tex of inlineMath(text)) {
          expect(() => texToHtml(tex, false), tex).not.toThrow();
          count++;
        }
      }
    }
    expect(count).toBeGreaterThan(200);
  });

  it("rejects TeX that does not parse, so the checks above can fail", () => {
    expect(() => texToHtml(String.raw`\frac{1}{`, true)).toThrow();
    expect(() => texToHtml(String.raw`\nosuchcommand`, false)).toThrow();
  });

  it("uses every formula exactly once on the page", () => {
    const used = SECTIONS.flatMap((section) =>
      section.body.flatMap((block) => (block.kind === "formula" ? [block.id] : [])),
    );
    expect([...used].sort()).toEqual((Object.keys(FORMULAS) as FormulaId[]).sort());
  });

  it("marks as wide only formulas that exist", () => {
    for (const id of WIDE_FORMULAS) expect(Object.keys(FORMULAS)).toContain(id);
  });
});
