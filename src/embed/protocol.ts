/**
 * What an embed tells the page around it, by window.postMessage (to any origin: a course
 * page may live anywhere, and nothing sent is private):
 *
 *   { type: "quaternion-explainer:state", scene, state }    a figure's state, on every change
 *   { type: "quaternion-explainer:resize", height }         the content's height in CSS px
 *   { type: "quaternion-explainer:exercise", kind, seed, attempts, solved, answer, answers }
 *                                                          after every check of an answer
 */
export const MESSAGE = {
  state: "quaternion-explainer:state",
  resize: "quaternion-explainer:resize",
  exercise: "quaternion-explainer:exercise",
} as const;

/** Sends `data` to the parent window, when there is one. */
export function postToParent(data: { type: string } & Record<string, unknown>): void {
  if (window.parent !== window) window.parent.postMessage(data, "*");
}

/** At most this often (ms) while the height keeps changing; the last change is always sent. */
const RESIZE_INTERVAL_MS = 100;

/**
 * Posts the height of `content` (the embed's body) once the page has loaded and its figure or
 * exercise is in place (`ready` settled), then whenever it changes by a pixel or more, at most
 * every RESIZE_INTERVAL_MS. The body is measured, not the document: the document is never
 * shorter than the frame, so a frame could then grow but never shrink.
 */
export function postHeightChanges(
  content: HTMLElement,
  ready: Promise<unknown> = Promise.resolve(),
): () => void {
  if (window.parent === window || typeof ResizeObserver === "undefined") return () => {};
  let sent = 0;
  let lastSentAt = -Infinity;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const send = (): void => {
    timer = undefined;
    const height = Math.ceil(content.getBoundingClientRect().height);
    if (Math.abs(height - sent) < 1) return;
    sent = height;
    lastSentAt = performance.now();
    postToParent({ type: MESSAGE.resize, height });
  };
  const schedule = (): void => {
    if (timer !== undefined) return;
    timer = setTimeout(send, Math.max(0, lastSentAt + RESIZE_INTERVAL_MS - performance.now()));
  };
  const observer = new ResizeObserver(schedule);
  // Measured before the page's stylesheets apply, the content can be thousands of pixels tall
  // for a moment; before its figure has loaded, only its title and link are there. A frame
  // sized to either would jump: it keeps its own height (the snippet's) until both are past.
  let stopped = false;
  const start = (): void => {
    ready
      .catch(() => undefined)
      .then(() => {
        if (!stopped) observer.observe(content);
      });
  };
  if (document.readyState === "complete") start();
  else window.addEventListener("load", start, { once: true });
  return () => {
    stopped = true;
    window.removeEventListener("load", start);
    observer.disconnect();
    if (timer !== undefined) clearTimeout(timer);
  };
}
