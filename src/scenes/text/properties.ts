/** The words of the properties figure (src/scenes/properties.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";
import type { Rich } from "../../ui/calculator";
import { plainEq, plainNum, plainQ } from "../calculator";
import type { Check, PropertiesResult } from "../properties";

export interface PropertiesText {
  labelA: Rich;
  labelB: Rich;
  notationHint: string;
  ownHeading: string;
  ownLabel: string;
  normalizedUndefined: Rich;
  inverseUndefined: Rich;
  pure: (pure: boolean, s: string) => Rich;
  vectorPart: Rich;
  vectorPartLabel: string;
  unit: (unit: boolean, pure: boolean, normRelation: string) => Rich;
  unitNote: Rich;
  checksHeading: Rich;
  checkLabel: (formula: string) => string;
  equal: string;
  notEqual: string;
  notDefined: string;
  inverseProductUndefined: Rich;
  counterHeading: string;
  counterLabel: string;
  counter: (differ: boolean) => Rich;
  overflow: string;
  readout: (r: PropertiesResult, holding: string[], failing: string[], undefinedChecks: string[]) => string;
}

export const CHECK_PLAIN: Record<Check, string> = {
  qqConj: "q q* = q* q = |q|²",
  conjProduct: "(q_a q_b)* = q_b* q_a*",
  normProduct: "|q_a q_b| = |q_a| |q_b|",
  inverseProduct: "(q_a q_b)⁻¹ = q_b⁻¹ q_a⁻¹",
};

const Q = { tex: "q" };
const V_HAT = { tex: "[0,\\ \\hat{\\mathbf{v}}]" };
const UNIT_V_HAT = { tex: "\\lVert \\hat{\\mathbf{v}} \\rVert = 1" };
const NORM_ONE = { tex: "|q| = 1" };
const NOT_CONJ = { tex: "(q_a q_b)^* \\neq q_a^* q_b^*" };
const EQ_CONJ = { tex: "(q_a q_b)^* = q_a^* q_b^*" };
const CROSS_ZERO = { tex: "\\mathbf{a} \\times \\mathbf{b} = \\mathbf{0}" };

/** `relation` is "= 2" or "\\approx 5.745": the norm as shown, then why q is not unit. */
const normTexOf = (relation: string): string => `|q| ${relation} \\neq 1`;

