/**
 * The shape of an exercise: a kind (one per idea of the lecture, with a stable public id)
 * generates, from a seed, a problem with one or more answer parts, a statement and a worked
 * solution. Statements and solutions are blocks of text and TeX; the TeX is built by the
 * kinds from numbers only, never from anything a student typed.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import type { AnswerShape } from "../input/reader";
import type { Random } from "./random";

/** A run of text with inline formulas: strings are text, `{ tex }` is inline math. */
export type Inline = string | { readonly tex: string };

/** A paragraph, or a display formula (which may scroll sideways on a narrow screen). */
export type Block = { readonly p: readonly Inline[] } | { readonly math: string };

/** A yes/no question (pure? unit? does the order matter?). */
export type PartShape = AnswerShape | "choice";

export interface PartSpec {
  /** Stable within the kind; the page writes it as `data-part`. */
  readonly id: string;
  readonly shape: PartShape;
  /**
   * The expected answer, computed with the Quaternion module: [s, x, y, z], [x, y, z], [v],
   * four matrix entries, or for a choice [1] (yes) / [0] (no).
   */
  readonly expected: readonly number[];
  /** A rotation quaternion: −q rotates every vector as q does, so it is accepted too. */
  readonly rotation?: boolean;
  /** The label beside the field, as TeX (`q_a q_b =`); unused when `labelText` is given. */
  readonly labelTex: string;
  /** A label in words instead, for questions that are not a formula ("Does the order matter?"). */
  readonly labelText?: Bilingual<string>;
  /** The same in words, for screen readers and for the feedback ("the product qa·qb"). */
  readonly name: Bilingual<string>;
}

/** The inputs of a problem as plain numbers, published as JSON in `data-problem`. */
export type ProblemData = Readonly<Record<string, number | readonly number[]>>;

/** What a kind's generator returns for one seed. */
export interface ProblemContent {
  readonly data: ProblemData;
  readonly parts: readonly PartSpec[];
  statement(lang: Lang): readonly Block[];
  solution(lang: Lang): readonly Block[];
  /** Extra remarks shown with the feedback once the answer has been checked (e.g. the double cover). */
  remarks?(lang: Lang, correct: boolean): readonly Block[];
}

export interface KindDefinition<Id extends string = string> {
  readonly id: Id;
  /** Rows of the lecture's record (docs/lecture.md) the kind practises. The page places it. */
  readonly rows: readonly number[];
  readonly title: Bilingual<string>;
  generate(random: Random): ProblemContent;
}
