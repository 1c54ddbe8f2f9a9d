/**
 * The scaffold every 3D figure is built on, so all of them look and behave alike:
 *
 *   ┌ .fig-scene ───────────────────────────────┐
 *   │ .fig-view      the ThreeView (+ overlays) │
 *   │ …the figure's own parts: hint, controls,  │
 *   │   buttons, .fig-numbers with formula boxes│
 *   │ .fig-readout   one sentence, role=status  │
 *   └───────────────────────────────────────────┘
 *
 * It owns what every figure has: the view with the page's "needs WebGL" sentence, the formula
 * boxes (one focus rule, see mathBoxes), the readout, one animation at a time, the playback
 * keys (buttons marked `data-action`, see keys.ts) and the order in which all of it is freed.
 * What a figure shows and how its state changes stays in the figure.
 */
import type { Lang } from "../../i18n/lang";
import { button, el } from "../../ui/dom";
import { mathBoxes } from "../../ui/math-boxes";
import { FORMULA_REGION, NEEDS_WEBGL } from "../text/common";
import { bindAnimationKeys } from "./keys";
import type { AnimationHandle } from "./scheduler";
import { ThreeView, type ThreeViewOptions } from "./view";
import "../../ui/controls.css";
import "./figure.css";

export interface FigureOptions {
  lang: Lang;
  /** The figure's own class prefix for its own CSS, e.g. "nc" gives .nc-scene and .nc-figure. */
  name: string;
  view: Omit<ThreeViewOptions, "lang" | "fallbackText">;
}

export class Figure3D {
  /** The view's wrapper: overlays such as split-view captions go in here. */
  readonly figure: HTMLElement;
  readonly view: ThreeView;
  readonly math: ReturnType<typeof mathBoxes>;
  readonly readout: HTMLElement = el("p", { class: "fig-readout", role: "status" });
  private tween: AnimationHandle | undefined;
  private unbindKeys: (() => void) | undefined;

  constructor(
    private readonly container: HTMLElement,
    private readonly options: FigureOptions,
  ) {
    const { lang, name } = options;
    this.figure = el("div", { class: `fig-view ${name}-figure` });
    this.view = new ThreeView(this.figure, { ...options.view, lang, fallbackText: NEEDS_WEBGL[lang] });
    this.math = mathBoxes(FORMULA_REGION[lang]);
  }

  /**
   * Puts the view, then `parts`, then the readout (then `afterReadout`, for asides that are
   * not about the current state) into the container, and binds the playback keys.
   */
  mount(parts: readonly HTMLElement[], afterReadout: readonly HTMLElement[] = []): void {
    const { name } = this.options;
    const root = el(
      "div",
      { class: `fig-scene ${name}-scene` },
      this.figure,
      ...parts,
      this.readout,
      ...afterReadout,
    );
    this.container.replaceChildren(root);
    this.unbindKeys = bindAnimationKeys(this.container, this.view, this.options.lang);
    root.addEventListener("focusin", (event) => this.keepClearOfView(event.target));
  }

  /**
   * A control that takes the focus under the view while the view stays at the top of a phone's
   * screen (figure.css) is scrolled to just below it: the browser scrolls a focused element
   * into view without knowing that the view covers it.
   */
  private keepClearOfView(target: EventTarget | null): void {
    if (!(target instanceof Element) || this.figure.contains(target)) return;
    if (getComputedStyle(this.figure).position !== "sticky") return;
    const view = this.figure.getBoundingClientRect();
    const control = target.getBoundingClientRect();
    // Under it, not beside it: a wide, short embed keeps its view stuck beside the controls.
    const under = control.left < view.right && control.right > view.left;
    if (under && control.top < view.bottom && control.bottom > view.top)
      window.scrollBy(0, control.top - view.bottom - 8);
  }

  /**
   * Runs one animation, cancelling the one before: `onFrame` gets 0..1 (the view eases
   * nothing, and under reduced motion jumps straight to 1), `onDone` runs when it ends.
   */
  animate(ms: number, onFrame: (t: number) => void, onDone?: () => void): void {
    this.stopAnimation();
    // Under reduced motion the tween ends inside view.tween, before it returns its handle.
    const handle = this.view.tween(ms, onFrame, () => {
      this.tween = undefined;
      onDone?.();
    });
    if (handle.running) this.tween = handle;
  }

  stopAnimation(): void {
    this.tween?.cancel();
    this.tween = undefined;
  }

  get animating(): boolean {
    return this.tween?.running === true;
  }

  dispose(): void {
    this.unbindKeys?.();
    this.stopAnimation();
    this.math.dispose();
    this.view.dispose();
    this.container.replaceChildren();
  }
}

/** A figure's button; `action` marks it for the playback keys ("play", "step-forward", "step-back"). */
export function figureButton(
  label: string,
  onClick: () => void,
  options: { primary?: boolean; action?: string } = {},
): HTMLButtonElement {
  const attributes: Record<string, string> = {
    class: options.primary ? "fig-button fig-button-primary" : "fig-button",
  };
  if (options.action) attributes["data-action"] = options.action;
  return button(label, onClick, attributes);
}

/** A row of buttons with a name for screen readers. */
export function buttonGroup(label: string, ...children: HTMLElement[]): HTMLElement {
  return el("div", { class: "fig-buttons", role: "group", "aria-label": label }, ...children);
}

/** The buttons that play and step an animation: hidden without WebGL, where nothing moves. */
export function playbackGroup(label: string, ...children: HTMLElement[]): HTMLElement {
  const group = buttonGroup(label, ...children);
  group.dataset.playback = "";
  return group;
}
