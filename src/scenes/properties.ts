/**
 * Conjugate, norm, normalised form and inverse (lecture rows 10–15) of a typed quaternion q,
 * whether q is pure or unit, and every property the slides state checked on the numbers of q
 * and a second quaternion q_b, with both sides shown; plus the counter-example
 * (q_a q_b)* ≠ q_a* q_b* that shows why the order has to be reversed.
 *
 * The zero quaternion is valid input: its norm is 0, and its normalised form and inverse are
 * shown as not defined, with the reason. All values come from the quaternion module.
 */
import "../ui/controls.css";
import "./calculators.css";
import { describeError } from "../i18n/errors";
import type { Bilingual, Lang } from "../i18n/lang";
import { Quaternion, QuaternionError } from "../math/quaternion";
import { dot3, norm3, scale3, type Vec3 } from "../math/vec3";
import {
  formulaSlot,
  inlineTex,
  mathBox,
  plainOf,
  type Rich,
  readoutElement,
  relabel,
  richText,
  section,
  setTex,
  type TextField,
  textQuaternionField,
  verdictElement,
} from "../ui/calculator";
import { el } from "../ui/controls";
import {
  isRounded,
  isRoundedTo,
  plainNum,
  plainQ,
  requireFinite,
  texFactor,
  texNum,
  texQ,
  texVec,
} from "./calculator";
import type { SceneDefinition, SceneInstance } from "./scene";

export interface PropertiesState {
  /** q = q_a in the lecture's notation. */
  a: string;
  /** q_b, the second factor of the two-quaternion properties. */
  b: string;
}

/** The slides' worked example (lecture row 6): instructive because neither is pure nor unit. */
const LECTURE_A = new Quaternion(2, -2, 3, -4);
const LECTURE_B = new Quaternion(1, -2, 5, -6);

/** Products and inverses round in the last bits; 1e-9 relative is far above that and far below 0.001. */
const EPS = 1e-9;

function closeNumbers(a: number, b: number): boolean {
  return Math.abs(a - b) <= EPS * Math.max(1, Math.abs(a), Math.abs(b));
}

interface PropertiesResult {
  qa: Quaternion;
  qb: Quaternion;
  conjugate: Quaternion;
  /** s² + ‖v‖², the radicand of the norm. */
  normSquared: number;
  normSquaredB: number;
  normSquaredAB: number;
  norm: number;
  vectorNorm: number;
  /** v̂ = v/‖v‖; undefined when v = 0. */
  direction: Vec3 | undefined;
  /** undefined for the zero quaternion, which has neither. */
  normalized: Quaternion | undefined;
  inverse: Quaternion | undefined;
  pure: boolean;
  unit: boolean;
  qqConj: Quaternion;
  qConjQ: Quaternion;
  ab: Quaternion;
  abConj: Quaternion;
  bConjAConj: Quaternion;
  aConjBConj: Quaternion;
  normAB: number;
  normA: number;
  normB: number;
  abInverse: Quaternion | undefined;
  bInvAInv: Quaternion | undefined;
}

/** s² + ‖v‖² as the slide writes it under the root (it may overflow: compute checks). */
function squaredNorm(q: Quaternion): number {
  return q.s * q.s + dot3(q.vector, q.vector);
}

/** Everything the figure shows; throws QuaternionError if any of it overflows. */
function compute(qa: Quaternion, qb: Quaternion): PropertiesResult {
  const v = qa.vector;
  const normSquared = squaredNorm(qa);
  const norm = qa.norm();
  const vectorNorm = norm3(v);
  const normA = norm;
  const normB = qb.norm();
  const ab = qa.mul(qb);
  const normSquaredB = squaredNorm(qb);
  const normSquaredAB = squaredNorm(ab);
  requireFinite("norm", normSquared, normSquaredB, normSquaredAB, normA * normB);
  const zeroA = norm === 0;
  const zeroB = normB === 0;
  return {
    qa,
    qb,
    conjugate: qa.conjugate(),
    normSquared,
    normSquaredB,
    normSquaredAB,
    norm,
    vectorNorm,
    direction: vectorNorm === 0 ? undefined : scale3(v, 1 / vectorNorm),
    normalized: zeroA ? undefined : qa.normalize(),
    inverse: zeroA ? undefined : qa.inverse(),
    pure: qa.s === 0,
    unit: closeNumbers(norm, 1),
    qqConj: qa.mul(qa.conjugate()),
    qConjQ: qa.conjugate().mul(qa),
    ab,
    abConj: ab.conjugate(),
    bConjAConj: qb.conjugate().mul(qa.conjugate()),
    aConjBConj: qa.conjugate().mul(qb.conjugate()),
    normAB: ab.norm(),
    normA,
    normB,
    abInverse: zeroA || zeroB ? undefined : ab.inverse(),
    bInvAInv: zeroA || zeroB ? undefined : qb.inverse().mul(qa.inverse()),
  };
}

