/**
 * Test helpers for the figures without WebGL (units, product, properties): mount a scene into a
 * fresh div, type into a field the way a reader does, and read the formulas as they are shown.
 */
import { expect } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import type { SceneDefinition, SceneInstance } from "../../src/scenes/scene";

export interface Mounted<S> {
  container: HTMLElement;
  scene: SceneInstance<S>;
  changes: S[];
}

export function mount<S>(definition: SceneDefinition<S>, lang: Lang, initial?: Partial<S>): Mounted<S> {
  const container = document.createElement("div");
  document.body.append(container);
  const changes: S[] = [];
  const scene = definition.create(
    container,
    { ...definition.defaultState(), ...initial },
    {
      lang,
      onStateChange: (state) => changes.push(state),
    },
  );
  return { container, scene, changes };
}

/** Sets the text and fires `input`, as typing does. */
export function type(input: HTMLInputElement, text: string): void {
  input.value = text;
  input.dispatchEvent(new Event("input", { bubbles: true }));
}

/** The input inside the field whose label reads `label` (the label may hold a formula). */
export function inputLabelled(container: HTMLElement, label: RegExp): HTMLInputElement {
  const labels = Array.from(container.querySelectorAll("label"));
  const match = labels.find((l) => label.test(visibleText(l)));
  if (match === undefined) throw new Error(`no label matching ${label}`);
  const input = container.querySelector<HTMLInputElement>(`#${match.getAttribute("for")}`);
  if (input === null) throw new Error(`label ${label} has no input`);
  return input;
}

/** The message element the input points to with aria-describedby. */
export function messageOf(container: HTMLElement, input: HTMLInputElement): HTMLElement {
  const id = input.getAttribute("aria-describedby") ?? "";
  const message = container.querySelector<HTMLElement>(`#${id}`);
  if (message === null) throw new Error("no message element");
  return message;
}

/**
 * The text of an element with each formula read from KaTeX's MathML (what screen readers get,
 * row by row even in aligned environments) rather than its positioned HTML copy or its TeX
 * source; spaces dropped, and the operators MathML spells typographically (− ⋅ ∗ ∣) read as
 * - · * |. A square root shows as its radicand alone. So
 * `[−41, −4i + 9j − 20k]` on screen becomes "[-41,-4i+9j-20k]".
 */
export function visibleText(element: Element): string {
  const clone = element.cloneNode(true) as Element;
  for (const hidden of Array.from(clone.querySelectorAll(".katex-html, annotation"))) hidden.remove();
  return (clone.textContent ?? "")
    .replace(/[\s\u200b]/g, "")
    .replace(/\u2212/g, "-")
    .replace(/\u22c5/g, "·")
    .replace(/\u2217/g, "*")
    .replace(/\u2223/g, "|");
}

/** The formulas of the whole figure, each normalised by `visibleText`, joined by " | ". */
export function shownMath(container: HTMLElement): string {
  return Array.from(container.querySelectorAll(".katex"))
    .map((k) => visibleText(k))
    .join(" | ");
}

/** [s, xi + yj + zk] the way the figure shows it, after `visibleText`: "[-41,-4i+9j-20k]". */
export function shownQuaternion(q: readonly number[], digits = 3): string {
  const n = (v: number): string => {
    const t = Number(v.toFixed(digits)).toString();
    return t === "-0" ? "0" : t;
  };
  // As the lecture writes a coefficient of 1: i, -j (written out here, not with the site's writer).
  const coefficient = (v: number): string => (n(v) === "1" ? "" : n(v) === "-1" ? "-" : n(v));
  const term = (v: number, unit: string): string =>
    n(v).startsWith("-") ? `${coefficient(v)}${unit}` : `+${coefficient(v)}${unit}`;
  return `[${n(q[0])},${coefficient(q[1])}i${term(q[2], "j")}${term(q[3], "k")}]`;
}

export function readout(container: HTMLElement): string {
  const status = container.querySelector('[role="status"]');
  expect(status).not.toBeNull();
  return status?.textContent ?? "";
}

/** Bad texts every quaternion field must refuse without harm. */
export const BAD_QUATERNION_TEXTS = ["", "abc", "[1, 2", "<script>alert(1)</script>", "1e400"] as const;

/** What a field says for each of BAD_QUATERNION_TEXTS, in English: the reader's sentence for it. */
export const BAD_QUATERNION_MESSAGES: Readonly<Record<(typeof BAD_QUATERNION_TEXTS)[number], RegExp>> = {
  "": /^Type a quaternion, e\.g\. \[2, -2i \+ 3j - 4k\]\.$/,
  abc: /^“abc” is not a number or one of the units i, j, k\.$/,
  "[1, 2": /^The bracket “\[” is never closed\.$/,
  "<script>alert(1)</script>": /^Cannot read a quaternion at “<script>alert\(1\)<\/script>”\./,
  "1e400": /^“1e400” is too large/,
};
