/**
 * Exercises beyond the lecture: the quaternion of three Euler angles, which angle locks a
 * gimbal, the quaternion read back off a rotation matrix, and the rotation from a to b. Angles are multiples of 90° and
 * matrices have entries 0 and ±1 (the 24 turns of a cube), so every number is nice and the
 * work can be done by hand; the expected answers come from the Quaternion module.
 */
import type { Lang } from "../../i18n/lang";
import { degToRad } from "../../input/domain";
import { fromEuler } from "../../math/euler-angles";
import {
  AXIS_UNITS,
  AXIS_VECTORS,
  EULER_ORDERS,
  type EulerOrder,
  lockedCombination,
  Quaternion,
} from "../../math/quaternion";
import {
  fromMatrix3,
  largestSquare,
  offDiagonalPair,
  shepperdComponents,
  squaresOfMatrix3,
} from "../../math/rotation-matrix";
import { cross3, dot3, norm3, type Vec3 } from "../../math/vec3";
import { tex, texQuat, texTuple } from "../notation";
import type { Random } from "../random";
import type { Block, Inline, KindDefinition } from "../types";
import {
  COORDINATE_AXES,
  niceRotation,
  quaternionOf,
  rotationQuaternionBlocks,
  trigArgument,
} from "./common";

const GREEK = ["\\alpha", "\\beta", "\\gamma"] as const;

function turnOf(axis: string, deg: number): Quaternion {
  return Quaternion.fromAxisAngle(AXIS_VECTORS[axis], degToRad(deg));
}

/** "α = 90°, β = 0°, γ = −90°" as TeX. */
function texAngles(angles: readonly number[]): string {
  return angles.map((a, n) => `${GREEK[n]} = ${tex(a)}^\\circ`).join(",\\ ");
}

/** R_Z(α) R_Y(β) R_X(γ) for "ZYX", as TeX. */
function texMatrixProduct(order: EulerOrder): string {
  return [...order].map((axis, n) => `R_${axis.toLowerCase()}(${GREEK[n]})`).join("\\,");
}

// ------------------------------------------------------------------ Euler angles → q

const EULER_TEXT = {
  en: {
    prompt: (order: EulerOrder, angles: readonly number[]): Inline[] => [
      `Write the unit quaternion of the Euler angles `,
      { tex: texAngles(angles) },
      ` in the order ${order}, that is of the matrix `,
      { tex: texMatrixProduct(order) },
      ".",
    ],
    factors: "Each angle is a turn about its axis, q = [cos ½θ, sin ½θ u] with u = i, j or k:",
    product: "The quaternion is their product in the same order, multiplied out left to right:",
    negative: ["The other sign, ", { tex: "-q" }, ", is the same rotation and is accepted too."],
  },
  pl: {
    prompt: (order: EulerOrder, angles: readonly number[]): Inline[] => [
      `Zapisz kwaternion jednostkowy odpowiadający kątom Eulera `,
      { tex: texAngles(angles) },
      ` w kolejności ${order}, czyli macierzy `,
      { tex: texMatrixProduct(order) },
      ".",
    ],
    factors: "Każdy kąt to obrót wokół swojej osi, q = [cos ½θ, sin ½θ u], gdzie u = i, j albo k:",
    product: "Kwaternion to ich iloczyn w tej samej kolejności, wymnażany od lewej:",
    negative: ["Drugi znak, ", { tex: "-q" }, ", to ten sam obrót i też jest przyjmowany."],
  },
} satisfies Record<Lang, unknown>;

