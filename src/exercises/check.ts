/**
 * Checking answers: each part's numbers against the expected ones, component by component,
 * within a tolerance, so that a student who types decimals rounded to three places (0.707 for
 * √2/2) is right and one who is off in the second decimal is not. Rotation quaternions also
 * accept −q, the other quaternion of the same rotation.
 */
import { type ReadProblem, readAs } from "../input/reader";
import type { PartSpec } from "./types";

/** Answers within 0.001 (relative, for numbers above 1) of the exact value are right. */
export const TOLERANCE = 1e-3;

export function withinTolerance(got: number, expected: number): boolean {
  return Math.abs(got - expected) <= TOLERANCE * Math.max(1, Math.abs(expected));
}

export interface PartVerdict {
  readonly correct: boolean;
  /** Per component, true when right: [s, x, y, z], [x, y, z], [v] or the four entries. */
  readonly components: readonly boolean[];
  /** The answer is −q for a rotation quaternion q: right, and worth a word on why. */
  readonly negated: boolean;
}

export interface Verdict {
  readonly correct: boolean;
  readonly parts: readonly PartVerdict[];
}

function compare(values: readonly number[], expected: readonly number[]): boolean[] {
  return expected.map((e, n) => withinTolerance(values[n], e));
}

/**
 * One part. For a rotation the components are judged against q or −q, whichever the answer
 * is nearer to, so that a student who wrote −q with one slip sees that one slip.
 */
export function checkPart(part: PartSpec, values: readonly number[]): PartVerdict {
  const direct = compare(values, part.expected);
  if (direct.every(Boolean) || !part.rotation) {
    return { correct: direct.every(Boolean), components: direct, negated: false };
  }
  const flipped = compare(
    values,
    part.expected.map((e) => -e),
  );
  if (flipped.every(Boolean)) return { correct: true, components: flipped, negated: true };
  const count = (list: boolean[]) => list.filter(Boolean).length;
  return { correct: false, components: count(flipped) > count(direct) ? flipped : direct, negated: false };
}

/** A text field's content, or for a yes/no part the choice (undefined: nothing chosen yet). */
export type PartAnswer = string | boolean | undefined;

/** "choose": a yes/no part with no choice made. */
export type PartProblem = ReadProblem | "choose";

export type CheckOutcome =
  | { readonly readable: true; readonly verdict: Verdict; readonly values: readonly (readonly number[])[] }
  | { readonly readable: false; readonly problems: ReadonlyMap<string, PartProblem> };

/**
 * Reads and checks every part. If any part cannot be read the answer is not judged at all
 * (and does not count as an attempt): the problems say which parts and why.
 */
export function checkAnswers(
  parts: readonly PartSpec[],
  answers: Readonly<Record<string, PartAnswer>>,
): CheckOutcome {
  const problems = new Map<string, PartProblem>();
  const values: (readonly number[])[] = [];
  for (const part of parts) {
    const answer = answers[part.id];
    if (part.shape === "choice") {
      if (typeof answer !== "boolean") problems.set(part.id, "choose");
      else values.push([answer ? 1 : 0]);
      continue;
    }
    const read = readAs(typeof answer === "string" ? answer : "", part.shape);
    if (read.ok) values.push(read.values);
    else problems.set(part.id, read.problem);
  }
  if (problems.size > 0) return { readable: false, problems };
  const verdicts = parts.map((part, n) => checkPart(part, values[n]));
  return { readable: true, verdict: { correct: verdicts.every((v) => v.correct), parts: verdicts }, values };
}
