/**
 * The inputs and the readout of one rotation in the 3D figures: an axis field and an angle
 * slider, and "90° about (1, 0, 0)". The rotation itself, `AxisAngle`, and what counts as a
 * valid one live in the input domain (src/input/domain.ts).
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { ANGLE_DIGITS, type AxisAngle } from "../input/domain";
import { formatVector, roundedNumber } from "../math/notation";
import { el, type Field, slider, vectorField } from "../ui/controls";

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
