/**
 * A problem's statement and solution as DOM: paragraphs with inline formulas, and display
 * formulas in boxes that scroll sideways when wider than the page. For the exercises and the
 * worksheets alike. innerHTML is used only for KaTeX's output for TeX that the kinds build
 * from numbers, never for anything typed or read from the address.
 */
import { el } from "../ui/dom";
import { texToHtml } from "../ui/tex";
import type { Block, Inline } from "./types";

export function inlineMath(tex: string, attributes: Record<string, string> = {}): HTMLElement {
  const span = el("span", { class: "exercise-inline-math", ...attributes });
  // TeX built by the kinds from numbers, never from typed text.
  span.innerHTML = texToHtml(tex);
  return span;
}

export function renderInline(pieces: readonly Inline[]): (Node | string)[] {
  return pieces.map((piece) => (typeof piece === "string" ? piece : inlineMath(piece.tex)));
}

export function renderBlocks(blocks: readonly Block[]): HTMLElement[] {
  return blocks.map((block) => {
    if ("p" in block) return el("p", {}, ...renderInline(block.p));
    const box = el("div", { class: "exercise-math" });
    box.innerHTML = texToHtml(block.math, true);
    return box;
  });
}

/**
 * The same blocks as HTML text, for a page built before any script runs; `tex` writes each
 * formula (the lesson's pages print MathML, which the browser typesets by itself).
 */
export function blocksHtml(
  blocks: readonly Block[],
  tex: (tex: string, display: boolean) => string,
  escapeText: (text: string) => string,
): string {
  const inline = (pieces: readonly Inline[]): string =>
    pieces.map((piece) => (typeof piece === "string" ? escapeText(piece) : tex(piece.tex, false))).join("");
  return blocks
    .map((block) =>
      "p" in block
        ? `<p>${inline(block.p)}</p>`
        : `<div class="exercise-math">${tex(block.math, true)}</div>`,
    )
    .join("");
}
