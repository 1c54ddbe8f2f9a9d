/**
 * Exact forms for the numbers of the exercises. Problems are built so that every number a
 * student meets is "nice": an integer, a simple fraction, or a fraction times one square
 * root (3/4, √2/2, 2√3, 2√33/33). The numbers themselves are computed in floating point by
 * the Quaternion module; this file recognises which exact form a double stands for, and
 * writes it as text (for the answer field) or as TeX (for the worked solutions).
 */
import { texNumber } from "../math/notation";

/** value = (num / den)·√root, with den > 0, gcd(num, den) = 1 and root square-free. */
export interface NiceNumber {
  readonly num: number;
  readonly den: number;
  readonly root: number;
}

/** Large enough for |q|² of the exercises (components up to 6) and their inverses. */
const MAX_DENOMINATOR = 400;
const MAX_NUMERATOR = 10_000;
const MAX_ROOT = 200;

const SQUARE_FREE: readonly number[] = (() => {
  const roots: number[] = [];
  for (let n = 1; n <= MAX_ROOT; n++) {
    let free = true;
    for (let d = 2; d * d <= n; d++) if (n % (d * d) === 0) free = false;
    if (free) roots.push(n);
  }
  return roots;
})();

/**
 * The best rational approximation p/q of t ≥ 0 with q ≤ maxDen (continued fractions).
 * Only the convergents are tried: an exact small fraction is always one of them.
 */
function convergent(t: number, maxDen: number): [number, number] {
  let [h0, h1, k0, k1] = [0, 1, 1, 0];
  let x = t;
  for (let step = 0; step < 64; step++) {
    const a = Math.floor(x);
    const h2 = a * h1 + h0;
    const k2 = a * k1 + k0;
    if (k2 > maxDen) break;
    [h0, h1, k0, k1] = [h1, h2, k1, k2];
    const rest = x - a;
    if (rest < 1e-12) break;
    x = 1 / rest;
  }
  return k1 === 0 ? [Math.round(t), 1] : [h1, k1];
}

/**
 * The exact form a double stands for, or undefined when it has none with a denominator up to
 * 400 and a root up to 200. Plain fractions win over roots, and small roots over large ones.
 */
export function niceOf(value: number): NiceNumber | undefined {
  if (!Number.isFinite(value)) return undefined;
  const tolerance = 1e-9 * Math.max(1, Math.abs(value));
  if (Math.abs(value) <= tolerance) return { num: 0, den: 1, root: 1 };
  const sign = value < 0 ? -1 : 1;
  for (const root of SQUARE_FREE) {
    const t = Math.abs(value) / Math.sqrt(root);
    const [p, q] = convergent(t, MAX_DENOMINATOR);
    if (p === 0 || p > MAX_NUMERATOR) continue;
    if (Math.abs((p / q) * Math.sqrt(root) - Math.abs(value)) <= tolerance) {
      return { num: sign * p, den: q, root };
    }
  }
  return undefined;
}

/**
 * Text a student could type back: `3`, `-3/4`, `√2/2`, `-2√3`, `2√33/33`. The minus is ASCII
 * here because the result goes into an input field; `niceDisplay` gives the typographic one.
 * Numbers without an exact form fall back to at most six decimals.
 */
export function niceText(value: number): string {
  const nice = niceOf(value);
  if (!nice) return String(Number(value.toFixed(6)));
  const { num, den, root } = nice;
  const sign = num < 0 ? "-" : "";
  const magnitude = Math.abs(num);
  if (root === 1) return den === 1 ? `${sign}${magnitude}` : `${sign}${magnitude}/${den}`;
  const head = magnitude === 1 ? `√${root}` : `${magnitude}√${root}`;
  return den === 1 ? `${sign}${head}` : `${sign}${head}/${den}`;
}

/** `niceText` with the typographic minus, for reading. */
export function niceDisplay(value: number): string {
  return niceText(value).replace("-", "−");
}

/**
 * TeX: `3`, `-\tfrac{3}{4}`, `\tfrac{\sqrt{2}}{2}`, `2\sqrt{3}`. Numbers without an exact form
 * fall back to texNumber's rounded decimal (the generator tests make sure that never happens).
 */
export function niceTex(value: number): string {
  const nice = niceOf(value);
  if (!nice) return texNumber(value);
  const { num, den, root } = nice;
  const sign = num < 0 ? "-" : "";
  const magnitude = Math.abs(num);
  const surd = root === 1 ? "" : `\\sqrt{${root}}`;
  const top = root === 1 ? `${magnitude}` : magnitude === 1 ? surd : `${magnitude}${surd}`;
  return den === 1 ? `${sign}${top}` : `${sign}\\tfrac{${top}}{${den}}`;
}
