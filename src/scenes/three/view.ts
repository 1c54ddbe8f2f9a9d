/**
 * ThreeView: the 3D view every three.js figure is drawn in.
 *
 * It owns a responsive canvas (sized by CSS), a PerspectiveCamera (z up, as in the lecture's
 * pictures) and a Scene, and takes care of what every figure would otherwise get wrong:
 * - turning and zooming by mouse, touch and keys, by one set of rules (./orbit.ts);
 * - render on demand: `requestRender()` any number of times, one frame is drawn; nothing is
 *   drawn while nothing changes (three.js manual, "Rendering on demand");
 * - `animate(step)` / `tween(ms, update)` run a frame loop only while an animation is in
 *   progress and the view is on screen; with prefers-reduced-motion they jump to the end;
 * - wake/sleep like distill's d-figure: the WebGLRenderer is made only when the figure comes
 *   within 200px of the viewport, and off screen nothing is drawn. At most 6 contexts are
 *   live on the page (./budget.ts); a view that loses its slot keeps its scene graph and
 *   makes a new renderer when it is scrolled back to;
 * - no WebGL: the canvas is replaced by the scene's explanation; the scene's HTML controls
 *   and readouts keep working, and nothing is thrown or logged;
 * - context lost → wait; restored → redraw. Resize → new drawing-buffer size and a redraw;
 * - `dispose()` frees every tracked geometry, material and texture, the renderer, observers
 *   and listeners, and removes the view's elements.
 *
 * Usage, in a scene's `create(container, state, { lang })`:
 *
 *   const view = new ThreeView(container, {
 *     label: TEXT[lang].canvasLabel,          // what the picture shows, for screen readers
 *     lang,                                   // for the view's own words (its keys)
 *     fallbackText: NEEDS_WEBGL[lang],        // "This 3D figure needs WebGL, which …"
 *     legend: [...axisLegendItems(lang), { colour: PALETTE.vector, label: "p" }],
 *   });
 *   view.add(new Axes());
 *   const arrow = view.add(new Arrow({ colour: PALETTE.vector, label: "p" }));
 *   const update = (p: Vec3) => { arrow.setVector(p); view.requestRender(); };
 *   view.tween(1000, (t) => arrow.setVector(rotatedBy(t)));   // t from 0 to 1, ~1 s
 *   // SceneInstance.render → view.requestRender(); SceneInstance.dispose → view.dispose()
 *
 * Two viewports with one renderer: pass `draw(renderer, width, height)` and use
 * renderer.setScissorTest / setScissor / setViewport there (sizes are CSS pixels).
 *
 * `framesDrawn` (and `data-frames` on the canvas) counts the frames actually drawn, for the
 * browser tests and benchmarks that check that an idle figure draws nothing.
 */
import { type Object3D, PerspectiveCamera, Scene, Vector3, Vector4, type WebGLRenderer } from "three";
import type { Lang } from "../../i18n/lang";
import type { Vec3 } from "../../math/vec3";
import { el } from "../../ui/dom";
import type { BudgetMember } from "./budget";
import { pageEnvironment, type ViewEnvironment } from "./environment";
import { LabelBatch } from "./label-batch";
import { isPixelSized } from "./labels";
import { createLegend, type LegendItem } from "./legend";
import { enablePointerOrbit, type OrbitLimits, orbitByKey, turnableAttributes } from "./orbit";
import { ResourceTracker } from "./resources";
import { type AnimationHandle, type AnimationStep, RenderScheduler } from "./scheduler";
import "./view.css";

