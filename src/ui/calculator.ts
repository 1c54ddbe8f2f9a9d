/**
 * The pieces of the calculator figures (units, product, properties), used by the exercises
 * too: formula boxes that scroll on their own instead of the page, rich text with inline
 * formulas, readouts and verdicts, and input fields whose text may also arrive from outside (a
 * URL, `setState`) and still gets the same message when it is bad.
 */
import { describeError } from "../i18n/errors";
import type { Bilingual, Lang } from "../i18n/lang";
import { readDecimal } from "../input/domain";
import { readQuaternionText } from "../input/reader";
import { Quaternion, QuaternionError } from "../math/quaternion";
import { fieldMessage, textInput } from "./controls";
import { el, uniqueId } from "./dom";
import { quaternionField } from "./quaternion-field";
import { renderTex, texToHtml } from "./tex";

/**
 * A box for wide formulas: it scrolls sideways itself so the page never does. Focusable and
 * named, so keyboard users can scroll it and screen readers say what it holds.
 */
export function mathBox(label: string, ...children: HTMLElement[]): HTMLElement {
  return el("div", { class: "math-scroll", role: "group", tabindex: "0", "aria-label": label }, ...children);
}

/** A block for one display formula (filled by renderTex). */
export function formulaSlot(className = "formula"): HTMLElement {
  return el("div", { class: className });
}

const shownTex = new WeakMap<HTMLElement, string>();

/**
 * Renders `tex` into `slot` unless it already shows exactly that: typing into one field then
 * redraws only the formulas whose numbers changed.
 */
export function setTex(slot: HTMLElement, tex: string, display = true): void {
  if (shownTex.get(slot) === tex) return;
  renderTex(slot, tex, display);
  shownTex.set(slot, tex);
}

/** Inline TeX written by the scene itself (never reader text) as an element. */
export function inlineTex(tex: string): HTMLElement {
  const span = el("span", { class: "inline-math" });
  span.innerHTML = texToHtml(tex);
  return span;
}

/** Text with inline formulas written by the scene: `["The product ", { tex: "q_a q_b" }]`. */
export type Rich = readonly (string | { readonly tex: string })[];

function richNodes(parts: Rich): (Node | string)[] {
  return parts.map((part) => (typeof part === "string" ? part : inlineTex(part.tex)));
}

/** The same text without typesetting, for aria-labels and first labels: TeX stays as typed. */
export function plainOf(parts: Rich): string {
  return parts.map((part) => (typeof part === "string" ? part : part.tex)).join("");
}

/** A paragraph mixing plain text and inline formulas. */
export function richText(tag: "p" | "span" | "li", parts: Rich, className = ""): HTMLElement {
  return el(tag, className === "" ? {} : { class: className }, ...richNodes(parts));
}

/** A titled part of a figure. The title is no heading element: the page around sets the levels. */
export function section(heading: Rich, ...children: HTMLElement[]): HTMLElement {
  return el("section", { class: "calc-section" }, richText("p", heading, "calc-heading"), ...children);
}

/** Gives a field built by controls.ts a label with formulas in it (q_a with a real subscript). */
export function relabel(field: HTMLElement, parts: Rich): void {
  const label = Array.from(field.children).find(
    (child) => child.tagName === "LABEL" || child.tagName === "LEGEND",
  );
  label?.replaceChildren(...richNodes(parts));
}

/** The plain-text sentence every scene keeps up to date, read politely by screen readers. */
export function readoutElement(): HTMLElement {
  return el("p", { class: "calc-readout", role: "status" });
}

/** A verdict that does not rely on colour: a mark and words. */
export function verdictElement(holds: boolean, yes: Rich | string, no: Rich | string): HTMLElement {
  const words = holds ? yes : no;
  return el(
    "span",
    { class: holds ? "verdict verdict-yes" : "verdict verdict-no" },
    el("span", { "aria-hidden": "true" }, holds ? "✓ " : "✗ "),
    ...(typeof words === "string" ? [words] : richNodes(words)),
  );
}

/** Shows `message` as the field's own error (role=alert, aria-invalid), as controls.ts does. */
function showFieldError(field: HTMLElement, message: string): void {
  const input = field.querySelector("input");
  const error = field.querySelector<HTMLElement>(".field-error");
  if (input === null || error === null) return;
  input.setAttribute("aria-invalid", "true");
  error.textContent = message;
  error.hidden = false;
}

export interface TextField<T> {
  readonly element: HTMLElement;
  /** Shows a valid value without calling back, and clears any message. */
  set(value: T): void;
  /**
   * Text from outside the field (a URL, `setState`): shown in the field as if typed. Returns
   * the value when it reads; otherwise shows the message and returns undefined.
   */
  showText(text: string): T | undefined;
  /** A reason the scene cannot use an otherwise readable value (say, the product overflows). */
  showError(message: string): void;
}

/** quaternionField plus `showText` and `showError`. */
export function textQuaternionField(options: {
  label: string;
  value: Quaternion;
  lang: Lang;
  onValid: (value: Quaternion) => void;
}): TextField<Quaternion> {
  const field = quaternionField({ ...options, reader: readQuaternionText });
  return {
    element: field.element,
    set: (value) => field.set(value),
    showText(text) {
      try {
        const value = new Quaternion(...readQuaternionText(text));
        field.set(value);
        return value;
      } catch (error) {
        const input = field.element.querySelector("input");
        if (input !== null) input.value = text;
        showFieldError(field.element, describeError(error, options.lang));
        return undefined;
      }
    },
    showError: (message) => showFieldError(field.element, message),
  };
}

const NUMBER_TEXT: Bilingual<{ invalid: string }> = {
  pl: { invalid: "Podaj skończoną liczbę, np. 2 lub -0,5." },
  en: { invalid: "Enter a finite number, e.g. 2 or -0.5." },
};

/** Reads a decimal number (a decimal comma and the Unicode minus allowed); throws otherwise. */
function readNumber(text: string): number {
  const value = readDecimal(text);
  if (value === undefined || !Number.isFinite(value)) {
    throw new QuaternionError("non-finite", "number", "Not a finite number");
  }
  return value;
}

/** A labelled number input with the same message behaviour as the quaternion fields. */
export function numberField(options: {
  label: string;
  value: number;
  lang: Lang;
  onValid: (value: number) => void;
}): TextField<number> {
  const id = uniqueId("n");
  const input = textInput(id, { inputmode: "decimal", class: "number-input" });
  input.value = String(options.value);
  const message = fieldMessage(id);
  const element = el(
    "div",
    { class: "field number-field" },
    el("label", { for: id }, options.label),
    input,
    message,
  );
  const clear = (): void => {
    input.removeAttribute("aria-invalid");
    message.textContent = "";
    message.hidden = true;
  };
  const invalid = NUMBER_TEXT[options.lang].invalid;
  const check = (): void => {
    let value: number;
    try {
      value = readNumber(input.value);
    } catch {
      showFieldError(element, invalid);
      return;
    }
    clear();
    options.onValid(value);
  };
  input.addEventListener("input", check);
  return {
    element,
    set(value) {
      input.value = String(value);
      clear();
    },
    showText(text) {
      input.value = text;
      try {
        const value = readNumber(text);
        clear();
        return value;
      } catch {
        showFieldError(element, invalid);
        return undefined;
      }
    },
    showError: (text) => showFieldError(element, text),
  };
}
