/**
 * Turning a 3D view from the keyboard, for readers who cannot drag: with the view focused, the
 * arrow keys turn the camera about the target (left and right about the up axis, up and down
 * over it), + and − move it nearer and farther, and Home puts it back. OrbitControls only pans
 * with plain arrow keys, and loads on the first drag; this needs neither.
 */

import { type PerspectiveCamera, Vector3 } from "three";
import type { Bilingual, Lang } from "../../i18n/lang";

/** One press of ← or →. */
export const TURN_STEP = Math.PI / 12; // 15°
/** One press of ↑ or ↓. */
export const TILT_STEP = Math.PI / 18; // 10°
/** One press of + (its inverse for −). */
export const ZOOM_FACTOR = 0.85;
/** The camera keeps this far from straight over or under the target, where "up" turns over. */
const POLE_MARGIN = Math.PI / 36; // 5°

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
  /** Nearest and farthest the camera may be from the target (as OrbitControls' limits). */
  minDistance: number;
  maxDistance: number;
  /** Where Home puts the camera. */
  home: Vector3;
}

const axis = new Vector3();
const offset = new Vector3();

/**
 * Moves `camera` for `key` about `target` and turns it to look at the target. Returns whether
 * the key was one of the view's, so the caller can keep the page from scrolling.
 */
export function orbitByKey(
  key: string,
  camera: PerspectiveCamera,
  target: Vector3,
  limits: OrbitLimits,
): boolean {
  offset.subVectors(camera.position, target);
  const up = camera.up;
  switch (key) {
    case "ArrowLeft":
    case "ArrowRight":
      offset.applyAxisAngle(up, key === "ArrowLeft" ? -TURN_STEP : TURN_STEP);
      break;
    case "ArrowUp":
    case "ArrowDown": {
      // Over the target is towards `up`: the angle from `up` shrinks. Kept off the poles.
      const fromUp = offset.angleTo(up);
      const wanted = fromUp + (key === "ArrowUp" ? -TILT_STEP : TILT_STEP);
      const clamped = Math.min(Math.PI - POLE_MARGIN, Math.max(POLE_MARGIN, wanted));
      axis.crossVectors(up, offset).normalize();
      offset.applyAxisAngle(axis, clamped - fromUp);
      break;
    }
    case "+":
    case "=":
    case "-":
    case "−": {
      const nearer = key === "+" || key === "=";
      const distance = offset.length() * (nearer ? ZOOM_FACTOR : 1 / ZOOM_FACTOR);
      offset.setLength(Math.min(limits.maxDistance, Math.max(limits.minDistance, distance)));
      break;
    }
    case "Home":
      offset.subVectors(limits.home, target);
      break;
    default:
      return false;
  }
  camera.position.addVectors(target, offset);
  camera.lookAt(target);
  return true;
}