export interface ThreeViewOptions {
  /** What the picture shows, read by screen readers (the canvas is role="img"). */
  label: string;
  /** The page's language, for the view's own words (how to turn it from the keyboard). */
  lang: Lang;
  /** Shown instead of the canvas when WebGL is unavailable, in the page's language. */
  fallbackText: string;
  /** Width / height of the drawing; CSS clamps the height for phones and tall screens. */
  aspect?: number;
  /**
   * Width / height when the figure is at most 480px wide (a phone), where a wide picture
   * would be too low to read; e.g. 1 for a square. Default: `aspect` at every width.
   */
  narrowAspect?: number;
  /** The camera; it looks at `target` from `position`, with `up` (default z) pointing up. */
  camera?: { position?: Vec3; target?: Vec3; up?: Vec3; fov?: number };
  /** Custom drawing, e.g. two viewports; the default renders `scene` with `camera`. */
  draw?: (renderer: WebGLRenderer, width: number, height: number) => void;
  /** A key under the canvas: swatch and name for each colour used. */
  legend?: readonly LegendItem[];
  /** Replaces parts of the page environment (tests: renderer factory, budget, observers). */
  environment?: Partial<ViewEnvironment>;
}

/**
 * The camera's vertical field of view for a view of `aspect` (width / height): `fov` itself
 * when the view is as wide as designed (`designAspect`) or wider, and wider when it is
 * narrower, so that what fits across the designed view still fits across this one. A fixed
 * vertical angle would crop the sides of a figure on a phone or in a narrow frame.
 */
export function fieldOfView(fov: number, aspect: number, designAspect: number): number {
  if (!(aspect > 0) || aspect >= designAspect) return fov;
  return (360 / Math.PI) * Math.atan((Math.tan((fov * Math.PI) / 360) * designAspect) / aspect);
}

/**
 * - "waiting": no renderer yet (off screen, or waiting for a context slot);
 * - "live": a renderer exists; it draws while the view is on screen;
 * - "lost": the browser took the WebGL context; waiting for it to come back;
 * - "unavailable": no WebGL on this page, the explanation is shown;
 * - "disposed".
 */
export type ViewStatus = "waiting" | "live" | "lost" | "unavailable" | "disposed";

const DEFAULT_CAMERA_POSITION: Vec3 = [5.4, 3.2, 2.9];
/** How near and far the camera may get, as multiples of its first distance (mouse and keys). */
const MIN_DISTANCE = 0.4;
const MAX_DISTANCE = 2.5;
/**
 * Room kept around framed content, in CSS pixels on each side: the height of a label's pill
 * and then some above and below, and the width of a long one ("q p q⁻¹", drawn beside the
 * tip it names) left and right.
 */
const FRAME_MARGIN_X_PX = 90;
const FRAME_MARGIN_Y_PX = 44;
/** Framing moves the camera only for a change of distance larger than this fraction. */
const FRAME_THRESHOLD = 0.04;
const FRAME_MS = 350;
const MAX_PIXEL_RATIO = 2;

/** Like `animate`, but the step gets Infinity: the state an animation must jump to. */
const JUMP_TO_END = Number.POSITIVE_INFINITY;

export class ThreeView {
  /** The element the view adds to its parent: the stage and the legend. */
  readonly root: HTMLDivElement;
  /** The drawing area: holds the canvas (or the fallback text); pointer events land here. */
  readonly element: HTMLDivElement;
  readonly scene = new Scene();
  readonly camera: PerspectiveCamera;
  /** The field of view the figure asked for, at the aspect it was designed for (see fieldOfView). */
  readonly baseFov: number;
  readonly designAspect: number;
  /** What the camera looks at and orbits about. */
  readonly target: Vector3;
  /** How near and far the camera may get, by mouse or keys, and where Home puts it. */
  private readonly limits: OrbitLimits;
  /** The figure's own camera offset from the target: framing only ever moves further out along it. */
  private readonly designedOffset: Vector3;
  /** What the figure asked to keep in view (frameContent), framed again on a resize. */
  private framed: readonly Vec3[] = [];
  /** The reader turned or zoomed the view since it was last framed: framing leaves it alone. */
  private readerMoved = false;
  private framing: AnimationHandle | undefined;
  readonly resources = new ResourceTracker();

  private readonly env: ViewEnvironment;
  private readonly scheduler: RenderScheduler;
  /** This view as the context budget sees it; `visible` is kept current by `setVisible`. */
  private readonly member: BudgetMember & { visible: boolean };
  private readonly drawFrame: ((renderer: WebGLRenderer, width: number, height: number) => void) | undefined;
  private readonly fallbackText: string;
  private readonly canvasLabel: string;
  private legend: HTMLUListElement | undefined;
  private readonly cleanups: (() => void)[] = [];
  private currentRenderer: WebGLRenderer | null = null;
  private currentCanvas: HTMLCanvasElement | null = null;
  private removeCanvasListeners: (() => void) | undefined;
  private width = 0;
  private height = 0;
  private frames = 0;
  private state: ViewStatus = "waiting";

