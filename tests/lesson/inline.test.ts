/** The inline markup and the escaper, against hostile strings. */
import fc from "fast-check";
import { Window } from "happy-dom";
import { afterAll, describe, expect, it } from "vitest";
import { escapeHtml, inlineToHtml, typeset } from "../../src/lesson/inline";

const window = new Window();
const document = window.document;
afterAll(() => window.happyDOM.close());

/** Parses an HTML fragment the way a browser would. */
function fragment(html: string) {
  const div = document.createElement("div");
  div.innerHTML = html;
  return div;
}

const HOSTILE = [
  "<script>alert(1)</script>",
  '"><img src=x onerror=alert(1)>',
  "' onmouseover='alert(1)",
  "&amp; &lt; &#60; &",
  "</p><p>",
  "<!-- comment -->",
  "a < b && c > d",
];

describe("escapeHtml", () => {
  it.each(HOSTILE)("keeps %s as text in element content", (text) => {
    const div = fragment(escapeHtml(text));
    expect(div.children.length).toBe(0);
    expect(div.textContent).toBe(text);
  });

  it("round-trips any string through element content and both kinds of attribute quotes", () => {
    fc.assert(
      // NUL and CR are normalised by HTML parsers themselves (and never occur in the lesson).
      fc.property(
        fc.string({ unit: "binary" }).filter((text) => !/[\0\r]/.test(text)),
        (text) => {
          expect(fragment(escapeHtml(text)).textContent).toBe(text);
          const double = fragment(`<a title="${escapeHtml(text)}"></a>`).firstElementChild;
          const single = fragment(`<a title='${escapeHtml(text)}'></a>`).firstElementChild;
          expect(double?.getAttribute("title")).toBe(text);
          expect(single?.getAttribute("title")).toBe(text);
        },
      ),
    );
  });
});

describe("inlineToHtml", () => {
  it.each(HOSTILE)("escapes %s and creates no elements from it", (text) => {
    const div = fragment(inlineToHtml(text));
    expect(div.querySelectorAll("*").length).toBe(0);
    expect(div.textContent).toBe(text);
  });

  it("makes <strong> and <em> from ** and *, escaping what is inside", () => {
    const div = fragment(inlineToHtml("**<b>bold</b>** and *<i>it</i>* & more"));
    expect(div.querySelectorAll("b, i").length).toBe(0);
    expect(div.querySelector("strong")?.textContent).toBe("<b>bold</b>");
    expect(div.querySelector("em")?.textContent).toBe("<i>it</i>");
    expect(div.textContent).toBe("<b>bold</b> and <i>it</i> & more");
  });

  it("nests emphasis properly", () => {
    const div = fragment(inlineToHtml("**first *second* first**"));
    expect(div.querySelector("strong > em")?.textContent).toBe("second");
  });

  it("renders $…$ with KaTeX, whose output carries the TeX and no raw < from it", () => {
    const div = fragment(inlineToHtml("where $a < b$ holds"));
    expect(div.querySelectorAll(".katex").length).toBe(1);
    expect(div.querySelector("annotation")?.textContent).toBe("a < b");
    expect(div.querySelectorAll("script, img, b").length).toBe(0);
  });

  it("leaves * inside math alone", () => {
    const div = fragment(inlineToHtml("the conjugate $q^*$ of *q*"));
    expect(div.querySelector("annotation")?.textContent).toBe("q^*");
    expect(div.querySelector("em")?.textContent).toBe("q");
  });

  it("binds short math to the punctuation after it, but not math that can break", () => {
    const short = fragment(inlineToHtml("images of $i$, $j$ and $k$."));
    const bound = [...short.querySelectorAll(".lesson-nowrap")].map((span) => span.textContent?.slice(-1));
    expect(bound).toEqual([",", "."]);
    const long = fragment(inlineToHtml("so $s_a s_b - x_a x_b - y_a y_b = 1$."));
    expect(long.querySelectorAll(".lesson-nowrap").length).toBe(0);
  });

  it.each([
    ["an unclosed $", "price $5"],
    ["empty math", "a $$ b"],
    ["unclosed bold", "**bold"],
    ["unclosed italic", "*italic"],
    ["crossed emphasis", "*a **b* c**"],
    ["TeX that does not parse", "$\\frac{1}{$"],
  ])("throws on %s", (_what, text) => {
    expect(() => inlineToHtml(text)).toThrow();
  });
});

describe("typeset", () => {
  it("ties Polish one-letter words to the next word, including neighbours", () => {
    expect(typeset("kot i w domu, a z psem", "pl")).toBe("kot i\u00a0w\u00a0domu, a\u00a0z\u00a0psem");
    expect(typeset("(o tym) I tak", "pl")).toBe("(o\u00a0tym) I\u00a0tak");
  });

  it("leaves longer words and English alone", () => {
    expect(typeset("oraz kwaternion", "pl")).toBe("oraz kwaternion");
    expect(typeset("a cat is a pet", "en")).toBe("a cat is a pet");
  });
});
