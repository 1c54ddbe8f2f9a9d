/**
 * Turning and zooming a 3D view's camera about its target, by keys and by pointers, with one
 * set of rules for both: turns are about the up axis and over it, never past 5° from straight
 * over or under the target (where "up" would turn over), and the distance stays within the
 * view's limits.
 *
 * - Keys, with the view focused: the arrows turn (← → about the up axis, ↑ ↓ over it), + and −
 *   zoom, Home puts the camera back.
 * - A mouse or a finger dragged across the view turns it as three.js's OrbitControls does: a
 *   drag the height of the view is a whole turn. One finger up or down scrolls the page
 *   instead (view.css: touch-action pan-y), and leaves the view as it was, so two fingers are
 *   how a touch tilts the view; they zoom by how far apart they move and turn by how their
 *   midpoint moves.
 * - A pinch on a trackpad (ctrl + wheel) or ctrl/cmd + wheel zooms; a plain wheel is the reader
 *   scrolling the page, and the view leaves it alone.
 * No damping: damping needs a frame every tick to settle, which rendering on demand avoids.
 */

import { type PerspectiveCamera, Vector3 } from "three";
import type { Bilingual, Lang } from "../../i18n/lang";

/** One press of ← or →. */
export const TURN_STEP = Math.PI / 12; // 15°
/** One press of ↑ or ↓. */
export const TILT_STEP = Math.PI / 18; // 10°
/** One press of + (its inverse for −). */
export const ZOOM_FACTOR = 0.85;
/**
 * A finger moves this far (CSS px) before it counts: mostly up or down, it is scrolling the
 * page (touch-action: pan-y), which the browser takes over a few moves later, and the view
 * must not have tilted meanwhile; mostly sideways, it turns the view.
 */
const TOUCH_SLOP_PX = 10;
/** The camera keeps this far from straight over or under the target, where "up" turns over. */
const POLE_MARGIN = Math.PI / 36; // 5°
/** A wheel's deltaY of 100 pixels (one notch) zooms by this factor, as OrbitControls does. */
const WHEEL_ZOOM_PER_100 = 0.95;
/** A wheel's deltaY in pixels for a delta in lines (deltaMode 1) and in pages (2). */
const WHEEL_PIXELS = [1, 16, 100] as const;
/**
 * A trackpad's pinch arrives as ctrl + wheel in steps of a few pixels, where a held ctrl and
 * a mouse wheel's notch give 100 pixels (or 3 lines): pixel steps smaller than this count ten
 * times, as OrbitControls counts a pinch, or a whole pinch would hardly zoom.
 */
const PINCH_STEP_BELOW = 50;

/** The view's accessible name for the keys, and the hint shown while it has the focus. */
export const KEYS_HINT: Bilingual<string> = {
  en: "3D view: arrow keys turn it, + and − zoom, Home resets",
  pl: "Widok 3D: strzałki go obracają, + i − przybliżają i oddalają, Home przywraca widok początkowy",
};

/** What makes a view's stage reachable and named for the keys above. */
export function turnableAttributes(lang: Lang): Record<string, string> {
  return {
    tabindex: "0",
    role: "group",
    "aria-label": KEYS_HINT[lang],
    "aria-keyshortcuts": "ArrowLeft ArrowRight ArrowUp ArrowDown + - Home",
  };
}

export interface OrbitLimits {
  /** Nearest and farthest the camera may be from the target. */
  minDistance: number;
  maxDistance: number;
  /** Where Home puts the camera. */
  home: Vector3;
}

const axis = new Vector3();
const offset = new Vector3();

/**
 * Moves `camera` about `target`: `turn` radians about the up axis, `tilt` radians towards it
 * (negative: away), and its distance times `scale`, within the limits; then turns it to look
 * at the target.
 */
export function orbit(
  camera: PerspectiveCamera,
  target: Vector3,
  limits: OrbitLimits,
  turn: number,
  tilt: number,
  scale = 1,
): void {
  offset.subVectors(camera.position, target);
  const up = camera.up;
  if (turn !== 0) offset.applyAxisAngle(up, turn);
  if (tilt !== 0) {
    const fromUp = offset.angleTo(up);
    const wanted = Math.min(Math.PI - POLE_MARGIN, Math.max(POLE_MARGIN, fromUp - tilt));
    axis.crossVectors(up, offset).normalize();
    offset.applyAxisAngle(axis, wanted - fromUp);
  }
  if (scale !== 1) {
    offset.setLength(Math.min(limits.maxDistance, Math.max(limits.minDistance, offset.length() * scale)));
  }
  camera.position.addVectors(target, offset);
  camera.lookAt(target);
}

/**
 * Moves `camera` for `key` about `target`. Returns whether the key was one of the view's, so
 * the caller can keep the page from scrolling.
 */
export function orbitByKey(
  key: string,
  camera: PerspectiveCamera,
  target: Vector3,
  limits: OrbitLimits,
): boolean {
  switch (key) {
    case "ArrowLeft":
    case "ArrowRight":
      orbit(camera, target, limits, key === "ArrowLeft" ? -TURN_STEP : TURN_STEP, 0);
      return true;
    case "ArrowUp":
    case "ArrowDown":
      orbit(camera, target, limits, 0, key === "ArrowUp" ? TILT_STEP : -TILT_STEP);
      return true;
    case "+":
    case "=":
      orbit(camera, target, limits, 0, 0, ZOOM_FACTOR);
      return true;
    case "-":
    case "−":
      orbit(camera, target, limits, 0, 0, 1 / ZOOM_FACTOR);
      return true;
    case "Home":
      camera.position.copy(limits.home);
      camera.lookAt(target);
      return true;
    default:
      return false;
  }
}

