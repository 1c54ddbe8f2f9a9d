// @vitest-environment happy-dom

import fc from "fast-check";
import { BoxGeometry, Mesh, MeshBasicMaterial, Vector3, type Vector4, type WebGLRenderer } from "three";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { LabelBatch } from "../../../src/scenes/three/label-batch";
import { Label } from "../../../src/scenes/three/labels";
import { KEYS_HINT, TILT_STEP, TURN_STEP, ZOOM_FACTOR } from "../../../src/scenes/three/orbit";
import { fieldOfView, ThreeView, type ThreeViewOptions } from "../../../src/scenes/three/view";
import { fakeEnvironment, pointer } from "./fake-environment";

const FALLBACK =
  "This 3D figure needs WebGL, which this browser has turned off. The numbers below still work.";

let container: HTMLElement;
const errors: unknown[] = [];

beforeEach(() => {
  container = document.createElement("div");
  document.body.append(container);
  errors.length = 0;
  vi.spyOn(console, "error").mockImplementation((...args) => errors.push(args));
  vi.spyOn(console, "warn").mockImplementation((...args) => errors.push(args));
});

afterEach(() => {
  container.remove();
  vi.restoreAllMocks();
});

function makeView(
  env: ReturnType<typeof fakeEnvironment>,
  options: Partial<ThreeViewOptions> = {},
): ThreeView {
  return new ThreeView(container, {
    label: "A test figure",
    lang: "en",
    fallbackText: FALLBACK,
    legend: [{ colour: "#d55e00", label: "x axis" }],
    environment: env.environment,
    ...options,
  });
}

describe("ThreeView: lazy renderer and render on demand", () => {
  it("makes no renderer until the figure comes near the viewport", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    expect(env.creations).toBe(0);
    expect(view.canvas).toBeNull();
    expect(view.status).toBe("waiting");
    expect(view.root.dataset.status).toBe("waiting");
    env.setVisible(view.element, true);
    expect(env.creations).toBe(1);
    expect(view.status).toBe("live");
    expect(view.root.dataset.status).toBe("live");
    expect(view.element.querySelector("canvas")).toBe(view.canvas);
  });

  it("draws once on waking, then nothing while nothing changes", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    env.frames.runAll();
    expect(view.framesDrawn).toBe(1);
    expect(view.canvas?.dataset.frames).toBe("1");
    for (let n = 0; n < 30; n++) env.frames.tick();
    expect(view.framesDrawn).toBe(1);
    expect(env.renderers[0].renders).toBe(1);
  });

  it("coalesces many requests between two frames into one draw", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    env.frames.runAll();
    for (let n = 0; n < 25; n++) view.requestRender();
    expect(env.frames.queued).toBe(1);
    env.frames.runAll();
    expect(view.framesDrawn).toBe(2);
    expect(view.canvas?.dataset.frames).toBe("2");
  });

  it("draws nothing off screen, and catches up with one frame when scrolled back", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    env.frames.runAll();
    env.setVisible(view.element, false);
    view.requestRender();
    view.requestRender();
    env.frames.runAll();
    expect(view.framesDrawn).toBe(1);
    env.setVisible(view.element, true);
    env.frames.runAll();
    expect(view.framesDrawn).toBe(2);
  });

  it("sizes the drawing buffer from the CSS size, with the pixel ratio capped at 2", () => {
    const env = fakeEnvironment({ size: [500, 375] });
    const ratio = globalThis.devicePixelRatio;
    Object.defineProperty(globalThis, "devicePixelRatio", { value: 3, configurable: true });
    try {
      const view = makeView(env);
      env.setVisible(view.element, true);
      expect(env.renderers[0].size).toEqual([500, 375]);
      expect(env.renderers[0].pixelRatio).toBe(2);
      expect(view.camera.aspect).toBeCloseTo(500 / 375, 12);
      env.frames.runAll();
      env.resize(view.element, 320, 240);
      expect(env.renderers[0].size).toEqual([320, 240]);
      env.frames.runAll();
      expect(view.framesDrawn).toBe(2);
    } finally {
      Object.defineProperty(globalThis, "devicePixelRatio", { value: ratio, configurable: true });
    }
  });

  it("knows how many world units one CSS pixel spans at the target, and tells the labels", () => {
    const env = fakeEnvironment({ size: [400, 300] });
    const view = makeView(env);
    const label = view.add(new Label("p", { colour: "#e69f00", pixelHeight: 20 }));
    env.setVisible(view.element, true);
    // Independently: two points worldPerPixel × 100 apart across the line of sight, at the
    // target, project 100 pixels apart on a 300-pixel-high canvas.
    view.camera.updateMatrixWorld(true);
    const up = new Vector3()
      .crossVectors(view.camera.getWorldDirection(new Vector3()), new Vector3(1, 0, 0))
      .normalize();
    const a = view.target.clone().project(view.camera);
    const b = view.target
      .clone()
      .addScaledVector(up, view.worldPerPixel * 100)
      .project(view.camera);
    expect(Math.hypot(b.x - a.x, ((b.y - a.y) * 300) / 400) * 200).toBeCloseTo(100, 6);
    expect(label.scale.y).toBeCloseTo(20 * view.worldPerPixel, 12);
    env.resize(view.element, 200, 150);
    expect(label.scale.y).toBeCloseTo(20 * view.worldPerPixel, 12);
    expect(view.worldPerPixel).toBeGreaterThan(0);
  });

  it("draws every label of its scene through one label batch, for the camera that renders", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    view.add(new Label("p", { colour: "#e69f00" }), new Label("q", { colour: "#0072b2" }));
    const batches = view.scene.children.filter((child) => child instanceof LabelBatch);
    expect(batches).toHaveLength(1);
    const batch = batches[0] as LabelBatch;
    view.scene.updateMatrixWorld();
    view.camera.updateMatrixWorld();
    // What WebGLRenderer.render calls before it draws the scene.
    const renderer = {
      getCurrentViewport: (target: Vector4) => target.set(0, 0, 400, 300),
      getPixelRatio: () => 1,
    } as unknown as WebGLRenderer;
    view.scene.onBeforeRender(renderer, view.scene, view.camera, null as never, null as never, null as never);
    expect(batch.labelsDrawn).toBe(2);
  });

  it("uses the scene's own draw function, with the CSS size, instead of rendering scene and camera", () => {
    const env = fakeEnvironment({ size: [600, 300] });
    const calls: [unknown, number, number][] = [];
    const view = makeView(env, { draw: (renderer, w, h) => calls.push([renderer, w, h]) });
    env.setVisible(view.element, true);
    env.frames.runAll();
    expect(calls).toEqual([[view.renderer, 600, 300]]);
    expect(env.renderers[0].renders).toBe(0);
    expect(view.framesDrawn).toBe(1);
  });
});

