/**
 * Exercises for the quaternion's properties (lecture rows 10–15, docs/lecture.md): pure quaternions as length
 * times direction, telling pure and unit quaternions apart, the conjugate, the norm, the
 * normalised quaternion and the inverse. Expected answers come from the Quaternion module.
 */
import { Quaternion } from "../../math/quaternion";
import type { Vec3 } from "../../math/vec3";
import { tex, texFactor, texQuat, texTerms, texTuple } from "../notation";
import type { Random } from "../random";
import type { Block, Inline, KindDefinition } from "../types";
import { arrayOf, intQuaternion, niceRotation, quaternionOf } from "./common";

/** Integer vectors whose length is an integer or a small root, so that v̂ is nice. */
const NICE_LENGTH_VECTORS: readonly Vec3[] = [
  [3, 4, 0],
  [1, 2, 2],
  [2, 3, 6],
  [1, 4, 8],
  [4, 4, 7],
  [2, 6, 9],
  [0, 0, 2],
  [1, 1, 0],
  [1, 1, 1],
  [1, 2, 0],
  [0, 5, 0],
];

function niceLengthVector(random: Random): Vec3 {
  const base = random.pick(NICE_LENGTH_VECTORS);
  const order = random.shuffle([0, 1, 2]);
  return order.map((n) => (random.chance(0.4) ? -base[n] : base[n])) as unknown as Vec3;
}

/** x² written for a sum of squares: negative and fractional numbers in brackets. */
function texSquare(n: number): string {
  const t = tex(n);
  return /^-|\\/.test(t) ? `(${t})^2` : `${t}^2`;
}

function texSumOfSquares(values: readonly number[]): string {
  return values.map(texSquare).join(" + ");
}

/** The right-hand sides of √n simplified where it can be, one per line: √50, 5√2; √36, 6. */
function rootSteps(n: number): string {
  const simple = tex(Math.sqrt(n));
  return simple === `\\sqrt{${n}}` ? simple : `\\sqrt{${tex(n)}} = ${simple}`;
}

/** |q| = √(s² + x² + y² + z²) on one line, the root and its simplest form on the next. */
function normLines(name: string, components: readonly number[]): string {
  const squared = Math.round(components.reduce((sum, c) => sum + c * c, 0) * 1e9) / 1e9;
  return String.raw`${name} &= \sqrt{${texSumOfSquares(components)}} \\ &= ${rootSteps(squared)}`;
}

// ------------------------------------------------------------------ row 10

const PURE_TEXT = {
  en: {
    prompt: [
      "Write the pure quaternion as ",
      { tex: String.raw`[0, \mathbf{v}] = v\,[0, \hat{\mathbf{v}}]` },
      " with ",
      { tex: String.raw`v = \|\mathbf{v}\|` },
      " and ",
      { tex: String.raw`\|\hat{\mathbf{v}}\| = 1` },
      ": give the length v and the direction ",
      { tex: String.raw`\hat{\mathbf{v}}` },
      " as (x, y, z).",
    ],
    how: "The length, then the vector divided by it:",
  },
  pl: {
    prompt: [
      "Zapisz czysty kwaternion w postaci ",
      { tex: String.raw`[0, \mathbf{v}] = v\,[0, \hat{\mathbf{v}}]` },
      ", gdzie ",
      { tex: String.raw`v = \|\mathbf{v}\|` },
      " i ",
      { tex: String.raw`\|\hat{\mathbf{v}}\| = 1` },
      ": podaj długość v oraz kierunek ",
      { tex: String.raw`\hat{\mathbf{v}}` },
      " jako (x, y, z).",
    ],
    how: "Najpierw długość, potem wektor podzielony przez nią:",
  },
};