  constructor(parent: HTMLElement, options: ThreeViewOptions) {
    this.env = { ...pageEnvironment, ...options.environment };
    this.fallbackText = options.fallbackText;
    this.canvasLabel = options.label;
    this.drawFrame = options.draw;

    this.element = el("div", { class: "three-stage" });
    this.element.style.setProperty("--three-aspect", String(options.aspect ?? 4 / 3));
    if (options.narrowAspect !== undefined) {
      this.element.style.setProperty("--three-aspect-narrow", String(options.narrowAspect));
    }
    // Focusable, so that a reader without a mouse can turn it too (./orbit.ts).
    for (const [name, value] of Object.entries(turnableAttributes(options.lang)))
      this.element.setAttribute(name, value);
    this.root = el("div", { class: "three-view" }, this.element);
    if (options.legend && options.legend.length > 0) {
      this.legend = createLegend(options.legend);
      this.root.append(this.legend);
    }
    this.root.dataset.status = this.state;
    parent.append(this.root);

    const camera = options.camera ?? {};
    this.baseFov = camera.fov ?? 35;
    this.designAspect = options.aspect ?? 4 / 3;
    this.camera = new PerspectiveCamera(this.baseFov, this.designAspect, 0.05, 100);
    this.camera.up.set(...(camera.up ?? [0, 0, 1]));
    this.camera.position.set(...(camera.position ?? DEFAULT_CAMERA_POSITION));
    const target = new Vector3(...(camera.target ?? [0, 0, 0]));
    this.camera.lookAt(target);
    // All the scene's labels in one draw call, laid out for whichever camera renders it.
    const labels = this.resources.track(new LabelBatch());
    this.scene.add(labels);
    const viewport = new Vector4();
    this.scene.onBeforeRender = (renderer, scene, renderCamera) => {
      // This render's viewport (a split figure draws two), in CSS pixels.
      const height = renderer.getCurrentViewport(viewport).w / renderer.getPixelRatio();
      labels.update(scene, renderCamera, height);
    };

    this.target = target;
    const distance = this.camera.position.distanceTo(target);
    this.limits = {
      minDistance: distance * MIN_DISTANCE,
      maxDistance: distance * MAX_DISTANCE,
      home: this.camera.position.clone(),
    };
    this.designedOffset = this.camera.position.clone().sub(target);
    /** The camera moved: a zoom changes how big a pixel is at the target (a turn does not, but is as cheap). */
    const cameraMoved = (): void => {
      this.updatePixelScale();
      this.requestRender();
    };
    const onKey = (event: KeyboardEvent): void => {
      if (event.target !== this.element || event.altKey || event.ctrlKey || event.metaKey) return;
      if (this.state === "unavailable" || this.state === "disposed") return;
      this.framing?.cancel();
      if (!orbitByKey(event.key, this.camera, this.target, this.limits)) return;
      // Home is the framed view again; any other key is the reader's own view.
      this.readerMoved = event.key !== "Home";
      event.preventDefault(); // the arrows would scroll the page
      cameraMoved();
    };
    this.element.addEventListener("keydown", onKey);
    this.cleanups.push(() => this.element.removeEventListener("keydown", onKey));
    this.cleanups.push(
      enablePointerOrbit(this.element, {
        camera: this.camera,
        target: this.target,
        limits: this.limits,
        enabled: () => this.state === "live",
        onStart: () => {
          this.framing?.cancel();
          this.readerMoved = true;
        },
        onChange: cameraMoved,
      }),
    );

    this.scheduler = new RenderScheduler(() => this.drawNow(), this.env.frames);
    this.member = {
      visible: false,
      revoke: () => this.releaseRenderer("waiting"),
      grant: () => this.startRenderer(),
    };

    if (this.env.webgl.supported === false) {
      this.showFallback();
      return;
    }
    this.cleanups.push(this.env.observeSize(this.element, (width, height) => this.resize(width, height)));
    this.cleanups.push(this.env.observeVisibility(this.element, (visible) => this.setVisible(visible)));
    const onBeforePrint = (): void => this.printStill();
    const onAfterPrint = (): void => this.element.querySelector(".three-still")?.remove();
    window.addEventListener("beforeprint", onBeforePrint);
    window.addEventListener("afterprint", onAfterPrint);
    this.cleanups.push(() => {
      window.removeEventListener("beforeprint", onBeforePrint);
      window.removeEventListener("afterprint", onAfterPrint);
    });
  }