describe("ThreeView: turning by pointer and wheel", () => {
  const ctrlWheel = (view: ThreeView, deltaY: number, ctrl = true, deltaMode = 0): WheelEvent => {
    const event = new WheelEvent("wheel", { bubbles: true, cancelable: true, deltaY, deltaMode });
    // happy-dom's WheelEvent leaves out the modifier keys of its init.
    Object.defineProperty(event, "ctrlKey", { value: ctrl });
    view.element.dispatchEvent(event);
    return event;
  };
  const offset = (view: ThreeView) => view.camera.position.clone().sub(view.target);
  const azimuth = (v: Vector3) => Math.atan2(v.y, v.x);
  /** A live view 300 px high (happy-dom lays nothing out), its camera at (4, 0, 1). */
  const liveView = (env: ReturnType<typeof fakeEnvironment>) => {
    const view = makeView(env, { camera: { position: [4, 0, 1], target: [0, 0, 0] } });
    Object.defineProperty(view.element, "clientHeight", { value: 300 });
    env.setVisible(view.element, true);
    env.frames.runAll();
    return view;
  };

  it("a mouse dragged across turns the camera about the up axis, the view's height a whole turn, and redraws", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const before = offset(view);
    const drawn = view.framesDrawn;
    pointer(view, "pointerdown", 100, 100);
    pointer(view, "pointermove", 130, 100);
    pointer(view, "pointermove", 175, 100);
    pointer(view, "pointerup", 175, 100);
    const after = offset(view);
    // 75 px of 300 is a quarter turn; dragging right turns the scene right: the camera left.
    expect(azimuth(after) - azimuth(before)).toBeCloseTo(-Math.PI / 2, 12);
    expect(after.length()).toBeCloseTo(before.length(), 12);
    expect(after.z).toBeCloseTo(before.z, 12);
    env.frames.runAll();
    expect(view.framesDrawn).toBe(drawn + 1);
    // Released: moving on does nothing.
    pointer(view, "pointermove", 250, 100);
    expect(offset(view).distanceTo(after)).toBeLessThan(1e-12);
    expect(errors).toEqual([]);
  });

  it("a drag down tilts the camera over the target, never past 5° from straight over it", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const up = new Vector3(0, 0, 1);
    const before = offset(view).angleTo(up);
    pointer(view, "pointerdown", 100, 100);
    pointer(view, "pointermove", 100, 110);
    expect(offset(view).angleTo(up)).toBeCloseTo(before - (2 * Math.PI * 10) / 300, 12);
    pointer(view, "pointermove", 100, 400);
    expect(offset(view).angleTo(up)).toBeCloseTo((5 * Math.PI) / 180, 12);
    pointer(view, "pointermove", 100, -400);
    expect(offset(view).angleTo(up)).toBeCloseTo(Math.PI - (5 * Math.PI) / 180, 12);
  });

  it("leaves a press another handler claimed, a press without a picture and other buttons alone", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const before = view.camera.position.clone();
    const claim = (event: Event) => event.preventDefault();
    view.element.addEventListener("pointerdown", claim, { capture: true });
    pointer(view, "pointerdown", 100, 100);
    pointer(view, "pointermove", 200, 150);
    pointer(view, "pointerup", 200, 150);
    view.element.removeEventListener("pointerdown", claim, { capture: true });
    pointer(view, "pointerdown", 100, 100, { button: 2 });
    pointer(view, "pointermove", 200, 150);
    pointer(view, "pointerup", 200, 150);
    expect(view.camera.position.distanceTo(before)).toBe(0);

    const blind = makeView(fakeEnvironment({ webgl: false }), { camera: { position: [4, 0, 1] } });
    const still = blind.camera.position.clone();
    pointer(blind, "pointerdown", 100, 100);
    pointer(blind, "pointermove", 200, 150);
    expect(blind.camera.position.distanceTo(still)).toBe(0);
  });

  it("two fingers zoom by how far apart they move and turn by their midpoint; one lifted, the other turns on", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const before = offset(view);
    const touch = (type: string, id: number, x: number, y: number) =>
      pointer(view, type, x, y, { pointerId: id, pointerType: "touch" });
    touch("pointerdown", 1, 100, 100);
    touch("pointerdown", 2, 200, 100);
    touch("pointermove", 2, 250, 100); // spread 100 → 150, midpoint 25 px right
    const after = offset(view);
    expect(after.length()).toBeCloseTo((before.length() * 100) / 150, 12);
    expect(azimuth(after) - azimuth(before)).toBeCloseTo((-2 * Math.PI * 25) / 300, 12);
    touch("pointerup", 1, 100, 100);
    const turned = azimuth(offset(view));
    touch("pointermove", 2, 280, 100);
    expect(azimuth(offset(view)) - turned).toBeCloseTo((-2 * Math.PI * 30) / 300, 12);
    expect(offset(view).length()).toBeCloseTo(after.length(), 12);
  });

  it("a plain wheel is the page scrolling; ctrl + wheel zooms, within the keys' limits, and not the page", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const distance = offset(view).length();
    const plain = ctrlWheel(view, 100, false);
    expect(plain.defaultPrevented).toBe(false);
    expect(offset(view).length()).toBe(distance);
    const zoom = ctrlWheel(view, 100);
    expect(zoom.defaultPrevented, "the browser does not zoom the page").toBe(true);
    expect(offset(view).length()).toBeCloseTo(distance / 0.95, 12);
    ctrlWheel(view, -200);
    expect(offset(view).length()).toBeCloseTo(distance * 0.95, 12);
    for (let n = 0; n < 50; n++) ctrlWheel(view, -100);
    expect(offset(view).length()).toBeCloseTo(distance * 0.4, 12);
    for (let n = 0; n < 50; n++) ctrlWheel(view, 100);
    expect(offset(view).length()).toBeCloseTo(distance * 2.5, 12);
  });

  it("a pinch's small steps count ten times, a wheel's notch in lines as 16 pixels a line, and no step nothing", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const distance = offset(view).length();
    ctrlWheel(view, -5); // a pinch outwards
    expect(offset(view).length()).toBeCloseTo(distance * 0.95 ** 0.5, 12);
    ctrlWheel(view, 3, true, 1); // a notch of 3 lines, 48 pixels: not a pinch
    expect(offset(view).length()).toBeCloseTo(distance * 0.95 ** 0.5 * 0.95 ** -0.48, 12);
    const before = view.camera.position.clone();
    ctrlWheel(view, 0);
    expect(view.camera.position.distanceTo(before)).toBe(0);
  });

  it("a tap, or a finger that goes on to scroll the page, is no turn: framing still moves the view", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    const view = liveView(env);
    env.resize(view.element, 640, 480);
    pointer(view, "pointerdown", 100, 100);
    pointer(view, "pointerup", 100, 100);
    pointer(view, "pointerdown", 100, 100, { pointerType: "touch" });
    pointer(view, "pointermove", 100, 100, { pointerType: "touch" });
    pointer(view, "pointercancel", 100, 100, { pointerType: "touch" });
    const before = view.camera.position.clone();
    view.frameContent([[0, 12, 0]]);
    expect(view.camera.position.length()).toBeGreaterThan(before.length());
  });

  it("one finger up or down is the page scrolling and leaves the view as it was; sideways, it turns it", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const touch = (type: string, x: number, y: number) => pointer(view, type, x, y, { pointerType: "touch" });
    const before = offset(view);
    // The browser sends the first moves of a scroll before it cancels the pointer.
    touch("pointerdown", 100, 200);
    for (const y of [196, 190, 182]) touch("pointermove", 101, y);
    touch("pointercancel", 101, 182);
    expect(offset(view).distanceTo(before), "not tilted").toBe(0);
    touch("pointerdown", 100, 200);
    touch("pointermove", 104, 201); // within the slop: nothing yet
    expect(offset(view).distanceTo(before)).toBe(0);
    touch("pointermove", 130, 204);
    expect(azimuth(offset(view)) - azimuth(before)).toBeCloseTo((-2 * Math.PI * 30) / 300, 12);
    touch("pointermove", 130, 240); // once turning, up and down tilt it too
    expect(offset(view).angleTo(new Vector3(0, 0, 1))).toBeLessThan(before.angleTo(new Vector3(0, 0, 1)));
  });

  it("a pen's tip turns the view, its barrel button does not", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    const before = offset(view);
    pointer(view, "pointerdown", 100, 100, { pointerType: "pen", button: 2 });
    pointer(view, "pointermove", 160, 100, { pointerType: "pen" });
    pointer(view, "pointerup", 160, 100, { pointerType: "pen" });
    expect(offset(view).distanceTo(before)).toBe(0);
    pointer(view, "pointerdown", 100, 100, { pointerType: "pen" });
    pointer(view, "pointermove", 160, 100, { pointerType: "pen" });
    expect(azimuth(offset(view)) - azimuth(before)).toBeCloseTo((-2 * Math.PI * 60) / 300, 12);
  });

  it("after the reader turns it, framing leaves the view alone", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    const view = liveView(env);
    env.resize(view.element, 640, 480);
    pointer(view, "pointerdown", 100, 100);
    pointer(view, "pointermove", 120, 100);
    pointer(view, "pointerup", 120, 100);
    const turned = view.camera.position.clone();
    view.frameContent([[0, 12, 0]]);
    expect(view.camera.position.distanceTo(turned)).toBeLessThan(1e-12);
  });

  it("removes its listeners when disposed, even in the middle of a drag", () => {
    const env = fakeEnvironment();
    const view = liveView(env);
    pointer(view, "pointerdown", 100, 100);
    pointer(view, "pointermove", 110, 100);
    view.dispose();
    const before = view.camera.position.clone();
    pointer(view, "pointermove", 200, 100);
    expect(view.camera.position.distanceTo(before)).toBe(0);
  });
});

