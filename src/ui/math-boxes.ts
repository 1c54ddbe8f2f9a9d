import { el, markScrollable } from "./controls";

/**
 * The display formulas of a figure, each in a box that scrolls sideways only when it must
 * (see markScrollable). `refresh()` after rendering; boxes are re-measured when they resize.
 */
export function mathBoxes(regionLabel: string) {
  const boxes: HTMLDivElement[] = [];
  const refresh = (): void => {
    for (const box of boxes) box.classList.toggle("rot-math-scrolls", markScrollable(box, regionLabel));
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
