/**
 * The fields of a rotation in the forms that have more than one number: a 3×3 rotation matrix
 * and three Euler angles in a chosen order. Kept apart from ./controls.ts so that only the
 * figures that convert between forms load them.
 *
 * Like every field (see ./controls.ts), they read only `.value`, show a message in the page's
 * language beside the field when the input is not a rotation, and report only valid values.
 */
import type { Bilingual } from "../i18n/lang";
import { readEntry } from "../input/domain";
import { EULER_ORDERS, type EulerOrder, type Quaternion, type Vec3 } from "../math/quaternion";
import { fromMatrix3 } from "../math/rotation-matrix";
import { entryInput, type Field, type FieldOptions, fieldMessage, validatedGroup } from "./controls";
import { el, uniqueId } from "./dom";

/** Digits a matrix entry is shown with: six, which the module's orthonormality check accepts. */
const MATRIX_DIGITS = 6;

const WORDS: Bilingual<{ entry: (row: number, column: number) => string; order: string }> = {
  pl: { entry: (row, column) => `wiersz ${row}, kolumna ${column}`, order: "Kolejność osi" },
  en: { entry: (row, column) => `row ${row}, column ${column}`, order: "Order of axes" },
};

/**
 * Nine number inputs, row by row, for a 3×3 rotation matrix (row-major, R·p = q p q⁻¹). Reports
 * the rotation's quaternion once all nine make a rotation; a matrix that is not orthonormal,
 * or a reflection, gets the module's message for it.
 */
export function matrixField(options: FieldOptions<Quaternion>): Field<Quaternion> {
  const id = uniqueId("m");
  const words = WORDS[options.lang];
  const message = fieldMessage(id);
  const inputs = Array.from({ length: 9 }, (_, n) =>
    entryInput(id, String(n), {
      "aria-label": `${options.label}: ${words.entry(Math.floor(n / 3) + 1, (n % 3) + 1)}`,
    }),
  );
  const read = (): Quaternion =>
    fromMatrix3(inputs.map((input, n) => readEntry(input.value, "number", `matrix entry ${n + 1}`)));
  const clears = validatedGroup(inputs, message, read, options);
  const show = (q: Quaternion): void => {
    q.toMatrix3().forEach((entry, n) => {
      inputs[n].value = String(Number(entry.toFixed(MATRIX_DIGITS)) || 0);
    });
  };
  show(options.value);
  const element = el(
    "fieldset",
    { class: "field matrix-field" },
    el("legend", {}, options.label),
    el("div", { class: "matrix-grid" }, ...inputs),
    message,
  );
  return {
    element,
    set(value) {
      show(value);
      for (const clear of clears) clear();
    },
  };
}

export interface EulerAngles {
  /** Degrees, in the order of the letters of `order`. */
  readonly anglesDeg: Vec3;
  readonly order: EulerOrder;
}

/**
 * The order as a choice of the six, and an angle in degrees for each of its letters. Valid
 * angles go to `onValid`; a new order goes to `onOrder` alone, and the figure decides what it
 * means (the convert figure keeps the rotation and shows its angles in the new order).
 */
export function eulerField(
  options: FieldOptions<EulerAngles> & {
    angleLabel: (n: number, axis: string) => string;
    /** Without it the order is fixed and not shown as a choice. */
    onOrder?: (order: EulerOrder) => void;
  },
): Field<EulerAngles> {
  const id = uniqueId("e");
  const words = WORDS[options.lang];
  let order = options.value.order;
  const select = el("select", { id: `${id}-order` });
  for (const o of EULER_ORDERS) select.append(el("option", { value: o }, o));
  select.value = order;
  const message = fieldMessage(id);
  const inputs = [0, 1, 2].map((n) => entryInput(id, String(n)));
  const labels = inputs.map((_input) => el("span", {}));
  const showLabels = (): void => {
    labels.forEach((label, n) => {
      label.textContent = options.angleLabel(n, order[n]);
    });
  };
  const read = (): EulerAngles => {
    const values = inputs.map((input, n) => readEntry(input.value, "angle", `angle ${n + 1}`));
    return { anglesDeg: [values[0], values[1], values[2]], order };
  };
  const clears = validatedGroup(inputs, message, read, options);
  const show = (value: EulerAngles): void => {
    order = value.order;
    select.value = order;
    showLabels();
    value.anglesDeg.forEach((angle, n) => {
      inputs[n].value = String(angle);
    });
  };
  show(options.value);
  select.addEventListener("change", () => {
    order = select.value as EulerOrder;
    showLabels();
    for (const clear of clears) clear();
    options.onOrder?.(order);
  });
  const element = el(
    "fieldset",
    { class: "field euler-field" },
    el("legend", {}, options.label),
    ...(options.onOrder
      ? [el("label", { for: select.id, class: "euler-order" }, el("span", {}, words.order), select)]
      : []),
    ...inputs.map((input, n) => el("label", { for: input.id, class: "euler-angle" }, labels[n], input)),
    message,
  );
  return {
    element,
    set(value) {
      show(value);
      for (const clear of clears) clear();
    },
  };
}
