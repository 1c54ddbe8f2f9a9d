/** The words of the noncommutative figure (src/scenes/noncommutative.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";
import type { Relation } from "../noncommutative";

export interface Text {
  rotation: string;
  firstThenSecond: (a: string, b: string) => string;
  /** "q₁: rotation by 90° about (1, 0, 0)". */
  rotationLine: (name: string, rotation: string) => string;
  products: (q2q1: string, q1q2: string) => string;
  relation: Record<Relation, (difference: string) => string>;
  verdict: Record<Relation, string>;
  shown: readonly [string, string, string];
  stepButtons: readonly [string, string, string];
  stepGroup: string;
  play: string;
  captionLeft: string;
  captionRight: string;
  /** Per view: at the start, turning by the first, after it, turning by the second, after both. */
  captionStep: { left: readonly string[]; right: readonly string[] };
  numbersHeading: string;
  whyHeading: string;
  why: string;
  canvasLabel: string;
  rotationAxis: (name: string) => string;
}

export const TEXT: Bilingual<Text> = {
  en: {
    rotation: "Rotation",
    firstThenSecond: (a, b) => `${a} applied first, then ${b}`,
    rotationLine: (name, rotation) => `${name}: rotation by ${rotation}`,
    products: (q2q1, q1q2) => `q₁ then q₂ gives q₂q₁ = ${q2q1}; q₂ then q₁ gives q₁q₂ = ${q1q2}.`,
    relation: {
      differ: (d) =>
        `q₂q₁ ≠ q₁q₂, because multiplication is not commutative: they differ by q₂q₁ − q₁q₂ = [0, 2(v₂ × v₁)] = ${d}, so the two airplanes end up turned differently.`,
      opposite: (d) =>
        `q₂q₁ ≠ q₁q₂ (the difference is ${d}), but q₂q₁ = −q₁q₂: q and −q are the same rotation, so both airplanes end up turned alike.`,
      "shared-axis": () =>
        "q₂q₁ = q₁q₂: the two rotations share an axis, so they commute and the order does not matter.",
      identity: () =>
        "q₂q₁ = q₁q₂: one rotation is by 0°, which changes nothing, so the order does not matter.",
    },
    verdict: {
      differ: "Different results: the order of the rotations matters.",
      opposite:
        "Different quaternions, opposite in sign, but the same rotation: here the order happens not to matter.",
      "shared-axis": "Equal: the rotations share an axis, so they commute.",
      identity: "Equal: a rotation by 0° commutes with every rotation.",
    },
    shown: ["Shown: the start.", "Shown: after the first rotation.", "Shown: after both rotations."],
    stepButtons: ["Start", "After the first rotation", "After the second rotation"],
    stepGroup: "Which stage to show",
    play: "Play",
    captionLeft: "q₁ applied first, then q₂ → q₂q₁",
    captionRight: "q₂ applied first, then q₁ → q₁q₂",
    captionStep: {
      left: ["start", "turning by q₁…", "after q₁", "after q₁, turning by q₂…", "after q₁, then q₂"],
      right: ["start", "turning by q₂…", "after q₂", "after q₂, turning by q₁…", "after q₂, then q₁"],
    },
    numbersHeading: "The two products",
    whyHeading: "Why they differ",
    why: "In [s₁, v₁][s₂, v₂] = [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁ × v₂] only the cross product changes sign when the factors swap, so the difference is twice the cross product of the vector parts. It vanishes only when they are parallel.",
    canvasLabel:
      "Two views of the same airplane: in the first it is turned by q₁ and then by q₂, in the second by q₂ and then by q₁.",
    rotationAxis: (name) => `axis of ${name} (dashed)`,
  },
  pl: {
    rotation: "Obrót",
    firstThenSecond: (a, b) => `najpierw ${a}, potem ${b}`,
    rotationLine: (name, rotation) => `${name}: obrót o ${rotation}`,
    products: (q2q1, q1q2) =>
      `Najpierw q₁, potem q₂ daje q₂q₁ = ${q2q1}; najpierw q₂, potem q₁ daje q₁q₂ = ${q1q2}.`,
    relation: {
      differ: (d) =>
        `q₂q₁ ≠ q₁q₂, bo mnożenie nie jest przemienne: różnica q₂q₁ − q₁q₂ = [0, 2(v₂ × v₁)] = ${d}, więc samoloty kończą w różnych orientacjach.`,
      opposite: (d) =>
        `q₂q₁ ≠ q₁q₂ (różnica to ${d}), ale q₂q₁ = −q₁q₂: q i −q opisują ten sam obrót, więc oba samoloty kończą w tej samej orientacji.`,
      "shared-axis": () =>
        "q₂q₁ = q₁q₂: oba obroty mają wspólną oś, więc są przemienne i kolejność nie ma znaczenia.",
      identity: () =>
        "q₂q₁ = q₁q₂: jeden z obrotów jest o 0°, czyli niczego nie zmienia, więc kolejność nie ma znaczenia.",
    },
    verdict: {
      differ: "Różne wyniki: kolejność obrotów ma znaczenie.",
      opposite:
        "Różne kwaterniony, przeciwne co do znaku, ale ten sam obrót: tu kolejność akurat nie ma znaczenia.",
      "shared-axis": "Równe: obroty mają wspólną oś, więc są przemienne.",
      identity: "Równe: obrót o 0° jest przemienny z każdym obrotem.",
    },
    shown: ["Widok: początek.", "Widok: po pierwszym obrocie.", "Widok: po obu obrotach."],
    stepButtons: ["Początek", "Po pierwszym obrocie", "Po drugim obrocie"],
    stepGroup: "Który etap pokazać",
    play: "Odtwórz",
    captionLeft: "najpierw q₁, potem q₂ → q₂q₁",
    captionRight: "najpierw q₂, potem q₁ → q₁q₂",
    captionStep: {
      left: ["początek", "w trakcie obrotu q₁…", "po q₁", "po q₁, w trakcie obrotu q₂…", "po obu obrotach"],
      right: ["początek", "w trakcie obrotu q₂…", "po q₂", "po q₂, w trakcie obrotu q₁…", "po obu obrotach"],
    },
    numbersHeading: "Oba iloczyny",
    whyHeading: "Skąd różnica",
    why: "We wzorze [s₁, v₁][s₂, v₂] = [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁ × v₂] po zamianie czynników znak zmienia tylko iloczyn wektorowy, więc różnica to podwojony iloczyn wektorowy części wektorowych. Znika tylko wtedy, gdy są one równoległe.",
    canvasLabel:
      "Dwa widoki tego samego samolotu: w pierwszym obrócony najpierw przez q₁, potem przez q₂, w drugim najpierw przez q₂, potem przez q₁.",
    rotationAxis: (name) => `oś ${name} (przerywana)`,
  },
};
