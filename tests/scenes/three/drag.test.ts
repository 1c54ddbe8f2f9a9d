// @vitest-environment happy-dom

import { Vector3 } from "three";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import type { Vec3 } from "../../../src/math/vec3";
import { enableDrag, GrabHandle } from "../../../src/scenes/three/drag";
import { ThreeView } from "../../../src/scenes/three/view";
import { fakeEnvironment, pointer } from "./fake-environment";

const WIDTH = 400;
const HEIGHT = 300;
let container: HTMLElement;

beforeEach(() => {
  container = document.createElement("div");
  document.body.append(container);
});

afterEach(() => {
  container.remove();
  vi.restoreAllMocks();
});

/** A live 400 × 300 view at the page's top left, a handle at `p`, and what the drag reported. */
function dragScene(p: Vec3) {
  const env = fakeEnvironment();
  const view = new ThreeView(container, {
    label: "A test figure",
    lang: "en",
    fallbackText: "No WebGL.",
    camera: { position: [4, 3, 2], target: [0, 0, 0] },
    environment: env.environment,
  });
  view.element.getBoundingClientRect = () => new DOMRect(0, 0, WIDTH, HEIGHT);
  Object.defineProperty(view.element, "clientHeight", { value: HEIGHT });
  env.setVisible(view.element, true);
  env.resize(view.element, WIDTH, HEIGHT);
  const handle = new GrabHandle();
  handle.setPoint(p);
  view.add(handle);
  let point = p;
  const log = { starts: 0, ends: 0, moves: [] as Vec3[] };
  enableDrag(view, {
    handle,
    point: () => point,
    onDrag: (to) => {
      point = to;
      log.moves.push(to);
    },
    onStart: () => log.starts++,
    onEnd: () => log.ends++,
  });
  return { view, log };
}

/**
 * Where `p` is on the stage, in CSS pixels, by three.js's projection from where the camera is
 * now (a copy's matrices, brought up to date: the view's own are left as they are).
 */
function onStage(view: ThreeView, p: Vec3): { x: number; y: number } {
  const camera = view.camera.clone();
  camera.updateMatrixWorld();
  const v = new Vector3(...p).project(camera);
  return { x: ((v.x + 1) / 2) * WIDTH, y: ((1 - v.y) / 2) * HEIGHT };
}

describe("dragging a point by its handle", () => {
  const P: Vec3 = [0.5, 0.8, 0.3];

  it("grabs within the handle's radius in CSS pixels, and turns the view instead beyond it", () => {
    const { view, log } = dragScene(P);
    const at = onStage(view, P);
    const camera = view.camera.position.clone();
    pointer(view, "pointerdown", at.x + 23, at.y);
    pointer(view, "pointerup", at.x + 23, at.y);
    expect(log.starts).toBe(0);
    const press = pointer(view, "pointerdown", at.x + 15, at.y - 15);
    expect(log.starts).toBe(1);
    expect(press.defaultPrevented, "the view's orbit leaves the press alone").toBe(true);
    pointer(view, "pointermove", at.x + 45, at.y - 15);
    pointer(view, "pointerup", at.x + 45, at.y - 15);
    expect(log.ends).toBe(1);
    expect(view.camera.position.distanceTo(camera), "the view did not turn").toBe(0);
  });

  it("moves the point under the pointer, in the plane through it that faces the camera, keeping where it was held", () => {
    const { view, log } = dragScene(P);
    const at = onStage(view, P);
    const held = { x: 8, y: -6 }; // pressed this far from the point
    pointer(view, "pointerdown", at.x + held.x, at.y + held.y);
    for (const [dx, dy] of [
      [30, -20],
      [-70, 55],
      [120, 90],
    ]) {
      pointer(view, "pointermove", at.x + held.x + dx, at.y + held.y + dy);
      const to = log.moves.at(-1);
      if (!to) throw new Error("no move reported");
      const now = onStage(view, to);
      expect(now.x).toBeCloseTo(at.x + dx, 6);
      expect(now.y).toBeCloseTo(at.y + dy, 6);
      const facing = new Vector3();
      view.camera.getWorldDirection(facing);
      expect(new Vector3(...to).sub(new Vector3(...P)).dot(facing)).toBeCloseTo(0, 9);
    }
  });

  it("keeps the view still while a finger drags the point, whatever a second finger does", () => {
    const { view, log } = dragScene(P);
    const at = onStage(view, P);
    const finger = (type: string, id: number, x: number, y: number) =>
      pointer(view, type, x, y, { pointerId: id, pointerType: "touch", isPrimary: id === 1 });
    const camera = view.camera.position.clone();
    finger("pointerdown", 1, at.x, at.y);
    expect(log.starts).toBe(1);
    finger("pointerdown", 2, at.x + 120, at.y);
    finger("pointermove", 2, at.x + 200, at.y + 40);
    finger("pointermove", 1, at.x + 10, at.y);
    expect(view.camera.position.distanceTo(camera)).toBe(0);
    expect(log.moves.length).toBe(1);
  });

  it("marks the stage grabbable while a mouse hovers over the handle", () => {
    const { view } = dragScene(P);
    const at = onStage(view, P);
    pointer(view, "pointermove", at.x + 5, at.y + 5);
    expect(view.element.classList.contains("three-grabbable")).toBe(true);
    pointer(view, "pointermove", at.x + 60, at.y);
    expect(view.element.classList.contains("three-grabbable")).toBe(false);
  });

  it("finds the handle where the camera is now, turned by keys before any frame was drawn", () => {
    const { view, log } = dragScene(P);
    view.element.dispatchEvent(
      new KeyboardEvent("keydown", { key: "ArrowLeft", bubbles: true, cancelable: true }),
    );
    const at = onStage(view, P);
    pointer(view, "pointerdown", at.x, at.y);
    expect(log.starts).toBe(1);
  });
});