describe("ThreeView: turning from the keyboard", () => {
  const key = (view: ThreeView, name: string): KeyboardEvent => {
    const event = new KeyboardEvent("keydown", { key: name, bubbles: true, cancelable: true });
    view.element.dispatchEvent(event);
    return event;
  };
  const offset = (view: ThreeView) => view.camera.position.clone().sub(view.target);

  it("is focusable and says which keys turn it, in the page's language", () => {
    const env = fakeEnvironment();
    const view = makeView(env, { lang: "pl" });
    expect(view.element.tabIndex).toBe(0);
    expect(view.element.getAttribute("role")).toBe("group");
    expect(view.element.getAttribute("aria-label")).toBe(KEYS_HINT.pl);
    expect(view.element.getAttribute("aria-keyshortcuts")).toContain("ArrowLeft");
  });

  it("← and → turn the camera about the up axis by a step, keeping its distance and height", () => {
    const env = fakeEnvironment();
    const view = makeView(env, { camera: { position: [4, 3, 2], target: [0, 0, 0.5] } });
    env.setVisible(view.element, true);
    env.frames.runAll();
    const drawn = view.framesDrawn;
    const before = offset(view);
    const event = key(view, "ArrowRight");
    expect(event.defaultPrevented, "the page does not scroll").toBe(true);
    const after = offset(view);
    expect(after.length()).toBeCloseTo(before.length(), 12);
    expect(after.z).toBeCloseTo(before.z, 12);
    const turned = Math.atan2(after.y, after.x) - Math.atan2(before.y, before.x);
    expect(turned).toBeCloseTo(TURN_STEP, 12);
    key(view, "ArrowLeft");
    expect(offset(view).distanceTo(before)).toBeLessThan(1e-12);
    env.frames.runAll();
    expect(view.framesDrawn).toBe(drawn + 1);
    // The camera looks at the target after every move.
    const looking = new Vector3();
    view.camera.getWorldDirection(looking);
    expect(looking.angleTo(offset(view).negate())).toBeLessThan(1e-9);
  });

  it("↑ and ↓ tilt over and under the target, never past the poles", () => {
    const env = fakeEnvironment();
    const view = makeView(env, { camera: { position: [4, 0, 0], target: [0, 0, 0] } });
    const up = new Vector3(0, 0, 1);
    key(view, "ArrowUp");
    expect(offset(view).angleTo(up)).toBeCloseTo(Math.PI / 2 - TILT_STEP, 12);
    for (let n = 0; n < 30; n++) key(view, "ArrowUp");
    expect(offset(view).angleTo(up)).toBeCloseTo((5 * Math.PI) / 180, 12);
    for (let n = 0; n < 40; n++) key(view, "ArrowDown");
    expect(offset(view).angleTo(up)).toBeCloseTo(Math.PI - (5 * Math.PI) / 180, 12);
    expect(offset(view).length()).toBeCloseTo(4, 12);
  });

  it("+ and − zoom within the mouse's limits, and Home puts the camera back", () => {
    const env = fakeEnvironment();
    const view = makeView(env, { camera: { position: [4, 0, 0], target: [0, 0, 0] } });
    key(view, "+");
    expect(offset(view).length()).toBeCloseTo(4 * ZOOM_FACTOR, 12);
    for (let n = 0; n < 20; n++) key(view, "+");
    expect(offset(view).length()).toBeCloseTo(4 * 0.4, 12);
    for (let n = 0; n < 20; n++) key(view, "-");
    expect(offset(view).length()).toBeCloseTo(4 * 2.5, 12);
    key(view, "ArrowLeft");
    key(view, "Home");
    expect(view.camera.position.toArray()).toEqual([4, 0, 0]);
  });

  it("leaves other keys, modified keys and keys from inside to the page", () => {
    const env = fakeEnvironment();
    const view = makeView(env, { camera: { position: [4, 0, 0], target: [0, 0, 0] } });
    expect(key(view, "k").defaultPrevented).toBe(false);
    const withCtrl = new KeyboardEvent("keydown", {
      key: "ArrowLeft",
      ctrlKey: true,
      bubbles: true,
      cancelable: true,
    });
    view.element.dispatchEvent(withCtrl);
    expect(withCtrl.defaultPrevented).toBe(false);
    const inner = document.createElement("button");
    view.element.append(inner);
    inner.dispatchEvent(new KeyboardEvent("keydown", { key: "ArrowLeft", bubbles: true, cancelable: true }));
    expect(view.camera.position.toArray()).toEqual([4, 0, 0]);
  });

  it("without WebGL it is plain text, not a focusable view", () => {
    const env = fakeEnvironment({ webgl: false });
    const view = makeView(env);
    env.setVisible(view.element, true);
    expect(view.element.hasAttribute("tabindex")).toBe(false);
    expect(view.element.hasAttribute("role")).toBe(false);
  });
});

