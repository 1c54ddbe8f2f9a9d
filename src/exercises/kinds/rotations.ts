/**
 * Exercises for rotations (lecture rows 16–19, docs/lecture.md): the quaternion of an axis and an angle, a
 * vector rotated by q p q⁻¹, the inverse rotation q⁻¹ p q, an entry of the rotation matrix,
 * and the composition q₂q₁ with the question whether the order matters. Angles are whole
 * degrees chosen so that every number is nice (90°, 180°, 120° about (1, 1, 1), …); the
 * expected answers come from the Quaternion module.
 */

import type { Bilingual, Lang } from "../../i18n/lang";
import type { AxisAngle } from "../../input/domain";
import { Quaternion } from "../../math/quaternion";
import type { Vec3 } from "../../math/vec3";
import { tex, texFactor, texQuat, texTuple } from "../notation";
import type { Block, Inline, KindDefinition } from "../types";
import {
  COORDINATE_AXES,
  type FactorNames,
  niceRotation,
  niceRotationAndVector,
  productBlocks,
  quaternionOf,
  rotationQuaternionBlocks,
  same,
  texAxis,
} from "./common";

/** "by 90° about (0, 0, 1)" as inline pieces. */
const ROTATION_WORDS: Bilingual<{ by: string; about: string }> = {
  pl: { by: "o kąt ", about: " wokół osi " },
  en: { by: "by ", about: " about the axis " },
};

function rotationWords(rotation: AxisAngle, lang: Lang, angleName = "\\theta"): Inline[] {
  const words = ROTATION_WORDS[lang];
  return [
    words.by,
    { tex: `${angleName} = ${rotation.angleDeg}^\\circ` },
    words.about,
    { tex: texAxis(rotation.axis) },
  ];
}

/** The rotation as the page publishes it in data-problem: axis (integers) and angle in degrees. */
function rotationData(
  rotation: AxisAngle,
  axis = "axis",
  angle = "angle",
): Record<string, number | readonly number[]> {
  return { [axis]: [...rotation.axis], [angle]: rotation.angleDeg };
}

/** The two products of the sandwich, each with its result: first·p, then ·last. */
function sandwichBlocks(first: Quaternion, p: Vec3, last: Quaternion, names: [string, string]): Block[] {
  const pq = Quaternion.pure(p);
  const half = first.mul(pq);
  const whole = half.mul(last);
  return [
    { math: String.raw`p = [0, \mathbf{p}] = ${texQuat(pq)}` },
    {
      math: String.raw`\begin{aligned} ${names[0]}\,p &= ${texQuat(half)}, \\ (${names[0]}\,p)\,${names[1]} &= ${texQuat(whole)} \end{aligned}`,
    },
  ];
}

// ------------------------------------------------------------------ row 16

const ROTATION_Q_TEXT = {
  en: {
    prompt: (words: Inline[]): Inline[] => [
      "Write the quaternion ",
      { tex: String.raw`q = [\cos\tfrac12\theta,\ \sin\tfrac12\theta\,\hat{\mathbf{v}}]` },
      " of the rotation ",
      ...words,
      ".",
    ],
    how: "Make the axis a unit vector, halve the angle, and fill in the formula:",
    negative: [
      "The other answer, ",
      { tex: "-q" },
      ", is the same rotation: ",
      { tex: "(-q)\\,p\\,(-q)^{-1} = qpq^{-1}" },
      ", and it is accepted too.",
    ],
  },
  pl: {
    prompt: (words: Inline[]): Inline[] => [
      "Zapisz kwaternion ",
      { tex: String.raw`q = [\cos\tfrac12\theta,\ \sin\tfrac12\theta\,\hat{\mathbf{v}}]` },
      " obrotu ",
      ...words,
      ".",
    ],
    how: "Normalizujemy oś, dzielimy kąt na pół i podstawiamy do wzoru:",
    negative: [
      "Druga odpowiedź, ",
      { tex: "-q" },
      ", opisuje ten sam obrót: ",
      { tex: "(-q)\\,p\\,(-q)^{-1} = qpq^{-1}" },
      ", więc też jest przyjmowana.",
    ],
  },
} satisfies Record<Lang, { prompt: (words: Inline[]) => Inline[]; how: string; negative: Inline[] }>;

