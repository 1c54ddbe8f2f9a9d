/**
 * The form controls of the figures: number and vector fields, sliders and toggles (the
 * quaternion field, which needs the reader, is ./quaternion-field.ts), real inputs with
 * labels, so the keyboard and screen readers work. Text from the reader is only ever read
 * from `.value` and written back with `textContent` or `.value`, never as HTML.
 *
 * Invalid input shows a message in the page's language next to the field (role=alert, and
 * aria-invalid on the field) and the scene keeps its last valid state.
 */
import { describeErrorSoon } from "../i18n/describe";
import type { Bilingual, Lang } from "../i18n/lang";
import { readDecimal, readEntry, refuseZeroVector } from "../input/domain";
import { QuaternionError } from "../math/errors";
import { roundedNumber } from "../math/notation";
import type { Vec3 } from "../math/vec3";
import { el, uniqueId } from "./dom";

export interface Field<T> {
  readonly element: HTMLElement;
  /** Sets the shown value without calling back, and clears any error. */
  set(value: T): void;
}

export interface FieldOptions<T> {
  label: string;
  value: T;
  lang: Lang;
  onValid: (value: T) => void;
}

/** A field's message, hidden until there is one; its inputs name it with aria-describedby. */
export function fieldMessage(id: string): HTMLElement {
  const message = el("p", { id: `${id}-error`, class: "field-error", role: "alert" });
  message.hidden = true;
  return message;
}

/** A one-line text input for typed maths: no spell check, no autocomplete, described by its message. */
export function textInput(id: string, attributes: Record<string, string>): HTMLInputElement {
  return el("input", {
    id,
    type: "text",
    spellcheck: "false",
    autocomplete: "off",
    "aria-describedby": `${id}-error`,
    ...attributes,
  });
}

/**
 * One entry of a field of several numbers (a vector's component, a matrix entry, an angle),
 * `${groupId}-${name}`, described by the group's message. Text, not `type=number`: Chromium's
 * number input drops a decimal comma, so "0,5" would be 5; readEntry reads what is typed.
 */
export function entryInput(
  groupId: string,
  name: string,
  attributes: Record<string, string> = {},
): HTMLInputElement {
  return el("input", {
    id: `${groupId}-${name}`,
    type: "text",
    inputmode: "decimal",
    class: "entry-input",
    spellcheck: "false",
    autocomplete: "off",
    "aria-describedby": `${groupId}-error`,
    ...attributes,
  });
}

/**
 * Wires a text input to a reader that throws on bad text; shows the error beside the field.
 * `read` may answer later (a promise, while the quaternion reader loads): then only the answer
 * to the latest text counts, and a `set` in the meantime (the returned function) drops it.
 */
export function validatedInput<T>(
  input: HTMLInputElement,
  message: HTMLElement,
  read: () => T | Promise<T>,
  options: FieldOptions<T>,
): () => void {
  let latest = 0;
  const clear = (): void => {
    latest += 1;
    input.removeAttribute("aria-invalid");
    message.textContent = "";
    message.hidden = true;
  };
  const refuse = (error: unknown): void => {
    input.setAttribute("aria-invalid", "true");
    const show = (text: string): void => {
      message.textContent = text;
      message.hidden = false;
    };
    const said = describeErrorSoon(error, options.lang);
    if (typeof said === "string") {
      show(said);
      return;
    }
    // The first error loads the sentences: shown if the text is still the one refused, and
    // until then no sentence of an earlier text stands for this one.
    message.textContent = "";
    message.hidden = true;
    const ticket = latest;
    void said.then((text) => {
      if (ticket === latest && input.isConnected) show(text);
    });
  };
  const accept = (value: T): void => {
    clear();
    options.onValid(value);
  };
  const check = (): void => {
    const ticket = ++latest;
    let answer: T | Promise<T>;
    try {
      answer = read();
    } catch (error) {
      refuse(error);
      return;
    }
    if (!(answer instanceof Promise)) {
      accept(answer);
      return;
    }
    // A field taken off the page in the meantime (its figure disposed) hears nothing more.
    const current = (): boolean => ticket === latest && input.isConnected;
    answer.then(
      (value) => {
        if (current()) accept(value);
      },
      (error: unknown) => {
        if (current()) refuse(error);
      },
    );
  };
  input.addEventListener("input", check);
  input.addEventListener("keydown", (event) => {
    if (event.key === "Enter") check();
  });
  return clear;
}

/**
 * Several inputs read as one value: each is checked on input, and a valid value clears the
 * marks of all of them, not only of the one just edited. Returns their clear functions.
 */
export function validatedGroup<T>(
  inputs: readonly HTMLInputElement[],
  message: HTMLElement,
  read: () => T | Promise<T>,
  options: FieldOptions<T>,
): (() => void)[] {
  const valid = { ...options, onValid: (value: T) => allClear(value) };
  const clears = inputs.map((input) => validatedInput(input, message, read, valid));
  const allClear = (value: T): void => {
    for (const clear of clears) clear();
    options.onValid(value);
  };
  return clears;
}

/**
 * Three number inputs x, y, z in a fieldset. `nonZero` refuses the zero vector, and one so
 * short that it prints as (0, 0, 0), worded for what the vector is (an axis or a direction).
 * Components are read as one-number fields read (readDecimal: "0,5" and "1e3" work), and
 * "abc" or "" is refused, each with its own message.
 */
