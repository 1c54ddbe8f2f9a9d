/**
 * The lesson's tiny inline markup, turned into HTML without a DOM (so the page can be
 * prerendered in Node):
 *   $tex$       inline math (KaTeX, through src/ui/tex.ts)
 *   **bold**    <strong>
 *   *italic*    <em>
 * Everything else is text and is escaped. The strings are the site's own, so malformed
 * markup (an unclosed `$` or `*`, crossed emphasis, empty math) throws: like a formula that
 * does not parse, it should fail the tests rather than reach a student.
 */
import type { Lang } from "../i18n/lang";
import { texToHtml } from "../ui/tex";

const ESCAPES: Record<string, string> = {
  "&": "&amp;",
  "<": "&lt;",
  ">": "&gt;",
  '"': "&quot;",
  "'": "&#39;",
};

/** Text made safe for HTML element content and for double- or single-quoted attributes. */
export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => ESCAPES[c]);
}

/**
 * Plain text with the language's typographic habits applied. Polish typesetting keeps the
 * one-letter words (a, i, o, u, w, z) off the end of a line, so they are tied to the next
 * word with a no-break space. (Done twice because neighbours such as "i w" share a space.)
 */
export function typeset(text: string, lang: Lang): string {
  if (lang !== "pl") return text;
  const tie = (s: string): string => s.replace(/(^|[\s(„])([aiouwzAIOUWZ]) /g, "$1$2\u00a0");
  return tie(tie(text));
}

type Emphasis = "strong" | "em";

/**
 * HTML for one string of lesson text in `lang`. Throws on malformed markup or TeX that does
 * not parse.
 */
export function inlineToHtml(text: string, lang: Lang = "en"): string {
  let html = "";
  const open: Emphasis[] = [];
  let plainStart = 0;
  let i = 0;
  const flushPlain = (end: number): void => {
    html += escapeHtml(typeset(text.slice(plainStart, end), lang));
  };
  const toggle = (tag: Emphasis, width: number): void => {
    flushPlain(i);
    if (open.at(-1) === tag) {
      open.pop();
      html += `</${tag}>`;
    } else if (open.includes(tag)) {
      throw new Error(`Crossed emphasis markers in lesson text: ${JSON.stringify(text)}`);
    } else {
      open.push(tag);
      html += `<${tag}>`;
    }
    i += width;
    plainStart = i;
  };
  while (i < text.length) {
    const c = text[i];
    if (c === "$") {
      const end = text.indexOf("$", i + 1);
      if (end === -1) throw new Error(`Unclosed $ in lesson text: ${JSON.stringify(text)}`);
      const tex = text.slice(i + 1, end);
      if (tex.trim() === "") throw new Error(`Empty $$ in lesson text: ${JSON.stringify(text)}`);
      const math = texToHtml(tex, false);
      // Browsers may break a line between KaTeX's box and a following comma, leaving the comma
      // alone at the start of a line. When the math has no break point of its own (KaTeX makes
      // one box per line-breakable piece), bind it and the punctuation in a no-wrap span.
      const closing = /^[,.;:!?)\]”’…]+/.exec(text.slice(end + 1))?.[0] ?? "";
      flushPlain(i);
      if (closing !== "" && math.split('class="katex-base"').length === 2) {
        html += `<span class="lesson-nowrap">${math}${escapeHtml(closing)}</span>`;
        i = end + 1 + closing.length;
      } else {
        html += math;
        i = end + 1;
      }
      plainStart = i;
    } else if (c === "*" && text[i + 1] === "*") {
      toggle("strong", 2);
    } else if (c === "*") {
      toggle("em", 1);
    } else {
      i += 1;
    }
  }
  flushPlain(text.length);
  if (open.length > 0) throw new Error(`Unclosed emphasis in lesson text: ${JSON.stringify(text)}`);
  return html;
}

/** The TeX of every `$…$` in a string, for the tests that parse each one. */
export function inlineMath(text: string): string[] {
  return [...text.matchAll(/\$([^$]*)\$/g)].map((match) => match[1]);
}
