/**
 * Holds a place in the lesson at the reading line while the page grows around it. After a
 * jump (a link to a section, the other language's page), the figures and exercises above the
 * place mount into their full height, thousands of pixels in all; the browser's scroll
 * anchoring does not hold the place through that in every case (the exercises replace their
 * first problems, and an anchor inside replaced content is lost). So `align` is run again at
 * every change of the page's height, until the reader scrolls, types or presses, or a few
 * seconds after the last change.
 */
const SETTLED_MS = 3000;
const READER_EVENTS = ["wheel", "touchstart", "keydown", "pointerdown"] as const;

let stopCurrent: (() => void) | undefined;

/** `now`: align at once too (not after a link's own scroll, which may be a smooth one). */
export function keepPlace(root: HTMLElement, align: () => void, now: boolean): void {
  stopCurrent?.();
  if (now) align();
  if (typeof ResizeObserver === "undefined") return;
  let height = root.offsetHeight;
  let timer = setTimeout(() => stop(), SETTLED_MS);
  const observer = new ResizeObserver(() => {
    if (root.offsetHeight === height) return;
    height = root.offsetHeight;
    align();
    clearTimeout(timer);
    timer = setTimeout(() => stop(), SETTLED_MS);
  });
  const stop = (): void => {
    observer.disconnect();
    clearTimeout(timer);
    for (const type of READER_EVENTS) window.removeEventListener(type, stop, true);
    stopCurrent = undefined;
  };
  for (const type of READER_EVENTS) window.addEventListener(type, stop, { capture: true, passive: true });
  observer.observe(root);
  stopCurrent = stop;
}