export function vectorField(options: FieldOptions<Vec3> & { nonZero?: "axis" | "direction" }): Field<Vec3> {
  const id = uniqueId("v");
  const message = fieldMessage(id);
  const inputs = (["x", "y", "z"] as const).map((name, n) => {
    const input = entryInput(id, name);
    input.value = String(options.value[n]);
    return input;
  });
  const read = (): Vec3 => {
    // An empty field first, wherever it is: "type a number in every field" says it all.
    if (inputs.some((input) => input.value.trim() === "")) {
      throw new QuaternionError("non-finite", "empty", "Every vector component needs a number");
    }
    const [x, y, z] = inputs.map((input, n) => readEntry(input.value, "number", `component ${n + 1}`));
    const v: Vec3 = [x, y, z];
    if (options.nonZero) refuseZeroVector(v, options.nonZero);
    return v;
  };
  const clears = validatedGroup(inputs, message, read, options);
  const element = el(
    "fieldset",
    { class: "field vector-field" },
    el("legend", {}, options.label),
    ...inputs.map((input, n) =>
      el("label", { for: input.id, class: "component" }, el("span", {}, ["x", "y", "z"][n]), input),
    ),
    message,
  );
  return {
    element,
    set(value) {
      inputs.forEach((input, n) => {
        input.value = String(Number(value[n].toFixed(6)));
      });
      for (const clear of clears) clear();
    },
  };
}

/**
 * A range input with its value beside it. The value shown is the one set, not the range's own,
 * which snaps to `step`: a URL's angle=12.3 shows "12.3°" as the readouts do, not "12°".
 * `digits` decimals are shown (default: as many as `step` has). Arrow keys move it by `step`.
 */
/** The number field beside an angle slider: what it says when it cannot take what was typed. */
const BETWEEN: Bilingual<(min: string, max: string) => string> = {
  pl: (min, max) => `Wpisz liczbę od ${min} do ${max}, np. 45 albo 12,5.`,
  en: (min, max) => `Type a number from ${min} to ${max}, e.g. 45 or 12.5.`,
};

/**
 * A slider with its value beside it. With `lang`, the value is a number field kept in step
 * with the slider (an angle can be typed exactly, not only dragged to): what is typed moves
 * the slider when it is a number within [min, max] (a decimal comma is fine on either page);
 * anything else gets a message in the page's language and changes nothing.
 */
export function slider(options: {
  label: string;
  min: number;
  max: number;
  step: number;
  value: number;
  unit?: string;
  digits?: number;
  lang?: Lang;
  onInput: (value: number) => void;
}): Field<number> & { relabel(label: string): void } {
  const digits = options.digits ?? String(options.step).split(".")[1]?.length ?? 0;
  const unit = options.unit ?? "";
  const id = uniqueId("s");
  const input = el("input", {
    id,
    type: "range",
    min: String(options.min),
    max: String(options.max),
    step: String(options.step),
  });
  let current = options.value;
  input.value = String(current);
  // One text node, rewritten in place: while a figure plays, the slider moves every frame, and
  // replacing the node (textContent) would also make the page restyle it each time.
  const shown = document.createTextNode("");
  const lang = options.lang;
  const number = lang
    ? el("input", {
        type: "text",
        inputmode: "decimal",
        class: "slider-number",
        autocomplete: "off",
        "aria-label": options.label,
        "aria-describedby": `${id}-error`,
      })
    : undefined;
  const message = fieldMessage(id);
  const show = (): void => {
    const text = `${roundedNumber(current, digits)}${unit}`;
    if (number && document.activeElement !== number) number.value = roundedNumber(current, digits);
    if (text === shown.data) return;
    shown.data = text;
    input.setAttribute("aria-valuetext", text);
  };
  const clearMessage = (): void => {
    message.hidden = true;
    message.textContent = "";
    number?.removeAttribute("aria-invalid");
  };
  show();
  input.addEventListener("input", () => {
    current = Number(input.value);
    clearMessage();
    show();
    options.onInput(current);
  });
  number?.addEventListener("input", () => {
    const value = readDecimal(number.value) ?? Number.NaN;
    if (!(value >= options.min && value <= options.max)) {
      const bound = (n: number): string => `${roundedNumber(n, digits)}${unit}`;
      message.textContent = BETWEEN[lang ?? "en"](bound(options.min), bound(options.max));
      message.hidden = false;
      number.setAttribute("aria-invalid", "true");
      return;
    }
    clearMessage();
    current = Number(value.toFixed(digits));
    input.value = String(current);
    show();
    options.onInput(current);
  });
  // Leaving the field shows the value as the slider holds it (rounded, or the last valid one).
  number?.addEventListener("blur", () => {
    if (message.hidden) number.value = roundedNumber(current, digits);
  });
  const value = number
    ? el("span", { class: "slider-value" }, number, unit ? el("span", { "aria-hidden": "true" }, unit) : "")
    : el("output", { for: id }, shown);
  const label = el("label", { for: id }, options.label);
  const element = el("div", { class: "field slider-field" }, label, input, value, message);
  return {
    element,
    set(value) {
      // Animations set the slider every frame, mostly to the value it already shows; writing
      // the same text again would still lay out and repaint it each time.
      if (value === current) return;
      current = value;
      input.value = String(value);
      clearMessage();
      show();
    },
    /** Renames the slider and its number field, for a screen reader as on screen. */
    relabel(text) {
      label.textContent = text;
      number?.setAttribute("aria-label", text);
    },
  };
}

/** A labelled checkbox. */
export function toggle(options: {
  label: string;
  checked: boolean;
  onChange: (checked: boolean) => void;
}): Field<boolean> {
  const id = uniqueId("t");
  const input = el("input", { id, type: "checkbox" });
  input.checked = options.checked;
  input.addEventListener("change", () => options.onChange(input.checked));
  const element = el("div", { class: "field toggle-field" }, input, el("label", { for: id }, options.label));
  return {
    element,
    set(value) {
      input.checked = value;
    },
  };
}
