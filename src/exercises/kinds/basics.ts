/**
 * Exercises for the algebra of the lecture's first half (lecture rows 2–9, docs/lecture.md): Hamilton's rules,
 * the products of the units, the scalar–vector form, the product and its order, the product
 * matrix, sums and scalar multiples. Every expected answer comes from the Quaternion module.
 */
import type { Lang } from "../../i18n/lang";
import { Quaternion } from "../../math/quaternion";
import { scale3 } from "../../math/vec3";
import { tex, texFactor, texQuat, texTerms, texTuple } from "../notation";
import type { Block, KindDefinition } from "../types";
import { arrayOf, intPair, intQuaternion, NAMES_A, NAMES_B, productBlocks, same } from "./common";

const BASIS = [Quaternion.ONE, Quaternion.I, Quaternion.J, Quaternion.K];
const UNIT_NAMES = ["1", "i", "j", "k"] as const;

/** e_u·e_w = sign·e_r for basis units (1, i, j, k), read off the Quaternion product. */
function unitProduct(u: number, w: number): { sign: number; unit: number } {
  const c = BASIS[u].mul(BASIS[w]).toArray();
  const unit = c.findIndex((n) => n !== 0);
  return { sign: c[unit], unit };
}

/** A coefficient in front of units: 1 → "", −1 → "-". */
function coefficientTex(c: number): string {
  return c === 1 ? "" : c === -1 ? "-" : tex(c);
}

/** ±1, ±i, ±j, ±k times a coefficient, as TeX. */
function signedUnitTex(c: number, unit: number): string {
  if (unit === 0) return tex(c);
  return `${coefficientTex(c)}${UNIT_NAMES[unit]}`;
}

// ------------------------------------------------------------------ rows 2 and 3

const CHAIN_TEXT = {
  en: {
    prompt:
      "Use Hamilton's rules i² = j² = k² = ijk = −1, and the products of units that follow from them, to compute:",
    how: "Multiply from the left, one pair at a time, with ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j and i² = j² = k² = −1:",
  },
  pl: {
    prompt:
      "Korzystając z reguł Hamiltona i² = j² = k² = ijk = −1 oraz wynikających z nich iloczynów jednostek, oblicz:",
    how: "Mnożymy od lewej, po dwa czynniki naraz, korzystając z ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j oraz i² = j² = k² = −1:",
  },
};

export const unitChain: KindDefinition<"unit-chain"> = {
  id: "unit-chain",
  rows: [2, 3],
  title: { en: "Hamilton's rules", pl: "Reguły Hamiltona" },
  generate(random) {
    const templates = [
      [1, 2, 3],
      [random.int(1, 3), random.int(1, 3)],
      random.shuffle([1, 2, 3]),
      (() => {
        const u = random.int(1, 3);
        const w = random.pick([1, 2, 3].filter((n) => n !== u));
        return random.pick([
          [u, w, u],
          [u, u, w],
          [w, u, u],
        ]);
      })(),
    ];
    const units = random.pick(templates);
    const coefficient = random.pick([1, 1, -1, 2, -2, 3]);
    const value = units.reduce((q, u) => q.mul(BASIS[u]), Quaternion.ONE.scale(coefficient));
    const expression = `${coefficientTex(coefficient)}${coefficient === 1 || coefficient === -1 ? "" : "\\,"}${units.map((u) => UNIT_NAMES[u]).join("")}`;
    return {
      data: { coefficient, units },
      parts: [
        {
          id: "value",
          shape: "quaternion",
          expected: value.toArray(),
          labelTex: `${expression} =`,
          name: { en: "the value", pl: "wynik" },
        },
      ],
      statement: (lang) => [{ p: [CHAIN_TEXT[lang].prompt] }, { math: expression }],
      solution: (lang) => {
        // Left to right: (u1 u2) first, then the result times the next unit.
        const steps = [expression];
        let c = coefficient;
        let current = units[0];
        for (let n = 1; n < units.length; n++) {
          const rest = units
            .slice(n + 1)
            .map((u) => `\\,${UNIT_NAMES[u]}`)
            .join("");
          const next = units[n];
          if (current === 0) {
            // A real number so far: it just multiplies the next unit.
            steps.push(`${tex(c)}\\,${UNIT_NAMES[next]}${rest}`);
            current = next;
            continue;
          }
          if (!(n === 1 && units.length === 2)) {
            steps.push(`${coefficientTex(c)}(${UNIT_NAMES[current]}${UNIT_NAMES[next]})${rest}`);
          }
          const { sign, unit } = unitProduct(current, next);
          c *= sign;
          current = unit;
        }
        steps.push(signedUnitTex(c, current));
        return [
          { p: [CHAIN_TEXT[lang].how] },
          {
            math: String.raw`\begin{aligned} ${steps[0]} &= ${steps.slice(1).join(String.raw` \\ &= `)} \end{aligned}`,
          },
        ];
      },
    };
  },
};