export const rotationQ: KindDefinition<"rotation-q"> = {
  id: "rotation-q",
  rows: [16],
  title: { en: "A rotation as a quaternion", pl: "Obrót jako kwaternion" },
  generate(random) {
    const rotation = niceRotation(random);
    const q = quaternionOf(rotation);
    return {
      data: rotationData(rotation),
      parts: [
        {
          id: "q",
          shape: "quaternion",
          expected: q.toArray(),
          rotation: true,
          labelTex: "q =",
          name: { en: "the rotation quaternion q", pl: "kwaternion obrotu q" },
        },
      ],
      statement: (lang) => [{ p: ROTATION_Q_TEXT[lang].prompt(rotationWords(rotation, lang)) }],
      solution: (lang) => [
        { p: [ROTATION_Q_TEXT[lang].how] },
        ...rotationQuaternionBlocks(rotation),
        { p: ROTATION_Q_TEXT[lang].negative },
        { math: `-q = ${texQuat(q.negate())}` },
      ],
    };
  },
};

const ROTATE_TEXT = {
  en: {
    prompt: (words: Inline[], p: string): Inline[] => [
      "Rotate the vector ",
      { tex: `\\mathbf{p} = ${p}` },
      " ",
      ...words,
      ": compute ",
      { tex: String.raw`\mathbf{p}'` },
      " with ",
      { tex: String.raw`qpq^{-1} = [0, \mathbf{p}']` },
      ".",
    ],
    q: "The quaternion of the rotation:",
    sandwich: [
      "For a unit quaternion ",
      { tex: "q^{-1} = q^*" },
      ". Carry the vector as a pure quaternion and multiply out from left to right:",
    ],
    result: "The scalar part is 0, as it must be; the vector part is the rotated vector:",
  },
  pl: {
    prompt: (words: Inline[], p: string): Inline[] => [
      "Obróć wektor ",
      { tex: `\\mathbf{p} = ${p}` },
      " ",
      ...words,
      ": oblicz ",
      { tex: String.raw`\mathbf{p}'` },
      ", gdzie ",
      { tex: String.raw`qpq^{-1} = [0, \mathbf{p}']` },
      ".",
    ],
    q: "Kwaternion obrotu:",
    sandwich: [
      "Dla kwaternionu jednostkowego ",
      { tex: "q^{-1} = q^*" },
      ". Wektor zapisujemy jako czysty kwaternion i wymnażamy od lewej do prawej:",
    ],
    result: "Część skalarna wynosi 0, tak jak powinna; część wektorowa to obrócony wektor:",
  },
} satisfies Record<Lang, unknown>;

