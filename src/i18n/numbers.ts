/**
 * Numbers of prose, as each language writes them: "5 000 000" and "0,002" in Polish,
 * "5,000,000" and "0.002" in English. The messages' limits and the timing results write
 * their numbers here.
 *
 * What the figures compute (angles, components, a rounding difference) is written in the
 * lecture's notation by src/math/notation.ts, with a point in both languages, as the fields
 * and the formulas beside it show it: there a comma separates components.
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