export const eulerQuaternion: KindDefinition<"euler-quaternion"> = {
  id: "euler-quaternion",
  rows: [],
  title: { en: "Euler angles as a quaternion", pl: "Kąty Eulera jako kwaternion" },
  generate(random) {
    const orderIndex = random.int(0, EULER_ORDERS.length - 1);
    const order = EULER_ORDERS[orderIndex];
    // The middle angle within ±90°, as the figure, its URL and every engine's convention keep it.
    let angles: number[];
    do {
      angles = [0, 1, 2].map((n) => random.pick(n === 1 ? [0, 90, -90] : [0, 90, 90, -90, 180]));
    } while (angles.filter((a) => a !== 0).length < 2);
    const turns = [...order].map((axis, n) => turnOf(axis, angles[n]));
    const q = fromEuler([degToRad(angles[0]), degToRad(angles[1]), degToRad(angles[2])], order);
    const firstTwo = turns[0].mul(turns[1]);
    return {
      data: { angles, order: orderIndex },
      parts: [
        {
          id: "q",
          shape: "quaternion",
          expected: q.toArray(),
          rotation: true,
          labelTex: "q =",
          name: { en: "the quaternion q", pl: "kwaternion q" },
        },
      ],
      statement: (lang) => [{ p: EULER_TEXT[lang].prompt(order, angles) }],
      solution: (lang) => {
        const text = EULER_TEXT[lang];
        const factors = [...order].map(
          (axis, n) =>
            String.raw`q_${axis.toLowerCase()}(${GREEK[n]}) &= [\cos${trigArgument(angles[n] / 2)},\ \sin${trigArgument(angles[n] / 2)}\,${AXIS_UNITS[axis]}] = ${texQuat(turns[n])}`,
        );
        const [a, b, c] = [...order].map((axis, n) => `q_${axis.toLowerCase()}(${GREEK[n]})`);
        return [
          { p: [text.factors] },
          { math: `\\begin{aligned} ${factors.join(" \\\\ ")} \\end{aligned}` },
          { p: [text.product] },
          {
            math: String.raw`\begin{aligned} ${a}\,${b} &= ${texQuat(firstTwo)}, \\ q = (${a}\,${b})\,${c} &= ${texQuat(q)} \end{aligned}`,
          },
          { p: text.negative },
        ];
      },
    };
  },
};

// ------------------------------------------------------------------ which angle locks

const LOCK_TEXT = {
  en: {
    prompt: (order: EulerOrder, angles: readonly number[]): Inline[] => [
      `A gimbal in the order ${order} (outer ring about ${order[0]}, middle about ${order[1]}, inner about ${order[2]}) holds the angles `,
      { tex: texAngles(angles) },
      ".",
    ],
    question: "Is it in gimbal lock?",
    rule: "Only the middle angle can lock a gimbal: at β = ±90° the middle ring turns the inner ring's axis onto the outer ring's.",
    locked: (first: string, third: string, sum: boolean, middle: number): Inline[] => [
      "Here ",
      { tex: `\\beta = ${tex(middle)}^\\circ` },
      `: the turns about ${first} and about ${third} are now turns about one axis, so only `,
      { tex: sum ? "\\alpha + \\gamma" : "\\alpha - \\gamma" },
      " matters. Yes, it is locked.",
    ],
    free: (middle: number): Inline[] => [
      "Here ",
      { tex: `\\beta = ${tex(middle)}^\\circ` },
      ": the three ring axes point three different ways, whatever the outer and inner angles are. No, it is not locked.",
    ],
  },
  pl: {
    prompt: (order: EulerOrder, angles: readonly number[]): Inline[] => [
      `Zawieszenie kardanowe w kolejności ${order} (pierścień zewnętrzny wokół ${order[0]}, środkowy wokół ${order[1]}, wewnętrzny wokół ${order[2]}) ma kąty `,
      { tex: texAngles(angles) },
      ".",
    ],
    question: "Czy jest w blokadzie przegubu?",
    rule: "Zablokować przegub może tylko środkowy kąt: przy β = ±90° pierścień środkowy ustawia oś wewnętrznego wzdłuż osi zewnętrznego.",
    locked: (first: string, third: string, sum: boolean, middle: number): Inline[] => [
      "Tu ",
      { tex: `\\beta = ${tex(middle)}^\\circ` },
      `: obroty wokół ${first} i wokół ${third} są teraz obrotami wokół jednej osi, więc liczy się tylko `,
      { tex: sum ? "\\alpha + \\gamma" : "\\alpha - \\gamma" },
      ". Tak, przegub jest zablokowany.",
    ],
    free: (middle: number): Inline[] => [
      "Tu ",
      { tex: `\\beta = ${tex(middle)}^\\circ` },
      ": osie trzech pierścieni wskazują trzy różne kierunki, jakiekolwiek są kąty zewnętrzny i wewnętrzny. Nie, przegub nie jest zablokowany.",
    ],
  },
} satisfies Record<Lang, unknown>;