/** The checks the slides state, each true, false, or undefined when it cannot be formed. */
type Check = "qqConj" | "conjProduct" | "normProduct" | "inverseProduct";
const CHECKS: readonly Check[] = ["qqConj", "conjProduct", "normProduct", "inverseProduct"];

function checkHolds(check: Check, r: PropertiesResult): boolean | undefined {
  switch (check) {
    case "qqConj":
      return r.qqConj.equals(r.qConjQ, EPS) && r.qqConj.equals(new Quaternion(r.normSquared, 0, 0, 0), EPS);
    case "conjProduct":
      return r.abConj.equals(r.bConjAConj, EPS);
    case "normProduct":
      return closeNumbers(r.normAB, r.normA * r.normB);
    case "inverseProduct":
      return r.abInverse === undefined || r.bInvAInv === undefined
        ? undefined
        : r.abInverse.equals(r.bInvAInv, EPS);
  }
}

const CHECK_TEX: Record<Check, string> = {
  qqConj: "q q^* = q^* q = |q|^2",
  conjProduct: "(q_a q_b)^* = q_b^* q_a^*",
  normProduct: "|q_a q_b| = |q_a|\\,|q_b|",
  inverseProduct: "(q_a q_b)^{-1} = q_b^{-1} q_a^{-1}",
};

/** "=" when the shown numbers are exact, "≈" when they are rounded. */
function eq(...values: number[]): string {
  return isRounded(...values) ? "\\approx" : "=";
}

/** The same choice in plain text. */
function plainEq(...values: number[]): string {
  return isRounded(...values) ? "≈" : "=";
}

function qEq(q: Quaternion): string {
  return eq(...q.toArray());
}

interface PropertiesText {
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

const CHECK_PLAIN: Record<Check, string> = {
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

const TEXT: Bilingual<PropertiesText> = {
  pl: {
    labelA: ["Kwaternion ", Q, " (", { tex: "= q_a" }, ")"],
    labelB: ["Drugi kwaternion ", { tex: "q_b" }],
    notationHint:
      "Zapis jak na wykładzie: [s, xi + yj + zk], np. [2, -2i + 3j - 4k]. Kwaternion zerowy to [0, 0].",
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
        r.abConj.equals(r.aConjBConj, EPS)
          ? "Tutaj także (q_a q_b)* = q_a* q_b*."
          : "Natomiast (q_a q_b)* ≠ q_a* q_b*.",
      ]
        .filter((part) => part !== "")
        .join(" "),
  },
  en: {
    labelA: ["Quaternion ", Q, " (", { tex: "= q_a" }, ")"],
    labelB: ["Second quaternion ", { tex: "q_b" }],
    notationHint:
      "In the lecture's notation: [s, xi + yj + zk], e.g. [2, -2i + 3j - 4k]. The zero quaternion is [0, 0].",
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
        r.abConj.equals(r.aConjBConj, EPS)
          ? "Here also (q_a q_b)* = q_a* q_b*."
          : "But (q_a q_b)* ≠ q_a* q_b*.",
      ]
        .filter((part) => part !== "")
        .join(" "),
  },
};

function describeProperties(r: PropertiesResult, lang: Lang): string {
  const holding: string[] = [];
  const failing: string[] = [];
  const undefinedChecks: string[] = [];
  for (const check of CHECKS) {
    const holds = checkHolds(check, r);
    (holds === undefined ? undefinedChecks : holds ? holding : failing).push(CHECK_PLAIN[check]);
  }
  return TEXT[lang].readout(r, holding, failing, undefinedChecks);
}