export const rotateVector: KindDefinition<"rotate-vector"> = {
  id: "rotate-vector",
  rows: [16],
  title: { en: "Rotating a vector", pl: "Obrót wektora" },
  generate(random) {
    const { rotation, p } = niceRotationAndVector(random);
    const q = quaternionOf(rotation);
    const image = q.rotate(p);
    return {
      data: { ...rotationData(rotation), p: [...p] },
      parts: [
        {
          id: "image",
          shape: "vector",
          expected: image,
          labelTex: String.raw`\mathbf{p}' =`,
          name: { en: "the rotated vector p′", pl: "obrócony wektor p′" },
        },
      ],
      statement: (lang) => [{ p: ROTATE_TEXT[lang].prompt(rotationWords(rotation, lang), texTuple(p)) }],
      solution: (lang) => [
        { p: [ROTATE_TEXT[lang].q] },
        ...rotationQuaternionBlocks(rotation),
        { p: ROTATE_TEXT[lang].sandwich },
        { math: `q^{-1} = q^* = ${texQuat(q.conjugate())}` },
        ...sandwichBlocks(q, p, q.conjugate(), ["q", "q^{-1}"]),
        { p: [ROTATE_TEXT[lang].result] },
        { math: String.raw`\mathbf{p}' = ${texTuple(image)}` },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 17

const INVERSE_ROTATION_TEXT = {
  en: {
    prompt: (words: Inline[], p: string, q: string): Inline[] => [
      { tex: `q = ${q}` },
      " rotates ",
      ...words,
      ". Give ",
      { tex: "q^{-1}" },
      ", and the vector ",
      { tex: String.raw`\mathbf{p}'` },
      " with ",
      { tex: String.raw`q^{-1}pq = [0, \mathbf{p}']` },
      " for ",
      { tex: `\\mathbf{p} = ${p}` },
      ": the rotation the other way, by ",
      { tex: "-\\theta" },
      ".",
    ],
    inverse: [
      "q is a unit quaternion, so ",
      { tex: "q^{-1} = q^*" },
      ", which is the rotation by ",
      { tex: "-\\theta" },
      " about the same axis:",
    ],
    sandwich: "Now the sandwich the other way round:",
  },
  pl: {
    prompt: (words: Inline[], p: string, q: string): Inline[] => [
      "Kwaternion ",
      { tex: `q = ${q}` },
      " obraca ",
      ...words,
      ". Podaj ",
      { tex: "q^{-1}" },
      " oraz wektor ",
      { tex: String.raw`\mathbf{p}'` },
      ", gdzie ",
      { tex: String.raw`q^{-1}pq = [0, \mathbf{p}']` },
      " dla ",
      { tex: `\\mathbf{p} = ${p}` },
      ": to obrót w odwrotną stronę, o kąt ",
      { tex: "-\\theta" },
      ".",
    ],
    inverse: [
      "q jest kwaternionem jednostkowym, więc ",
      { tex: "q^{-1} = q^*" },
      ", czyli obrót o kąt ",
      { tex: "-\\theta" },
      " wokół tej samej osi:",
    ],
    sandwich: "Teraz mnożenie w odwrotnej kolejności:",
  },
} satisfies Record<Lang, unknown>;

export const inverseRotation: KindDefinition<"inverse-rotation"> = {
  id: "inverse-rotation",
  rows: [17],
  title: { en: "The inverse rotation", pl: "Obrót odwrotny" },
  generate(random) {
    let { rotation, p } = niceRotationAndVector(random);
    // By 180° the inverse rotation is the rotation itself: nothing would show the other way.
    while (rotation.angleDeg === 180) ({ rotation, p } = niceRotationAndVector(random));
    const q = quaternionOf(rotation);
    const inverse = q.inverse();
    const image = q.rotateInverse(p);
    return {
      data: { ...rotationData(rotation), p: [...p], q: q.toArray() },
      parts: [
        {
          id: "inverse",
          shape: "quaternion",
          expected: inverse.toArray(),
          labelTex: "q^{-1} =",
          name: { en: "the inverse q⁻¹", pl: "kwaternion odwrotny q⁻¹" },
        },
        {
          id: "image",
          shape: "vector",
          expected: image,
          labelTex: String.raw`\mathbf{p}' =`,
          name: { en: "the vector p′", pl: "wektor p′" },
        },
      ],
      statement: (lang) => [
        { p: INVERSE_ROTATION_TEXT[lang].prompt(rotationWords(rotation, lang), texTuple(p), texQuat(q)) },
      ],
      solution: (lang) => [
        { p: INVERSE_ROTATION_TEXT[lang].inverse },
        {
          math: String.raw`\begin{aligned} q^{-1} = q^* &= \left[\cos\tfrac12\theta,\ -\sin\tfrac12\theta\,\hat{\mathbf{v}}\right] \\ &= ${texQuat(inverse)} \end{aligned}`,
        },
        { p: [INVERSE_ROTATION_TEXT[lang].sandwich] },
        ...sandwichBlocks(inverse, p, q, ["q^{-1}", "q"]),
        { math: String.raw`\mathbf{p}' = ${texTuple(image)}` },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 18

/** The slide's nine entries, symbolically and as functions of (s, x, y, z). */
const ENTRIES: readonly {
  tex: string;
  fill: (f: (n: number) => string, sq: (n: number) => string) => string;
}[] = [
  { tex: "1 - 2(y^2 + z^2)", fill: (_, sq) => `1 - 2(${sq(2)} + ${sq(3)})` },
  { tex: "2(xy - sz)", fill: (f) => `2(${f(1)}\\cdot ${f(2)} - ${f(0)}\\cdot ${f(3)})` },
  { tex: "2(xz + sy)", fill: (f) => `2(${f(1)}\\cdot ${f(3)} + ${f(0)}\\cdot ${f(2)})` },
  { tex: "2(xy + sz)", fill: (f) => `2(${f(1)}\\cdot ${f(2)} + ${f(0)}\\cdot ${f(3)})` },
  { tex: "1 - 2(x^2 + z^2)", fill: (_, sq) => `1 - 2(${sq(1)} + ${sq(3)})` },
  { tex: "2(yz - sx)", fill: (f) => `2(${f(2)}\\cdot ${f(3)} - ${f(0)}\\cdot ${f(1)})` },
  { tex: "2(xz - sy)", fill: (f) => `2(${f(1)}\\cdot ${f(3)} - ${f(0)}\\cdot ${f(2)})` },
  { tex: "2(yz + sx)", fill: (f) => `2(${f(2)}\\cdot ${f(3)} + ${f(0)}\\cdot ${f(1)})` },
  { tex: "1 - 2(x^2 + y^2)", fill: (_, sq) => `1 - 2(${sq(1)} + ${sq(2)})` },
];

const MATRIX_ENTRY_TEXT = {
  en: {
    prompt: (r: number, c: number, words: Inline[]): Inline[] => [
      "The unit quaternion below rotates ",
      ...words,
      ". Give the entry ",
      { tex: `R_{${r}${c}}` },
      " (row ",
      String(r),
      ", column ",
      String(c),
      ") of its rotation matrix R, with ",
      { tex: "q = [s, xi + yj + zk]" },
      ":",
    ],
    entry: "The slide's matrix has in that place:",
    whole: "The whole matrix, for comparison (its columns are the images of i, j and k):",
  },
  pl: {
    prompt: (r: number, c: number, words: Inline[]): Inline[] => [
      "Poniższy kwaternion jednostkowy obraca ",
      ...words,
      ". Podaj element ",
      { tex: `R_{${r}${c}}` },
      " (wiersz ",
      String(r),
      ", kolumna ",
      String(c),
      ") jego macierzy obrotu R, gdzie ",
      { tex: "q = [s, xi + yj + zk]" },
      ":",
    ],
    entry: "Macierz ze slajdów ma w tym miejscu:",
    whole: "Cała macierz, dla porównania (jej kolumny to obrazy i, j oraz k):",
  },
} satisfies Record<Lang, unknown>;

export const matrixEntry: KindDefinition<"matrix-entry"> = {
  id: "matrix-entry",
  rows: [18],
  title: { en: "An entry of the rotation matrix", pl: "Element macierzy obrotu" },
  generate(random) {
    const rotation = niceRotation(random);
    const q = quaternionOf(rotation);
    const r = random.int(1, 3);
    const c = random.int(1, 3);
    const matrix = q.toMatrix3();
    const value = matrix[3 * (r - 1) + (c - 1)];
    const components = q.toArray();
    const entry = ENTRIES[3 * (r - 1) + (c - 1)];
    const square = (n: number) => {
      const t = tex(components[n]);
      return /^-|\\/.test(t) ? `(${t})^2` : `${t}^2`;
    };
    const rows = [0, 1, 2].map((row) =>
      matrix
        .slice(3 * row, 3 * row + 3)
        .map((e) => tex(e))
        .join(" & "),
    );
    return {
      data: { ...rotationData(rotation), q: components, row: r, column: c },
      parts: [
        {
          id: "entry",
          shape: "number",
          expected: [value],
          labelTex: `R_{${r}${c}} =`,
          name: same(`R${r}${c}`),
        },
      ],
      statement: (lang) => [
        { p: MATRIX_ENTRY_TEXT[lang].prompt(r, c, rotationWords(rotation, lang)) },
        { math: `q = ${texQuat(q)}` },
      ],
      solution: (lang) => [
        { p: [MATRIX_ENTRY_TEXT[lang].entry] },
        {
          math: String.raw`\begin{aligned} R_{${r}${c}} &= ${entry.tex} \\ &= ${entry.fill((n) => texFactor(components[n]), square)} \\ &= ${tex(value)} \end{aligned}`,
        },
        { p: [MATRIX_ENTRY_TEXT[lang].whole] },
        { math: String.raw`R = \begin{bmatrix} ${rows.join(String.raw` \\ `)} \end{bmatrix}` },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 19

const NAMES_2: FactorNames = { q: "q_2", s: "s_2", v: String.raw`\mathbf{v}_2` };
const NAMES_1: FactorNames = { q: "q_1", s: "s_1", v: String.raw`\mathbf{v}_1` };

const COMPOSITION_TEXT = {
  en: {
    prompt: (first: Inline[], second: Inline[]): Inline[] => [
      "First rotate with ",
      { tex: "q_1" },
      " (",
      ...first,
      "), then with ",
      { tex: "q_2" },
      " (",
      ...second,
      "). Give the quaternion of the composed rotation, and say whether the order matters: does ",
      { tex: "q_1 q_2" },
      " rotate differently from ",
      { tex: "q_2 q_1" },
      "?",
    ],
    given: "The two rotations:",
    product: [
      "First ",
      { tex: "q_1" },
      ", then ",
      { tex: "q_2" },
      ": ",
      { tex: "q_2 (q_1 p q_1^{-1}) q_2^{-1} = (q_2 q_1)\\, p\\, (q_2 q_1)^{-1}" },
      ", so the composed rotation is the product ",
      { tex: "q_2 q_1" },
      ":",
    ],
    other: "In the other order:",
    equal: "The two products are equal: here the order does not matter (both rotations share an axis).",
    negated: [
      "The two products differ only in sign, ",
      { tex: "q_1 q_2 = -q_2 q_1" },
      ", and −q is the same rotation as q: here the order does not matter.",
    ],
    differ: "The two products are different rotations: the order matters.",
    negative: [
      "A quaternion of the composition, ",
      { tex: "-q_2 q_1" },
      ", would be accepted too: it is the same rotation.",
    ],
  },
  pl: {
    prompt: (first: Inline[], second: Inline[]): Inline[] => [
      "Najpierw obracamy kwaternionem ",
      { tex: "q_1" },
      " (",
      ...first,
      "), a następnie ",
      { tex: "q_2" },
      " (",
      ...second,
      "). Podaj kwaternion złożenia obrotów i odpowiedz, czy kolejność ma znaczenie: czy ",
      { tex: "q_1 q_2" },
      " obraca inaczej niż ",
      { tex: "q_2 q_1" },
      "?",
    ],
    given: "Oba obroty:",
    product: [
      "Najpierw ",
      { tex: "q_1" },
      ", potem ",
      { tex: "q_2" },
      ": ",
      { tex: "q_2 (q_1 p q_1^{-1}) q_2^{-1} = (q_2 q_1)\\, p\\, (q_2 q_1)^{-1}" },
      ", więc złożenie obrotów to iloczyn ",
      { tex: "q_2 q_1" },
      ":",
    ],
    other: "W odwrotnej kolejności:",
    equal: "Oba iloczyny są równe: tu kolejność nie ma znaczenia (oba obroty mają wspólną oś).",
    negated: [
      "Iloczyny różnią się tylko znakiem, ",
      { tex: "q_1 q_2 = -q_2 q_1" },
      ", a −q to ten sam obrót co q: tu kolejność nie ma znaczenia.",
    ],
    differ: "Iloczyny to różne obroty: kolejność ma znaczenie.",
    negative: ["Kwaternion ", { tex: "-q_2 q_1" }, " też zostałby przyjęty: opisuje ten sam obrót."],
  },
} satisfies Record<Lang, unknown>;

export const composition: KindDefinition<"composition"> = {
  id: "composition",
  rows: [19],
  title: { en: "Composing two rotations", pl: "Złożenie obrotów" },
  generate(random) {
    const first: AxisAngle = { axis: random.pick(COORDINATE_AXES), angleDeg: random.pick([90, 90, 180]) };
    // Mostly perpendicular axes (the order matters, except for two half turns); sometimes the
    // same axis (it never does). Two half turns about one axis would be the identity: avoided.
    const sameAxis = random.chance(0.2);
    const second: AxisAngle = {
      axis: sameAxis ? first.axis : random.pick(COORDINATE_AXES.filter((a) => a !== first.axis)),
      angleDeg: sameAxis && first.angleDeg === 180 ? 90 : random.pick([90, 90, 180]),
    };
    const q1 = quaternionOf(first);
    const q2 = quaternionOf(second);
    const composed = q2.mul(q1);
    const reversed = q1.mul(q2);
    const orderMatters = !composed.sameRotation(reversed, 1e-9);
    return {
      data: { ...rotationData(first, "axis1", "angle1"), ...rotationData(second, "axis2", "angle2") },
      parts: [
        {
          id: "composed",
          shape: "quaternion",
          expected: composed.toArray(),
          rotation: true,
          labelTex: "q_2 q_1 =",
          name: { en: "the composed rotation q2 q1", pl: "złożenie obrotów q2 q1" },
        },
        {
          id: "order",
          shape: "choice",
          expected: [orderMatters ? 1 : 0],
          labelTex: "",
          labelText: { en: "Does the order matter?", pl: "Czy kolejność ma znaczenie?" },
          name: { en: "does the order matter", pl: "czy kolejność ma znaczenie" },
        },
      ],
      statement: (lang) => [
        {
          p: COMPOSITION_TEXT[lang].prompt(
            rotationWords(first, lang, "\\theta_1"),
            rotationWords(second, lang, "\\theta_2"),
          ),
        },
      ],
      solution: (lang) => {
        const text = COMPOSITION_TEXT[lang];
        const verdict: Block = orderMatters
          ? { p: [text.differ] }
          : composed.equals(reversed, 1e-9)
            ? { p: [text.equal] }
            : { p: text.negated };
        return [
          { p: [text.given] },
          { math: String.raw`\begin{aligned} q_1 &= ${texQuat(q1)}, \\ q_2 &= ${texQuat(q2)} \end{aligned}` },
          { p: text.product },
          ...productBlocks(q2, q1, NAMES_2, NAMES_1),
          { p: [text.other] },
          { math: `q_1 q_2 = ${texQuat(reversed)}` },
          verdict,
          { p: text.negative },
        ];
      },
    };
  },
};
