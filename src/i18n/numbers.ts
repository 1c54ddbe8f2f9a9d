/**
 * Numbers in a sentence, as each language writes them: "5 000 000" and "0,002" in Polish,
 * "5,000,000" and "0.002" in English, and a tiny one as a power of ten, "2,2 × 10⁻¹⁶". The
 * messages, the readouts' notes and the timing results all write their numbers here.
 *
 * Numbers in the lecture's notation (vectors, quaternions, matrices, formulas) are written by
 * src/math/notation.ts, with a point in both languages: there a comma separates components.
 */
import { type Lang, LOCALES } from "./lang";

export interface Digits {
  /** Exactly this many decimals. */
  decimals?: number;
  /** At most this many significant digits (for limits such as 0.002 and 1 000 000). */
  significant?: number;
}

/** `n` in `lang`'s way, with its grouping: whole, to `decimals` decimals, or `significant` digits. */
export function proseNumber(n: number, lang: Lang, digits: Digits = {}): string {
  return new Intl.NumberFormat(LOCALES[lang], {
    ...(digits.decimals !== undefined && {
      minimumFractionDigits: digits.decimals,
      maximumFractionDigits: digits.decimals,
    }),
    ...(digits.significant !== undefined && { maximumSignificantDigits: digits.significant }),
  }).format(n);
}

const SUPERSCRIPTS = "⁰¹²³⁴⁵⁶⁷⁸⁹";

/** A tiny number (a difference that is rounding) to two significant digits: "2.2 × 10⁻¹⁶", or "0". */
export function tinyNumber(n: number, lang: Lang): string {
  if (n === 0) return "0";
  const [mantissa = "", exponent = "0"] = n.toExponential(1).split("e");
  const power = Number(exponent);
  const digits = [...String(Math.abs(power))].map((d) => SUPERSCRIPTS[Number(d)]).join("");
  return `${proseNumber(Number(mantissa), lang, { decimals: 1 })} × 10${power < 0 ? "⁻" : ""}${digits}`;
}
