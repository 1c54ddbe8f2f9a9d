/**
 * The deterministic randomness behind every exercise: the same kind and seed always give the
 * same problem, so `?exercise=product&seed=7` is a problem a teacher can hand out. Problem
 * generation never calls Math.random; only the choice of a *new* seed does (see `freshSeed`).
 */

/** The largest seed a URL may carry: seeds are unsigned 32-bit integers. */
export const MAX_SEED = 0xffffffff;

/**
 * mulberry32: a tiny, fast PRNG with a 32-bit state, more than random enough for choosing
 * small integers. Returns numbers in [0, 1).
 */
export function mulberry32(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** FNV-1a, so that seed 7 of one kind is unrelated to seed 7 of another. */
function hashText(text: string): number {
  let h = 0x811c9dc5;
  for (let n = 0; n < text.length; n++) {
    h ^= text.charCodeAt(n);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

export class Random {
  private readonly next: () => number;

  constructor(seed: number, stream = "") {
    this.next = mulberry32((seed ^ hashText(stream)) >>> 0);
  }

  /** A uniform number in [0, 1). */
  float(): number {
    return this.next();
  }

  /** An integer in [min, max], both ends included. */
  int(min: number, max: number): number {
    return min + Math.floor(this.next() * (max - min + 1));
  }

  /** A non-zero integer in [−max, max]. */
  nonZero(max: number): number {
    const magnitude = this.int(1, max);
    return this.chance(0.5) ? -magnitude : magnitude;
  }

  pick<T>(items: readonly T[]): T {
    return items[Math.floor(this.next() * items.length)];
  }

  chance(p: number): boolean {
    return this.next() < p;
  }

  /** A shuffled copy (Fisher–Yates). */
  shuffle<T>(items: readonly T[]): T[] {
    const copy = [...items];
    for (let n = copy.length - 1; n > 0; n--) {
      const m = Math.floor(this.next() * (n + 1));
      [copy[n], copy[m]] = [copy[m], copy[n]];
    }
    return copy;
  }
}

/**
 * A seed from a URL parameter: a plain decimal integer in [0, MAX_SEED], nothing else
 * (no signs, spaces, exponents or hex). Undefined for anything unreadable.
 */
export function parseSeed(text: string | null | undefined): number | undefined {
  if (typeof text !== "string" || !/^\d{1,10}$/.test(text)) return undefined;
  const seed = Number(text);
  return seed <= MAX_SEED ? seed : undefined;
}

/** A seed as the generators take it: a whole number in [0, MAX_SEED]. */
export function isSeed(value: unknown): value is number {
  return Number.isInteger(value) && (value as number) >= 0 && (value as number) <= MAX_SEED;
}

/**
 * A new seed for "new problem". Short (at most six digits) so the address stays readable.
 * This is the one place where real randomness is wanted: crypto when the browser has it.
 */
export function freshSeed(): number {
  const buffer = new Uint32Array(1);
  if (typeof crypto !== "undefined" && typeof crypto.getRandomValues === "function") {
    crypto.getRandomValues(buffer);
  } else {
    buffer[0] = Math.floor(Math.random() * MAX_SEED);
  }
  return 1 + (buffer[0] % 999_999);
}