// ---- the TeX of each part, from the numbers ---------------------------------------------

function normTex(r: PropertiesResult): string {
  const squares = r.qa
    .toArray()
    .map((n) => `${texFactor(n)}^2`)
    .join(" + ");
  const root =
    r.norm === 0
      ? "= 0"
      : `${eq(r.normSquared)} \\sqrt{${texNum(r.normSquared)}} ${eq(r.norm)} ${texNum(r.norm)}`;
  return `\\begin{aligned} |q| &= \\sqrt{s^2 + \\lVert \\mathbf{v} \\rVert^2} = \\sqrt{${squares}} \\\\ &${root} \\end{aligned}`;
}

/** Inverses are small numbers: a fourth decimal keeps them readable. */
const INVERSE_DIGITS = 4;

function qEqTo(digits: number, q: Quaternion): string {
  return isRoundedTo(digits, ...q.toArray()) ? "\\approx" : "=";
}

/** Both sides of each check, one step a line so that phones scroll little. */
function checkTex(check: Check, r: PropertiesResult): string {
  switch (check) {
    case "qqConj":
      return (
        `\\begin{aligned} q q^* &= ${texQ(r.qa)}\\,${texQ(r.conjugate)} \\\\ &${qEq(r.qqConj)} ${texQ(r.qqConj)} \\\\[0.4em] ` +
        `q^* q &= ${texQ(r.conjugate)}\\,${texQ(r.qa)} \\\\ &${qEq(r.qConjQ)} ${texQ(r.qConjQ)} \\\\[0.4em] ` +
        `|q|^2 &${eq(r.normSquared)} ${texNum(r.normSquared)} \\end{aligned}`
      );
    case "conjProduct":
      return (
        `\\begin{aligned} (q_a q_b)^* &= ${texQ(r.ab)}^* \\\\ &${qEq(r.abConj)} ${texQ(r.abConj)} \\\\[0.4em] ` +
        `q_b^* q_a^* &= ${texQ(r.qb.conjugate())}\\,${texQ(r.conjugate)} \\\\ &${qEq(r.bConjAConj)} ${texQ(r.bConjAConj)} \\end{aligned}`
      );
    case "normProduct":
      return (
        `\\begin{aligned} |q_a q_b| &= |${texQ(r.ab)}| \\\\ &${eq(r.normAB)} ${texNum(r.normAB)} \\\\[0.4em] ` +
        `|q_a|\\,|q_b| &${eq(r.normA, r.normB)} ${texNum(r.normA)} \\cdot ${texNum(r.normB)} \\\\ &${eq(r.normA * r.normB)} ${texNum(r.normA * r.normB)} \\end{aligned}`
      );
    case "inverseProduct": {
      if (r.abInverse === undefined || r.bInvAInv === undefined) {
        return `q_a = ${texQ(r.qa)},\\quad q_b = ${texQ(r.qb)}`;
      }
      const d = INVERSE_DIGITS;
      return (
        `\\begin{aligned} (q_a q_b)^{-1} &= \\frac{(q_a q_b)^*}{|q_a q_b|^2} = \\frac{${texQ(r.abConj)}}{${texNum(r.normSquaredAB)}} \\\\ ` +
        `&${qEqTo(d, r.abInverse)} ${texQ(r.abInverse, d)} \\\\[0.4em] ` +
        `q_b^{-1} q_a^{-1} &= \\frac{${texQ(r.qb.conjugate())}}{${texNum(r.normSquaredB)}}\\,\\frac{${texQ(r.conjugate)}}{${texNum(r.normSquared)}} \\\\ ` +
        `&${qEqTo(d, r.bInvAInv)} ${texQ(r.bInvAInv, d)} \\end{aligned}`
      );
    }
  }
}

// ---- the scene --------------------------------------------------------------------------

/** Where a refused value's reason is shown: the field whose change caused it. */
type ErrorTarget = Pick<TextField<unknown>, "showError">;

