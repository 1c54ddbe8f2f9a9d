/**
 * The inputs and the readout of rotations in the 3D figures: an axis field and an angle slider
 * per rotation (and, for the rotation and matrix figures, the vector p with them), and
 * "90° about (1, 0, 0)". The rotation itself, `AxisAngle`, and what counts as a valid one
 * live in the input domain (src/input/domain.ts).
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { ANGLE_DIGITS, type AxisAngle, MAX_ANGLE_DEG } from "../input/domain";
import { formatVector, roundedNumber } from "../math/notation";
import type { Vec3 } from "../math/quaternion";
import { type Field, slider, vectorField } from "../ui/controls";
import { el } from "../ui/dom";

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
 * vector is refused beside the field) and an angle slider in whole degrees. `labels` replaces
 * "Axis of q₁" and "Angle of q₁" where the figure shows a single rotation.
 */
export function axisAngleControls(options: {
  name: string;
  labels?: { axis: string; angle: string };
  lang: Lang;
  value: AxisAngle;
  maxDeg: number;
  onChange: (rotation: AxisAngle) => void;
}): AxisAngleControls {
  const words = WORDS[options.lang];
  const labels = options.labels ?? {
    axis: `${words.axis} ${options.name}`,
    angle: `${words.angle} ${options.name}`,
  };
  let current = options.value;
  const axisField = vectorField({
    label: labels.axis,
    value: current.axis,
    lang: options.lang,
    nonZero: "axis",
    onValid: (axis) => {
      current = { axis, angleDeg: current.angleDeg };
      options.onChange(current);
    },
  });
  const angleField = slider({
    label: labels.angle,
    min: -options.maxDeg,
    max: options.maxDeg,
    step: 1,
    value: current.angleDeg,
    unit: "°",
    digits: ANGLE_DIGITS,
    lang: options.lang,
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

/** What the rotation and matrix figures take from the reader: an axis, an angle and a vector p. */
export interface AxisAngleP {
  readonly axis: Vec3;
  readonly angleDeg: number;
  readonly p: Vec3;
}

export interface AxisAnglePFields {
  readonly axis: Field<Vec3>;
  readonly angle: Field<number>;
  readonly p: Field<Vec3>;
  /** Shows a state in all three fields without calling back. */
  set(value: AxisAngleP): void;
}

/**
 * The axis field (zero refused beside it), the angle slider (±360°, to 0.1°) and the p field
 * of the rotation and matrix figures, each reporting its own change as a patch.
 */
export function axisAnglePFields(options: {
  words: { axis: string; angle: string; vector: string };
  lang: Lang;
  value: AxisAngleP;
  onChange: (patch: Partial<AxisAngleP>) => void;
}): AxisAnglePFields {
  const { words, lang, value, onChange } = options;
  const axis = vectorField({
    label: words.axis,
    value: value.axis,
    lang,
    nonZero: "axis",
    onValid: (a) => onChange({ axis: a }),
  });
  const angle = slider({
    label: words.angle,
    min: -MAX_ANGLE_DEG,
    max: MAX_ANGLE_DEG,
    step: 1,
    value: value.angleDeg,
    unit: "°",
    digits: ANGLE_DIGITS,
    lang,
    onInput: (angleDeg) => onChange({ angleDeg }),
  });
  const p = vectorField({ label: words.vector, value: value.p, lang, onValid: (v) => onChange({ p: v }) });
  return {
    axis,
    angle,
    p,
    set(state) {
      axis.set(state.axis);
      angle.set(state.angleDeg);
      p.set(state.p);
    },
  };
}
