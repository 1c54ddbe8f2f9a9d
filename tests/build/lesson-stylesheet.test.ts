/**
 * What a lesson page links of KaTeX's stylesheet, and the classes that stand for KaTeX's
 * inline styles (build/katex-stylesheet.ts, build/lesson-markup.ts). The oracle for "this rule
 * can apply" is happy-dom's selector engine, run over formulas KaTeX renders here.
 */
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import fc from "fast-check";
import { Window } from "happy-dom";
import katex from "katex";
import { describe, expect, it } from "vitest";
import { subsetStylesheet, woff2Only } from "../../build/katex-stylesheet";
import { classesIn, styleClasses, styleClassRules, withStyleClasses } from "../../build/lesson-markup";
import { compactMath } from "../../src/ui/tex";

const KATEX_CSS = readFileSync(createRequire(import.meta.url).resolve("katex/dist/katex.min.css"), "utf8");

// Formulas with the structures the lesson uses: fractions, roots, accents, matrices, sub- and
// superscripts, bold vectors, big brackets, aligned steps.
const FORMULAS = [
  String.raw`q = [s, \mathbf{v}] = s + xi + yj + zk`,
  String.raw`q^{-1} = \frac{q^*}{\lVert q \rVert^2}`,
  String.raw`\sqrt{s^2 + x^2 + y^2 + z^2}`,
  String.raw`\hat{\mathbf{n}} = \frac{\mathbf{v}}{\lVert \mathbf{v} \rVert}`,
  String.raw`\begin{bmatrix} 1 - 2(y^2+z^2) & 2(xy - sz) \\ 2(xy + sz) & 1 \end{bmatrix}`,
  String.raw`\begin{aligned} q_1 q_2 &= [s_1 s_2 - \mathbf{v}_1 \cdot \mathbf{v}_2,\ s_1\mathbf{v}_2] \\ &\approx 0.707 \end{aligned}`,
  String.raw`\left( \cos\tfrac{\theta}{2},\ \sin\tfrac{\theta}{2}\,\mathbf{n} \right)`,
  String.raw`\vec{p}\,' = q\,p\,q^{-1}, \quad \theta \in [0, 2\pi)`,
];

const rendered = FORMULAS.map((tex, i) =>
  compactMath(katex.renderToString(tex, { throwOnError: true, displayMode: i % 2 === 0 })),
);

function documentOf(html: string) {
  const window = new Window();
  window.document.body.innerHTML = html;
  return window.document;
}

/** The selectors of each plain rule (not at-rules), with pseudo-elements taken off for matching. */
function selectorsOf(css: string): string[] {
  return [...css.replace(/@font-face\{[^}]*\}/g, "").matchAll(/([^{}]+)\{[^}]*\}/g)].flatMap(([, list]) =>
    list.split(",").map((selector) => selector.trim()),
  );
}

const matchable = (selector: string) => selector.replace(/::?(before|after)\b/g, "");

