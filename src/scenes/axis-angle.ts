/**
 * One rotation as the 3D figures take it from the reader: an axis and an angle in degrees,
 * `{ axis: [x, y, z], angleDeg }`, a plain JSON value (URLs carry it as `q1=x,y,z,angle`).
 *
 * The figures keep this form in their state rather than a quaternion so that what the reader
 * typed survives unchanged (an axis of (0, 0, 2) stays (0, 0, 2)); the quaternion
 * [cos ½θ, sin ½θ v̂] is made from it by the quaternion module whenever a number is shown.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { ANGLE_DIGITS, roundedNumber } from "../math/notation";
import { Quaternion, type Vec3 } from "../math/quaternion";
import { el, type Field, slider, vectorField } from "./controls";

export interface AxisAngle {
  readonly axis: Vec3;
  readonly angleDeg: number;
}

/** The vector field's own limit: larger components are refused there, so here too. */
const AXIS_LIMIT = 1e6;

/** The rotation quaternion [cos ½θ, sin ½θ v̂] (θ in radians inside the module). */
export function toQuaternion(rotation: AxisAngle): Quaternion {
  return Quaternion.fromAxisAngle(rotation.axis, (rotation.angleDeg * Math.PI) / 180);
}

/**
 * `value` as a rotation if it is a valid one for a slider of ±`maxDeg`, otherwise undefined,
 * so that a bad URL parameter or patch leaves the figure's last valid state alone.
 * Valid: a non-zero axis of three finite numbers no larger than the vector field accepts, and
 * a finite angle within the slider's range.
 */
export function readAxisAngle(value: unknown, maxDeg: number): AxisAngle | undefined {
  if (typeof value !== "object" || value === null) return undefined;
  const { axis, angleDeg } = value as { axis?: unknown; angleDeg?: unknown };
  if (!Array.isArray(axis) || axis.length !== 3) return undefined;
  if (!axis.every((c) => typeof c === "number" && Number.isFinite(c) && Math.abs(c) <= AXIS_LIMIT)) {
    return undefined;
  }
  if (axis.every((c) => c === 0)) return undefined;
  if (typeof angleDeg !== "number" || !Number.isFinite(angleDeg) || Math.abs(angleDeg) > maxDeg) {
    return undefined;
  }
  return { axis: [axis[0], axis[1], axis[2]], angleDeg };
}

/** `(0.707, 0, 1)`: a vector for reading, rounded like every number on screen. */
export function formatVector(v: Vec3, digits = 3): string {
  return `(${v.map((c) => roundedNumber(c, digits)).join(", ")})`;
}

const WORDS: Bilingual<{ about: string; axis: string; angle: string }> = {
  pl: { about: "wokół osi", axis: "Oś obrotu", angle: "Kąt obrotu" },
  en: { about: "about", axis: "Axis of", angle: "Angle of" },
};

/** "90° about (1, 0, 0)" / "90° wokół osi (1, 0, 0)". */
export function formatAxisAngle(rotation: AxisAngle, lang: Lang): string {
  return `${roundedNumber(rotation.angleDeg, 1)}° ${WORDS[lang].about} ${formatVector(rotation.axis)}`;
}

export interface AxisAngleControls extends Field<AxisAngle> {}

/**
 * The inputs for one rotation named `name` (e.g. "q₁"): a vector field for the axis (the zero
 * vector is refused beside the field) and an angle slider in whole degrees.
 */
export function axisAngleControls(options: {
  name: string;
  lang: Lang;
  value: AxisAngle;
  maxDeg: number;
  onChange: (rotation: AxisAngle) => void;
}): AxisAngleControls {
  const words = WORDS[options.lang];
  let current = options.value;
  const axisField = vectorField({
    label: `${words.axis} ${options.name}`,
    value: current.axis,
    lang: options.lang,
    nonZero: true,
    onValid: (axis) => {
      current = { axis, angleDeg: current.angleDeg };
      options.onChange(current);
    },
  });
  const angleField = slider({
    label: `${words.angle} ${options.name}`,
    min: -options.maxDeg,
    max: options.maxDeg,
    step: 1,
    value: current.angleDeg,
    unit: "°",
    digits: ANGLE_DIGITS,
    onInput: (angleDeg) => {
      current = { axis: current.axis, angleDeg };
      options.onChange(current);
    },
  });
  const element = el("div", { class: "axis-angle" }, axisField.element, angleField.element);
  return {
    element,
    set(value) {
      current = value;
      axisField.set(value.axis);
      angleField.set(value.angleDeg);
    },
  };
}