  /**
   * For printing: the view as it is now, as a picture in place of the canvas (a WebGL canvas
   * prints blank). Drawn and read in one go, so the drawing buffer is still there to read. A
   * view without a renderer (asleep, its context given to another or taken by the browser, or
   * never on screen) borrows one for this picture alone and frees it at once, so printing
   * never holds more contexts than the page already does, plus one. Without WebGL there is no
   * picture: print styles leave the stage out, and the figure prints its formulas and readout.
   */
  printStill(): void {
    let src: string | undefined;
    if (this.state === "live" && this.currentCanvas) {
      this.drawNow();
      src = pictureOf(this.currentCanvas, this.background());
    } else if ((this.state === "waiting" || this.state === "lost") && this.width > 0 && this.height > 0) {
      src = this.borrowedPicture();
    }
    if (src === undefined) return;
    this.element.querySelector(".three-still")?.remove();
    this.element.append(el("img", { class: "three-still", src, alt: this.canvasLabel }));
  }

  /** The stage's colour now: a dark page's picture keeps its dark ground on white paper. */
  private background(): string {
    const colour = getComputedStyle(this.element).backgroundColor;
    return colour && colour !== "rgba(0, 0, 0, 0)" && colour !== "transparent" ? colour : "#ffffff";
  }

  private borrowedPicture(): string | undefined {
    const canvas = document.createElement("canvas");
    let renderer: WebGLRenderer | null = null;
    try {
      renderer = this.env.createRenderer(canvas);
      if (!renderer) return undefined;
      renderer.setClearColor(0x000000, 0);
      this.sizeRenderer(renderer);
      this.drawWith(renderer);
      return pictureOf(canvas, this.background());
    } catch {
      return undefined;
    } finally {
      try {
        renderer?.dispose();
        renderer?.forceContextLoss();
      } catch {
        // Already lost: nothing left to free.
      }
    }
  }

  get status(): ViewStatus {
    return this.state;
  }

  /** The renderer, while one exists (null when asleep without a context, or without WebGL). */
  get renderer(): WebGLRenderer | null {
    return this.currentRenderer;
  }

  /** The canvas being drawn into, while a renderer exists. */
  get canvas(): HTMLCanvasElement | null {
    return this.currentCanvas;
  }

  /** Frames actually drawn since the view was made (also `data-frames` on the canvas). */
  get framesDrawn(): number {
    return this.frames;
  }

  /** Whether the reader asked for reduced motion: scenes should not autoplay then. */
  get reducedMotion(): boolean {
    return this.env.prefersReducedMotion();
  }

  /** The drawing area's size in CSS pixels. */
  get size(): { width: number; height: number } {
    return { width: this.width, height: this.height };
  }

  /** Adds objects to the scene, tracks their GPU resources for dispose, and redraws. */
  add<T extends Object3D>(object: T, ...more: Object3D[]): T {
    for (const item of [object, ...more]) {
      this.resources.track(item);
      this.scene.add(item);
    }
    this.updatePixelScale();
    this.requestRender();
    return object;
  }

  /** Replaces the key under the canvas (e.g. when a toggle renames what an arrow shows). */
  setLegend(items: readonly LegendItem[]): void {
    const next = createLegend(items);
    next.hidden = this.state === "unavailable";
    if (this.legend) this.legend.replaceWith(next);
    else this.root.append(next);
    this.legend = next;
  }