export const gimbalLock: KindDefinition<"gimbal-lock"> = {
  id: "gimbal-lock",
  rows: [],
  title: { en: "Is this gimbal locked?", pl: "Czy ten przegub jest zablokowany?" },
  generate(random) {
    const orderIndex = random.int(0, EULER_ORDERS.length - 1);
    const order = EULER_ORDERS[orderIndex];
    const locked = random.chance(0.5);
    const other = () => random.pick([10, 20, 30, 40, 50, 60, -30]);
    // Unlocked problems often hold 90° in the first or third angle: only the middle one locks.
    const angles = locked
      ? [other(), random.pick([90, -90]), other()]
      : random.chance(0.6)
        ? random.chance(0.5)
          ? [90, random.pick([0, 30, 45, 60, -45]), other()]
          : [other(), random.pick([0, 30, 45, 60, -45]), 90]
        : [other(), random.pick([30, 45, 60, 80, -80]), other()];
    const sum = lockedCombination(order, angles[1]) === "sum";
    return {
      data: { angles, order: orderIndex },
      parts: [
        {
          id: "locked",
          shape: "choice",
          expected: [locked ? 1 : 0],
          labelTex: "",
          labelText: { en: LOCK_TEXT.en.question, pl: LOCK_TEXT.pl.question },
          name: { en: "is it in gimbal lock", pl: "czy przegub jest zablokowany" },
        },
      ],
      statement: (lang) => [{ p: LOCK_TEXT[lang].prompt(order, angles) }],
      solution: (lang) => {
        const text = LOCK_TEXT[lang];
        return [
          { p: [text.rule] },
          { p: locked ? text.locked(order[0], order[2], sum, angles[1]) : text.free(angles[1]) },
        ];
      },
    };
  },
};

// ------------------------------------------------------------------ matrix → q

const MATRIX_TEXT = {
  en: {
    prompt: (matrix: string): Inline[] => [
      "Find a unit quaternion q of the rotation matrix ",
      { tex: `R = ${matrix}` },
      " (either sign).",
    ],
    squares: "Four times the square of each component, from the diagonal:",
    largest: (name: string, tie: boolean): Inline[] => [
      tie ? "The largest (of equal ones, the first) is " : "The largest is ",
      { tex: `4${name}^2` },
      `: take ${name} from its root, and divide a sum or difference of two entries off the diagonal by `,
      { tex: `4${name}` },
      " for each other component:",
    ],
    sign: "Both q and −q are right; the one with s ≥ 0 is:",
  },
  pl: {
    prompt: (matrix: string): Inline[] => [
      "Znajdź kwaternion jednostkowy q odpowiadający macierzy obrotu ",
      { tex: `R = ${matrix}` },
      " (znak dowolny).",
    ],
    squares: "Czterokrotności kwadratów składowych, z przekątnej:",
    largest: (name: string, tie: boolean): Inline[] => [
      tie ? "Największa (z równych pierwsza) jest " : "Największa jest ",
      { tex: `4${name}^2` },
      `: ${name} bierzemy z jej pierwiastka, a każdą inną składową dostajemy, dzieląc sumę lub różnicę dwóch wyrazów spoza przekątnej przez `,
      { tex: `4${name}` },
      ":",
    ],
    sign: "Dobre są oba znaki, q i −q; ten z s ≥ 0 to:",
  },
} satisfies Record<Lang, unknown>;

