/**
 * Two views of one ThreeView scene, drawn by its one renderer with scissor and viewport
 * (a page has few WebGL contexts to spare), for figures that compare two outcomes: q₂q₁
 * against q₁q₂, the short arc against the long one. Both views share the camera, so orbiting
 * either turns both and the comparison stays fair.
 *
 * Side by side on a wide stage, stacked on a tall one (the figures ask the view for a tall
 * stage on phones with `narrowAspect`; the lesson caps it where the view stays at the top of
 * a phone's screen, figure.css): whichever gives the squarer views. Each view has an
 * HTML caption over its corner, so the comparison is also told in words.
 *
 * Usage: create the SplitViews, pass `draw: (r, w, h) => split.draw(r, w, h)` to the view,
 * then `split.attach(view, figure, [objectsOnlyInFirst, objectsOnlyInSecond])`.
 */
import type { Object3D, WebGLRenderer } from "three";
import { el } from "../../ui/dom";
import { isPixelSized } from "./labels";
import { fieldOfView, type ThreeView } from "./view";
import "./split-views.css";

/** For ThreeViewOptions: two square views side by side, or stacked on a phone. */
export const SPLIT_ASPECT = 2;
export const SPLIT_NARROW_ASPECT = 5 / 8;
/** How far each view's picture sits below its centre, as a fraction of the view's height. */
const CAPTION_SHIFT = 0.08;

export class SplitViews {
  /** The captions' second lines, for what each view shows at the moment (see setStages). */
  private readonly stages: readonly [HTMLElement, HTMLElement];
  private readonly overlay: HTMLElement;
  private view: ThreeView | undefined;
  private only: readonly [readonly Object3D[], readonly Object3D[]] = [[], []];
  private stacked: boolean | undefined;

  constructor(titles: readonly [string, string]) {
    const caption = (title: string, n: number): [HTMLElement, HTMLElement] => {
      const stage = el("span", { class: "split-caption-stage" });
      const element = el(
        "p",
        { class: `split-caption split-caption-${n === 0 ? "first" : "second"}` },
        el("span", { class: "split-caption-title" }, title),
        stage,
      );
      return [element, stage];
    };
    const [first, firstStage] = caption(titles[0], 0);
    const [second, secondStage] = caption(titles[1], 1);
    this.stages = [firstStage, secondStage];
    this.overlay = el("div", { class: "split-overlay" }, first, second);
  }

  /**
   * What each view shows at the moment, in the captions' second lines. Figures call this on
   * every animation frame; a caption is rewritten only when its text changes, since rewriting
   * the same text would make the page lay the captions out again each frame.
   */
  setStages(first: string, second: string): void {
    const [one, two] = this.stages;
    if (one.textContent !== first) one.textContent = first;
    if (two.textContent !== second) two.textContent = second;
  }

  /**
   * Puts the captions over the view's stage (the view must already be in `figure`), and names
   * the objects that belong to one view only; everything else is drawn in both.
   */
  attach(
    view: ThreeView,
    figure: HTMLElement,
    only: readonly [readonly Object3D[], readonly Object3D[]],
  ): void {
    this.view = view;
    this.only = only;
    figure.classList.add("split");
    figure.insertBefore(this.overlay, figure.firstChild);
  }

  /** The view's draw hook. */
  draw(renderer: WebGLRenderer, width: number, height: number): void {
    const view = this.view;
    if (!view) return;
    const stacked = height > width;
    if (stacked !== this.stacked) {
      this.stacked = stacked;
      this.overlay.classList.toggle("split-stacked", stacked);
    }
    // The captions cover the stage, not the legend under it. Written only when it changes:
    // this runs every animation frame, and a style write makes the page recompute its style.
    const overlayHeight = `${height}px`;
    if (this.overlay.style.height !== overlayHeight) this.overlay.style.height = overlayHeight;
    const w = stacked ? width : width / 2;
    const h = stacked ? height / 2 : height;
    // Viewports count from the bottom left, in CSS pixels (three.js applies the pixel ratio).
    const corners = stacked
      ? [
          [0, h],
          [0, 0],
        ]
      : [
          [0, 0],
          [w, 0],
        ];
    const camera = view.camera;
    camera.aspect = w / h;
    // Each view is designed square (SPLIT_ASPECT 2): a narrower one widens its angle to match.
    camera.fov = fieldOfView(view.baseFov, camera.aspect, 1);
    camera.updateProjectionMatrix();
    // The view sizes labels for a viewport as tall as the stage; stacked views are half as
    // tall, so a pixel spans twice as much of the world there.
    const worldPerPixel = (view.worldPerPixel * height) / h;
    view.scene.traverse((object) => {
      if (isPixelSized(object)) object.setPixelScale(worldPerPixel);
    });
    const shown = this.only.map((objects) => objects.map((object) => object.visible));
    // One clear of the whole canvas instead of one per view: the views' scissor boxes do not
    // overlap, so each view's depth test only meets depth cleared here. A scissored clear in
    // the middle of the frame cost SwiftShader a measurable share of the frame.
    const autoClear = renderer.autoClear;
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, width, height);
    renderer.clear();
    renderer.autoClear = false;
    renderer.setScissorTest(true);
    corners.forEach(([x, y], n) => {
      this.only.forEach((objects, m) => {
        objects.forEach((object, k) => {
          object.visible = shown[m][k] && m === n;
        });
      });
      // The picture a little lower than centre: the caption covers the top of each view,
      // and the lower edge holds only the faint negative half of the z axis.
      renderer.setViewport(x, y - CAPTION_SHIFT * h, w, h);
      renderer.setScissor(x, y, w, h);
      renderer.render(view.scene, camera);
    });
    renderer.setScissorTest(false);
    renderer.autoClear = autoClear;
    this.only.forEach((objects, m) => {
      objects.forEach((object, k) => {
        object.visible = shown[m][k];
      });
    });
  }
}
