/**
 * Dragging a point of the figure with the pointer (mouse, pen or finger): grab `handle`, and
 * the point follows the pointer in the plane through it that faces the camera. A press that
 * misses the handle turns the view as usual (./orbit.ts). Keyboard users
 * edit the same value in the scene's number fields, so this adds nothing they lack.
 */
import { Object3D, Plane, Ray, Vector3 } from "three";
import type { Vec3 } from "../../math/vec3";
import type { ThreeView } from "./view";

/**
 * Where a point can be grabbed: within `radiusPixels` CSS pixels of it on screen, however far
 * the camera is, so it is as easy to hit on a phone as on a desktop and kinder to fingers than
 * an arrow tip. Never drawn. Add it to the scene (it follows its parents) and move it with
 * `setPoint`.
 */
export class GrabHandle extends Object3D {
  constructor(readonly radiusPixels = 22) {
    super();
  }

  setPoint(p: Vec3): void {
    this.position.set(p[0], p[1], p[2]);
  }
}

export interface DragOptions {
  /** What can be grabbed. */
  handle: GrabHandle;
  /** Where the dragged point is now. */
  point(): Vec3;
  /** The pointer moved the point to `to`. */
  onDrag(to: Vec3): void;
  onStart?(): void;
  onEnd?(): void;
}

/** Wires the drag to `view.element`; returns a function that removes every listener. */
export function enableDrag(view: ThreeView, options: DragOptions): () => void {
  const element = view.element;
  const ray = new Ray();
  const plane = new Plane();
  const hit = new Vector3();
  const grabOffset = new Vector3();
  const normal = new Vector3();
  const onScreen = new Vector3();
  let dragging: number | undefined;

  /**
   * The stage's box, with the camera's matrices brought up to date (turned by keys or the
   * pointer since the last frame, they may not be); undefined while the stage has no size.
   */
  const stage = (): DOMRect | undefined => {
    const box = element.getBoundingClientRect();
    if (box.width <= 0 || box.height <= 0) return undefined;
    view.camera.updateMatrixWorld();
    return box;
  };

  /** Aims `ray` from the camera through the pointer at (x, y) on `box`. */
  const aim = (box: DOMRect, event: { clientX: number; clientY: number }): void => {
    const camera = view.camera;
    ray.origin.setFromMatrixPosition(camera.matrixWorld);
    ray.direction
      .set(
        ((event.clientX - box.left) / box.width) * 2 - 1,
        -((event.clientY - box.top) / box.height) * 2 + 1,
        0.5,
      )
      .unproject(camera)
      .sub(ray.origin)
      .normalize();
  };

  /** Whether the pointer is within the handle's radius of it on screen (and the handle in front). */
  const overHandle = (box: DOMRect | undefined, event: { clientX: number; clientY: number }): boolean => {
    if (!box) return false;
    options.handle.getWorldPosition(onScreen).project(view.camera);
    if (onScreen.z < -1 || onScreen.z > 1) return false;
    const dx = ((onScreen.x + 1) / 2) * box.width + box.left - event.clientX;
    const dy = ((1 - onScreen.y) / 2) * box.height + box.top - event.clientY;
    return Math.hypot(dx, dy) <= options.handle.radiusPixels;
  };

  const onDown = (event: PointerEvent): void => {
    // A second finger while one drags the point would turn the view under it, and the point
    // moves in a plane that faces the camera as it was: the drag keeps the view still.
    if (dragging !== undefined) {
      event.preventDefault();
      return;
    }
    if (view.status !== "live" || !event.isPrimary || event.button !== 0) return;
    const box = stage();
    if (!box || !overHandle(box, event)) return;
    aim(box, event);
    // Capture phase on the stage, so this runs before the view's orbit, which leaves a press
    // whose default is prevented alone: the view does not turn while the point is dragged.
    event.stopPropagation();
    event.preventDefault();
    const [x, y, z] = options.point();
    const start = new Vector3(x, y, z);
    view.camera.getWorldDirection(normal);
    plane.setFromNormalAndCoplanarPoint(normal, start);
    grabOffset.set(0, 0, 0);
    if (ray.intersectPlane(plane, hit)) grabOffset.subVectors(start, hit);
    dragging = event.pointerId;
    element.setPointerCapture?.(event.pointerId);
    element.classList.add("three-dragging");
    options.onStart?.();
  };

  const onMove = (event: PointerEvent): void => {
    if (dragging === undefined) {
      if (event.pointerType === "mouse")
        element.classList.toggle("three-grabbable", overHandle(stage(), event));
      return;
    }
    const box = event.pointerId === dragging ? stage() : undefined;
    if (!box) return;
    aim(box, event);
    event.stopPropagation();
    if (!ray.intersectPlane(plane, hit)) return;
    hit.add(grabOffset);
    options.onDrag([hit.x, hit.y, hit.z]);
  };

  const onUp = (event: PointerEvent): void => {
    if (event.pointerId !== dragging) return;
    dragging = undefined;
    element.releasePointerCapture?.(event.pointerId);
    element.classList.remove("three-dragging");
    options.onEnd?.();
  };

  // A finger on the handle drags the point, in any direction: the page must not scroll (the
  // stage lets one finger scroll it vertically, view.css). Pointer events cannot stop that;
  // a touch listener that is not passive can.
  const onTouchStart = (event: TouchEvent): void => {
    const touch = event.targetTouches[0];
    if (event.targetTouches.length === 1 && view.status === "live" && touch && overHandle(stage(), touch))
      event.preventDefault();
  };

  element.addEventListener("touchstart", onTouchStart, { passive: false });
  element.addEventListener("pointerdown", onDown, { capture: true });
  element.addEventListener("pointermove", onMove, { capture: true });
  element.addEventListener("pointerup", onUp);
  element.addEventListener("pointercancel", onUp);
  return () => {
    element.removeEventListener("touchstart", onTouchStart);
    element.removeEventListener("pointerdown", onDown, { capture: true });
    element.removeEventListener("pointermove", onMove, { capture: true });
    element.removeEventListener("pointerup", onUp);
    element.removeEventListener("pointercancel", onUp);
    element.classList.remove("three-dragging", "three-grabbable");
  };
}
