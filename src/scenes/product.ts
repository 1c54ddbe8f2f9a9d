/**
 * The product calculator (lecture rows 5–9). Two quaternions typed in the lecture's notation,
 * prefilled with the slides' worked example; the product written out term by term exactly as
 * on the slide, q_a q_b beside q_b q_a with their difference 2(a × b), the 4×4 matrix form
 * L(q_a)·q_b, and the sum, difference and scalar multiple.
 *
 * Every value comes from the quaternion module (mul, add, sub, scale, leftMatrix) or from its
 * vector pieces (dot3, cross3, scale3). A value that would overflow keeps the last valid result
 * on screen and says why next to the field that caused it.
 */
import "../ui/controls.css";
import "./calculators.css";
import { describeError } from "../i18n/errors";
import type { Lang } from "../i18n/lang";
import { Quaternion, QuaternionError } from "../math/quaternion";
import { cross3, dot3, scale3, type Vec3 } from "../math/vec3";
import {
  formulaSlot,
  mathBox,
  numberField,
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
import { renderTex, type TexColour, texColour } from "../ui/tex";
import { requireFinite, texFactor, texNum, texQ, texTerms } from "./calculator";
import type { SceneDefinition, SceneInstance } from "./scene";
import { TEXT } from "./text/product";

export interface ProductState {
  /** q_a in the lecture's notation, e.g. "[2, -2i + 3j - 4k]". */
  a: string;
  /** q_b in the lecture's notation. */
  b: string;
  /** λ of the scalar multiple λ q_a. */
  lambda: number;
}

/** The slides' worked example (lecture row 6). */
const LECTURE_A = new Quaternion(2, -2, 3, -4);
const LECTURE_B = new Quaternion(1, -2, 5, -6);

/**
 * One colour per term of [s_a s_b − a·b, s_a b + s_b a + a × b]: Okabe–Ito hues, darkened on a
 * light page and lightened on a dark one (base.css), so that text in them keeps at least 4.5:1
 * contrast on the page. Each term is also labelled.
 */
const TERM_COLOUR = {
  scalar: "term-scalar",
  saB: "term-sab",
  sbA: "term-sba",
  cross: "term-cross",
} as const satisfies Record<string, TexColour>;
export type Term = keyof typeof TERM_COLOUR;
const TERMS: readonly Term[] = ["scalar", "saB", "sbA", "cross"];

const TERM_TEX: Record<Term, string> = {
  scalar: "s_a s_b - \\mathbf{a} \\cdot \\mathbf{b}",
  saB: "s_a \\mathbf{b}",
  sbA: "s_b \\mathbf{a}",
  cross: "\\mathbf{a} \\times \\mathbf{b}",
};

function coloured(term: Term, tex: string): string {
  return texColour(TERM_COLOUR[term], tex);
}

/** A coloured piece of the expansion with its name under a brace, so colour is not the only cue. */
function braced(term: Term, tex: string, label = TERM_TEX[term]): string {
  return coloured(term, `\\underbrace{${tex}}_{\\textstyle \\small ${label}}`);
}

export interface ProductResult {
  qa: Quaternion;
  qb: Quaternion;
  lambda: number;
  /** s_a s_b */
  scalars: number;
  /** a·b */
  dot: number;
  saB: Vec3;
  sbA: Vec3;
  cross: Vec3;
  ab: Quaternion;
  ba: Quaternion;
  /** q_a q_b − q_b q_a */
  difference: Quaternion;
  twiceCross: Vec3;
  matrix: number[];
  matrixProduct: Quaternion;
  sum: Quaternion;
  diff: Quaternion;
  scaled: Quaternion;
}

/** Everything the figure shows; throws QuaternionError if any of it overflows. */
function compute(qa: Quaternion, qb: Quaternion, lambda: number): ProductResult {
  const a = qa.vector;
  const b = qb.vector;
  const scalars = qa.s * qb.s;
  const dot = dot3(a, b);
  const saB = scale3(b, qa.s);
  const sbA = scale3(a, qb.s);
  const cross = cross3(a, b);
  const twiceCross = scale3(cross, 2);
  requireFinite("product", scalars, dot, ...saB, ...sbA, ...cross, ...twiceCross);
  const ab = qa.mul(qb);
  const ba = qb.mul(qa);
  const matrix = qa.leftMatrix();
  const column = qb.toArray();
  // The matrix form computed as a matrix: row r of L(q_a) times the column (s_b, x_b, y_b, z_b)ᵀ.
  const rows = [0, 1, 2, 3].map((r) => column.reduce((sum, value, c) => sum + matrix[4 * r + c] * value, 0));
  return {
    qa,
    qb,
    lambda,
    scalars,
    dot,
    saB,
    sbA,
    cross,
    ab,
    ba,
    difference: ab.sub(ba),
    twiceCross,
    matrix,
    matrixProduct: Quaternion.fromArray(rows),
    sum: qa.add(qb),
    diff: qa.sub(qb),
    scaled: qa.scale(lambda),
  };
}

// ---- the TeX of each part, from the numbers ---------------------------------------------

/** The slide's layout of q_a q_b, with the numbers of this product and each term coloured. */
function expansionTex(r: ProductResult): string {
  const [xa, ya, za] = r.qa.vector;
  const [xb, yb, zb] = r.qb.vector;
  const f = texFactor;
  const dotTex = `${f(xa)} \\cdot ${f(xb)} + ${f(ya)} \\cdot ${f(yb)} + ${f(za)} \\cdot ${f(zb)}`;
  const scalar = braced("scalar", `${f(r.qa.s)} \\cdot ${f(r.qb.s)} - (${dotTex})`);
  const saB = braced("saB", `${f(r.qa.s)}(${texTerms(r.qb.vector)})`);
  const sbA = braced("sbA", `${f(r.qb.s)}(${texTerms(r.qa.vector)})`);
  // a × b as the slide writes it: (y_a z_b − z_a y_b)i − (x_a z_b − z_a x_b)j + (x_a y_b − y_a x_b)k
  const crossI = braced(
    "cross",
    `(${f(ya)} \\cdot ${f(zb)} - ${f(za)} \\cdot ${f(yb)})i`,
    "(\\mathbf{a} \\times \\mathbf{b})_x",
  );
  const crossJK = braced(
    "cross",
    `- (${f(xa)} \\cdot ${f(zb)} - ${f(za)} \\cdot ${f(xb)})j + (${f(xa)} \\cdot ${f(yb)} - ${f(ya)} \\cdot ${f(xb)})k`,
    "(\\mathbf{a} \\times \\mathbf{b})_y,\\ (\\mathbf{a} \\times \\mathbf{b})_z",
  );
  const sumLine =
    `[${coloured("scalar", texNum(r.ab.s))},\\ ` +
    `${coloured("saB", `(${texTerms(r.saB)})`)} + ${coloured("sbA", `(${texTerms(r.sbA)})`)} + ${coloured("cross", `(${texTerms(r.cross)})`)}]`;
  return (
    `\\begin{aligned} q_a q_b &= [\\,${scalar},\\ ${saB} \\\\ ` +
    `&\\qquad + ${sbA} + ${crossI} \\\\ ` +
    `&\\qquad ${crossJK}\\,] \\\\ ` +
    `&= ${sumLine} \\\\ ` +
    `&= ${texQ(r.ab)} \\end{aligned}`
  );
}

/** The value of each term on its own, for the labelled list. */
function termTex(term: Term, r: ProductResult): string {
  switch (term) {
    case "scalar":
      return `${TERM_TEX.scalar} = ${texNum(r.scalars)} - ${texFactor(r.dot)} = ${texNum(r.ab.s)}`;
    case "saB":
      return `${TERM_TEX.saB} = ${texFactor(r.qa.s)}(${texTerms(r.qb.vector)}) = ${texTerms(r.saB)}`;
    case "sbA":
      return `${TERM_TEX.sbA} = ${texFactor(r.qb.s)}(${texTerms(r.qa.vector)}) = ${texTerms(r.sbA)}`;
    case "cross":
      return `${TERM_TEX.cross} = ${texTerms(r.cross)}`;
  }
}

function matrixTex(values: readonly number[], columns: number): string {
  const rows: string[] = [];
  for (let r = 0; r < values.length / columns; r++) {
    rows.push(
      values
        .slice(r * columns, (r + 1) * columns)
        .map(texNum)
        .join(" & "),
    );
  }
  return `\\begin{bmatrix} ${rows.join(" \\\\ ")} \\end{bmatrix}`;
}

/** (u ± v) per component, signed numbers in parentheses: `(-2 + (-2))i`. */
function componentwise(u: Quaternion, v: Quaternion, op: "+" | "-"): string {
  const [x, y, z] = u.vector.map((n, index) => `(${texNum(n)} ${op} ${texFactor(v.vector[index])})`);
  return `[${texNum(u.s)} ${op} ${texFactor(v.s)},\\ ${x}i + ${y}j + ${z}k]`;
}

/** Each operation on three lines (the rule, the numbers, the result) so phones scroll less. */
function linearTex(r: ProductResult): string {
  const l = texFactor(r.lambda);
  return (
    `\\begin{aligned} q_a + q_b &= [s_a + s_b,\\ \\mathbf{a} + \\mathbf{b}] \\\\ &= ${componentwise(r.qa, r.qb, "+")} \\\\ ` +
    `&= ${texQ(r.sum)} \\\\[0.6em] ` +
    `q_a - q_b &= [s_a - s_b,\\ \\mathbf{a} - \\mathbf{b}] \\\\ &= ${componentwise(r.qa, r.qb, "-")} \\\\ ` +
    `&= ${texQ(r.diff)} \\\\[0.6em] ` +
    `\\lambda q_a &= [\\lambda s_a,\\ \\lambda \\mathbf{a}] \\\\ &= [${l} \\cdot ${texFactor(r.qa.s)},\\ ${l}(${texTerms(r.qa.vector)})] \\\\ ` +
    `&= ${texQ(r.scaled)} \\end{aligned}`
  );
}

// ---- the scene --------------------------------------------------------------------------

/** Where a refused value's reason is shown: the field whose change caused it. */
type ErrorTarget = Pick<TextField<unknown>, "showError">;

export const productScene: SceneDefinition<ProductState> = {
  id: "product",
  usesWebGL: false,
  defaultState: () => ({ a: LECTURE_A.toString(), b: LECTURE_B.toString(), lambda: 2 }),
  create(container, initial, context): SceneInstance<ProductState> {
    const lang: Lang = context.lang;
    const t = TEXT[lang];
    let result = compute(LECTURE_A, LECTURE_B, 2);
    let disposed = false;
    let dirty = true;

    const message = (error: unknown): string =>
      error instanceof QuaternionError && error.code === "non-finite"
        ? `${t.overflow} ${describeError(error, lang)}`
        : describeError(error, lang);

    /** Accepts the new inputs only if everything they lead to is finite. */
    function commit(
      qa: Quaternion,
      qb: Quaternion,
      lambda: number,
      sources: readonly ErrorTarget[],
      byReader: boolean,
    ): void {
      if (disposed) return;
      try {
        result = compute(qa, qb, lambda);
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
      onValid: (q) => commit(q, result.qb, result.lambda, [fieldA], true),
    });
    const fieldB = textQuaternionField({
      label: plainOf(t.labelB),
      value: LECTURE_B,
      lang,
      onValid: (q) => commit(result.qa, q, result.lambda, [fieldB], true),
    });
    const fieldLambda = numberField({
      label: plainOf(t.labelLambda),
      value: 2,
      lang,
      onValid: (lambda) => commit(result.qa, result.qb, lambda, [fieldLambda], true),
    });

    relabel(fieldA.element, t.labelA);
    relabel(fieldB.element, t.labelB);
    relabel(fieldLambda.element, t.labelLambda);

    const generalFormula = formulaSlot();
    renderTex(
      generalFormula,
      `[s_a,\\ \\mathbf{a}][s_b,\\ \\mathbf{b}] = [${coloured("scalar", TERM_TEX.scalar)},\\ ` +
        `${coloured("saB", TERM_TEX.saB)} + ${coloured("sbA", TERM_TEX.sbA)} + ${coloured("cross", TERM_TEX.cross)}]`,
      true,
    );
    const expansionFormula = formulaSlot();
    const termFormulas = new Map<Term, HTMLElement>();
    const termList = el(
      "ol",
      { class: "term-list" },
      ...TERMS.map((term) => {
        const formula = el("span", { class: "term-formula" });
        termFormulas.set(term, formula);
        return el(
          "li",
          { class: "term", style: `--term-colour: var(--${TERM_COLOUR[term]})` },
          richText("span", t.termName[term], "term-name"),
          formula,
        );
      }),
    );
    const sumFormula = formulaSlot();

    const abFormula = formulaSlot("formula product-card");
    const baFormula = formulaSlot("formula product-card");
    const differenceFormula = formulaSlot();
    const orderVerdict = el("p", { class: "calc-verdict" });

    const matrixFormula = formulaSlot();
    const matrixVerdict = el("p", { class: "calc-verdict" });
    const linearFormula = formulaSlot();
    const readout = readoutElement();

    const root = el(
      "div",
      { class: "calc product-scene", lang },
      el(
        "div",
        { class: "calc-controls" },
        fieldA.element,
        fieldB.element,
        el("p", { class: "calc-hint" }, t.notationHint),
      ),
      section(
        t.stepsHeading,
        mathBox(t.stepsLabel, generalFormula, expansionFormula, termList, el("p", {}, t.sumStep), sumFormula),
      ),
      section(
        t.orderHeading,
        mathBox(t.orderLabel, el("div", { class: "product-pair" }, abFormula, baFormula), differenceFormula),
        richText("p", t.orderExplanation),
        orderVerdict,
      ),
      section(t.matrixHeading, mathBox(t.matrixLabel, matrixFormula), matrixVerdict),
      section(
        [t.linearHeading],
        el("div", { class: "calc-controls" }, fieldLambda.element),
        mathBox(t.linearLabel, linearFormula),
      ),
      readout,
    );
    container.replaceChildren(root);

    function draw(): void {
      const r = result;
      setTex(expansionFormula, expansionTex(r), true);
      for (const term of TERMS) {
        const slot = termFormulas.get(term);
        if (slot !== undefined) setTex(slot, coloured(term, termTex(term, r)));
      }
      setTex(
        sumFormula,
        `${coloured("saB", `(${texTerms(r.saB)})`)} + ${coloured("sbA", `(${texTerms(r.sbA)})`)} + ` +
          `${coloured("cross", `(${texTerms(r.cross)})`)} = ${texTerms(r.ab.vector)}`,
        true,
      );

      setTex(abFormula, `q_a q_b = ${texQ(r.ab)}`, true);
      setTex(baFormula, `q_b q_a = ${texQ(r.ba)}`, true);
      setTex(
        differenceFormula,
        `\\begin{aligned} q_a q_b - q_b q_a &= [0,\\ 2(\\mathbf{a} \\times \\mathbf{b})] \\\\ ` +
          `&= [0,\\ 2(${texTerms(r.cross)})] \\\\ &= ${texQ(r.difference)} \\end{aligned}`,
        true,
      );
      orderVerdict.replaceChildren(richText("span", t.orderVerdict(r.ab.equals(r.ba))));

      setTex(
        matrixFormula,
        `\\begin{aligned} L(q_a) &= \\begin{bmatrix} s_a & -x_a & -y_a & -z_a \\\\ x_a & s_a & -z_a & y_a \\\\ ` +
          `y_a & z_a & s_a & -x_a \\\\ z_a & -y_a & x_a & s_a \\end{bmatrix} \\\\ &= ${matrixTex(r.matrix, 4)} \\\\[0.6em] ` +
          `L(q_a) \\begin{bmatrix} s_b \\\\ x_b \\\\ y_b \\\\ z_b \\end{bmatrix} &= ${matrixTex(r.matrix, 4)} ` +
          `${matrixTex(r.qb.toArray(), 1)} \\\\ &= ${matrixTex(r.matrixProduct.toArray(), 1)} \\end{aligned}`,
        true,
      );
      const sameAsProduct = r.matrixProduct.equals(r.ab);
      matrixVerdict.replaceChildren(verdictElement(sameAsProduct, t.matrixSame, t.matrixDifferent));

      setTex(linearFormula, linearTex(r), true);
      readout.textContent = t.readout(r);
      dirty = false;
    }

    function getState(): ProductState {
      return { a: result.qa.toString(), b: result.qb.toString(), lambda: result.lambda };
    }

    /** A patch from outside (a URL): shown in the fields as if typed, refused the same way. */
    function apply(patch: Partial<ProductState>): void {
      if (disposed) return;
      let { qa, qb, lambda } = result;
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
      if (patch.lambda !== undefined) {
        const value = fieldLambda.showText(String(patch.lambda));
        if (value !== undefined) {
          lambda = value;
          sources.push(fieldLambda);
        }
      }
      if (sources.length > 0) commit(qa, qb, lambda, sources, false);
    }

    apply(initial);
    if (dirty) draw();

    return {
      setState: apply,
      getState,
      describe: () => t.readout(result),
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
