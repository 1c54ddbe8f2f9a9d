/**
 * The one module that talks to KaTeX. Every formula on the site goes through here, with
 * throwOnError so that a formula that does not parse fails the tests instead of showing
 * red text to a student. It brings KaTeX's whole stylesheet: a lesson page links only the
 * rules of its own prerendered formulas (build/katex-stylesheet.ts).
 */
import "katex/dist/katex.min.css";
import katex from "katex";

/**
 * `\htmlClass{tex-NAME}` is the one HTML extension every formula may use, and only with the
 * site's colour classes (see texColour); `\htmlData` is the templates' alone.
 */
const OPTIONS = {
  throwOnError: true,
  strict: (code: string) => (code === "htmlExtension" ? "ignore" : "error"),
  // Throwing, not refusing: a refused command would show as red text instead of failing.
  trust: ({ command, class: name }: { command: string; class?: string }): boolean => {
    if (command === "\\htmlClass" && COLOUR_CLASSES.has(name ?? "")) return true;
    throw new Error(`${command}${name ? ` {${name}}` : ""} is not allowed in the site's formulas`);
  },
  output: "htmlAndMathml",
} as const;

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
    trust: (context) => context.command === "\\htmlData" || OPTIONS.trust(context),
  });
  return html.replace('<span class="katex-html" aria-hidden="true">', '<span class="katex-html">');
}

/**
 * The colours a formula may use, each a CSS variable of base.css with a light and a dark value,
 * so that a formula follows the theme and prints light. (`\textcolor` would take only a literal
 * colour, one for both themes.)
 */
export const TEX_COLOURS = ["error", "term-scalar", "term-sab", "term-sba", "term-cross"] as const;
export type TexColour = (typeof TEX_COLOURS)[number];

const COLOUR_CLASSES = new Set<string>(TEX_COLOURS.map((name) => `tex-${name}`));

/** `tex` in one of the site's colours (base.css: `.katex .tex-NAME`). */
export function texColour(name: TexColour, tex: string): string {
  return `\\htmlClass{tex-${name}}{${tex}}`;
}
