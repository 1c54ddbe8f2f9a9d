/**
 * Dragging a point of the figure with the pointer (mouse, pen or finger): grab `handle`, and
 * the point follows the pointer in the plane through it that faces the camera. A press that
 * misses the handle goes on to OrbitControls and turns the view as usual. Keyboard users
 * edit the same value in the scene's number fields, so this adds nothing they lack.
 */
import {
  Mesh,
  MeshBasicMaterial,
  type Object3D,
  Plane,
  Raycaster,
  SphereGeometry,
  Vector2,
  Vector3,
} from "three";
import type { Vec3 } from "../../math/vec3";
import type { PixelSized } from "./labels";
import type { ThreeView } from "./view";

/**
 * An invisible ball to grab a point by: never drawn (its material is not visible) but hit by
 * the pointer's ray, with a radius in CSS pixels so it is as easy to hit on a phone as on a
 * desktop. Move it with `setPoint`.
 */
export class GrabHandle extends Mesh<SphereGeometry, MeshBasicMaterial> implements PixelSized {
  constructor(private readonly radiusPixels = 22) {
    super(new SphereGeometry(1, 12, 8), new MeshBasicMaterial({ visible: false }));
  }

  setPoint(p: Vec3): void {
    this.position.set(p[0], p[1], p[2]);
  }

  setPixelScale(worldPerPixel: number): void {
    this.scale.setScalar(this.radiusPixels * worldPerPixel);
  }

  override dispose(): void {
    super.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }
}

export interface DragOptions {
  /** What can be grabbed (a generous invisible sphere is kinder to fingers than an arrow tip). */
  handle: Object3D;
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
  const raycaster = new Raycaster();
  const pointer = new Vector2();
  const plane = new Plane();
  const hit = new Vector3();
  const grabOffset = new Vector3();
  const normal = new Vector3();
  let dragging: number | undefined;

  /** Points the raycaster from the camera through the pointer; false if the stage has no size. */
  const aim = (event: { clientX: number; clientY: number }): boolean => {
    const box = element.getBoundingClientRect();
    if (box.width <= 0 || box.height <= 0) return false;
    pointer.set(
      ((event.clientX - box.left) / box.width) * 2 - 1,
      -((event.clientY - box.top) / box.height) * 2 + 1,
    );
    raycaster.setFromCamera(pointer, view.camera);
    return true;
  };

  const overHandle = (event: { clientX: number; clientY: number }): boolean =>
    aim(event) && raycaster.intersectObject(options.handle, true).length > 0;

  const onDown = (event: PointerEvent): void => {
    if (dragging !== undefined || view.status !== "live" || !event.isPrimary || event.button !== 0) return;
    if (!overHandle(event)) return;
    // Capture phase on the stage: stopping here keeps OrbitControls (listening on the same
    // element, bubble phase) from turning the view while the point is dragged.
    event.stopPropagation();
    event.preventDefault();
    const [x, y, z] = options.point();
    const start = new Vector3(x, y, z);
    view.camera.getWorldDirection(normal);
    plane.setFromNormalAndCoplanarPoint(normal, start);
    grabOffset.set(0, 0, 0);
    if (raycaster.ray.intersectPlane(plane, hit)) grabOffset.subVectors(start, hit);
    dragging = event.pointerId;
    element.setPointerCapture?.(event.pointerId);
    element.classList.add("three-dragging");
    options.onStart?.();
  };

  const onMove = (event: PointerEvent): void => {
    if (dragging === undefined) {
      if (event.pointerType === "mouse") element.classList.toggle("three-grabbable", overHandle(event));
      return;
    }
    if (event.pointerId !== dragging || !aim(event)) return;
    event.stopPropagation();
    if (!raycaster.ray.intersectPlane(plane, hit)) return;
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
    if (event.targetTouches.length === 1 && view.status === "live" && touch && overHandle(touch))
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
