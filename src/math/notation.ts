/**
 * The lecture's written notation for quaternions, as the site and `toString` write it.
 *
 * Written form (`formatComponents`): `[2, -2i + 3j - 4k]`, the scalar–vector form of the
 * slides with every one of the three vector terms present, so the pattern `[s, xi + yj + zk]`
 * is always visible. Numbers are JavaScript's shortest round-trip form, so reading the text
 * back (`parseQuaternion`, ./parse.ts) gives exactly the same doubles (negative zero
 * included: it is written `-0`).
 *
 * This is also where the site writes numbers, vectors and quaternions: exact
 * (`formatComponents`), rounded plain text (`formatRounded`, `formatVector`, `roundedNumber`)
 * and TeX (`texNumber`); `signedTerms` is the one join of "a + bj − ck" that the writers with
 * a style of their own build on (the calculators' powers of ten in src/scenes/calculator.ts,
 * the exercises' exact fractions and roots in src/exercises/notation.ts), and `tinyNumber`, a
 * rounding difference as a power of ten. They write a decimal point in both languages: here
 * a comma separates components. The numbers of prose (a limit in a message, a timing) are the
 * language's own, from src/i18n/numbers.ts.
 */
export type Components = [s: number, x: number, y: number, z: number];

const UNITS = ["i", "j", "k"] as const;

/**
 * One term of a vector part as the lecture writes it: the unit alone for a coefficient of 1
 * (`i`, `-j`), else the number and the unit (`0k`, `2.5i`). `number` is the coefficient as
 * it will be shown (rounded, or as TeX), so a coefficient shown as 1 is written as the unit.
 */
export function unitTerm(number: string, unit: string): string {
  if (number === "1") return unit;
  if (number === "-1") return `-${unit}`;
  return `${number}${unit}`;
}

/**
 * Terms joined with their signs, as the slides write a vector part: `-2i + 3j - k`. `number`
 * writes each coefficient (in whatever style); unitTerm adds its unit. A term that starts with
 * "-" is joined as " - …", any other as " + …".
 */
export function signedTerms(
  values: readonly number[],
  units: readonly string[],
  number: (n: number) => string,
): string {
  return values
    .map((n, index) => {
      const t = unitTerm(number(n), units[index]);
      if (index === 0) return t;
      return t.startsWith("-") ? ` - ${t.slice(1)}` : ` + ${t}`;
    })
    .join("");
}

/** `[s, xi + yj + zk]` with the shortest exact decimal for each number. */
export function formatComponents(s: number, x: number, y: number, z: number): string {
  return `[${formatNumber(s)}, ${signedTerms([x, y, z], UNITS, formatNumber)}]`;
}

/**
 * For reading on screen, not for round trips: at most `digits` decimals, trailing zeros
 * dropped, and no "-0" (a rounded −0.0001 is just 0). `[0.707, 0i + 0j + 0.707k]`.
 */
export function formatRounded(s: number, x: number, y: number, z: number, digits = 3): string {
  const vector = signedTerms([x, y, z], UNITS, (n) => roundedNumber(n, digits));
  return `[${roundedNumber(s, digits)}, ${vector}]`;
}

/** `(90°, 0°, -12.5°)`: angles in degrees for reading, such as Euler angles. */
export function formatDegrees(angles: readonly number[], digits = 1): string {
  return `(${angles.map((a) => `${roundedNumber(a, digits)}°`).join(", ")})`;
}

/** `(0.707, 0, 1)`: a vector for reading, rounded like every number on screen. */
export function formatVector(v: readonly number[], digits = 3): string {
  return `(${v.map((c) => roundedNumber(c, digits)).join(", ")})`;
}

/** A number as TeX: rounded for reading, never "-0". */
export function texNumber(n: number, digits = 3): string {
  return roundedNumber(n, digits);
}

/** A number for the screen: at most `digits` decimals, no trailing zeros, never "-0". */
export function roundedNumber(n: number, digits = 3): string {
  const text = Number(n.toFixed(digits)).toString();
  return text === "-0" || Object.is(Number(text), -0) ? "0" : text;
}

/** A tiny number (a difference that is rounding) to two significant digits: "2.2 × 10⁻¹⁶", or "0". */
export function tinyNumber(n: number): string {
  const [mantissa, exponent = ""] = n.toExponential(1).split("e");
  const power = String(Number(exponent)).replace(/./g, (c) => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"["-0123456789".indexOf(c)] ?? "");
  return n === 0 ? "0" : `${mantissa} × 10${power}`;
}

function formatNumber(n: number): string {
  return Object.is(n, -0) ? "-0" : String(n);
}