// ------------------------------------------------------------------ row 3

const UNITS_TEXT = {
  en: {
    prompt: "Compute the product, using the products of the units:",
    rule: (a: string, b: string, r: string) => [{ tex: `${a}${b} = ${r}` }, ", so"] as const,
  },
  pl: {
    prompt: "Oblicz iloczyn, korzystając z iloczynów jednostek:",
    rule: (a: string, b: string, r: string) => [{ tex: `${a}${b} = ${r}` }, ", więc"] as const,
  },
};

export const unitProductKind: KindDefinition<"unit-product"> = {
  id: "unit-product",
  rows: [3],
  title: { en: "Products of the units", pl: "Iloczyny jednostek" },
  generate(random) {
    const u = random.int(1, 3);
    const w = random.chance(0.2) ? u : random.pick([1, 2, 3].filter((n) => n !== u));
    const a = random.nonZero(3);
    const b = random.nonZero(3);
    const left = BASIS[u].scale(a);
    const right = BASIS[w].scale(b);
    const value = left.mul(right);
    const factor = (c: number, unit: number) => `(${signedUnitTex(c, unit)})`;
    const expression = `${factor(a, u)}${factor(b, w)}`;
    const { sign, unit } = unitProduct(u, w);
    return {
      data: { a, u, b, w },
      parts: [
        {
          id: "value",
          shape: "quaternion",
          expected: value.toArray(),
          labelTex: `${expression} =`,
          name: { en: "the product", pl: "iloczyn" },
        },
      ],
      statement: (lang) => [{ p: [UNITS_TEXT[lang].prompt] }, { math: expression }],
      solution: (lang) => [
        { p: [...UNITS_TEXT[lang].rule(UNIT_NAMES[u], UNIT_NAMES[w], signedUnitTex(sign, unit))] },
        {
          math: String.raw`\begin{aligned} ${expression} &= ${texFactor(a)}\cdot ${texFactor(b)}\,(${UNIT_NAMES[u]}${UNIT_NAMES[w]}) \\ &= ${tex(a * b)}\cdot ${sign < 0 ? `(${signedUnitTex(sign, unit)})` : signedUnitTex(sign, unit)} \\ &= ${signedUnitTex(a * b * sign, unit)} \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 4

const FORM_TEXT = {
  en: {
    prompt: [
      "Write the quaternion in the scalar–vector form ",
      { tex: String.raw`q = [s, \mathbf{v}]` },
      ": give the scalar part s and the vector part ",
      { tex: String.raw`\mathbf{v}` },
      " as (x, y, z).",
    ],
    how: "Sort the terms into s + xi + yj + zk; a missing term has coefficient 0:",
  },
  pl: {
    prompt: [
      "Zapisz kwaternion w postaci ",
      { tex: String.raw`q = [s, \mathbf{v}]` },
      ": podaj część skalarną s i część wektorową ",
      { tex: String.raw`\mathbf{v}` },
      " jako (x, y, z).",
    ],
    how: "Porządkujemy wyrazy w kolejności s + xi + yj + zk; brakujący wyraz ma współczynnik 0:",
  },
};

export const vectorPart: KindDefinition<"vector-part"> = {
  id: "vector-part",
  rows: [4],
  title: { en: "Scalar part and vector part", pl: "Część skalarna i część wektorowa" },
  generate(random) {
    const q = intQuaternion(random, 6, 2);
    const c = q.toArray();
    // Hamilton's form with the terms shuffled and the zero ones left out.
    const terms = random
      .shuffle([0, 1, 2, 3])
      .filter((n) => c[n] !== 0)
      .map((n, position) => {
        const body = n === 0 ? tex(Math.abs(c[n])) : `${coefficientTex(Math.abs(c[n]))}${UNIT_NAMES[n]}`;
        if (position === 0) return c[n] < 0 ? `-${body}` : body;
        return c[n] < 0 ? ` - ${body}` : ` + ${body}`;
      });
    const given = `q = ${terms.join("")}`;
    return {
      data: { q: arrayOf(q) },
      parts: [
        {
          id: "s",
          shape: "number",
          expected: [q.s],
          labelTex: "s =",
          name: { en: "the scalar part s", pl: "część skalarna s" },
        },
        {
          id: "v",
          shape: "vector",
          expected: q.vector,
          labelTex: String.raw`\mathbf{v} =`,
          name: { en: "the vector part v", pl: "część wektorowa v" },
        },
      ],
      statement: (lang) => [{ p: FORM_TEXT[lang].prompt }, { math: given }],
      solution: (lang) => [
        { p: [FORM_TEXT[lang].how] },
        {
          math: String.raw`\begin{aligned} q &= ${tex(q.s)} + ${texTerms(q.vector)} \\ &= ${texQuat(q)}, \\ s &= ${tex(q.s)}, \quad \mathbf{v} = ${texTuple(q.vector)} \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ rows 5 and 6

function givenPair(a: Quaternion, b: Quaternion): Block {
  return { math: String.raw`\begin{aligned} q_a &= ${texQuat(a)}, \\ q_b &= ${texQuat(b)} \end{aligned}` };
}

const PRODUCT_TEXT = {
  en: {
    prompt: [
      "Compute the product ",
      { tex: "q_a q_b" },
      " with ",
      {
        tex: String.raw`[s_a, \mathbf{a}][s_b, \mathbf{b}] = [s_a s_b - \mathbf{a}\cdot\mathbf{b},\ s_a\mathbf{b} + s_b\mathbf{a} + \mathbf{a}\times\mathbf{b}]`,
      },
      ":",
    ],
    parts: "The dot product, the cross product, then the four pieces of the formula:",
  },
  pl: {
    prompt: [
      "Oblicz iloczyn ",
      { tex: "q_a q_b" },
      " ze wzoru ",
      {
        tex: String.raw`[s_a, \mathbf{a}][s_b, \mathbf{b}] = [s_a s_b - \mathbf{a}\cdot\mathbf{b},\ s_a\mathbf{b} + s_b\mathbf{a} + \mathbf{a}\times\mathbf{b}]`,
      },
      ":",
    ],
    parts: "Iloczyn skalarny, iloczyn wektorowy, a potem cztery składniki wzoru:",
  },
};

export const product: KindDefinition<"product"> = {
  id: "product",
  rows: [5],
  title: { en: "The product of two quaternions", pl: "Iloczyn dwóch kwaternionów" },
  generate(random) {
    const [a, b] = intPair(random, 6);
    return {
      data: { qa: arrayOf(a), qb: arrayOf(b) },
      parts: [
        {
          id: "ab",
          shape: "quaternion",
          expected: a.mul(b).toArray(),
          labelTex: "q_a q_b =",
          name: { en: "the product qa qb", pl: "iloczyn qa qb" },
        },
      ],
      statement: (lang) => [{ p: PRODUCT_TEXT[lang].prompt }, givenPair(a, b)],
      solution: (lang) => [{ p: [PRODUCT_TEXT[lang].parts] }, ...productBlocks(a, b, NAMES_A, NAMES_B)],
    };
  },
};

const REVERSED_TEXT = {
  en: {
    prompt: [
      "Compute both products, ",
      { tex: "q_a q_b" },
      " and ",
      { tex: "q_b q_a" },
      ". Multiplication is not commutative: compare the two.",
    ],
    first: [{ tex: "q_a q_b" }, ":"],
    second: [{ tex: "q_b q_a" }, ": the dot product is the same, the cross product changes sign:"],
    difference: "Only the cross product changes, so the two products differ by twice it:",
  },
  pl: {
    prompt: [
      "Oblicz oba iloczyny: ",
      { tex: "q_a q_b" },
      " oraz ",
      { tex: "q_b q_a" },
      ". Mnożenie nie jest przemienne: porównaj wyniki.",
    ],
    first: [{ tex: "q_a q_b" }, ":"],
    second: [{ tex: "q_b q_a" }, ": iloczyn skalarny jest ten sam, iloczyn wektorowy zmienia znak:"],
    difference: "Zmienia się tylko iloczyn wektorowy, więc iloczyny różnią się o jego podwojenie:",
  },
};

export const productReversed: KindDefinition<"product-reversed"> = {
  id: "product-reversed",
  rows: [6],
  title: { en: "Multiplication is not commutative", pl: "Mnożenie nie jest przemienne" },
  generate(random) {
    const [a, b] = intPair(random, 6);
    const ab = a.mul(b);
    const ba = b.mul(a);
    return {
      data: { qa: arrayOf(a), qb: arrayOf(b) },
      parts: [
        {
          id: "ab",
          shape: "quaternion",
          expected: ab.toArray(),
          labelTex: "q_a q_b =",
          name: { en: "the product qa qb", pl: "iloczyn qa qb" },
        },
        {
          id: "ba",
          shape: "quaternion",
          expected: ba.toArray(),
          labelTex: "q_b q_a =",
          name: { en: "the product qb qa", pl: "iloczyn qb qa" },
        },
      ],
      statement: (lang) => [{ p: REVERSED_TEXT[lang].prompt }, givenPair(a, b)],
      solution: (lang) => [
        { p: REVERSED_TEXT[lang].first },
        ...productBlocks(a, b, NAMES_A, NAMES_B),
        { p: REVERSED_TEXT[lang].second },
        ...productBlocks(b, a, NAMES_B, NAMES_A),
        { p: [REVERSED_TEXT[lang].difference] },
        {
          math: String.raw`\begin{aligned} q_a q_b - q_b q_a &= [0,\ 2\,\mathbf{a}\times\mathbf{b}] \\ &= ${texQuat(ab.sub(ba))} \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ row 7

const ROW_NAMES = ["s", "x", "y", "z"] as const;

const MATRIX_TEXT = {
  en: {
    prompt: (r: number) => [
      "The product is a matrix times a vector: ",
      { tex: String.raw`q_a q_b = L(q_a)\,(s_b, x_b, y_b, z_b)^\mathsf{T}` },
      ". Give row ",
      String(r),
      " of ",
      { tex: "L(q_a)" },
      ", and the component ",
      { tex: `${ROW_NAMES[r - 1]}_{ab}` },
      " of ",
      { tex: String.raw`q_a q_b = [s_{ab},\ x_{ab} i + y_{ab} j + z_{ab} k]` },
      " that this row gives.",
    ],
    matrix: ["The matrix of the slides, with the numbers of ", { tex: "q_a" }, ":"],
    row: (r: number) => [`Row ${r} times the column of `, { tex: "q_b" }, ":"],
  },
  pl: {
    prompt: (r: number) => [
      "Iloczyn to macierz razy wektor: ",
      { tex: String.raw`q_a q_b = L(q_a)\,(s_b, x_b, y_b, z_b)^\mathsf{T}` },
      ". Podaj wiersz ",
      String(r),
      " macierzy ",
      { tex: "L(q_a)" },
      " oraz składową ",
      { tex: `${ROW_NAMES[r - 1]}_{ab}` },
      " iloczynu ",
      { tex: String.raw`q_a q_b = [s_{ab},\ x_{ab} i + y_{ab} j + z_{ab} k]` },
      ", którą daje ten wiersz.",
    ],
    matrix: ["Macierz ze slajdów, z liczbami kwaternionu ", { tex: "q_a" }, ":"],
    row: (r: number) => [`Wiersz ${r} razy kolumna kwaternionu `, { tex: "q_b" }, ":"],
  },
};

function texMatrix(entries: readonly number[], columns: number): string {
  const rows: string[] = [];
  for (let n = 0; n < entries.length; n += columns) {
    rows.push(
      entries
        .slice(n, n + columns)
        .map((e) => tex(e))
        .join(" & "),
    );
  }
  return String.raw`\begin{bmatrix} ${rows.join(String.raw` \\ `)} \end{bmatrix}`;
}

export const productMatrix: KindDefinition<"product-matrix"> = {
  id: "product-matrix",
  rows: [7],
  title: { en: "The product as a matrix", pl: "Mnożenie w postaci macierzowej" },
  generate(random) {
    const [a, b] = intPair(random, 5);
    const r = random.int(1, 4);
    const L = a.leftMatrix();
    const row = L.slice(4 * (r - 1), 4 * r);
    const value = a.mul(b).toArray()[r - 1];
    const column = b.toArray();
    const rowLabel = [1, 2, 3, 4].map((c) => `L_{${r}${c}}`).join(", ");
    const products = row.map((e, n) => `${texFactor(e)}\\cdot ${texFactor(column[n])}`);
    return {
      data: { qa: arrayOf(a), qb: arrayOf(b), row: r },
      parts: [
        {
          id: "row",
          shape: "row",
          expected: row,
          labelTex: `(${rowLabel}) =`,
          name: { en: `row ${r} of L(qa)`, pl: `wiersz ${r} macierzy L(qa)` },
        },
        {
          id: "entry",
          shape: "number",
          expected: [value],
          labelTex: `${ROW_NAMES[r - 1]}_{ab} =`,
          name: same(`${ROW_NAMES[r - 1]}ab`),
        },
      ],
      statement: (lang) => [{ p: MATRIX_TEXT[lang].prompt(r) }, givenPair(a, b)],
      solution: (lang) => [
        { p: MATRIX_TEXT[lang].matrix },
        {
          math: String.raw`\begin{aligned} L(q_a) &= \begin{bmatrix} s_a & -x_a & -y_a & -z_a \\ x_a & s_a & -z_a & y_a \\ y_a & z_a & s_a & -x_a \\ z_a & -y_a & x_a & s_a \end{bmatrix} \\ &= ${texMatrix(L, 4)} \end{aligned}`,
        },
        { p: MATRIX_TEXT[lang].row(r) },
        {
          math: String.raw`\begin{aligned} ${ROW_NAMES[r - 1]}_{ab} &= ${products.slice(0, 2).join(" + ")} \\ &\quad + ${products.slice(2).join(" + ")} \\ &= ${tex(value)} \end{aligned}`,
        },
      ],
    };
  },
};

// ------------------------------------------------------------------ rows 8 and 9

const SUM_TEXT = {
  en: {
    prompt: [
      "Compute the sum ",
      { tex: "q_a + q_b" },
      " and the difference ",
      { tex: "q_a - q_b" },
      ", with ",
      {
        tex: String.raw`[s_a, \mathbf{a}] \pm [s_b, \mathbf{b}] = [s_a \pm s_b,\ \mathbf{a} \pm \mathbf{b}]`,
      },
      ":",
    ],
    how: "Component by component:",
  },
  pl: {
    prompt: [
      "Oblicz sumę ",
      { tex: "q_a + q_b" },
      " i różnicę ",
      { tex: "q_a - q_b" },
      " ze wzoru ",
      {
        tex: String.raw`[s_a, \mathbf{a}] \pm [s_b, \mathbf{b}] = [s_a \pm s_b,\ \mathbf{a} \pm \mathbf{b}]`,
      },
      ":",
    ],
    how: "Składowa po składowej:",
  },
};

export const sumDifference: KindDefinition<"sum-difference"> = {
  id: "sum-difference",
  rows: [8],
  title: { en: "Sum and difference", pl: "Dodawanie i odejmowanie" },
  generate(random) {
    const a = intQuaternion(random, 6, 2);
    const b = intQuaternion(random, 6, 2);
    const sum = a.add(b);
    const difference = a.sub(b);
    const line = (op: "+" | "-", result: Quaternion) => {
      const pieces = [0, 1, 2, 3].map(
        (n) => `${texFactor(a.toArray()[n])} ${op} ${texFactor(b.toArray()[n])}`,
      );
      return String.raw`q_a ${op} q_b &= [${pieces[0]}, \\ &\qquad (${pieces[1]})i + (${pieces[2]})j \\ &\qquad + (${pieces[3]})k] \\ &= ${texQuat(result)}`;
    };
    return {
      data: { qa: arrayOf(a), qb: arrayOf(b) },
      parts: [
        {
          id: "sum",
          shape: "quaternion",
          expected: sum.toArray(),
          labelTex: "q_a + q_b =",
          name: { en: "the sum qa + qb", pl: "suma qa + qb" },
        },
        {
          id: "difference",
          shape: "quaternion",
          expected: difference.toArray(),
          labelTex: "q_a - q_b =",
          name: { en: "the difference qa − qb", pl: "różnica qa − qb" },
        },
      ],
      statement: (lang) => [{ p: SUM_TEXT[lang].prompt }, givenPair(a, b)],
      solution: (lang) => [
        { p: [SUM_TEXT[lang].how] },
        { math: String.raw`\begin{aligned} ${line("+", sum)} \\ ${line("-", difference)} \end{aligned}` },
      ],
    };
  },
};

const SCALAR_TEXT = {
  en: {
    prompt: (lambda: string) => [
      "Multiply the quaternion by the scalar ",
      { tex: `\\lambda = ${lambda}` },
      ": compute ",
      { tex: String.raw`\lambda q` },
      " with ",
      { tex: String.raw`\lambda[s, \mathbf{v}] = [\lambda s,\ \lambda\mathbf{v}]` },
      ".",
    ],
    how: "Every component is multiplied by λ:",
  },
  pl: {
    prompt: (lambda: string) => [
      "Pomnóż kwaternion przez skalar ",
      { tex: `\\lambda = ${lambda}` },
      ": oblicz ",
      { tex: String.raw`\lambda q` },
      " ze wzoru ",
      { tex: String.raw`\lambda[s, \mathbf{v}] = [\lambda s,\ \lambda\mathbf{v}]` },
      ".",
    ],
    how: "Każdą składową mnożymy przez λ:",
  },
};

export const scalarMultiple: KindDefinition<"scalar-multiple"> = {
  id: "scalar-multiple",
  rows: [9],
  title: { en: "Multiplying by a scalar", pl: "Mnożenie przez skalar" },
  generate(random) {
    const q = intQuaternion(random, 6, 2);
    const lambda = random.pick([2, 3, -2, -3, -1, 1 / 2, -1 / 2, 3 / 2, 1 / 3]);
    const result = q.scale(lambda);
    const scaled = scale3(q.vector, lambda);
    return {
      data: { lambda, q: arrayOf(q) },
      parts: [
        {
          id: "value",
          shape: "quaternion",
          expected: result.toArray(),
          labelTex: String.raw`\lambda q =`,
          name: same("λq"),
        },
      ],
      statement: (lang) => [{ p: SCALAR_TEXT[lang].prompt(tex(lambda)) }, { math: `q = ${texQuat(q)}` }],
      solution: (lang: Lang): Block[] => [
        { p: [SCALAR_TEXT[lang].how] },
        {
          math: String.raw`\begin{aligned} \lambda q &= [${texFactor(lambda)}\cdot ${texFactor(q.s)},\ ${texFactor(lambda)}\,(${texTerms(q.vector)})] \\ &= [${tex(lambda * q.s)}, ${texTerms(scaled)}] \end{aligned}`,
        },
      ],
    };
  },
};
