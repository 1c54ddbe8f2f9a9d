/** The words of the product figure (src/scenes/product.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";
import type { Rich } from "../../ui/calculator";
import { plainNum, plainQ } from "../calculator";
import type { ProductResult, Term } from "../product";

export interface ProductText {
  labelA: Rich;
  labelB: Rich;
  labelLambda: Rich;
  notationHint: string;
  stepsHeading: Rich;
  stepsLabel: string;
  termName: Record<Term, Rich>;
  sumStep: string;
  orderHeading: Rich;
  orderLabel: string;
  orderExplanation: Rich;
  orderVerdict: (equal: boolean) => Rich;
  matrixHeading: Rich;
  matrixLabel: string;
  matrixSame: Rich;
  matrixDifferent: Rich;
  linearHeading: string;
  linearLabel: string;
  overflow: string;
  readout: (r: ProductResult) => string;
}

const A = { tex: "\\mathbf{a}" };
const B = { tex: "\\mathbf{b}" };
const QA = { tex: "q_a" };
const QB = { tex: "q_b" };
const QAQB = { tex: "q_a q_b" };
const QBQA = { tex: "q_b q_a" };

export const TEXT: Bilingual<ProductText> = {
  pl: {
    labelA: ["Kwaternion ", QA],
    labelB: ["Kwaternion ", QB],
    labelLambda: ["Skalar ", { tex: "\\lambda" }],
    notationHint:
      "Zapis jak na wykładzie: [s, xi + yj + zk], np. [2, -2i + 3j - 4k], albo 2 - 2i + 3j - 4k; można też wpisać cztery liczby [s, x, y, z], ułamki (1/2) i pierwiastki (√2).",
    stepsHeading: ["Mnożenie ", QAQB, " krok po kroku, jak na slajdzie"],
    stepsLabel: "Iloczyn q_a q_b rozpisany na składniki",
    termName: {
      scalar: ["część skalarna: iloczyn skalarów minus iloczyn skalarny wektorów"],
      saB: ["wektor ", B, " razy skalar ", { tex: "s_a" }],
      sbA: ["wektor ", A, " razy skalar ", { tex: "s_b" }],
      cross: ["iloczyn wektorowy"],
    },
    sumStep: "Suma składników wektorowych daje część wektorową iloczynu:",
    orderHeading: ["Mnożenie nie jest przemienne: ", QAQB, " i ", QBQA],
    orderLabel: "Porównanie iloczynów q_a q_b i q_b q_a",
    orderExplanation: [
      "Oba iloczyny mają tę samą część skalarną, a ich części wektorowe różnią się o podwojony iloczyn wektorowy ",
      { tex: "2(\\mathbf{a} \\times \\mathbf{b})" },
      ". Są więc równe dokładnie wtedy, gdy ",
      { tex: "\\mathbf{a} \\times \\mathbf{b} = \\mathbf{0}" },
      ", czyli gdy wektory ",
      A,
      " i ",
      B,
      " są równoległe (lub któryś z nich jest zerowy).",
    ],
    orderVerdict: (equal) =>
      equal
        ? [
            "Tutaj ",
            { tex: "\\mathbf{a} \\times \\mathbf{b} = \\mathbf{0}" },
            ", więc ",
            { tex: "q_a q_b = q_b q_a" },
            ".",
          ]
        : [
            "Tutaj ",
            { tex: "\\mathbf{a} \\times \\mathbf{b} \\neq \\mathbf{0}" },
            " (wektory nie są równoległe), więc ",
            { tex: "q_a q_b \\neq q_b q_a" },
            ".",
          ],
    matrixHeading: ["Postać macierzowa: ", { tex: "L(q_a)\\, q_b" }],
    matrixLabel: "Iloczyn jako macierz 4 × 4 razy wektor",
    matrixSame: ["Wynik jest tym samym kwaternionem co ", QAQB, " powyżej."],
    matrixDifferent: ["Wynik różni się od ", QAQB, " (błąd zaokrągleń)."],
    linearHeading: "Dodawanie, odejmowanie i mnożenie przez skalar",
    linearLabel: "Suma, różnica i iloczyn przez skalar",
    overflow: "Wynik wychodzi poza zakres liczb zmiennoprzecinkowych, więc pokazano ostatni poprawny wynik.",
    readout: (r) =>
      `q_a = ${plainQ(r.qa)}, q_b = ${plainQ(r.qb)}. ` +
      `q_a q_b = ${plainQ(r.ab)}, q_b q_a = ${plainQ(r.ba)}; ` +
      `różnica q_a q_b − q_b q_a = ${plainQ(r.difference)} = [0, 2(a × b)]. ` +
      `q_a + q_b = ${plainQ(r.sum)}, q_a − q_b = ${plainQ(r.diff)}, ${plainNum(r.lambda)} q_a = ${plainQ(r.scaled)}.`,
  },
  en: {
    labelA: ["Quaternion ", QA],
    labelB: ["Quaternion ", QB],
    labelLambda: ["Scalar ", { tex: "\\lambda" }],
    notationHint:
      "In the lecture's notation: [s, xi + yj + zk], e.g. [2, -2i + 3j - 4k], or 2 - 2i + 3j - 4k; four numbers [s, x, y, z], fractions (1/2) and roots (√2) work too.",
    stepsHeading: ["The product ", QAQB, " step by step, as on the slide"],
    stepsLabel: "The product q_a q_b written out term by term",
    termName: {
      scalar: ["the scalar part: the product of the scalars minus the dot product of the vectors"],
      saB: ["the vector ", B, " times the scalar ", { tex: "s_a" }],
      sbA: ["the vector ", A, " times the scalar ", { tex: "s_b" }],
      cross: ["the cross product"],
    },
    sumStep: "The vector terms add up to the vector part of the product:",
    orderHeading: ["Multiplication is not commutative: ", QAQB, " and ", QBQA],
    orderLabel: "The products q_a q_b and q_b q_a compared",
    orderExplanation: [
      "Both products have the same scalar part; their vector parts differ by twice the cross product, ",
      { tex: "2(\\mathbf{a} \\times \\mathbf{b})" },
      ". So they are equal exactly when ",
      { tex: "\\mathbf{a} \\times \\mathbf{b} = \\mathbf{0}" },
      ", that is when the vectors ",
      A,
      " and ",
      B,
      " are parallel (or one of them is zero).",
    ],
    orderVerdict: (equal) =>
      equal
        ? [
            "Here ",
            { tex: "\\mathbf{a} \\times \\mathbf{b} = \\mathbf{0}" },
            ", so ",
            { tex: "q_a q_b = q_b q_a" },
            ".",
          ]
        : [
            "Here ",
            { tex: "\\mathbf{a} \\times \\mathbf{b} \\neq \\mathbf{0}" },
            " (the vectors are not parallel), so ",
            { tex: "q_a q_b \\neq q_b q_a" },
            ".",
          ],
    matrixHeading: ["The matrix form: ", { tex: "L(q_a)\\, q_b" }],
    matrixLabel: "The product as a 4 × 4 matrix times a vector",
    matrixSame: ["The result is the same quaternion as ", QAQB, " above."],
    matrixDifferent: ["The result differs from ", QAQB, " (rounding error)."],
    linearHeading: "Sum, difference and scalar multiple",
    linearLabel: "Sum, difference and scalar multiple",
    overflow: "The result is beyond the range of floating-point numbers, so the last valid result is shown.",
    readout: (r) =>
      `q_a = ${plainQ(r.qa)}, q_b = ${plainQ(r.qb)}. ` +
      `q_a q_b = ${plainQ(r.ab)}, q_b q_a = ${plainQ(r.ba)}; ` +
      `their difference q_a q_b − q_b q_a = ${plainQ(r.difference)} = [0, 2(a × b)]. ` +
      `q_a + q_b = ${plainQ(r.sum)}, q_a − q_b = ${plainQ(r.diff)}, ${plainNum(r.lambda)} q_a = ${plainQ(r.scaled)}.`,
  },
};
