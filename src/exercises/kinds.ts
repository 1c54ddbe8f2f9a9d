/**
 * The registry of exercise kinds. Each kind's id is public: a page places an exercise with
 * `<div data-exercise="KIND" data-section="SECTION">` (the lesson's LAYOUT says where, in
 * src/lesson/sections.ts), and `?exercise=KIND&seed=N` links to one problem of it. The lesson
 * puts a kind in the section of the latest row it needs, so that a reader has met everything
 * it asks for: the definition (row 2) and the unit quaternion (row 11) have none of their own,
 * since checking Hamilton's rules takes the products of units (row 3) and telling a unit
 * quaternion takes the norm (row 13).
 *
 * tests/lesson/placement.test.ts prints the whole map: each row of the lecture, the sections
 * that teach it, the figures that show it and the kinds that practise it.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import {
  product,
  productMatrix,
  productReversed,
  scalarMultiple,
  sumDifference,
  unitChain,
  unitProductKind,
  vectorPart,
} from "./kinds/basics";
import {
  betweenQuaternion,
  eulerQuaternion,
  gimbalLock,
  matrixQuaternion,
  quaternionPower,
} from "./kinds/beyond";
import { conjugate, inverse, normalise, normKind, pureOrUnit, pureSplit } from "./kinds/properties";
import { composition, inverseRotation, matrixEntry, rotateVector, rotationQ } from "./kinds/rotations";
import { Random } from "./random";
import { TEXT } from "./text";
import type { ProblemContent } from "./types";

/** In the lecture's order: by the latest row each kind needs, the simpler kind first. */
const DEFINITIONS = [
  unitProductKind,
  unitChain,
  vectorPart,
  product,
  productReversed,
  productMatrix,
  sumDifference,
  scalarMultiple,
  pureSplit,
  conjugate,
  normKind,
  pureOrUnit,
  normalise,
  inverse,
  rotationQ,
  rotateVector,
  inverseRotation,
  matrixEntry,
  composition,
  // Beyond the lecture, in the lesson's order.
  quaternionPower,
  eulerQuaternion,
  gimbalLock,
  matrixQuaternion,
  betweenQuaternion,
] as const;

export type KindId = (typeof DEFINITIONS)[number]["id"];

export const KIND_IDS: readonly KindId[] = DEFINITIONS.map((kind) => kind.id);

export function isKindId(value: unknown): value is KindId {
  return typeof value === "string" && (KIND_IDS as readonly string[]).includes(value);
}

export interface KindInfo {
  readonly id: KindId;
  readonly rows: readonly number[];
  readonly title: Bilingual<string>;
}

export function kindInfo(id: KindId): KindInfo {
  const kind = DEFINITIONS.find((k) => k.id === id) as (typeof DEFINITIONS)[number];
  return { id: kind.id, rows: kind.rows, title: kind.title };
}

export interface Problem extends ProblemContent {
  readonly kind: KindId;
  readonly seed: number;
}

/**
 * The problem a lesson page prints for each kind (`data-first-seed`), readable before any
 * script and kept when the exercise mounts, unless something names another.
 */
export const FIRST_SEED = 1;

/** "Exercise: The norm", the heading of an exercise in the page's language. */
export function exerciseHeading(kind: KindId, lang: Lang): string {
  return `${TEXT[lang].exercise}: ${kindInfo(kind).title[lang]}`;
}

/** The problem of `kind` for `seed`: the same seed always gives the same problem. */
export function generateProblem(kind: KindId, seed: number): Problem {
  const definition = DEFINITIONS.find((k) => k.id === kind) as (typeof DEFINITIONS)[number];
  const content = definition.generate(new Random(seed, kind));
  return { ...content, kind, seed };
}