export const propertiesScene: SceneDefinition<PropertiesState> = {
  id: "properties",
  usesWebGL: false,
  defaultState: () => ({ a: LECTURE_A.toString(), b: LECTURE_B.toString() }),
  create(container, initial, context): SceneInstance<PropertiesState> {
    const lang: Lang = context.lang;
    const t = TEXT[lang];
    let result = compute(LECTURE_A, LECTURE_B);
    let disposed = false;
    let dirty = true;

    const message = (error: unknown): string =>
      error instanceof QuaternionError && error.code === "non-finite"
        ? `${t.overflow} ${describeError(error, lang)}`
        : describeError(error, lang);

    function commit(
      qa: Quaternion,
      qb: Quaternion,
      sources: readonly ErrorTarget[],
      byReader: boolean,
    ): void {
      if (disposed) return;
      try {
        result = compute(qa, qb);
      } catch (error) {
        for (const source of sources) source.showError(message(error));
        return;
      }
      dirty = true;
      draw();
      if (byReader) context.onStateChange?.(getState());
    }

    const fieldA = textQuaternionField({
      label: plainOf(t.labelA),
      value: LECTURE_A,
      lang,
      onValid: (q) => commit(q, result.qb, [fieldA], true),
    });
    const fieldB = textQuaternionField({
      label: plainOf(t.labelB),
      value: LECTURE_B,
      lang,
      onValid: (q) => commit(result.qa, q, [fieldB], true),
    });

    const conjugateFormula = formulaSlot();
    const normFormula = formulaSlot();
    const normalizedFormula = formulaSlot();
    const normalizedNote = richText("p", t.normalizedUndefined, "calc-undefined");
    const inverseFormula = formulaSlot();
    const inverseNote = richText("p", t.inverseUndefined, "calc-undefined");
    const pureText = el("p", { class: "calc-fact" });
    const vectorPartText = richText("p", t.vectorPart);
    const vectorPartFormula = formulaSlot();
    const unitText = el("p", { class: "calc-fact" });
    const unitNote = richText("p", t.unitNote, "calc-note");

    const checkParts = new Map<Check, { formula: HTMLElement; verdict: HTMLElement }>();
    const checkItems = CHECKS.map((check) => {
      const formula = formulaSlot();
      const verdict = el("p", { class: "calc-verdict" });
      checkParts.set(check, { formula, verdict });
      return el(
        "li",
        { class: "check" },
        el("p", { class: "check-title" }, inlineTex(CHECK_TEX[check])),
        mathBox(t.checkLabel(CHECK_PLAIN[check]), formula),
        verdict,
      );
    });
    const counterFormula = formulaSlot();
    const counterVerdict = el("p", { class: "calc-verdict" });
    const readout = readoutElement();

    relabel(fieldA.element, t.labelA);
    relabel(fieldB.element, t.labelB);

    const root = el(
      "div",
      { class: "calc properties-scene", lang },
      el(
        "div",
        { class: "calc-controls" },
        fieldA.element,
        fieldB.element,
        el("p", { class: "calc-hint" }, t.notationHint),
      ),
      section(
        [t.ownHeading],
        mathBox(
          t.ownLabel,
          conjugateFormula,
          normFormula,
          normalizedFormula,
          normalizedNote,
          inverseFormula,
          inverseNote,
        ),
        pureText,
        vectorPartText,
        mathBox(t.vectorPartLabel, vectorPartFormula),
        unitText,
        unitNote,
      ),
      section(t.checksHeading, el("ul", { class: "check-list" }, ...checkItems)),
      section([t.counterHeading], mathBox(t.counterLabel, counterFormula), counterVerdict),
      readout,
    );
    container.replaceChildren(root);

    function draw(): void {
      const r = result;
      setTex(conjugateFormula, `q^* = [s,\\ -\\mathbf{v}] = ${texQ(r.conjugate)}`, true);
      setTex(normFormula, normTex(r), true);

      const n = texNum(r.norm);
      if (r.normalized === undefined) {
        setTex(normalizedFormula, `q' = \\frac{q}{|q|} = \\frac{${texQ(r.qa)}}{0}`, true);
        normalizedNote.hidden = false;
      } else {
        setTex(
          normalizedFormula,
          `\\begin{aligned} q' &= \\frac{q}{|q|} = \\frac{${texQ(r.qa)}}{${n}} \\\\ &${qEq(r.normalized)} ${texQ(r.normalized)} \\end{aligned}`,
          true,
        );
        normalizedNote.hidden = true;
      }
      if (r.inverse === undefined) {
        setTex(inverseFormula, `q^{-1} = \\frac{q^*}{|q|^2} = \\frac{${texQ(r.conjugate)}}{0}`, true);
        inverseNote.hidden = false;
      } else {
        setTex(
          inverseFormula,
          `\\begin{aligned} q^{-1} &= \\frac{q^*}{|q|^2} = \\frac{${texQ(r.conjugate)}}{${texNum(r.normSquared)}} \\\\ &${qEq(r.inverse)} ${texQ(r.inverse)} \\end{aligned}`,
          true,
        );
        inverseNote.hidden = true;
      }

      pureText.replaceChildren(richText("span", t.pure(r.pure, texNum(r.qa.s))));
      if (r.direction === undefined) {
        setTex(vectorPartFormula, `[0,\\ \\mathbf{v}] = [0,\\ 0] \\quad (\\mathbf{v} = \\mathbf{0})`, true);
      } else {
        setTex(
          vectorPartFormula,
          `[0,\\ \\mathbf{v}] = \\lVert \\mathbf{v} \\rVert\\,[0,\\ \\hat{\\mathbf{v}}] ${eq(r.vectorNorm, ...r.direction)} ` +
            `${texNum(r.vectorNorm)}\\,[0,\\ ${texVec(r.direction)}]`,
          true,
        );
      }
      unitText.replaceChildren(richText("span", t.unit(r.unit, r.pure, `${eq(r.norm)} ${texNum(r.norm)}`)));

      for (const check of CHECKS) {
        const parts = checkParts.get(check);
        if (parts === undefined) continue;
        setTex(parts.formula, checkTex(check, r), true);
        const holds = checkHolds(check, r);
        if (holds === undefined) {
          parts.verdict.replaceChildren(
            richText("span", [`${t.notDefined} `, ...t.inverseProductUndefined], "verdict verdict-undefined"),
          );
        } else {
          parts.verdict.replaceChildren(verdictElement(holds, t.equal, t.notEqual));
        }
      }

      const differ = !r.abConj.equals(r.aConjBConj, EPS);
      setTex(
        counterFormula,
        `\\begin{aligned} (q_a q_b)^* &${qEq(r.abConj)} ${texQ(r.abConj)} \\\\[0.4em] ` +
          `q_a^* q_b^* &= ${texQ(r.conjugate)}\\,${texQ(r.qb.conjugate())} \\\\ &${qEq(r.aConjBConj)} ${texQ(r.aConjBConj)} \\\\[0.4em] ` +
          `(q_a q_b)^* &${differ ? "\\neq" : "="} q_a^* q_b^* \\end{aligned}`,
        true,
      );
      counterVerdict.replaceChildren(richText("span", t.counter(differ)));
      readout.textContent = describeProperties(r, lang);
      dirty = false;
    }

    function getState(): PropertiesState {
      return { a: result.qa.toString(), b: result.qb.toString() };
    }

    /** A patch from outside (a URL): shown in the fields as if typed, refused the same way. */
    function apply(patch: Partial<PropertiesState>): void {
      if (disposed) return;
      let { qa, qb } = result;
      const sources: ErrorTarget[] = [];
      if (patch.a !== undefined) {
        const q = fieldA.showText(String(patch.a));
        if (q !== undefined) {
          qa = q;
          sources.push(fieldA);
        }
      }
      if (patch.b !== undefined) {
        const q = fieldB.showText(String(patch.b));
        if (q !== undefined) {
          qb = q;
          sources.push(fieldB);
        }
      }
      if (sources.length > 0) commit(qa, qb, sources, false);
    }

    apply(initial);
    if (dirty) draw();

    return {
      setState: apply,
      getState,
      describe: () => describeProperties(result, lang),
      render() {
        if (dirty && !disposed) draw();
      },
      dispose() {
        disposed = true;
        container.replaceChildren();
      },
    };
  },
};