  /** Tracks a geometry, material, texture or object for dispose without adding it. */
  track<T>(resource: T): T {
    return this.resources.track(resource);
  }

  /** Something changed: draw once on the next animation frame (or when the view wakes). */
  requestRender(): void {
    if (this.state === "disposed" || this.state === "unavailable") return;
    this.scheduler.request();
  }

  /**
   * Runs `step(elapsed)` every frame while the view is awake, until it returns false; each
   * frame is drawn after the steps. `elapsed` is the awake time in ms since the start (0 on
   * the first frame), or Infinity once when the animation must jump to its end state (reduced
   * motion, no WebGL, `finishAnimations`): a step must handle that.
   */
  animate(step: AnimationStep, onEnd?: () => void): AnimationHandle {
    if (this.reducedMotion || this.state === "unavailable" || this.state === "disposed") {
      step(JUMP_TO_END);
      onEnd?.();
      this.requestRender();
      return { cancel() {}, running: false };
    }
    return this.scheduler.animate(step, onEnd);
  }

  /** A tween over `duration` ms: `update(t)` with t from 0 to 1 (exactly 1 at the end). */
  tween(duration: number, update: (t: number) => void, onEnd?: () => void): AnimationHandle {
    return this.animate((elapsed) => {
      const t = duration > 0 ? Math.min(1, elapsed / duration) : 1;
      update(t);
      return t < 1;
    }, onEnd);
  }

  /** Jumps every running animation to its end. */
  finishAnimations(): void {
    this.scheduler.finishAll();
  }

  get animating(): boolean {
    return this.scheduler.animating;
  }

  get paused(): boolean {
    return this.scheduler.isPaused;
  }

  /** Pauses the running animations, or lets paused ones go on. Returns whether they are paused now. */
  togglePause(): boolean {
    this.scheduler.setPaused(this.animating && !this.scheduler.isPaused);
    return this.scheduler.isPaused;
  }

  /** Frees everything and removes the view's elements from the page. Safe to call twice. */
  dispose(): void {
    if (this.state === "disposed") return;
    this.scheduler.stop();
    for (const cleanup of this.cleanups.splice(0)) cleanup();
    this.releaseRenderer("disposed");
    this.env.budget.leave(this.member);
    this.resources.dispose();
    this.scene.clear();
    this.root.remove();
    this.setStatus("disposed");
  }

  /** Also shown as `data-status` on the root, for CSS (hide drag hints without WebGL) and tests. */
  private setStatus(status: ViewStatus): void {
    this.state = status;
    this.root.dataset.status = status;
  }

  private setVisible(visible: boolean): void {
    if (this.state === "disposed" || this.state === "unavailable") return;
    this.member.visible = visible;
    if (!visible) {
      this.scheduler.setAwake(false);
      this.env.budget.sleep(this.member);
      return;
    }
    if (this.state === "lost") {
      // A context the browser took (too many on the page, a GPU reset) and never gave back:
      // start afresh with a new canvas rather than stay blank.
      this.releaseRenderer("waiting");
    }
    if (this.currentRenderer) {
      this.env.budget.seen(this.member);
      this.scheduler.setAwake(true);
    } else if (this.env.budget.request(this.member)) {
      this.startRenderer();
    }
  }

  private startRenderer(): void {
    if (this.state !== "waiting" || this.currentRenderer) return;
    if (this.env.webgl.supported === false) {
      this.env.budget.leave(this.member);
      this.showFallback();
      return;
    }
    const canvas = el("canvas", { class: "three-canvas", role: "img", "aria-label": this.canvasLabel });
    let renderer: WebGLRenderer | null = null;
    try {
      renderer = this.env.createRenderer(canvas);
    } catch {
      // A browser that refuses WebGL may throw rather than return null: same outcome.
      renderer = null;
    }
    if (!renderer) {
      this.env.webgl.supported = false;
      this.env.budget.leave(this.member);
      this.showFallback();
      return;
    }
    this.env.webgl.supported = true;
    renderer.setClearColor(0x000000, 0);
    this.currentRenderer = renderer;
    this.currentCanvas = canvas;
    canvas.dataset.frames = String(this.frames);
    this.watchContext(canvas);
    this.element.replaceChildren(canvas);
    this.setStatus("live");
    this.applySize();
    this.scheduler.request();
    this.scheduler.setAwake(this.member.visible);
  }