const NAMES = ["s", "x", "y", "z"] as const;

/** r_{32} and the like: the TeX name of a row-major index. */
const entryName = (index: number): string => `r_{${Math.floor(index / 3) + 1}${(index % 3) + 1}}`;

function texMatrix(m: readonly number[]): string {
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => tex(m[3 * r + c])).join(" & "));
  return `\\begin{bmatrix} ${rows.join(" \\\\ ")} \\end{bmatrix}`;
}

export const matrixQuaternion: KindDefinition<"matrix-quaternion"> = {
  id: "matrix-quaternion",
  rows: [],
  title: { en: "From a matrix back to the quaternion", pl: "Z macierzy z powrotem do kwaternionu" },
  generate(random) {
    // A turn of the cube: every entry 0 or ±1, so the matrix can be typed and read by hand.
    let matrix: number[];
    do {
      matrix = quaternionOf(niceRotation(random))
        .toMatrix3()
        .map((entry) => Math.round(entry * 1e9) / 1e9);
    } while (!matrix.every(Number.isInteger));
    matrix = matrix.map((entry) => entry + 0); // no −0
    const q = fromMatrix3(matrix);
    const squares = squaresOfMatrix3(matrix);
    const largest = largestSquare(squares);
    const raw = shepperdComponents(matrix);
    return {
      data: { matrix },
      parts: [
        {
          id: "q",
          shape: "quaternion",
          expected: q.toArray(),
          rotation: true,
          labelTex: "q =",
          name: { en: "the quaternion q", pl: "kwaternion q" },
        },
      ],
      statement: (lang) => [{ p: MATRIX_TEXT[lang].prompt(texMatrix(matrix)) }],
      solution: (lang): Block[] => {
        const text = MATRIX_TEXT[lang];
        const sums = [
          "1 + r_{11} + r_{22} + r_{33}",
          "1 + r_{11} - r_{22} - r_{33}",
          "1 - r_{11} + r_{22} - r_{33}",
          "1 - r_{11} - r_{22} + r_{33}",
        ];
        const squareRows = NAMES.map((name, n) => `4${name}^2 &= ${sums[n]} = ${tex(squares[n])}`);
        const c = NAMES[largest];
        const componentRows = NAMES.map((name, n) => {
          if (n === largest) return `${name} &= \\tfrac12\\sqrt{${tex(squares[n])}} = ${tex(raw[n])}`;
          const [first, second, sign] = offDiagonalPair(n, largest);
          const numerator = `${entryName(first)} ${sign > 0 ? "+" : "-"} ${entryName(second)}`;
          const value = matrix[first] + sign * matrix[second];
          return `${name} &= \\frac{${numerator}}{4${c}} = \\frac{${tex(value)}}{${tex(4 * raw[largest])}} = ${tex(raw[n])}`;
        });
        const tie = squares.filter((square) => square === squares[largest]).length > 1;
        const result = Quaternion.fromArray(raw);
        return [
          { p: [text.squares] },
          { math: `\\begin{aligned} ${squareRows.join(" \\\\ ")} \\end{aligned}` },
          { p: text.largest(c, tie) },
          { math: `\\begin{aligned} ${componentRows.join(" \\\\ ")} \\end{aligned}` },
          { p: [text.sign] },
          { math: `q = ${texQuat(result.s < 0 ? result.negate() : result)}` },
        ];
      },
    };
  },
};

// ------------------------------------------------------------------ from a to b