describe("ThreeView: animations", () => {
  it("a tween runs over about its duration, ends at exactly 1 and then stops the frame loop", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    env.frames.runAll();
    const seen: number[] = [];
    let ended = false;
    view.tween(
      1000,
      (t) => seen.push(t),
      () => {
        ended = true;
      },
    );
    const frames = env.frames.runAll(20);
    expect(frames).toBe(51);
    expect(seen[0]).toBe(0);
    expect(seen[seen.length - 1]).toBe(1);
    expect(seen.every((t, n) => n === 0 || t > seen[n - 1])).toBe(true);
    expect(ended).toBe(true);
    const drawn = view.framesDrawn;
    for (let n = 0; n < 10; n++) env.frames.tick();
    expect(view.framesDrawn).toBe(drawn);
  });

  it("with prefers-reduced-motion a tween jumps to its end: no frame loop", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    const view = makeView(env);
    env.setVisible(view.element, true);
    env.frames.runAll();
    const seen: number[] = [];
    view.tween(1000, (t) => seen.push(t));
    expect(seen).toEqual([1]);
    expect(view.animating).toBe(false);
    expect(env.frames.runAll()).toBe(1);
  });

  it("pauses off screen and goes on where it was when scrolled back", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    const seen: number[] = [];
    view.tween(100, (t) => seen.push(t));
    env.frames.tick(20);
    env.frames.tick(20);
    env.setVisible(view.element, false);
    env.frames.tick(5000);
    expect(seen).toEqual([0, 0.2]);
    env.setVisible(view.element, true);
    env.frames.runAll(20);
    expect(seen).toEqual([0, 0.2, 0.2, 0.4, 0.6, 0.8, 1]);
  });
});