  /** Frees the renderer and its context; the scene graph stays for the next renderer. */
  private releaseRenderer(next: ViewStatus): void {
    this.scheduler.setAwake(false);
    this.removeCanvasListeners?.();
    this.removeCanvasListeners = undefined;
    const renderer = this.currentRenderer;
    if (renderer) {
      try {
        renderer.dispose();
        // dispose() leaves the context alive until garbage collection; the budget needs it gone now.
        renderer.forceContextLoss();
      } catch {
        // Already lost: nothing left to free.
      }
    }
    this.currentCanvas?.remove();
    this.currentRenderer = null;
    this.currentCanvas = null;
    if (this.state !== "unavailable") this.setStatus(next);
    // Whatever is drawn next is drawn on a fresh canvas.
    if (next === "waiting") this.scheduler.request();
  }

  private watchContext(canvas: HTMLCanvasElement): void {
    const onLost = (event: Event): void => {
      // preventDefault tells the browser we want the context back when it can.
      event.preventDefault();
      this.setStatus("lost");
      this.scheduler.setAwake(false);
    };
    const onRestored = (): void => {
      // three.js re-creates its GPU state and re-uploads buffers and textures on its own.
      this.setStatus("live");
      this.scheduler.request();
      this.scheduler.setAwake(this.member.visible);
    };
    canvas.addEventListener("webglcontextlost", onLost);
    canvas.addEventListener("webglcontextrestored", onRestored);
    this.removeCanvasListeners = () => {
      canvas.removeEventListener("webglcontextlost", onLost);
      canvas.removeEventListener("webglcontextrestored", onRestored);
    };
  }

  private showFallback(): void {
    this.setStatus("unavailable");
    this.scheduler.finishAll();
    this.scheduler.stop();
    this.element.classList.add("three-stage-fallback");
    // Nothing to turn: the explanation is plain text.
    for (const name of Object.keys(turnableAttributes("en"))) this.element.removeAttribute(name);
    this.element.replaceChildren(el("p", { class: "three-fallback" }, this.fallbackText));
    if (this.legend) this.legend.hidden = true;
  }

  private resize(width: number, height: number): void {
    if (width === this.width && height === this.height) return;
    this.width = width;
    this.height = height;
    this.applySize();
    if (this.framed.length > 0) this.frameContent(this.framed, false);
    this.requestRender();
  }

  /**
   * Keeps `points` (world coordinates: the tips of the figure's vectors, its paths, where its
   * labels sit) inside the view with room to spare for the labels, by moving the camera out along
   * the figure's own direction of view, never nearer than the figure placed it. Call it on
   * every change of state; the view also frames again when it is resized. The camera moves
   * only for a change of more than FRAME_THRESHOLD, in a short eased move (at once with
   * `animate` false or under reduced motion), and not at all once the reader has turned or
   * zoomed the view: Home returns to the framed view.
   */
  frameContent(points: readonly Vec3[], animate = true): void {
    this.framed = points;
    const distance = this.distanceToFrame(points);
    const home = this.designedOffset.clone().setLength(distance).add(this.target);
    this.limits.home.copy(home);
    this.limits.maxDistance = Math.max(this.limits.maxDistance, distance * 1.5);
    if (this.readerMoved) return;
    const from = this.camera.position.distanceTo(this.target);
    if (Math.abs(distance - from) <= FRAME_THRESHOLD * from) return;
    this.framing?.cancel();
    const start = this.camera.position.clone();
    const move = (t: number): void => {
      const eased = t * t * (3 - 2 * t);
      this.camera.position.lerpVectors(start, home, eased);
      this.camera.lookAt(this.target);
      this.updatePixelScale();
    };
    if (!animate || this.width <= 0) {
      move(1);
      this.requestRender();
      return;
    }
    this.framing = this.tween(FRAME_MS, move, () => {
      this.framing = undefined;
    });
  }