export interface PointerOrbitOptions {
  camera: PerspectiveCamera;
  target: Vector3;
  limits: OrbitLimits;
  /** Whether the view can be turned now (it has a picture). */
  enabled(): boolean;
  /** The reader began to turn or zoom the view: the first move or zoom of a gesture. */
  onStart(): void;
  /** The camera moved. */
  onChange(): void;
}

/**
 * Turns and zooms the camera by pointers and the wheel on `element` (see the top of this
 * file). A press another handler has claimed (its default prevented, as a drag handle does)
 * is left alone, and a tap or a finger that scrolls the page moves nothing: the gesture
 * starts with its first move. Returns a function that removes every listener.
 */
export function enablePointerOrbit(element: HTMLElement, options: PointerOrbitOptions): () => void {
  const { camera, target, limits } = options;
  const pointers = new Map<number, { x: number; y: number }>();
  /** A lone finger that has not moved far enough yet to tell what it does (its entry stays where it went down). */
  let undecided: number | undefined;
  /** The midpoint and spread of the pointers at the last move. */
  let last: { x: number; y: number; spread: number } | undefined;
  /** The pointers down have moved the camera. */
  let moved = false;

  const measure = (): { x: number; y: number; spread: number } => {
    const points = [...pointers.values()];
    const x = points.reduce((sum, p) => sum + p.x, 0) / points.length;
    const y = points.reduce((sum, p) => sum + p.y, 0) / points.length;
    const [a, b] = points;
    const spread = a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
    return { x, y, spread };
  };

  const onDown = (event: PointerEvent): void => {
    if (event.defaultPrevented || !options.enabled() || pointers.size >= 2) return;
    // A mouse's or a pen's main button only; a finger has none to tell.
    if (event.pointerType !== "touch" && event.button !== 0) return;
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    // A mouse or a pen keeps turning the view when it leaves it; a finger is captured anyway.
    if (event.pointerType !== "touch") element.setPointerCapture?.(event.pointerId);
    // A second finger makes it two: they turn and zoom, whichever way they move.
    undecided = event.pointerType === "touch" && pointers.size === 1 ? event.pointerId : undefined;
    last = measure();
  };

  const onMove = (event: PointerEvent): void => {
    const pointer = pointers.get(event.pointerId);
    if (!pointer || !last) return;
    if (undecided === event.pointerId) {
      const dx = event.clientX - pointer.x;
      const dy = event.clientY - pointer.y;
      if (Math.hypot(dx, dy) < TOUCH_SLOP_PX) return;
      if (Math.abs(dy) > Math.abs(dx)) {
        // Scrolling the page: this finger is the browser's.
        pointers.delete(event.pointerId);
        undecided = undefined;
        last = undefined;
        return;
      }
      undecided = undefined;
    }
    pointer.x = event.clientX;
    pointer.y = event.clientY;
    const now = measure();
    if (now.x === last.x && now.y === last.y && now.spread === last.spread) return;
    if (!moved) options.onStart();
    moved = true;
    const height = element.clientHeight || 1;
    const scale = pointers.size === 2 && now.spread > 0 && last.spread > 0 ? last.spread / now.spread : 1;
    orbit(
      camera,
      target,
      limits,
      (-2 * Math.PI * (now.x - last.x)) / height,
      (2 * Math.PI * (now.y - last.y)) / height,
      scale,
    );
    last = now;
    options.onChange();
  };

  /** Released, cancelled (the page scrolls instead) or its capture lost (e.g. another window). */
  const onUp = (event: PointerEvent): void => {
    if (undecided === event.pointerId) undecided = undefined;
    if (!pointers.delete(event.pointerId)) return;
    if (element.hasPointerCapture?.(event.pointerId)) element.releasePointerCapture(event.pointerId);
    // The finger left on the view goes on turning it from where it is.
    last = pointers.size > 0 ? measure() : undefined;
    if (pointers.size === 0) moved = false;
  };

  const onWheel = (event: WheelEvent): void => {
    if ((!event.ctrlKey && !event.metaKey) || !options.enabled()) return;
    event.preventDefault(); // the browser would zoom the page
    let pixels = event.deltaY * (WHEEL_PIXELS[event.deltaMode] ?? 1);
    if (pixels === 0) return;
    if (event.ctrlKey && event.deltaMode === 0 && Math.abs(pixels) < PINCH_STEP_BELOW) pixels *= 10;
    options.onStart();
    orbit(camera, target, limits, 0, 0, WHEEL_ZOOM_PER_100 ** (-pixels / 100));
    options.onChange();
  };

  // Two fingers pinch or turn the view, not the page (one finger up or down scrolls it:
  // view.css). Only a touch listener that is not passive can keep the browser from panning.
  const onTouchStart = (event: TouchEvent): void => {
    if (event.targetTouches.length > 1 && options.enabled()) event.preventDefault();
  };

  const listeners = [
    ["pointerdown", onDown],
    ["pointermove", onMove],
    ["pointerup", onUp],
    ["pointercancel", onUp],
    ["lostpointercapture", onUp],
  ] as const;
  for (const [type, listener] of listeners) element.addEventListener(type, listener);
  element.addEventListener("wheel", onWheel, { passive: false });
  element.addEventListener("touchstart", onTouchStart, { passive: false });
  return () => {
    for (const [type, listener] of listeners) element.removeEventListener(type, listener);
    element.removeEventListener("wheel", onWheel);
    element.removeEventListener("touchstart", onTouchStart);
  };
}
