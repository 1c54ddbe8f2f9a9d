/**
 * The registry of exercise kinds. Each kind's id is public: the lesson places an exercise with
 * `<div data-exercise="KIND">`, and `?exercise=KIND&seed=N` links to one problem of it.
 * A kind sits in the section of the latest OUTLINE row it needs, so that a reader has met
 * everything it asks for: the definition (row 2) and the unit quaternion (row 11) have none of
 * their own, since checking Hamilton's rules takes the products of units (row 3) and telling a
 * unit quaternion takes the norm (row 13).
 *
 * | OUTLINE row | idea                      | kind(s)                        | lesson section     |
 * |-------------|---------------------------|--------------------------------|--------------------|
 * | 2, 3        | i²=j²=k²=ijk=−1 and the products of units | `unit-product`, `unit-chain` | `units` |
 * | 4           | scalar–vector form        | `vector-part`                  | `scalar-vector`    |
 * | 5           | product                   | `product`                      | `product`          |
 * | 6           | not commutative           | `product-reversed`             | `not-commutative`  |
 * | 7           | product as a matrix       | `product-matrix`               | `product-matrix`   |
 * | 8           | sum, difference           | `sum-difference`               | `addition`         |
 * | 9           | scalar multiple           | `scalar-multiple`              | `addition`         |
 * | 10          | pure quaternion           | `pure-split`                   | `pure-quaternion`  |
 * | 12          | conjugate                 | `conjugate`                    | `conjugate`        |
 * | 10, 11, 13  | norm; pure? "unit"?       | `norm`, `pure-or-unit`         | `norm`             |
 * | 14          | normalised                | `normalise`                    | `normalised`       |
 * | 15          | inverse                   | `inverse`                      | `inverse`          |
 * | 16          | rotation                  | `rotation-q`, `rotate-vector`  | `rotation`         |
 * | 17          | inverse rotation          | `inverse-rotation`             | `inverse-rotation` |
 * | 18          | rotation matrix           | `matrix-entry`                 | `rotation-matrix`  |
 * | 19          | composition               | `composition`                  | `composition`      |
 */
import type { Bilingual } from "../i18n/lang";
import type { SectionId } from "../lesson/sections";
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
import { conjugate, inverse, normalise, normKind, pureOrUnit, pureSplit } from "./kinds/properties";
import { composition, inverseRotation, matrixEntry, rotateVector, rotationQ } from "./kinds/rotations";
import { Random } from "./random";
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
] as const;

export type KindId = (typeof DEFINITIONS)[number]["id"];

export const KIND_IDS: readonly KindId[] = DEFINITIONS.map((kind) => kind.id);

export function isKindId(value: unknown): value is KindId {
  return typeof value === "string" && (KIND_IDS as readonly string[]).includes(value);
}

export interface KindInfo {
  readonly id: KindId;
  readonly section: SectionId;
  readonly rows: readonly number[];
  readonly title: Bilingual<string>;
}

export function kindInfo(id: KindId): KindInfo {
  const kind = DEFINITIONS.find((k) => k.id === id) as (typeof DEFINITIONS)[number];
  return { id: kind.id, section: kind.section, rows: kind.rows, title: kind.title };
}

/** Every kind's section, for the progress counts. */
export const KIND_SECTIONS: ReadonlyMap<KindId, SectionId> = new Map(
  DEFINITIONS.map((k) => [k.id, k.section]),
);

export interface Problem extends ProblemContent {
  readonly kind: KindId;
  readonly seed: number;
  readonly section: SectionId;
}

/** The problem of `kind` for `seed`: the same seed always gives the same problem. */
export function generateProblem(kind: KindId, seed: number): Problem {
  const definition = DEFINITIONS.find((k) => k.id === kind) as (typeof DEFINITIONS)[number];
  const content = definition.generate(new Random(seed, kind));
  return { ...content, kind, seed, section: definition.section };
}