describe("ThreeView: the page's context budget", () => {
  it("a sleeping view gives its context to a view that wakes when the budget is full, and gets one back later", () => {
    const env = fakeEnvironment({ limit: 2 });
    const a = makeView(env);
    const b = makeView(env);
    const c = makeView(env);
    const mesh = a.add(new Mesh(new BoxGeometry(), new MeshBasicMaterial()));
    env.setVisible(a.element, true);
    env.setVisible(b.element, true);
    env.frames.runAll();
    const firstCanvas = a.canvas;
    env.setVisible(a.element, false);
    env.setVisible(c.element, true);
    // a was the least recently visible sleeping view: its renderer and context are gone.
    expect(env.renderers[0].disposed).toBe(true);
    expect(env.renderers[0].contextLost).toBe(true);
    expect(a.canvas).toBeNull();
    expect(firstCanvas?.isConnected).toBe(false);
    expect(c.status).toBe("live");
    // Its scene graph survives for the next renderer.
    expect(a.scene.children).toContain(mesh);
    // Back on screen while b and c are visible: a waits; when c leaves, a gets the slot.
    env.setVisible(a.element, true);
    expect(a.status).toBe("waiting");
    env.setVisible(c.element, false);
    expect(a.status).toBe("live");
    expect(env.creations).toBe(4);
    env.frames.runAll();
    expect(env.renderers[3].renders).toBe(1);
    expect(a.canvas).not.toBe(firstCanvas);
  });

  it("dispose frees the slot for a waiting view", () => {
    const env = fakeEnvironment({ limit: 1 });
    const a = makeView(env);
    const b = makeView(env);
    env.setVisible(a.element, true);
    env.setVisible(b.element, true);
    expect(b.status).toBe("waiting");
    a.dispose();
    expect(b.status).toBe("live");
  });
});

