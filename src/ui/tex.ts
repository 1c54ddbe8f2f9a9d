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

/** The site's colours that templates name (\textcolor needs a literal), as the theme's variables. */
const THEME_COLOURS: Readonly<Record<string, string>> = { "#b00020": "var(--error)" };

function withThemeColours(html: string): string {
  return html.replace(/color:(#[0-9a-f]{6})/gi, (all, colour: string) => {
    const variable = THEME_COLOURS[colour.toLowerCase()];
    return variable ? `color:${variable}` : all;
  });
}