describe("the lesson's subset of KaTeX's stylesheet", () => {
  const page = rendered.join("\n");
  const subset = subsetStylesheet(KATEX_CSS, classesIn(page));
  const kept = new Set(selectorsOf(subset));

  it("keeps every rule of KaTeX's that applies to an element of the page", () => {
    const document = documentOf(page);
    const applying = selectorsOf(KATEX_CSS).filter(
      (selector) => document.querySelector(matchable(selector)) !== null,
    );
    expect(applying.length).toBeGreaterThan(40);
    expect(applying.filter((selector) => !kept.has(selector))).toEqual([]);
  });

  it("leaves out rules for what the page does not have", () => {
    expect(subset.length).toBeLessThan(KATEX_CSS.length / 2);
    // \boxed, \cancel and the script fonts are not in these formulas.
    for (const name of ["boxpad", "cancel-pad", "mathscr"]) expect(subset).not.toContain(`.${name}`);
  });

  it("keeps a selector whose class stands inside :not(), which the element must not have", () => {
    expect(subset).toContain(".accent-body:not(.accent-full)");
  });

  it("keeps the font faces of the families its rules name, and only those", () => {
    const families = new Set([...subset.matchAll(/font-family:"?(KaTeX_\w+)/g)].map(([, family]) => family));
    expect(families).toContain("KaTeX_Main");
    expect(families).toContain("KaTeX_Math");
    expect(families).not.toContain("KaTeX_Fraktur");
    expect(families).not.toContain("KaTeX_Typewriter");
  });

  it("keeps only what applies, on small stylesheets of its own", () => {
    const css = [
      "@font-face{font-family:KaTeX_A;src:url(a.woff2)}",
      "@font-face{font-family:KaTeX_B;src:url(b.woff2)}",
      ".x .y{font-family:KaTeX_A}",
      ".x .z,.w{color:red}",
      "@media print{.z{color:blue}}",
    ].join("");
    expect(subsetStylesheet(css, new Set(["x", "y"]))).toBe(
      [
        "@font-face{font-family:KaTeX_A;src:url(a.woff2)}",
        ".x .y{font-family:KaTeX_A}",
        "@media print{.z{color:blue}}",
      ].join("\n"),
    );
    expect(subsetStylesheet(css, new Set(["w"]))).toBe(
      [".w{color:red}", "@media print{.z{color:blue}}"].join("\n"),
    );
    expect(() => subsetStylesheet(".a{color:red", new Set())).toThrow(/flat list/);
  });

  it("keeps the fonts as woff2 alone", () => {
    const fonts = woff2Only(KATEX_CSS);
    expect(fonts).toContain('format("woff2")');
    expect(fonts).not.toMatch(/\.woff\)|\.ttf\)/);
    expect(() => woff2Only(fonts)).toThrow(/changed/);
  });
});

describe("classes for KaTeX's inline styles", () => {
  /** The inverse of withStyleClasses, written out here: each class back to its inline style. */
  function inlineAgain(html: string, classes: ReadonlyMap<string, string>): string {
    const styleOf = new Map([...classes].map(([style, name]) => [name, style]));
    return html.replace(/<span class="([^"]*)"([^>]*)>/g, (span, list: string, rest: string) => {
      const names = list.split(" ");
      const style = names.map((name) => styleOf.get(name)).find((found) => found !== undefined);
      if (style === undefined) return span;
      const others = names.filter((name) => !styleOf.has(name));
      const kept = others.length > 0 ? ` class="${others.join(" ")}"` : "";
      return `<span${kept} style="${style}"${rest}>`;
    });
  }

  it("changes nothing but the style attributes it names", () => {
    const classes = styleClasses(rendered, 2);
    expect(classes.size).toBeGreaterThan(5);
    for (const html of rendered) {
      const compact = withStyleClasses(html, classes);
      expect(compact.length).toBeLessThan(html.length);
      expect(inlineAgain(compact, classes)).toBe(html);
    }
  });

  it("names the most used style first, with names no page uses", () => {
    const pages = [
      '<span class="k0" style="top:1em;"></span><span style="top:1em;"></span><span style="top:1em;"></span>',
      '<span style="left:2em;"></span><span style="left:2em;"></span><span style="left:3em;"></span>',
    ];
    const classes = styleClasses(pages, 2);
    expect([...classes]).toEqual([
      ["top:1em;", "k1"],
      ["left:2em;", "k2"],
    ]);
    expect(withStyleClasses(pages[0], classes)).toBe(
      '<span class="k0 k1"></span><span class="k1"></span><span class="k1"></span>',
    );
  });

  it("leaves alone a style that would read differently in a stylesheet", () => {
    const quoted = '<span style="font-family:&quot;A&quot;;"></span>';
    expect(styleClasses([quoted, quoted, quoted], 2).size).toBe(0);
  });

  it("writes each class's declarations as important", () => {
    const rules = styleClassRules(new Map([["top:-3.063em;margin-right:0.05em;", "k7"]]));
    expect(rules).toBe(".katex .k7{top:-3.063em!important;margin-right:0.05em!important}");
  });

  it("never drops or invents a span, for any mix of styled spans", () => {
    const span = fc
      .tuple(
        fc.option(fc.constantFrom("mord", "vlist", "pstrut mspace")),
        fc.constantFrom("top:1em;", "height:2em;", "left:0;"),
      )
      .map(([list, style]) => `<span${list ? ` class="${list}"` : ""} style="${style}"></span>`);
    fc.assert(
      fc.property(fc.array(span, { maxLength: 30 }), (spans) => {
        const html = spans.join("");
        const classes = styleClasses([html], 1);
        const compact = withStyleClasses(html, classes);
        expect(compact.match(/<span/g)?.length ?? 0).toBe(spans.length);
        expect(compact).not.toContain("style=");
        expect(inlineAgain(compact, classes)).toBe(html);
      }),
    );
  });
});
