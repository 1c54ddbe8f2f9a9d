/**
 * What the bench puts into every page before the page's own scripts run (page.addInitScript):
 *
 * - a WebGL draw-call counter: drawArrays, drawElements and their instanced forms on both
 *   WebGLRenderingContext and WebGL2RenderingContext, counted per canvas, so an idle figure
 *   (or one off screen) that still draws shows up by name;
 * - the moments the first text and the first formula are visible: the first paragraph in the
 *   viewport with a box; the page's first formula (in document order: the lesson's first one is
 *   below the fold of a desktop screen) with a box and every KaTeX font it uses loaded (KaTeX's
 *   fonts use font-display: block, so until then a formula is invisible, and scrolled to, it
 *   would show at once). Times are performance.now(), i.e. milliseconds since navigation began.
 *
 * These functions are serialised into the page: they must not use anything from outside.
 */

export interface DrawCount {
  /** The figure's id, or "detached" for a canvas no longer in the page (a released context). */
  scene: string;
  calls: number;
  /** Whether the canvas is (at least partly) inside the viewport at the time of reading. */
  onScreen: boolean;
}

export interface BenchProbe {
  firstText?: number;
  firstFormula?: number;
  resetDraws(): void;
  draws(): DrawCount[];
}

declare global {
  interface Window {
    __bench: BenchProbe;
  }
}

export function installProbe(): void {
  const counts = new Map<HTMLCanvasElement | OffscreenCanvas, number>();
  const count = (canvas: HTMLCanvasElement | OffscreenCanvas): void => {
    counts.set(canvas, (counts.get(canvas) ?? 0) + 1);
  };
  const methods = ["drawArrays", "drawElements", "drawArraysInstanced", "drawElementsInstanced"] as const;
  for (const context of [globalThis.WebGLRenderingContext, globalThis.WebGL2RenderingContext]) {
    if (!context) continue;
    const prototype = context.prototype as unknown as Record<string, unknown>;
    for (const name of methods) {
      const original = prototype[name];
      if (typeof original !== "function") continue;
      prototype[name] = function (this: WebGLRenderingContext, ...args: unknown[]) {
        count(this.canvas);
        return original.apply(this, args);
      };
    }
  }

  const inViewport = (element: Element): boolean => {
    const box = element.getBoundingClientRect();
    return (
      box.width > 0 &&
      box.height > 0 &&
      box.bottom > 0 &&
      box.top < innerHeight &&
      box.right > 0 &&
      box.left < innerWidth
    );
  };
  /** Every web font the formula's text uses (its first family, style and weight) has loaded. */
  const fontsReady = (formula: Element): boolean => {
    const faces = [...document.fonts];
    for (const element of [formula, ...formula.querySelectorAll("*")].slice(0, 300)) {
      if (![...element.childNodes].some((node) => node.nodeType === 3 && node.textContent?.trim())) continue;
      const style = getComputedStyle(element);
      const family = style.fontFamily
        .split(",")[0]
        .trim()
        .replace(/^["']|["']$/g, "");
      const candidates = faces.filter((face) => face.family.replace(/^["']|["']$/g, "") === family);
      if (candidates.length === 0) continue; // a system font: nothing to wait for
      const matching = candidates.filter(
        (face) => face.style === style.fontStyle && String(face.weight) === String(style.fontWeight),
      );
      if (!(matching.length > 0 ? matching : candidates).some((face) => face.status === "loaded"))
        return false;
    }
    return true;
  };

  const probe: BenchProbe = {
    resetDraws: () => counts.clear(),
    draws: () =>
      [...counts].map(([canvas, calls]) => {
        const element = canvas instanceof HTMLCanvasElement ? canvas : undefined;
        const figure = element?.isConnected ? element.closest<HTMLElement>("[data-scene]") : null;
        return {
          scene: figure?.dataset.scene ?? (element?.isConnected ? "bare" : "detached"),
          calls,
          onScreen: element ? inViewport(element) : false,
        };
      }),
  };
  window.__bench = probe;

  const started = performance.now();
  const poll = (): void => {
    const now = performance.now();
    if (probe.firstText === undefined) {
      const text = [...document.querySelectorAll("#lesson p, #embed-scene p, #embed-scene label")].find(
        (element) => element.textContent?.trim() && inViewport(element),
      );
      if (text) probe.firstText = now;
    }
    if (probe.firstFormula === undefined) {
      const formula = document.querySelector("#lesson .katex, #embed-scene .katex");
      const box = formula?.getBoundingClientRect();
      if (formula && box && box.width > 0 && box.height > 0 && fontsReady(formula)) probe.firstFormula = now;
    }
    // Polls only while the page is loading, so it adds nothing to the idle measurements.
    const done = probe.firstText !== undefined && probe.firstFormula !== undefined;
    if (!done && now - started < 60_000) requestAnimationFrame(poll);
  };
  requestAnimationFrame(poll);
}
