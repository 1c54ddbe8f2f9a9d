/**
 * What a reader sees of the formulas under `root`, one line per formula, without KaTeX's
 * spacing: "qp=[−0.707,0.707i+0j+0.707k]". It reads the drawn HTML (not KaTeX's MathML copy),
 * so it covers live formulas, whose numbers are written into prerendered templates.
 */
export function formulaText(root: ParentNode): string {
  return [...root.querySelectorAll(".katex")]
    .map((formula) => {
      const clone = formula.cloneNode(true) as Element;
      for (const hidden of clone.querySelectorAll(".katex-mathml")) hidden.remove();
      // KaTeX draws ≠ as its own slash glyph (U+E020, private use) laid over "=".
      return (clone.textContent ?? "").replace(/[\s\u200b]/g, "").replace(/\ue020=/g, "≠");
    })
    .join("\n");
}

/** The slot element named `name` (see src/scenes/live-tex.ts), inside `root`. */
export function slotElement(root: ParentNode, name: string): HTMLElement | null {
  return root.querySelector<HTMLElement>(`[data-slot="${name}"]`);
}