export const pureSplit: KindDefinition<"pure-split"> = {
  id: "pure-split",
  rows: [10],
  title: { en: "A pure quaternion: length times direction", pl: "Czysty kwaternion: długość razy kierunek" },
  generate(random) {
    const v = niceLengthVector(random);
    const p = Quaternion.pure(v);
    const length = p.norm();
    const direction = p.normalize().vector;
    return {
      data: { v: [...v] },
      parts: [
        {
          id: "length",
          shape: "number",
          expected: [length],
          labelTex: String.raw`v = \|\mathbf{v}\| =`,
          name: { en: "the length v", pl: "długość v" },
        },
        {
          id: "direction",
          shape: "vector",
          expected: direction,
          labelTex: String.raw`\hat{\mathbf{v}} =`,
          name: { en: "the direction v̂", pl: "kierunek v̂" },
        },
      ],
      statement: (lang) => [{ p: PURE_TEXT[lang].prompt }, { math: `[0, \\mathbf{v}] = ${texQuat(p)}` }],
      solution: (lang) => [
        { p: [PURE_TEXT[lang].how] },
        {
          math: String.raw`\begin{aligned} ${normLines("v", v)}, \\ \hat{\mathbf{v}} &= \frac{\mathbf{v}}{v} = ${texTuple(direction)}, \\ [0, \mathbf{v}] &= ${texFactor(length)}\,[0, ${texTerms(direction)}] \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ rows 10, 11 and 13

const CLASSIFY_TEXT = {
  en: {
    prompt: [
      "Is this quaternion pure (",
      { tex: "s = 0" },
      ")? Does it have norm 1 (",
      { tex: "|q| = 1" },
      ")?",
    ],
    pure: (yes: boolean, s: string): Inline[] => [
      "The scalar part is ",
      { tex: yes ? "s = 0" : `s = ${s} \\neq 0` },
      yes ? ", so q is pure." : ", so q is not pure.",
    ],
    norm: (yes: boolean): Inline[] => [yes ? "The norm is 1:" : "The norm is not 1:"],
    slides:
      "This is what the slides call a unit quaternion (kwaternion jednostkowy): [0, v̂] with ‖v̂‖ = 1. Strictly it is a pure unit quaternion: any q with |q| = 1 is a unit quaternion, pure or not.",
    strictly:
      "Strictly this is a unit quaternion (|q| = 1), though not of the form [0, v̂] the slides give that name to. Rotations are exactly such quaternions.",
  },
  pl: {
    prompt: [
      "Czy ten kwaternion jest czysty (",
      { tex: "s = 0" },
      ")? Czy ma normę 1 (",
      { tex: "|q| = 1" },
      ")?",
    ],
    pure: (yes: boolean, s: string): Inline[] => [
      "Część skalarna to ",
      { tex: yes ? "s = 0" : `s = ${s} \\neq 0` },
      yes ? ", więc q jest czystym kwaternionem." : ", więc q nie jest czystym kwaternionem.",
    ],
    norm: (yes: boolean): Inline[] => [yes ? "Norma jest równa 1:" : "Norma nie jest równa 1:"],
    slides:
      "Właśnie taki kwaternion slajdy nazywają kwaternionem jednostkowym: [0, v̂], gdzie ‖v̂‖ = 1. Ściślej jest to czysty kwaternion jednostkowy: jednostkowy jest każdy kwaternion o normie |q| = 1, czysty czy nie.",
    strictly:
      "Ściśle biorąc, jest to kwaternion jednostkowy (|q| = 1), choć nie ma postaci [0, v̂], której slajdy nadają tę nazwę. Obroty opisują właśnie takie kwaterniony.",
  },
};

/** One of four cases with equal chance: pure and unit, pure only, unit only, neither. */
function classifyCandidate(random: Random): Quaternion {
  switch (random.int(0, 3)) {
    case 0:
      return Quaternion.pure(niceLengthVector(random)).normalize();
    case 1:
      return Quaternion.pure(niceLengthVector(random)).scale(random.pick([1, 2]));
    case 2: {
      for (;;) {
        const q = quaternionOf(niceRotation(random));
        if (q.s !== 0 && Math.abs(q.s) > 1e-12) return q;
      }
    }
    default: {
      // Halves look like the components of a unit quaternion but need not be one.
      const q = intQuaternion(random, 3, 1);
      const scaled = random.chance(0.5) ? q.scale(1 / 2) : q;
      if (scaled.s === 0) return scaled.add(Quaternion.ONE);
      return Math.abs(scaled.norm() - 1) < 1e-9 ? scaled.scale(2) : scaled;
    }
  }
}

export const pureOrUnit: KindDefinition<"pure-or-unit"> = {
  id: "pure-or-unit",
  rows: [10, 11, 13],
  title: { en: "Pure? Unit?", pl: "Czysty? Jednostkowy?" },
  generate(random) {
    const q = classifyCandidate(random);
    const isPure = Math.abs(q.s) < 1e-12;
    const norm = q.norm();
    const isUnit = Math.abs(norm - 1) < 1e-9;
    const squares = q.toArray();
    return {
      data: { q: arrayOf(q) },
      parts: [
        {
          id: "pure",
          shape: "choice",
          expected: [isPure ? 1 : 0],
          labelTex: "",
          labelText: { en: "Pure (s = 0)?", pl: "Czysty (s = 0)?" },
          name: { en: "pure (s = 0)", pl: "czysty (s = 0)" },
        },
        {
          id: "unit",
          shape: "choice",
          expected: [isUnit ? 1 : 0],
          labelTex: "",
          labelText: { en: "Norm 1 (|q| = 1)?", pl: "Norma równa 1 (|q| = 1)?" },
          name: { en: "norm 1 (|q| = 1)", pl: "norma równa 1 (|q| = 1)" },
        },
      ],
      statement: (lang) => [{ p: CLASSIFY_TEXT[lang].prompt }, { math: `q = ${texQuat(q)}` }],
      solution: (lang) => {
        const blocks: Block[] = [
          { p: CLASSIFY_TEXT[lang].pure(isPure, tex(q.s)) },
          { p: CLASSIFY_TEXT[lang].norm(isUnit) },
          { math: String.raw`\begin{aligned} ${normLines("|q|", squares)} \end{aligned}` },
        ];
        if (isUnit) blocks.push({ p: [isPure ? CLASSIFY_TEXT[lang].slides : CLASSIFY_TEXT[lang].strictly] });
        return blocks;
      },
    };
  },
};

// ------------------------------------------------------------------ row 12

const CONJUGATE_TEXT = {
  en: {
    prompt: [
      "Compute the conjugate ",
      { tex: String.raw`q^* = [s, -\mathbf{v}]` },
      " and the product ",
      { tex: "qq^*" },
      ":",
    ],
    how: [
      "Only the vector part changes sign. In ",
      { tex: "qq^*" },
      " the cross product ",
      { tex: String.raw`\mathbf{v}\times(-\mathbf{v})` },
      " is zero and what is left is real:",
    ],
  },
  pl: {
    prompt: [
      "Oblicz kwaternion sprzężony ",
      { tex: String.raw`q^* = [s, -\mathbf{v}]` },
      " oraz iloczyn ",
      { tex: "qq^*" },
      ":",
    ],
    how: [
      "Znak zmienia tylko część wektorowa. W iloczynie ",
      { tex: "qq^*" },
      " iloczyn wektorowy ",
      { tex: String.raw`\mathbf{v}\times(-\mathbf{v})` },
      " jest zerem i zostaje liczba rzeczywista:",
    ],
  },
} satisfies Record<string, { prompt: Inline[]; how: Inline[] }>;

export const conjugate: KindDefinition<"conjugate"> = {
  id: "conjugate",
  rows: [12],
  title: { en: "The conjugate", pl: "Kwaternion sprzężony" },
  generate(random) {
    const q = intQuaternion(random, 6, 2);
    const star = q.conjugate();
    const product = q.mul(star);
    return {
      data: { q: arrayOf(q) },
      parts: [
        {
          id: "conjugate",
          shape: "quaternion",
          expected: star.toArray(),
          labelTex: "q^* =",
          name: { en: "the conjugate q*", pl: "kwaternion sprzężony q*" },
        },
        {
          id: "product",
          shape: "quaternion",
          expected: product.toArray(),
          labelTex: "qq^* =",
          name: { en: "the product q q*", pl: "iloczyn q q*" },
        },
      ],
      statement: (lang) => [{ p: CONJUGATE_TEXT[lang].prompt }, { math: `q = ${texQuat(q)}` }],
      solution: (lang) => [
        { p: CONJUGATE_TEXT[lang].how },
        {
          math: String.raw`\begin{aligned} q^* &= ${texQuat(star)}, \\ qq^* &= [s^2 + \mathbf{v}\cdot\mathbf{v},\ -s\mathbf{v} + s\mathbf{v} - \mathbf{v}\times\mathbf{v}] \\ &= [${texSumOfSquares(q.toArray())},\ \mathbf{0}] \\ &= ${texQuat(product)} \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 13

const NORM_TEXT = {
  en: {
    prompt: [
      "Compute the norm ",
      { tex: String.raw`|q| = \sqrt{s^2 + \|\mathbf{v}\|^2}` },
      " (a root such as √30 or 2√3 is fine):",
    ],
    how: "The square root of the sum of the squares of all four components:",
  },
  pl: {
    prompt: [
      "Oblicz normę ",
      { tex: String.raw`|q| = \sqrt{s^2 + \|\mathbf{v}\|^2}` },
      " (wynik można zapisać z pierwiastkiem, np. √30 lub 2√3):",
    ],
    how: "Pierwiastek z sumy kwadratów wszystkich czterech składowych:",
  },
} satisfies Record<string, { prompt: Inline[]; how: string }>;

export const normKind: KindDefinition<"norm"> = {
  id: "norm",
  rows: [13],
  title: { en: "The norm", pl: "Norma" },
  generate(random) {
    const q = intQuaternion(random, 5, 1);
    const norm = q.norm();
    return {
      data: { q: arrayOf(q) },
      parts: [
        {
          id: "norm",
          shape: "number",
          expected: [norm],
          labelTex: "|q| =",
          name: { en: "the norm |q|", pl: "norma |q|" },
        },
      ],
      statement: (lang) => [{ p: NORM_TEXT[lang].prompt }, { math: `q = ${texQuat(q)}` }],
      solution: (lang) => [
        { p: [NORM_TEXT[lang].how] },
        { math: String.raw`\begin{aligned} ${normLines("|q|", q.toArray())} \end{aligned}` },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 14

/** |q|² for which q/|q| has simple components: perfect squares mostly, a few small roots. */
const NICE_SQUARED_NORMS = new Set([1, 4, 9, 16, 25, 36, 49, 2, 3, 8, 12, 18]);

const NORMALISE_TEXT = {
  en: {
    prompt: ["Normalise the quaternion: compute ", { tex: String.raw`q' = \frac{q}{|q|}` }, "."],
    how: "The norm first, then every component divided by it:",
  },
  pl: {
    prompt: [
      "Znormalizuj kwaternion: oblicz kwaternion znormalizowany ",
      { tex: String.raw`q' = \frac{q}{|q|}` },
      ".",
    ],
    how: "Najpierw norma, potem każda składowa podzielona przez nią:",
  },
} satisfies Record<string, { prompt: Inline[]; how: string }>;

export const normalise: KindDefinition<"normalise"> = {
  id: "normalise",
  rows: [14],
  title: { en: "The normalised quaternion", pl: "Kwaternion znormalizowany" },
  generate(random) {
    // Mostly a whole-number norm (plain fractions), sometimes a root (√2, √3, 2√2, …).
    const wholeNorm = random.chance(0.7);
    const acceptable = (n: number) =>
      n > 1 && NICE_SQUARED_NORMS.has(n) && (!wholeNorm || Number.isInteger(Math.sqrt(n)));
    let q = intQuaternion(random, 4, 1);
    while (!acceptable(q.toArray().reduce((sum, c) => sum + c * c, 0))) q = intQuaternion(random, 4, 1);
    const norm = q.norm();
    const unit = q.normalize();
    return {
      data: { q: arrayOf(q) },
      parts: [
        {
          id: "unit",
          shape: "quaternion",
          expected: unit.toArray(),
          labelTex: "q' =",
          name: { en: "the normalised q′", pl: "kwaternion znormalizowany q′" },
        },
      ],
      statement: (lang) => [{ p: NORMALISE_TEXT[lang].prompt }, { math: `q = ${texQuat(q)}` }],
      solution: (lang) => [
        { p: [NORMALISE_TEXT[lang].how] },
        {
          math: String.raw`\begin{aligned} ${normLines("|q|", q.toArray())}, \\ q' &= \frac{1}{${tex(norm)}}\,${texQuat(q)} \\ &= ${texQuat(unit)} \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 15

const INVERSE_TEXT = {
  en: {
    prompt: [
      "Compute the inverse ",
      { tex: String.raw`q^{-1} = \frac{q^*}{|q|^2}` },
      " (fractions such as 1/30 are fine):",
    ],
    how: [
      "The conjugate, the squared norm (no root needed), and their quotient; check: ",
      { tex: "qq^{-1} = 1" },
      ".",
    ],
  },
  pl: {
    prompt: [
      "Oblicz kwaternion odwrotny ",
      { tex: String.raw`q^{-1} = \frac{q^*}{|q|^2}` },
      " (można wpisać ułamki, np. 1/30):",
    ],
    how: [
      "Kwaternion sprzężony, kwadrat normy (bez pierwiastka) i ich iloraz; sprawdzenie: ",
      { tex: "qq^{-1} = 1" },
      ".",
    ],
  },
} satisfies Record<string, { prompt: Inline[]; how: Inline[] }>;

export const inverse: KindDefinition<"inverse"> = {
  id: "inverse",
  rows: [15],
  title: { en: "The inverse", pl: "Kwaternion odwrotny" },
  generate(random) {
    let q = intQuaternion(random, 4, 1);
    while (q.toArray().reduce((sum, c) => sum + c * c, 0) > 40) q = intQuaternion(random, 4, 1);
    const star = q.conjugate();
    const squared = Math.round(q.norm() ** 2);
    const result = q.inverse();
    return {
      data: { q: arrayOf(q) },
      parts: [
        {
          id: "inverse",
          shape: "quaternion",
          expected: result.toArray(),
          labelTex: "q^{-1} =",
          name: { en: "the inverse q⁻¹", pl: "kwaternion odwrotny q⁻¹" },
        },
      ],
      statement: (lang) => [{ p: INVERSE_TEXT[lang].prompt }, { math: `q = ${texQuat(q)}` }],
      solution: (lang) => [
        { p: INVERSE_TEXT[lang].how },
        {
          math: String.raw`\begin{aligned} q^* &= ${texQuat(star)}, \\ |q|^2 &= ${texSumOfSquares(q.toArray())} \\ &= ${squared}, \\ q^{-1} &= \frac{1}{${squared}}\,${texQuat(star)} \\ &= ${texQuat(result)} \end{aligned}`,
        },
      ],
    };
  },
};
