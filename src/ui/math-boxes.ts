import { el, markScrollable } from "./dom";

/**
 * The display formulas of a figure, each in a box that scrolls sideways only when it must,
 * and only then is a tab stop (see markScrollable): the one focus rule of every figure's
 * formulas. `refresh()` after rendering; boxes are re-measured when they resize and once the
 * page's fonts have loaded (KaTeX's fonts widen a formula without resizing its box). Boxes get
 * `boxClass`, and `${boxClass}-scrolls` while they scroll.
 */
export function mathBoxes(regionLabel: string, boxClass = "fig-math") {
  const boxes: HTMLDivElement[] = [];
  const refresh = (): void => {
    for (const box of boxes) box.classList.toggle(`${boxClass}-scrolls`, markScrollable(box, regionLabel));
  };
  const observer = typeof ResizeObserver === "undefined" ? undefined : new ResizeObserver(refresh);
  let disposed = false;
  globalThis.document?.fonts?.ready.then(() => {
    if (!disposed) refresh();
  });
  return {
    box(className = ""): HTMLDivElement {
      const box = el("div", { class: `${boxClass} ${className}`.trim() });
      boxes.push(box);
      observer?.observe(box);
      return box;
    },
    refresh,
    dispose(): void {
      disposed = true;
      observer?.disconnect();
    },
  };
}
