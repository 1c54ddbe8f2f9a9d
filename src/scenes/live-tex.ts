/**
 * Live formulas without KaTeX in the browser.
 *
 * The 3D figures show formulas whose structure never changes while their numbers do:
 * q = [0.707, 0i + 0j + 0.707k], a 3×3 matrix, a dot product. KaTeX is 77 kB of gzip JS, more
 * than half of what a three.js page weighs, so a course page with a few embedded figures would
 * pay for it several times over. Instead each formula is written once as TeX with named
 * slots, rendered to HTML by KaTeX when the site is built (build/live-formulas.ts, through
 * src/ui/tex.ts), and the page only writes numbers into the slots' text nodes.
 *
 * A slot is `\htmlData{slot=NAME}{0}`: KaTeX wraps it in an "enclosing" span that keeps the
 * spacing of what it holds, so a number slot stays an ordinary atom and a sign slot stays a
 * binary operator (with its spaces) whether it shows + or −.
 *
 * Numbers only ever reach the page as text nodes: nothing a reader types becomes HTML.
 */
// The whole of KaTeX's stylesheet: a lesson page links only the rules of its own formulas.
import "katex/dist/katex.min.css";
import { roundedNumber } from "../math/notation";
import type { Vec3 } from "../math/vec3";

/** A formula: TeX with slots, and whether it is a centred display formula. */
export interface LiveTemplate {
  readonly tex: string;
  readonly display?: boolean;
}

/** The text for each slot of a formula, by slot name. */
export type SlotValues = Record<string, string>;

// ---------------------------------------------------------------- TeX with slots (build time)

/** A slot showing a number (or any short text), typeset upright like KaTeX's digits. */
export function slot(name: string): string {
  return `\\htmlData{slot=${name}}{0}`;
}

/** A slot showing + or − as a binary operator. */
function signSlot(name: string): string {
  return `\\htmlData{slot=${name}}{+}`;
}

/** A slot showing a relation (<, ≥, …) with a relation's spacing: fill it with its character. */
export function relationSlot(name: string): string {
  return `\\htmlData{slot=${name}}{<}`;
}

/**
 * [s, xi + yj + zk] with slots NAME.s, NAME.x, NAME.y, NAME.z and the signs NAME.y± and NAME.z±.
 * `scalar` can dress the scalar's slot, e.g. in a box.
 */
export function quaternionSlots(name: string, scalar = (tex: string): string => tex): string {
  return `[${scalar(slot(`${name}.s`))},\\ ${slot(`${name}.x`)}i ${signSlot(`${name}.y±`)} ${slot(`${name}.y`)}j ${signSlot(`${name}.z±`)} ${slot(`${name}.z`)}k]`;
}

/** (x, y, z) with slots NAME.0, NAME.1, NAME.2. */
export function vectorSlots(name: string): string {
  return `(${[0, 1, 2].map((c) => slot(`${name}.${c}`)).join(",\\ ")})`;
}

/** A column vector in brackets, slots NAME.0..2. */
export function columnSlots(name: string): string {
  return `\\begin{bmatrix}${[0, 1, 2].map((c) => slot(`${name}.${c}`)).join("\\\\")}\\end{bmatrix}`;
}

/** A 3×3 matrix in brackets, row-major slots NAME.0..8. */
export function matrixSlots(name: string): string {
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => slot(`${name}.${3 * r + c}`)).join(" & "));
  return `\\begin{bmatrix}${rows.join("\\\\")}\\end{bmatrix}`;
}

// ---------------------------------------------------------------- slot values (run time)

const MINUS = "\u2212";

/** A number as KaTeX would show it: rounded, with a true minus sign and no −0. */
export function numberText(n: number, digits = 3): string {
  return roundedNumber(n, digits).replace("-", MINUS);
}

export function numberValues(name: string, n: number, digits = 3): SlotValues {
  return { [name]: numberText(n, digits) };
}

export function quaternionValues(
  name: string,
  q: { s: number; x: number; y: number; z: number },
  digits = 3,
): SlotValues {
  // A coefficient shown as 1 is not written, as the lecture writes i − 2j + k (unitTerm).
  const coefficient = (text: string): string => (text === "1" ? "" : text === `${MINUS}1` ? MINUS : text);
  const signed = (n: number, part: "y" | "z"): SlotValues => {
    const text = numberText(n, digits);
    const negative = text.startsWith(MINUS);
    return {
      [`${name}.${part}±`]: negative ? MINUS : "+",
      [`${name}.${part}`]: coefficient(negative ? text.slice(1) : text),
    };
  };
  return {
    [`${name}.s`]: numberText(q.s, digits),
    [`${name}.x`]: coefficient(numberText(q.x, digits)),
    ...signed(q.y, "y"),
    ...signed(q.z, "z"),
  };
}

/** Values for vectorSlots or columnSlots. */
export function vectorValues(name: string, v: Vec3, digits = 3): SlotValues {
  return Object.fromEntries(v.map((c, k) => [`${name}.${k}`, numberText(c, digits)]));
}

/** Values for matrixSlots, from a row-major 3×3 matrix. */
export function matrixValues(name: string, m: readonly number[], digits = 3): SlotValues {
  return Object.fromEntries(m.slice(0, 9).map((c, k) => [`${name}.${k}`, numberText(c, digits)]));
}

// ---------------------------------------------------------------- filling the page

/** The first text node under a slot: the digit KaTeX drew, not the spacing beside it. */
function slotText(element: Element): Text {
  const walker = element.ownerDocument.createTreeWalker(element, 4 /* NodeFilter.SHOW_TEXT */);
  const node = walker.nextNode();
  if (!node) throw new Error(`live formula slot ${element.getAttribute("data-slot")} has no text`);
  return node as Text;
}

/**
 * Shows `html` (a prerendered template) in `element` with `values` in its slots. The template's
 * HTML is written only when it changes (another variant of the formula); after that an update
 * touches only the slots' text. Every slot must get a value and every value must have a slot:
 * a mismatch is a bug in the figure, so it throws (the figures' tests render every variant).
 */
export function showLiveFormula(element: HTMLElement, html: string, values: SlotValues): void {
  const shown = slotsShown.get(element);
  let slots = shown?.html === html ? shown.slots : undefined;
  if (!slots) {
    // The HTML comes from the build (KaTeX over our own TeX), never from a reader.
    element.innerHTML = html;
    slots = new Map<string, Text[]>();
    for (const e of element.querySelectorAll("[data-slot]")) {
      const name = e.getAttribute("data-slot") ?? "";
      slots.set(name, [...(slots.get(name) ?? []), slotText(e)]);
    }
    slotsShown.set(element, { html, slots });
  }
  for (const name of slots.keys()) {
    if (!(name in values)) throw new Error(`live formula slot ${name} has no value`);
  }
  for (const [name, text] of Object.entries(values)) {
    const nodes = slots.get(name);
    if (!nodes) throw new Error(`live formula has no slot ${name}`);
    for (const node of nodes) if (node.data !== text) node.data = text;
  }
}

/**
 * The template each element shows and its slots' text nodes, by name. A name may appear more
 * than once in a formula (v̂ in two lines of the rotation figure): each copy gets the value.
 */
const slotsShown = new WeakMap<HTMLElement, { html: string; slots: Map<string, Text[]> }>();

/** The type of `import html from "./formulas/NAME.ts?prerendered"`: one HTML string per template. */
export type Prerendered<Templates> = { readonly [Key in keyof Templates]: string };