describe("ThreeView without WebGL", () => {
  for (const webgl of [false, "throw"] as const) {
    it(`shows the scene's explanation in place of the canvas when the renderer ${webgl === false ? "cannot be made" : "throws"}`, () => {
      const env = fakeEnvironment({ webgl });
      const view = makeView(env);
      env.setVisible(view.element, true);
      expect(view.status).toBe("unavailable");
      expect(view.root.dataset.status).toBe("unavailable");
      expect(view.element.querySelector("canvas")).toBeNull();
      expect(view.element.textContent).toBe(FALLBACK);
      expect(view.root.querySelector<HTMLElement>(".three-legend")?.hidden).toBe(true);
      view.requestRender();
      expect(env.frames.queued).toBe(0);
      expect(errors).toEqual([]);
    });
  }

  it("detects once per page: later views show the explanation without trying again", () => {
    const env = fakeEnvironment({ webgl: false });
    const first = makeView(env);
    env.setVisible(first.element, true);
    const second = makeView(env);
    expect(second.status).toBe("unavailable");
    expect(second.element.textContent).toBe(FALLBACK);
    env.setVisible(second.element, true);
    expect(env.creations).toBe(1);
    expect(env.environment.budget.live).toBe(0);
  });

  it("animations jump to their end, since nothing will ever draw them", () => {
    const env = fakeEnvironment({ webgl: false });
    const view = makeView(env);
    env.setVisible(view.element, true);
    const seen: number[] = [];
    view.tween(1000, (t) => seen.push(t));
    expect(seen).toEqual([1]);
  });

  it("an animation started before the failure is detected jumps to its end then", () => {
    const env = fakeEnvironment({ webgl: false });
    const view = makeView(env);
    const seen: number[] = [];
    view.tween(1000, (t) => seen.push(t));
    expect(seen).toEqual([]);
    env.setVisible(view.element, true);
    expect(seen).toEqual([1]);
  });
});

