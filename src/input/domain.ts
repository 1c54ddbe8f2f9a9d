/**
 * The input domain: what the site accepts from a reader, wherever it comes from (a number
 * field, a slider, a URL parameter, a message to an embed, an exercise), and the units it
 * speaks. One home, so that a field, a link and a figure never disagree about what is valid.
 *
 * - Numbers: finite, at most MAX_COMPONENT in absolute value.
 * - Angles: degrees on screen and in URLs, within ±MAX_ANGLE_DEG; radians inside the
 *   quaternion module (degToRad / radToDeg at the seam).
 * - An axis is usable when some component shows as non-zero: a direction that prints as
 *   (0, 0, 0) would read as "about (0, 0, 0)", so it is refused like the zero vector.
 */
import { QuaternionError } from "../math/errors";
import { roundedNumber } from "../math/notation";
import type { Vec3 } from "../math/vec3";

/** The largest magnitude a number field, URL parameter or state patch takes for one number. */
export const MAX_COMPONENT = 1e6;
/** The sliders' and URLs' range of an angle, ± this many degrees. */
export const MAX_ANGLE_DEG = 360;
/** Decimals of an angle in degrees, as the figures' readouts and sliders print it. */
export const ANGLE_DIGITS = 1;
/** Decimals of a vector's components, as the figures print them (roundedNumber's default). */
export const VECTOR_DIGITS = 3;
/** The smallest component an axis needs: anything less prints as 0. */
export const MIN_AXIS_COMPONENT = 10 ** -VECTOR_DIGITS;

/** Decimals of a point placed by dragging it in a 3D view (a drag is no finer than that). */
export const DRAG_DIGITS = 2;

const DECIMAL = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;

/**
 * One number as a reader types it into a one-number field: a decimal point or a decimal
 * comma (on either page's language: "0,5" is never anything but a half), a minus typed as
 * "-", "−" or "–", and an exponent ("1e3"). Anything else is undefined: fractions and roots
 * are the quaternion reader's (./reader.ts), for the fields that take whole quaternions.
 */
export function readDecimal(text: string): number | undefined {
  const plain = text
    .trim()
    .replace(/[\u2212\u2013]/g, "-")
    .replace(/^([+-]?\d*),(\d+)/, "$1.$2");
  return DECIMAL.test(plain) ? Number(plain) : undefined;
}

/**
 * readDecimal for one entry of a group (a vector's component, a matrix entry, an angle in
 * degrees): throws QuaternionError "non-finite" with detail "empty", "not-a-number", or
 * "too-large" beyond ±MAX_COMPONENT ("angle-too-large" beyond ±MAX_ANGLE_DEG for an angle),
 * each with its own message (src/i18n/errors.ts).
 */
export function readEntry(text: string, kind: "number" | "angle", what: string): number {
  if (text.trim() === "") throw new QuaternionError("non-finite", "empty", `${what} is empty`);
  const n = readDecimal(text);
  if (n === undefined) throw new QuaternionError("non-finite", "not-a-number", `${what} is not a number`);
  const limit = kind === "angle" ? MAX_ANGLE_DEG : MAX_COMPONENT;
  if (!Number.isFinite(n) || Math.abs(n) > limit) {
    const detail = kind === "angle" ? "angle-too-large" : "too-large";
    throw new QuaternionError("non-finite", detail, `${what} must be at most ${limit} in size`);
  }
  return n;
}

/** `n` rounded to `digits` decimals, never −0. */
export function roundTo(n: number, digits: number): number {
  const scale = 10 ** digits;
  const r = Math.round(n * scale) / scale;
  return r === 0 ? 0 : r;
}

export const degToRad = (degrees: number): number => (degrees * Math.PI) / 180;
export const radToDeg = (radians: number): number => (radians * 180) / Math.PI;

/**
 * One rotation as the reader gives it: an axis (any usable length) and an angle in degrees.
 * Figures keep this form rather than a quaternion so that what the reader typed survives
 * unchanged (an axis of (0, 0, 2) stays (0, 0, 2)); URLs carry it as `q1=x,y,z,angle`.
 */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angleDeg: number;
}

/** A finite number no larger than MAX_COMPONENT in absolute value. */
export function isComponent(value: unknown): value is number {
  return typeof value === "number" && Number.isFinite(value) && Math.abs(value) <= MAX_COMPONENT;
}

/** Three components, each within the domain. */
function isVector(value: unknown): value is Vec3 {
  return Array.isArray(value) && value.length === 3 && value.every(isComponent);
}

/**
 * Whether every component of `v` shows as 0, as the figures print vectors. Such an axis is
 * refused as if it were zero: its direction is real, but a reader would see "about (0, 0, 0)".
 */
export function showsAsZeroVector(v: readonly number[]): boolean {
  return v.every((c) => roundedNumber(c, VECTOR_DIGITS) === "0");
}

/**
 * Refuses a vector that shows as (0, 0, 0), as the fields and the URL layer both do: as a
 * rotation axis, or as a direction (between's b), each in its own words (src/i18n/errors.ts).
 */
export function refuseZeroVector(v: readonly number[], as: "axis" | "direction"): void {
  if (!showsAsZeroVector(v)) return;
  throw as === "axis"
    ? new QuaternionError("zero-axis", "axis", "The axis must not be the zero vector")
    : new QuaternionError("zero-vector", "direction", "A direction must not be the zero vector");
}

/** A vector within the domain that can serve as a rotation axis. */
export function isUsableAxis(value: unknown): value is Vec3 {
  return isVector(value) && !showsAsZeroVector(value);
}

/** A finite angle in degrees within ±maxDeg. */
export function isAngle(value: unknown, maxDeg = MAX_ANGLE_DEG): value is number {
  return typeof value === "number" && Number.isFinite(value) && Math.abs(value) <= maxDeg;
}

/** `value` as a vector of the domain (a fresh copy), or undefined. */
export function readVector(value: unknown): Vec3 | undefined {
  return isVector(value) ? [value[0], value[1], value[2]] : undefined;
}

/**
 * `value` as a rotation if it is a valid one for a slider of ±`maxDeg`, otherwise undefined,
 * so that a bad URL parameter or patch leaves the figure's last valid state alone.
 */
export function readAxisAngle(value: unknown, maxDeg = MAX_ANGLE_DEG): AxisAngle | undefined {
  if (typeof value !== "object" || value === null) return undefined;
  const { axis, angleDeg } = value as { axis?: unknown; angleDeg?: unknown };
  if (!isUsableAxis(axis) || !isAngle(angleDeg, maxDeg)) return undefined;
  return { axis: [axis[0], axis[1], axis[2]], angleDeg };
}
