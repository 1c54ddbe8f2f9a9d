/**
 * The one module that talks to KaTeX. Every formula on the site goes through here, with
 * throwOnError so that a formula that does not parse fails the tests instead of showing
 * red text to a student. It brings KaTeX's whole stylesheet: a lesson page links only the
 * rules of its own prerendered formulas (build/katex-stylesheet.ts).
 */
import "katex/dist/katex.min.css";
import katex from "katex";

const OPTIONS = { throwOnError: true, strict: "error", output: "htmlAndMathml" } as const;

/** HTML for a formula; `display` for a centred block formula. Throws on invalid TeX. */
export function texToHtml(tex: string, display = false): string {
  return katex.renderToString(tex, { ...OPTIONS, displayMode: display });
}

/**
 * MathML alone, which browsers typeset themselves: a quarter of the bytes of texToHtml. For
 * text that stands in until the page's code replaces it (an exercise's first problem).
 */
export function texToMathml(tex: string, display = false): string {
  return katex.renderToString(tex, { ...OPTIONS, output: "mathml", displayMode: display });
}

/**
 * KaTeX keeps each formula's TeX source in its MathML as an <annotation>: a second copy of
 * every formula that no reader sees (screen readers read the MathML itself), a tenth of a
 * lesson page's compressed size. The prerendered pages leave it out, and with it the
 * <semantics> wrapper that paired the two, and the MathML namespace, which HTML does not need.
 */
export function compactMath(html: string): string {
  return html
    .replace(
      /<semantics>(.*?)<annotation encoding="application\/x-tex">[^<]*<\/annotation><\/semantics>/gs,
      "$1",
    )
    .replaceAll(' xmlns="http://www.w3.org/1998/Math/MathML"', "");
}

/** Renders into `element`, replacing its content. Throws on invalid TeX. */
export function renderTex(element: HTMLElement, tex: string, display = false): void {
  katex.render(tex, element, { ...OPTIONS, displayMode: display });
  for (const coloured of element.querySelectorAll<HTMLElement>('[style*="color"]')) {
    const variable = THEME_COLOURS.get(coloured.style.color ? hexOf(coloured.style.color) : "");
    if (variable) coloured.style.color = variable;
  }
}

/** `rgb(176, 0, 32)` (how the DOM gives a colour back) as `#b00020`. */
function hexOf(colour: string): string {
  const rgb = /^rgb\((\d+), (\d+), (\d+)\)$/.exec(colour);
  if (!rgb) return colour.toLowerCase();
  return `#${rgb
    .slice(1)
    .map((c) => Number(c).toString(16).padStart(2, "0"))
    .join("")}`;
}

/**
 * HTML for a live formula's template (src/scenes/live-tex.ts), rendered when the site is built.
 * `\htmlData` marks the slots, so it is the one HTML extension allowed, and only here: the
 * templates are our own TeX. HTML output only: the page rewrites the slots' text, and a
 * MathML copy would go stale. So the HTML is not hidden from screen readers, which read its
 * text ("q = [0.707, 0i + 0j + 0.707k]"); the figures' readouts say the same in words.
 */
export function templateToHtml(tex: string, display = false): string {
  const html = katex.renderToString(tex, {
    ...OPTIONS,
    output: "html",
    displayMode: display,
    trust: ({ command }) => command === "\\htmlData",
    strict: (code: string) => (code === "htmlExtension" ? "ignore" : "error"),
  });
  return withThemeColours(html).replace(
    '<span class="katex-html" aria-hidden="true">',
    '<span class="katex-html">',
  );
}

/**
 * The colours formulas may name. `\textcolor` takes a literal colour, so TeX names the light
 * page's value, and the rendered formula gets the CSS variable of the same name instead
 * (base.css gives each a light and a dark value): a formula follows the theme, and prints
 * light.
 */
export const TEX_COLOURS = {
  error: "#b00020",
  "term-scalar": "#0072b2",
  "term-sab": "#a84600",
  "term-sba": "#007a5a",
  "term-cross": "#9c3a73",
} as const;

const THEME_COLOURS = new Map<string, string>(
  Object.entries(TEX_COLOURS).map(([name, colour]) => [colour, `var(--${name})`]),
);

function withThemeColours(html: string): string {
  return html.replace(/color:(#[0-9a-f]{6})/gi, (all, colour: string) => {
    const variable = THEME_COLOURS.get(colour.toLowerCase());
    return variable ? `color:${variable}` : all;
  });
}
