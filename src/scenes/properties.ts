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
import type { Lang } from "../i18n/lang";
import { Quaternion, QuaternionError } from "../math/quaternion";
import { dot3, norm3, scale3, type Vec3 } from "../math/vec3";
import {
  formulaSlot,
  inlineTex,
  mathBox,
  plainOf,
  readoutElement,
  relabel,
  richText,
  section,
  setTex,
  type TextField,
  textQuaternionField,
  verdictElement,
} from "../ui/calculator";
import { el } from "../ui/dom";
import { isRounded, isRoundedTo, requireFinite, texFactor, texNum, texQ, texTerms } from "./calculator";
import type { SceneDefinition, SceneInstance } from "./scene";
import { CHECK_PLAIN, TEXT } from "./text/properties";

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

export interface PropertiesResult {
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
  /** (q_a q_b)* differs from q_a* q_b* (to EPS): the order the conjugates take matters. */
  conjOrderMatters: boolean;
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
    conjOrderMatters: !ab.conjugate().equals(qa.conjugate().mul(qb.conjugate()), EPS),
    normAB: ab.norm(),
    normA,
    normB,
    abInverse: zeroA || zeroB ? undefined : ab.inverse(),
    bInvAInv: zeroA || zeroB ? undefined : qb.inverse().mul(qa.inverse()),
  };
}

/** The checks the slides state, each true, false, or undefined when it cannot be formed. */
export type Check = "qqConj" | "conjProduct" | "normProduct" | "inverseProduct";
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
function qEq(q: Quaternion): string {
  return eq(...q.toArray());
}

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
            `${texNum(r.vectorNorm)}\\,[0,\\ ${texTerms(r.direction)}]`,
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

      const differ = r.conjOrderMatters;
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