  /** How far along the figure's direction of view the camera must be to show `points`. */
  private distanceToFrame(points: readonly Vec3[]): number {
    const designed = this.designedOffset.length();
    if (this.width <= 0 || this.height <= 0) return designed;
    const back = this.designedOffset.clone().normalize();
    const right = new Vector3().crossVectors(this.camera.up, back).normalize();
    const up = new Vector3().crossVectors(back, right);
    const tanV = Math.tan((this.camera.fov * Math.PI) / 360);
    const tanH = tanV * (this.width / this.height);
    // The share of each half-extent that content may use, the margin left for the labels.
    const keepX = Math.max(0.3, 1 - (2 * FRAME_MARGIN_X_PX) / this.width);
    const keepY = Math.max(0.3, 1 - (2 * FRAME_MARGIN_Y_PX) / this.height);
    let needed = designed;
    const p = new Vector3();
    for (const point of points) {
      p.set(point[0], point[1], point[2]).sub(this.target);
      const along = p.dot(back);
      needed = Math.max(
        needed,
        along + Math.abs(p.dot(right)) / (tanH * keepX),
        along + Math.abs(p.dot(up)) / (tanV * keepY),
      );
    }
    return needed;
  }

  /**
   * World units per CSS pixel at the orbit target, handed to every PixelSized object (labels,
   * arrows) so text and line widths keep their size on screen at any figure width or zoom.
   */
  get worldPerPixel(): number {
    const height = this.height > 0 ? this.height : 450;
    const distance = this.camera.position.distanceTo(this.target);
    return (2 * Math.tan((this.camera.fov * Math.PI) / 360) * distance) / height;
  }

  private updatePixelScale(): void {
    const scale = this.worldPerPixel;
    this.scene.traverse((object) => {
      if (isPixelSized(object)) object.setPixelScale(scale);
    });
  }

  private applySize(): void {
    if (this.width <= 0 || this.height <= 0) return;
    this.camera.aspect = this.width / this.height;
    this.camera.fov = fieldOfView(this.baseFov, this.camera.aspect, this.designAspect);
    this.camera.updateProjectionMatrix();
    this.updatePixelScale();
    if (this.currentRenderer) this.sizeRenderer(this.currentRenderer);
  }

  private sizeRenderer(renderer: WebGLRenderer): void {
    renderer.setPixelRatio(Math.min(globalThis.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    // false: the CSS sizes the canvas; three.js only sets the drawing-buffer size.
    renderer.setSize(this.width, this.height, false);
  }

  /** One frame into `renderer`: the figure's own draw (two viewports), or the scene whole. */
  private drawWith(renderer: WebGLRenderer): void {
    if (this.drawFrame) this.drawFrame(renderer, this.width, this.height);
    else renderer.render(this.scene, this.camera);
  }

  private drawNow(): void {
    const renderer = this.currentRenderer;
    if (!renderer || this.state !== "live" || this.width <= 0 || this.height <= 0) return;
    try {
      this.drawWith(renderer);
    } catch {
      // A frame that fails (a context lost mid-frame) is simply not counted; the next
      // change draws again. Throwing here would repeat in the console on every frame.
      return;
    }
    this.frames += 1;
    if (this.currentCanvas) this.currentCanvas.dataset.frames = String(this.frames);
  }
}

/**
 * A canvas's picture on `background`, as a data URL, or undefined if it cannot be read. The
 * WebGL canvas is transparent where nothing is drawn: the page's colour shows through it on
 * screen, and the picture must carry it, or a dark theme's light lines would print on white.
 */
function pictureOf(canvas: HTMLCanvasElement, background: string): string | undefined {
  try {
    const flat = document.createElement("canvas");
    flat.width = canvas.width;
    flat.height = canvas.height;
    const context = flat.getContext("2d");
    if (!context) return canvas.toDataURL("image/png");
    context.fillStyle = background;
    context.fillRect(0, 0, flat.width, flat.height);
    context.drawImage(canvas, 0, 0);
    return flat.toDataURL("image/png");
  } catch {
    return undefined;
  }
}