const BETWEEN_TEXT = {
  en: {
    prompt: (a: string, b: string): Inline[] => [
      "Find the unit quaternion of the shortest rotation that turns the direction of ",
      { tex: `\\mathbf{a} = ${a}` },
      " into the direction of ",
      { tex: `\\mathbf{b} = ${b}` },
      ".",
    ],
    how: "The shortest rotation turns in the plane of a and b: about a × b, by the angle between them. By hand its cosine is enough; the figure takes the angle from atan2(‖a × b‖, a·b), which keeps its digits near 0° and 180°.",
    quaternion: "Then the rotation's quaternion, from the unit axis and half the angle:",
  },
  pl: {
    prompt: (a: string, b: string): Inline[] => [
      "Znajdź kwaternion jednostkowy najkrótszego obrotu, który przeprowadza kierunek ",
      { tex: `\\mathbf{a} = ${a}` },
      " na kierunek ",
      { tex: `\\mathbf{b} = ${b}` },
      ".",
    ],
    how: "Najkrótszy obrót odbywa się w płaszczyźnie a i b: wokół a × b, o kąt między nimi. Na kartce wystarczy jego cosinus; ilustracja bierze kąt z atan2(‖a × b‖, a·b), który zachowuje cyfry w pobliżu 0° i 180°.",
    quaternion: "Potem kwaternion obrotu, z osi jednostkowej i połowy kąta:",
  },
} satisfies Record<Lang, unknown>;

/** Pairs of directions with a nice angle (90° between coordinate axes, 60° or 120° between edge axes), never opposite. */
function niceDirections(random: Random): [Vec3, Vec3] {
  const signed = (v: Vec3): Vec3 => (random.chance(0.3) ? [-v[0], -v[1], -v[2]] : v);
  if (random.chance(0.5)) {
    const [a, b] = random.shuffle(COORDINATE_AXES).slice(0, 2);
    return [signed(a), signed(b)];
  }
  const edges: readonly Vec3[] = [
    [1, 1, 0],
    [0, 1, 1],
    [1, 0, 1],
    [1, -1, 0],
    [0, 1, -1],
    [-1, 0, 1],
  ];
  let a: Vec3;
  let b: Vec3;
  do {
    a = signed(random.pick(edges));
    b = signed(random.pick(edges));
  } while (Math.abs(Math.abs(dot3(a, b)) - 1) > 1e-12); // |a·b| = 1 for edge axes: 60° or 120°
  return [a, b];
}

export const betweenQuaternion: KindDefinition<"between-q"> = {
  id: "between-q",
  rows: [],
  title: { en: "The rotation from a to b", pl: "Obrót od a do b" },
  generate(random) {
    const [a, b] = niceDirections(random);
    const q = Quaternion.fromUnitVectors(a, b);
    const axis = cross3(a, b);
    const cos = dot3(a, b) / (norm3(a) * norm3(b));
    const angleDeg = Math.round((Math.acos(cos) * 180) / Math.PI);
    return {
      data: { a: [...a], b: [...b] },
      parts: [
        {
          id: "q",
          shape: "quaternion",
          expected: q.toArray(),
          rotation: true,
          labelTex: "q =",
          name: { en: "the quaternion q", pl: "kwaternion q" },
        },
      ],
      statement: (lang) => [{ p: BETWEEN_TEXT[lang].prompt(texTuple(a), texTuple(b)) }],
      solution: (lang) => {
        const text = BETWEEN_TEXT[lang];
        return [
          { p: [text.how] },
          {
            math: String.raw`\begin{aligned} \mathbf{a}\times\mathbf{b} &= ${texTuple(axis)}, \\ \cos\theta &= \frac{\mathbf{a}\cdot\mathbf{b}}{\lVert\mathbf{a}\rVert\,\lVert\mathbf{b}\rVert} = ${tex(cos)}, \quad \theta = ${angleDeg}^\circ \end{aligned}`,
          },
          { p: [text.quaternion] },
          ...rotationQuaternionBlocks({ axis, angleDeg }),
        ];
      },
    };
  },
};

// ------------------------------------------------------------------ powers

