/**
 * Numbers and quaternions written for the calculator figures (units, product, properties): at
 * any size, as TeX or plain text. The boxes and fields these go into are in src/ui/calculator.ts.
 */
import { roundedNumber, signedTerms, texNumber } from "../math/notation";
import { type Quaternion, QuaternionError } from "../math/quaternion";
import type { Vec3 } from "../math/vec3";

/** From a million on, a power of ten: 21 digits of 1e20 help nobody, and 1e200 has 201. */
const SCIENTIFIC_FROM = 1e6;

function powerOfTen(n: number): { mantissa: string; exponent: string } {
  const [mantissa, exponent] = n.toExponential(3).split("e");
  return { mantissa: String(Number(mantissa)), exponent: String(Number(exponent)) };
}

/** A number as TeX: at most `digits` decimals, or m·10ⁿ for large magnitudes. */
export function texNum(n: number, digits = 3): string {
  if (Math.abs(n) < SCIENTIFIC_FROM) return texNumber(n, digits);
  const { mantissa, exponent } = powerOfTen(n);
  return `${mantissa} \\cdot 10^{${exponent}}`;
}

/** The same number as plain text, for readouts: `-5.745`, `1.5 × 10^200`. */
export function plainNum(n: number): string {
  if (Math.abs(n) < SCIENTIFIC_FROM) return roundedNumber(n, 3);
  const { mantissa, exponent } = powerOfTen(n);
  return `${mantissa} × 10^${exponent}`;
}

/**
 * A number as a factor or base: negative numbers and powers of ten in parentheses,
 * `(-2) \cdot 5`, `(1.5 \cdot 10^{200})^2`.
 */
export function texFactor(n: number, digits = 3): string {
  const t = texNum(n, digits);
  return t.startsWith("-") || t.includes("\\cdot") ? `(${t})` : t;
}

/** True when showing `values` with `digits` decimals changes one of them (then "≈", not "="). */
export function isRoundedTo(digits: number, ...values: number[]): boolean {
  return values.some((n) => Math.abs(n) >= SCIENTIFIC_FROM || Number(n.toFixed(digits)) !== n);
}

/** isRoundedTo with the usual three decimals. */
export function isRounded(...values: number[]): boolean {
  return isRoundedTo(3, ...values);
}

const UNITS = ["i", "j", "k"];

/** A vector part xi + yj + zk as TeX, every term present as on the slides: `-2i + 3j - 4k`. */
export function texTerms(v: Vec3, digits = 3): string {
  return signedTerms(v, UNITS, (n) => texNum(n, digits));
}

/** [s, xi + yj + zk] as TeX, with large components as powers of ten. */
export function texQ(q: Quaternion, digits = 3): string {
  return `[${texNum(q.s, digits)},\\ ${texTerms(q.vector, digits)}]`;
}

/** [s, xi + yj + zk] as plain text for readouts. */
export function plainQ(q: Quaternion): string {
  return `[${plainNum(q.s)}, ${signedTerms(q.vector, UNITS, plainNum)}]`;
}

/**
 * Throws QuaternionError("non-finite") when an intermediate value overflowed. The module
 * guards its own results; the written-out steps (a·b, a × b, L(q_a)·q_b) are checked here so
 * that no Infinity or NaN ever reaches the screen.
 */
export function requireFinite(what: string, ...values: number[]): void {
  if (!values.every(Number.isFinite)) {
    throw new QuaternionError("non-finite", what, `An intermediate value of ${what} is not finite`);
  }
}

/** "≈" when showing `values` rounds one of them, "=" otherwise. */
export function plainEq(...values: number[]): string {
  return isRounded(...values) ? "≈" : "=";
}
