/**
 * Colours in formulas: a class the theme's CSS colours (light and dark), never a literal colour,
 * and no other HTML extension gets through.
 */
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { TEX_COLOURS, templateToHtml, texColour, texToHtml } from "../../src/ui/tex";

describe("formulas in the site's colours", () => {
  it("wrap the coloured part in a class of base.css, with no colour of their own", () => {
    const html = texToHtml(texColour("term-scalar", "s_a s_b"));
    expect(html).toContain('class="enclosing tex-term-scalar"');
    expect(html).not.toMatch(/color:/);
    expect(templateToHtml(texColour("error", String.raw`\boxed{0}`))).toContain("tex-error");
  });

  it("each colour a formula may name has its rule in base.css, with a variable for both themes", () => {
    const css = readFileSync(new URL("../../src/styles/base.css", import.meta.url), "utf8");
    for (const name of TEX_COLOURS) {
      expect(css, name).toMatch(new RegExp(`\\.katex \\.tex-${name} \\{[^}]*var\\(--${name}\\)`));
      expect(css, name).toMatch(new RegExp(`--${name}: light-dark\\(`));
    }
  });

  it("fail on any other class or HTML extension, instead of showing red text", () => {
    expect(() => texToHtml(String.raw`\htmlClass{evil}{x}`)).toThrow(/not allowed/);
    expect(() => texToHtml(String.raw`\htmlData{slot=a}{0}`)).toThrow(/not allowed/);
    expect(() => texToHtml(String.raw`\href{https://example.com}{x}`)).toThrow(/not allowed/);
    expect(templateToHtml(String.raw`\htmlData{slot=a}{0}`)).toContain('data-slot="a"');
  });
});
