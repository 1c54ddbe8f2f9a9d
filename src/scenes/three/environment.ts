/**
 * What a ThreeView needs from the page, gathered in one object so tests can replace any
 * piece: how to make a renderer, the shared context budget, whether WebGL works, the frame
 * source, the observers and the reduced-motion preference. The defaults are the real
 * browser; `pageEnvironment` is shared by every view on the page.
 */
import { WebGLRenderer } from "three";
import { type ContextBudget, pageBudget } from "./budget";
import { animationFrames, type FrameSource } from "./scheduler";

/**
 * Makes a renderer drawing into `canvas`, or returns null when there is no WebGL. May throw;
 * a throw counts as "no WebGL" too.
 */
export type RendererFactory = (canvas: HTMLCanvasElement) => WebGLRenderer | null;

export interface ViewEnvironment {
  createRenderer: RendererFactory;
  budget: ContextBudget;
  /** Whether WebGL works on this page: undefined until the first view tried, then fixed. */
  webgl: { supported: boolean | undefined };
  frames: FrameSource;
  /** Calls `onChange(true)` when `element` comes near the viewport and `false` when it leaves. */
  observeVisibility(element: Element, onChange: (visible: boolean) => void): () => void;
  /** Calls `onResize` with the element's CSS size now and whenever it changes. */
  observeSize(element: Element, onResize: (width: number, height: number) => void): () => void;
  prefersReducedMotion(): boolean;
}

/** How far outside the viewport a view wakes: enough that the first frame is ready in time. */
export const WAKE_MARGIN = "200px";

/**
 * The real renderer. The context is asked for here rather than by three.js, because a
 * browser without WebGL then gives a plain null (three.js would log an error and throw).
 */
export const createWebGLRenderer: RendererFactory = (canvas) => {
  const attributes: WebGLContextAttributes = { alpha: true, antialias: true, powerPreference: "low-power" };
  const context = canvas.getContext("webgl2", attributes);
  if (!context) return null;
  return new WebGLRenderer({ canvas, context, antialias: true, alpha: true });
};

function observeVisibility(element: Element, onChange: (visible: boolean) => void): () => void {
  if (typeof IntersectionObserver === "undefined") {
    onChange(true);
    return () => {};
  }
  const observer = new IntersectionObserver(
    (entries) => {
      const last = entries[entries.length - 1];
      if (last) onChange(last.isIntersecting);
    },
    { rootMargin: WAKE_MARGIN },
  );
  observer.observe(element);
  return () => observer.disconnect();
}

function observeSize(element: Element, onResize: (width: number, height: number) => void): () => void {
  const measure = (): void => {
    const box = element.getBoundingClientRect();
    onResize(box.width, box.height);
  };
  if (typeof ResizeObserver === "undefined") {
    measure();
    window.addEventListener("resize", measure);
    return () => window.removeEventListener("resize", measure);
  }
  const observer = new ResizeObserver((entries) => {
    const last = entries[entries.length - 1];
    if (last) onResize(last.contentRect.width, last.contentRect.height);
  });
  observer.observe(element);
  return () => observer.disconnect();
}

function prefersReducedMotion(): boolean {
  return typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
}

export const pageEnvironment: ViewEnvironment = {
  createRenderer: createWebGLRenderer,
  budget: pageBudget,
  webgl: { supported: undefined },
  frames: animationFrames,
  observeVisibility,
  observeSize,
  prefersReducedMotion,
};
