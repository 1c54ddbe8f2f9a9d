import { el } from "./controls";

/**
 * The display formulas of a figure, each in a box that scrolls sideways only when it must (a
 * phone too narrow for the formula, KaTeX's last pixel or two do not count). A box that
 * scrolls becomes a focusable, named region so keyboard users can scroll it too; a box that
 * fits is no tab stop. `refresh()` after rendering; boxes are re-measured when they resize.
 */
export function mathBoxes(regionLabel: string) {
  const boxes: HTMLDivElement[] = [];
  const refresh = (): void => {
    for (const box of boxes) {
      const scrolls = box.scrollWidth - box.clientWidth > 3;
      box.classList.toggle("rot-math-scrolls", scrolls);
      if (scrolls) {
        box.tabIndex = 0;
        box.setAttribute("role", "region");
        box.setAttribute("aria-label", regionLabel);
      } else {
        box.removeAttribute("tabindex");
        box.removeAttribute("role");
        box.removeAttribute("aria-label");
      }
    }
  };
  const observer = typeof ResizeObserver === "undefined" ? undefined : new ResizeObserver(refresh);
  return {
    box(className = ""): HTMLDivElement {
      const box = el("div", { class: `rot-math ${className}`.trim() });
      boxes.push(box);
      observer?.observe(box);
      return box;
    },
    refresh,
    dispose(): void {
      observer?.disconnect();
    },
  };
}