describe("ThreeView: lost contexts", () => {
  it("prevents the default on context loss, draws nothing meanwhile and redraws on restore", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    env.frames.runAll();
    const lost = new Event("webglcontextlost", { cancelable: true });
    view.canvas?.dispatchEvent(lost);
    expect(lost.defaultPrevented).toBe(true);
    expect(view.status).toBe("lost");
    view.requestRender();
    env.frames.runAll();
    expect(view.framesDrawn).toBe(1);
    view.canvas?.dispatchEvent(new Event("webglcontextrestored"));
    expect(view.status).toBe("live");
    env.frames.runAll();
    expect(view.framesDrawn).toBe(2);
  });

  it("a context that never comes back is replaced when the figure is scrolled to again", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    env.setVisible(view.element, true);
    view.canvas?.dispatchEvent(new Event("webglcontextlost", { cancelable: true }));
    env.setVisible(view.element, false);
    env.setVisible(view.element, true);
    expect(env.creations).toBe(2);
    expect(view.status).toBe("live");
    env.frames.runAll();
    expect(env.renderers[1].renders).toBe(1);
  });
});

describe("ThreeView.dispose", () => {
  it("frees geometries, materials, textures, the renderer and observers, and leaves the container empty", () => {
    const env = fakeEnvironment();
    const view = makeView(env);
    const geometry = new BoxGeometry();
    const material = new MeshBasicMaterial();
    const disposed: string[] = [];
    geometry.addEventListener("dispose", () => disposed.push("geometry"));
    material.addEventListener("dispose", () => disposed.push("material"));
    view.add(new Mesh(geometry, material));
    env.setVisible(view.element, true);
    env.frames.runAll();
    view.dispose();
    expect(disposed.sort()).toEqual(["geometry", "material"]);
    expect(env.renderers[0].disposed).toBe(true);
    expect(env.renderers[0].contextLost).toBe(true);
    expect(env.observers).toBe(0);
    expect(container.childNodes.length).toBe(0);
    expect(env.environment.budget.live).toBe(0);
    expect(view.status).toBe("disposed");
    view.requestRender();
    expect(env.frames.queued).toBe(0);
    view.dispose();
  });
});