export const TEXT: Bilingual<PropertiesText> = {
  pl: {
    labelA: ["Kwaternion ", Q, " (", { tex: "= q_a" }, ")"],
    labelB: ["Drugi kwaternion ", { tex: "q_b" }],
    notationHint:
      "Zapis jak na wykładzie: [s, xi + yj + zk], np. [2, -2i + 3j - 4k]; można też wpisać cztery liczby [s, x, y, z], ułamki (1/2) i pierwiastki (√2). Kwaternion zerowy to [0, 0].",
    ownHeading: "Kwaternion sprzężony, norma, kwaternion znormalizowany i kwaternion odwrotny",
    ownLabel: "Obliczenia dla kwaternionu q",
    normalizedUndefined: [
      "Kwaternion znormalizowany nie jest określony: ",
      { tex: "|q| = 0" },
      ", a przez zero dzielić nie można. Kwaternion zerowy nie ma kierunku.",
    ],
    inverseUndefined: [
      "Kwaternion odwrotny nie jest określony: ",
      { tex: "|q|^2 = 0" },
      ". Kwaternion zerowy nie ma odwrotności, bo ",
      { tex: "q p = 0" },
      " dla każdego ",
      { tex: "p" },
      ", a nigdy 1.",
    ],
    pure: (pure, s) =>
      pure
        ? [Q, " jest czystym kwaternionem: ", { tex: "s = 0" }, "."]
        : [Q, " nie jest czystym kwaternionem: ", { tex: `s = ${s} \\neq 0` }, "."],
    vectorPart: [
      "Część wektorowa ",
      Q,
      " jako czysty kwaternion: długość wektora razy kwaternion ",
      V_HAT,
      ", gdzie ",
      UNIT_V_HAT,
      ".",
    ],
    vectorPartLabel: "Czysty kwaternion [0, v] jako długość razy [0, v̂]",
    unit: (unit, pure, normRelation) =>
      unit
        ? pure
          ? [
              NORM_ONE,
              " i ",
              { tex: "s = 0" },
              ": ",
              Q,
              " jest czystym kwaternionem jednostkowym, czyli ma właśnie postać ",
              V_HAT,
              " ze slajdów.",
            ]
          : [
              NORM_ONE,
              ": ",
              Q,
              " jest kwaternionem jednostkowym (ale nie czystym, bo ",
              { tex: "s \\neq 0" },
              ").",
            ]
        : [{ tex: normTexOf(normRelation) }, ": ", Q, " nie jest kwaternionem jednostkowym."],
    unitNote: [
      "Na slajdach kwaternionem jednostkowym nazwano kwaternion ",
      V_HAT,
      ", gdzie ",
      UNIT_V_HAT,
      ". Ściślej jest to czysty kwaternion jednostkowy: jednostkowy jest każdy kwaternion o normie ",
      NORM_ONE,
      ", także taki z ",
      { tex: "s \\neq 0" },
      ", na przykład kwaterniony obrotu z dalszej części wykładu.",
    ],
    checksHeading: ["Własności z wykładu, sprawdzone na liczbach (", { tex: "q_a = q" }, ")"],
    checkLabel: (formula) => `Sprawdzenie: ${formula}`,
    equal: "równe",
    notEqual: "różne (błąd zaokrągleń)",
    notDefined: "Nieokreślone.",
    inverseProductUndefined: [
      "Nie da się tego tu sprawdzić: ",
      { tex: "q_a" },
      " lub ",
      { tex: "q_b" },
      " jest kwaternionem zerowym, a wtedy ani on, ani iloczyn ",
      { tex: "q_a q_b" },
      " nie ma odwrotności.",
    ],
    counterHeading: "Kontrprzykład: kolejność czynników trzeba odwrócić",
    counterLabel: "Porównanie (q_a q_b)* z q_a* q_b*",
    counter: (differ) =>
      differ
        ? [NOT_CONJ, ": bez odwrócenia kolejności czynników równość nie zachodzi."]
        : [
            "Tutaj wyjątkowo ",
            EQ_CONJ,
            ", bo wektory ",
            { tex: "\\mathbf{a}" },
            " i ",
            { tex: "\\mathbf{b}" },
            " są równoległe lub któryś z nich jest zerowy (",
            CROSS_ZERO,
            "); w ogólności te kwaterniony są różne.",
          ],
    overflow: "Wynik wychodzi poza zakres liczb zmiennoprzecinkowych, więc pokazano ostatni poprawny wynik.",
    readout: (r, holding, failing, undefinedChecks) =>
      [
        `q = ${plainQ(r.qa)}: q* = ${plainQ(r.conjugate)}, |q| ${plainEq(r.norm)} ${plainNum(r.norm)}, ` +
          (r.normalized === undefined || r.inverse === undefined
            ? "kwaternion znormalizowany i kwaternion odwrotny nie są określone (kwaternion zerowy)."
            : `q/|q| ${plainEq(...r.normalized.toArray())} ${plainQ(r.normalized)}, q⁻¹ ${plainEq(...r.inverse.toArray())} ${plainQ(r.inverse)}.`),
        `q ${r.pure ? "jest" : "nie jest"} czystym kwaternionem i ${r.unit ? "jest" : "nie jest"} kwaternionem jednostkowym.`,
        `Dla q_b = ${plainQ(r.qb)}`,
        holding.length === 0
          ? ""
          : `${holding.length === 1 ? "spełniona jest własność" : "spełnione są własności"} ${holding.join("; ")}.`,
        failing.length > 0 ? `Różne przez zaokrąglenia: ${failing.join("; ")}.` : "",
        undefinedChecks.length > 0 ? `Nieokreślone: ${undefinedChecks.join("; ")}.` : "",
        !r.conjOrderMatters ? "Tutaj także (q_a q_b)* = q_a* q_b*." : "Natomiast (q_a q_b)* ≠ q_a* q_b*.",
      ]
        .filter((part) => part !== "")
        .join(" "),
  },
  en: {
    labelA: ["Quaternion ", Q, " (", { tex: "= q_a" }, ")"],
    labelB: ["Second quaternion ", { tex: "q_b" }],
    notationHint:
      "In the lecture's notation: [s, xi + yj + zk], e.g. [2, -2i + 3j - 4k]; four numbers [s, x, y, z], fractions (1/2) and roots (√2) work too. The zero quaternion is [0, 0].",
    ownHeading: "Conjugate, norm, normalised quaternion and inverse",
    ownLabel: "Computations for the quaternion q",
    normalizedUndefined: [
      "The normalised quaternion is not defined: ",
      { tex: "|q| = 0" },
      ", and there is no dividing by zero. The zero quaternion has no direction.",
    ],
    inverseUndefined: [
      "The inverse is not defined: ",
      { tex: "|q|^2 = 0" },
      ". The zero quaternion has no inverse, since ",
      { tex: "q p = 0" },
      " for every ",
      { tex: "p" },
      ", never 1.",
    ],
    pure: (pure, s) =>
      pure
        ? [Q, " is a pure quaternion: ", { tex: "s = 0" }, "."]
        : [Q, " is not a pure quaternion: ", { tex: `s = ${s} \\neq 0` }, "."],
    vectorPart: [
      "The vector part of ",
      Q,
      " as a pure quaternion: the length of the vector times ",
      V_HAT,
      ", with ",
      UNIT_V_HAT,
      ".",
    ],
    vectorPartLabel: "The pure quaternion [0, v] as a length times [0, v̂]",
    unit: (unit, pure, normRelation) =>
      unit
        ? pure
          ? [
              NORM_ONE,
              " and ",
              { tex: "s = 0" },
              ": ",
              Q,
              " is a pure unit quaternion, exactly the form ",
              V_HAT,
              " of the slides.",
            ]
          : [
              NORM_ONE,
              ": ",
              Q,
              " is a unit quaternion (but not a pure one, since ",
              { tex: "s \\neq 0" },
              ").",
            ]
        : [{ tex: normTexOf(normRelation) }, ": ", Q, " is not a unit quaternion."],
    unitNote: [
      "The slides call the quaternion ",
      V_HAT,
      " with ",
      UNIT_V_HAT,
      " a unit quaternion (kwaternion jednostkowy). Strictly, that is a pure unit quaternion: a unit quaternion is any quaternion with ",
      NORM_ONE,
      ", including ones with ",
      { tex: "s \\neq 0" },
      ", such as the rotation quaternions later in the lecture.",
    ],
    checksHeading: ["The lecture's properties, checked on the numbers (", { tex: "q_a = q" }, ")"],
    checkLabel: (formula) => `Check: ${formula}`,
    equal: "equal",
    notEqual: "different (rounding error)",
    notDefined: "Not defined.",
    inverseProductUndefined: [
      "This cannot be checked here: ",
      { tex: "q_a" },
      " or ",
      { tex: "q_b" },
      " is the zero quaternion, and then neither it nor the product ",
      { tex: "q_a q_b" },
      " has an inverse.",
    ],
    counterHeading: "A counter-example: the order of the factors must be reversed",
    counterLabel: "(q_a q_b)* compared with q_a* q_b*",
    counter: (differ) =>
      differ
        ? [NOT_CONJ, ": without reversing the order of the factors the equation fails."]
        : [
            "Here, exceptionally, ",
            EQ_CONJ,
            ", because the vectors ",
            { tex: "\\mathbf{a}" },
            " and ",
            { tex: "\\mathbf{b}" },
            " are parallel or one of them is zero (",
            CROSS_ZERO,
            "); in general the two differ.",
          ],
    overflow: "The result is beyond the range of floating-point numbers, so the last valid result is shown.",
    readout: (r, holding, failing, undefinedChecks) =>
      [
        `q = ${plainQ(r.qa)}: q* = ${plainQ(r.conjugate)}, |q| ${plainEq(r.norm)} ${plainNum(r.norm)}, ` +
          (r.normalized === undefined || r.inverse === undefined
            ? "the normalised quaternion and the inverse are not defined (the zero quaternion)."
            : `q/|q| ${plainEq(...r.normalized.toArray())} ${plainQ(r.normalized)}, q⁻¹ ${plainEq(...r.inverse.toArray())} ${plainQ(r.inverse)}.`),
        `q is ${r.pure ? "" : "not "}a pure quaternion and ${r.unit ? "" : "not "}a unit quaternion.`,
        `With q_b = ${plainQ(r.qb)}:`,
        holding.length === 0
          ? ""
          : `${holding.length === 1 ? "the property" : "the properties"} ${holding.join("; ")} ${holding.length === 1 ? "holds" : "hold"}.`,
        failing.length > 0 ? `Different by rounding: ${failing.join("; ")}.` : "",
        undefinedChecks.length > 0 ? `Not defined: ${undefinedChecks.join("; ")}.` : "",
        !r.conjOrderMatters ? "Here also (q_a q_b)* = q_a* q_b*." : "But (q_a q_b)* ≠ q_a* q_b*.",
      ]
        .filter((part) => part !== "")
        .join(" "),
  },
};