const POWER_TEXT = {
  en: {
    prompt: (words: Inline[], t: string): Inline[] => [
      "Let q be the rotation by ",
      ...words,
      ". Write ",
      { tex: `q^{${t}}` },
      ", the unit quaternion of the rotation about the same axis by ",
      { tex: `${t}\\theta` },
      ".",
    ],
    how: (t: string): Inline[] => [
      "A power of a unit quaternion turns about the same axis by the angle multiplied by ",
      { tex: t },
      ": ",
      { tex: String.raw`q^t = [\cos\tfrac12 t\theta,\ \sin\tfrac12 t\theta\,\hat{\mathbf{v}}]` },
      ".",
    ],
  },
  pl: {
    prompt: (words: Inline[], t: string): Inline[] => [
      "Niech q będzie obrotem o kąt ",
      ...words,
      ". Zapisz ",
      { tex: `q^{${t}}` },
      ", kwaternion jednostkowy obrotu wokół tej samej osi o kąt ",
      { tex: `${t}\\theta` },
      ".",
    ],
    how: (t: string): Inline[] => [
      "Potęga kwaternionu jednostkowego obraca wokół tej samej osi o kąt pomnożony przez ",
      { tex: t },
      ": ",
      { tex: String.raw`q^t = [\cos\tfrac12 t\theta,\ \sin\tfrac12 t\theta\,\hat{\mathbf{v}}]` },
      ".",
    ],
  },
} satisfies Record<Lang, unknown>;

/** (θ, t as a fraction) with tθ among 60°, 90°, 120°, 180°: every component stays nice. */
const POWERS: readonly { angleDeg: number; t: [number, number] }[] = [
  { angleDeg: 180, t: [1, 2] },
  { angleDeg: 120, t: [1, 2] },
  { angleDeg: 180, t: [1, 3] },
  { angleDeg: 90, t: [2, 1] },
  { angleDeg: 240, t: [1, 2] },
  { angleDeg: 180, t: [2, 3] },
  { angleDeg: 60, t: [3, 2] },
  { angleDeg: 90, t: [4, 3] },
];

const texFraction = ([n, d]: [number, number]): string => (d === 1 ? `${n}` : `\\tfrac{${n}}{${d}}`);

export const quaternionPower: KindDefinition<"q-power"> = {
  id: "q-power",
  rows: [],
  title: { en: "A power of a rotation", pl: "Potęga obrotu" },
  generate(random) {
    const { angleDeg, t } = random.pick(POWERS);
    const axis = random.pick([...COORDINATE_AXES, [1, 1, 1], [-1, 1, 1], [1, 1, 0]] as readonly Vec3[]);
    const rotation = { axis, angleDeg };
    const q = quaternionOf(rotation);
    const power = q.pow(t[0] / t[1]);
    const tex_t = texFraction(t);
    return {
      data: { axis: [...axis], angle: angleDeg, tNumerator: t[0], tDenominator: t[1] },
      parts: [
        {
          id: "power",
          shape: "quaternion",
          expected: power.toArray(),
          // −q^t turns every vector as q^t does; the remark on the double cover says so.
          rotation: true,
          labelTex: `q^{${tex_t}} =`,
          name: { en: "the power of q", pl: "potęga q" },
        },
      ],
      statement: (lang) => [
        {
          p: POWER_TEXT[lang].prompt(
            [
              { tex: `\\theta = ${angleDeg}^\\circ` },
              lang === "pl" ? " wokół osi " : " about ",
              { tex: texTuple(axis) },
            ],
            tex_t,
          ),
        },
      ],
      solution: (lang) => [
        { p: POWER_TEXT[lang].how(tex_t) },
        ...rotationQuaternionBlocks(rotation),
        // The same axis as q's, worked out just above: its first block would say it again.
        ...rotationQuaternionBlocks(
          { axis, angleDeg: (angleDeg * t[0]) / t[1] },
          `q^{${tex_t}}`,
          "t\\theta",
        ).slice(1),
      ],
    };
  },
};