describe("fieldOfView", () => {
  const halfWidth = (fov: number, aspect: number) => Math.tan((fov * Math.PI) / 360) * aspect;

  it("keeps the figure's angle when the view is as wide as designed or wider", () => {
    expect(fieldOfView(35, 4 / 3, 4 / 3)).toBe(35);
    expect(fieldOfView(35, 2.5, 4 / 3)).toBe(35);
  });

  it("widens it for a narrower view so that the designed width still fits across", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 10, max: 80, noNaN: true }),
        fc.double({ min: 0.5, max: 3, noNaN: true }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
        (fov, design, shrink) => {
          const aspect = design * shrink;
          const wider = fieldOfView(fov, aspect, design);
          expect(wider).toBeGreaterThanOrEqual(fov - 1e-9);
          expect(wider).toBeLessThan(180);
          expect(halfWidth(wider, aspect)).toBeCloseTo(halfWidth(fov, design), 9);
        },
      ),
    );
  });

  it("is the figure's angle for a view with no size yet", () => {
    expect(fieldOfView(35, 0, 4 / 3)).toBe(35);
    expect(fieldOfView(35, Number.NaN, 4 / 3)).toBe(35);
  });
});

describe("ThreeView: framing its content", () => {
  const key = (view: ThreeView, name: string): void => {
    view.element.dispatchEvent(new KeyboardEvent("keydown", { key: name, bubbles: true, cancelable: true }));
  };
  /** The content's points projected to the view, as fractions of its half-width and half-height. */
  function projected(view: ThreeView, points: readonly [number, number, number][]): number[] {
    view.camera.updateMatrixWorld();
    return points.flatMap(([x, y, z]) => {
      const p = new Vector3(x, y, z).project(view.camera);
      return [Math.abs(p.x), Math.abs(p.y)];
    });
  }

  it("moves out along its own direction until far points fit, never nearer than designed", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    const view = makeView(env, { camera: { position: [4, 3, 2], target: [0, 0, 0] } });
    env.resize(view.element, 640, 480);
    const designed = view.camera.position.clone();
    view.frameContent([[0.5, 0, 0]]);
    expect(view.camera.position.distanceTo(designed)).toBeLessThan(1e-12);
    const far: [number, number, number][] = [
      [10, 0, 0],
      [0, 10, 0],
      [0, 0, -6],
    ];
    view.frameContent(far);
    const moved = view.camera.position.clone();
    expect(moved.length()).toBeGreaterThan(designed.length() * 1.5);
    expect(moved.clone().normalize().angleTo(designed.clone().normalize())).toBeLessThan(1e-9);
    for (const share of projected(view, far)) expect(share).toBeLessThan(1);
    // The margin for labels: the farthest point stays clear of the edge.
    expect(Math.max(...projected(view, far))).toBeLessThan(1 - 80 / 640);
    // Back to a small content: back to the designed view.
    view.frameContent([[0.5, 0, 0]]);
    expect(view.camera.position.distanceTo(designed)).toBeLessThan(1e-9);
  });

  it("eases the move over a few frames, or jumps under reduced motion", () => {
    const env = fakeEnvironment();
    const view = makeView(env, { camera: { position: [4, 0, 0], target: [0, 0, 0] } });
    env.resize(view.element, 400, 300);
    env.setVisible(view.element, true);
    view.frameContent([[0, 12, 0]]);
    const start = view.camera.position.length();
    env.frames.runAll();
    expect(view.camera.position.length()).toBeGreaterThan(start);
  });

  it("leaves a view the reader has turned alone; Home goes to the framed view", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    const view = makeView(env, { camera: { position: [4, 0, 0], target: [0, 0, 0] } });
    env.resize(view.element, 640, 480);
    key(view, "ArrowLeft");
    const turned = view.camera.position.clone();
    view.frameContent([[0, 12, 0]]);
    expect(view.camera.position.distanceTo(turned)).toBeLessThan(1e-12);
    key(view, "Home");
    expect(view.camera.position.length()).toBeGreaterThan(4 * 1.5);
    expect(view.camera.position.y).toBeCloseTo(0, 9);
    // Home makes it the framed view again: the next change of content frames it.
    view.frameContent([[0.5, 0, 0]]);
    expect(view.camera.position.toArray().map((c) => Number(c.toFixed(9)))).toEqual([4, 0, 0]);
  });

  it("frames again for its new shape when resized", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    const view = makeView(env, { camera: { position: [4, 0, 0], target: [0, 0, 0] } });
    env.resize(view.element, 640, 480);
    view.frameContent([[0, 6, 0]]);
    const wide = view.camera.position.length();
    env.resize(view.element, 240, 480);
    expect(view.camera.position.length()).toBeGreaterThan(wide);
  });
});
