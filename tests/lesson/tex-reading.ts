/**
 * Reading numbers back out of the lesson's TeX, so that tests compare what the page SHOWS
 * with what the Quaternion module computes (instead of copying the numbers into the tests).
 */

import { parseQuaternion } from "../../src/math/parse";
import type { Quaternion } from "../../src/math/quaternion";

/** The lecture's notation hidden in a piece of TeX, made readable by parseQuaternion. */
export function plainQuaternionText(tex: string): string {
  return tex
    .replace(/\\tfrac\{\\sqrt2\}\{2\}/g, String(Math.SQRT1_2))
    .replace(/\\tfrac\{(\d+)\}\{(\d+)\}/g, (_, a, b) => String(Number(a) / Number(b)))
    .replace(/\\tfrac(\d)(\d)/g, (_, a, b) => String(Number(a) / Number(b)))
    .replace(/\\mathbf\{0\}/g, "0")
    .replace(/\\[,!;: ]/g, " ")
    .replace(/[&{}]/g, "")
    .trim();
}

/** Every top-level `[...]` group in the TeX, in order (brackets of \left[ included). */
export function bracketGroups(tex: string): string[] {
  const groups: string[] = [];
  let depth = 0;
  let start = -1;
  for (let i = 0; i < tex.length; i++) {
    if (tex[i] === "[") {
      if (depth === 0) start = i;
      depth++;
    } else if (tex[i] === "]") {
      depth--;
      if (depth === 0) groups.push(tex.slice(start, i + 1));
    }
  }
  return groups;
}

/** The quaternions written in the TeX as `[s, xi + yj + zk]`, in order. */
export function quaternionsIn(tex: string): Quaternion[] {
  return bracketGroups(tex).map((group) =>
    parseQuaternion(plainQuaternionText(group.replace(/\\(left|right)/g, ""))),
  );
}

/** The last quaternion written in the TeX: the result of a worked-out line. */
export function lastQuaternionIn(tex: string): Quaternion {
  const last = bracketGroups(tex).at(-1);
  if (last === undefined) throw new Error(`No [...] in ${tex}`);
  return parseQuaternion(plainQuaternionText(last.replace(/\\(left|right)/g, "")));
}

/** The cells of every bmatrix in the TeX, as rows of trimmed cell strings. */
export function bmatrices(tex: string): string[][][] {
  return [...tex.matchAll(/\\begin\{bmatrix\}([\s\S]*?)\\end\{bmatrix\}/g)].map((match) =>
    match[1].split("\\\\").map((row) => row.split("&").map((cell) => cell.trim())),
  );
}

/**
 * Evaluates a cell such as `1 - 2(y^2 + z^2)`, `2(xy - sz)` or `-x_a`: numbers, variables
 * (a letter with an optional `_a`/`_b`), + and −, brackets, ^ with a number, and products
 * written by juxtaposition. Throws on anything else, so a typo in the lesson fails loudly.
 */
export function evaluate(cell: string, variables: Record<string, number>): number {
  const tokens = cell.match(/\d+(?:\.\d+)?|[a-z](?:_[a-z])?|[-+()^]|\S/g) ?? [];
  let pos = 0;
  const peek = (): string | undefined => tokens[pos];
  const take = (): string => {
    const token = tokens[pos++];
    if (token === undefined) throw new Error(`Unexpected end of "${cell}"`);
    return token;
  };
  const startsAtom = (token: string | undefined): boolean =>
    token !== undefined && (token === "(" || /^[\d.]|^[a-z]/.test(token));
  const atom = (): number => {
    const token = take();
    if (token === "(") {
      const value = sum();
      if (take() !== ")") throw new Error(`Missing ) in "${cell}"`);
      return value;
    }
    if (/^\d/.test(token)) return Number(token);
    if (Object.hasOwn(variables, token)) return variables[token];
    throw new Error(`Unknown token "${token}" in "${cell}"`);
  };
  const power = (): number => {
    const base = atom();
    if (peek() !== "^") return base;
    take();
    return base ** Number(take());
  };
  const product = (): number => {
    let value = power();
    while (startsAtom(peek())) value *= power();
    return value;
  };
  const sum = (): number => {
    let value: number;
    if (peek() === "-") {
      take();
      value = -product();
    } else {
      value = product();
    }
    while (peek() === "+" || peek() === "-") {
      value = take() === "+" ? value + product() : value - product();
    }
    return value;
  };
  const value = sum();
  if (pos !== tokens.length) throw new Error(`Unread "${tokens.slice(pos).join("")}" in "${cell}"`);
  return value;
}

/** The lines of an aligned/gathered block. */
export function texLines(tex: string): string[] {
  return tex
    .replace(/\\begin\{(aligned|gathered)\}|\\end\{(aligned|gathered)\}/g, "")
    .split("\\\\")
    .map((line) => line.trim());
}
