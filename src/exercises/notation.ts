/**
 * Writing the exercises' numbers, vectors and quaternions exactly, in the lecture's notation:
 * as TeX for statements and worked solutions (`[2, -2i + 3j - 4k]`, `\tfrac{\sqrt{2}}{2}`), and
 * as text a student could type into the answer field (`[√2/2, 0i + 0j + √2/2k]`), which the
 * answer reader reads back to the same values.
 */
import { roundedNumber, signedTerms } from "../math/notation";
import type { Vec3 } from "../math/vec3";
import { niceTex, niceText } from "./nice";
import type { PartSpec } from "./types";

const UNITS = ["i", "j", "k"] as const;

/** A number as TeX. */
export function tex(n: number): string {
  return niceTex(n);
}

/** A number as TeX in brackets when negative, for products as on the slides: 2\cdot(-3). */
export function texFactor(n: number): string {
  const t = niceTex(n);
  return t.startsWith("-") ? `(${t})` : t;
}

/** The vector part as terms, every unit present so the pattern xi + yj + zk shows: `-2i + 5j - 6k`. */
export function texTerms(v: Vec3): string {
  return signedTerms(v, UNITS, niceTex);
}

/** `[s, xi + yj + zk]` as TeX. */
export function texQuat(q: { s: number; x: number; y: number; z: number }): string {
  return `[${tex(q.s)}, ${texTerms([q.x, q.y, q.z])}]`;
}

/** `(x, y, z)` as TeX. */
export function texTuple(v: readonly number[]): string {
  return `(${v.map(tex).join(", ")})`;
}

/** Text for the answer field: `[√2/2, 0i + 0j + √2/2k]`, ASCII minus; `number` writes each number. */
export function textQuat(q: readonly number[], number: (n: number) => string = niceText): string {
  return `[${number(q[0])}, ${signedTerms(q.slice(1, 4), UNITS, number)}]`;
}

/** Text for the answer field: `(1, -√3/2, 0)`. */
export function textList(values: readonly number[], number: (n: number) => string = niceText): string {
  return `(${values.map(number).join(", ")})`;
}

/**
 * How to write back what was read from `typed`: as decimals when the student typed no
 * fraction or root (6.72 stays 6.72, not 168/25), else in the nice forms (√2/2, 1/3).
 */
export function writerLike(typed: string): (n: number) => string {
  return /[/√]|sqrt/i.test(typed) ? niceText : (n) => roundedNumber(n, 6);
}

/**
 * The expected answer of a part as text in the lecture's notation, or undefined for a yes/no
 * part (which has no text field).
 */
export function answerText(part: PartSpec): string | undefined {
  switch (part.shape) {
    case "quaternion":
      return textQuat(part.expected);
    case "vector":
    case "row":
      return textList(part.expected);
    case "number":
      return niceText(part.expected[0]);
    case "choice":
      return undefined;
  }
}
