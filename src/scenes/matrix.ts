/**
 * The rotation matrix of the lecture (row 18): for |q| = 1, q p q⁻¹ = diag(1, R)·(0, x_p, y_p, z_p)ᵀ
 * with
 *   R = [1 − 2(y² + z²)  2(xy − sz)  2(xz + sy); 2(xy + sz)  1 − 2(x² + z²)  2(yz − sx);
 *        2(xz − sy)  2(yz + sx)  1 − 2(x² + y²)].
 *
 * The figure shows R's entries live from q (`toMatrix3`), beside the slide's symbolic form,
 * draws R's columns as the images of i, j and k (over the faint original basis), and shows
 * that R·p and the sandwich q p q⁻¹, computed independently, are the same vector.
 */
import type { Lang } from "../i18n/lang";
import { DRAG_DIGITS, degToRad, roundTo } from "../input/domain";
import { formatVector, roundedNumber, tinyNumber } from "../math/notation";
import { Quaternion, type Vec3 } from "../math/quaternion";
import { norm3, scale3, sub3 } from "../math/vec3";
import { el } from "../ui/dom";
import { axisAnglePFields } from "./axis-angle";

import type MATRIX_FORMULAS from "./formulas/matrix";
import matrixFormulas from "./formulas/matrix.ts?prerendered";
import {
  matrixValues,
  numberValues,
  type Prerendered,
  quaternionValues,
  showLiveFormula,
  vectorValues,
} from "./live-tex";
import { cssColour, PALETTE } from "./palette";
import { mergeRotationState, sameAxisAngleP } from "./rotation-state";
import type { SceneContext, SceneDefinition, SceneInstance } from "./scene";
import { enableDrag, GrabHandle } from "./three/drag";
import type { ViewEnvironment } from "./three/environment";
import { Figure3D } from "./three/figure";
import { Arrow, Axes, axisColours } from "./three/helpers";
import type { LegendItem } from "./three/legend";
import "./matrix.css";
import { BASIS, TEXT } from "./text/matrix";

export interface MatrixState {
  axis: Vec3;
  /** θ in degrees, −360..360. */
  angleDeg: number;
  p: Vec3;
}

/** A dragged p stays within this length, so it cannot leave the picture. */
const DRAG_LIMIT = 2.5;
/** Agreement of R·p and q p q⁻¹ beyond this would mean a bug, not rounding. */
const AGREEMENT = 1e-9;

export function defaultMatrixState(): MatrixState {
  // A quarter turn about (1, 0, 1): every basis vector moves somewhere new (an axis along i,
  // j or k would leave one where it was, hiding the faint original under its image), and the
  // entries are simple, 0, ±0.5 and ±0.707.
  return { axis: [1, 0, 1], angleDeg: 90, p: [1, 0.5, 0] };
}

/** `patch` over `base`, keeping each key whose new value is invalid (see mergeRotationState). */
export function mergeMatrixState(base: MatrixState, patch: unknown): MatrixState {
  const merged = mergeRotationState({ ...base, inverse: false }, patch);
  return { axis: merged.axis, angleDeg: merged.angleDeg, p: merged.p };
}

export interface MatrixNumbers {
  q: Quaternion;
  /** R, row-major, from q by the slide's formula. */
  matrix: number[];
  /** The columns of R: the images of i, j, k. */
  columns: [Vec3, Vec3, Vec3];
  /** R·p, as a matrix times a column. */
  matrixTimesP: Vec3;
  /** q p q⁻¹, multiplied out as two Hamilton products. */
  sandwich: Quaternion;
  /** The largest difference between R·p and q p q⁻¹ (scalar part included, which should be 0). */
  difference: number;
}

export function matrixNumbers(state: MatrixState): MatrixNumbers {
  const q = Quaternion.fromAxisAngle(state.axis, degToRad(state.angleDeg));
  const m = q.toMatrix3();
  const column = (c: number): Vec3 => [m[c], m[3 + c], m[6 + c]];
  const [px, py, pz] = state.p;
  const matrixTimesP: Vec3 = [
    m[0] * px + m[1] * py + m[2] * pz,
    m[3] * px + m[4] * py + m[5] * pz,
    m[6] * px + m[7] * py + m[8] * pz,
  ];
  const sandwich = q.mul(Quaternion.pure(state.p)).mul(q.inverse());
  const difference = Math.max(
    Math.abs(sandwich.s),
    ...sandwich.vector.map((c, n) => Math.abs(c - matrixTimesP[n])),
  );
  return { q, matrix: m, columns: [column(0), column(1), column(2)], matrixTimesP, sandwich, difference };
}

/** The readout, e.g. "R for 120° about (1, 1, 1) has the columns R·i = (0, 1, 0), …". */
export function describeMatrix(state: MatrixState, lang: Lang): string {
  const n = matrixNumbers(state);
  const text = TEXT[lang];
  const sentence = text.sentence(
    roundedNumber(state.angleDeg, 1),
    formatVector(state.axis),
    [formatVector(n.columns[0]), formatVector(n.columns[1]), formatVector(n.columns[2])],
    formatVector(state.p),
    formatVector(n.matrixTimesP),
  );
  return n.difference <= AGREEMENT ? sentence : sentence + text.disagree(formatVector(n.sandwich.vector));
}

const HTML = matrixFormulas as Prerendered<typeof MATRIX_FORMULAS>;

export function createMatrixScene(
  container: HTMLElement,
  initial: MatrixState,
  context: SceneContext<MatrixState>,
  environment?: Partial<ViewEnvironment>,
): SceneInstance<MatrixState> {
  const { lang } = context;
  const text = TEXT[lang];
  let state = mergeMatrixState(defaultMatrixState(), initial);

  // ------------------------------------------------------------------ the 3D view
  const legend: LegendItem[] = [
    ...axisColours().map((colour, n) => ({ colour, label: text.legendColumn(n + 1, BASIS[n]) })),
    { colour: PALETTE.before, label: text.legendBefore, style: "faint" as const },
    { colour: PALETTE.rotationAxis, label: text.legendAxis },
    { colour: PALETTE.vector, label: text.legendP },
    { colour: PALETTE.result, label: text.legendRp },
  ];
  const figure = new Figure3D(container, {
    lang,
    name: "mx",
    view: {
      label: text.canvasLabel,
      camera: { position: [3.7, 2.4, 2.1], target: [0, 0, 0.15] },
      narrowAspect: 1,
      legend,
      environment,
    },
  });
  const { view, math, readout } = figure;
  const before = new Axes({ length: 1, opacity: 0.3, labels: BASIS, negative: false });
  const columns = axisColours().map(
    (colour, n) => new Arrow({ colour, label: `R·${BASIS[n]}`, radius: 0.02, headLength: 0.13 }),
  );
  const axisArrow = new Arrow({ colour: PALETTE.rotationAxis, label: "v̂", radius: 0.009, headLength: 0.12 });
  const pArrow = new Arrow({ colour: PALETTE.vector, label: "p" });
  const rpArrow = new Arrow({ colour: PALETTE.result, label: "R·p" });
  const grab = new GrabHandle();
  view.add(before, axisArrow, ...columns, pArrow, rpArrow, grab);

  // ------------------------------------------------------------------ controls
  const setState = (next: MatrixState): void => {
    if (sameAxisAngleP(next, state)) return;
    state = next;
    update();
    context.onStateChange?.(getState());
  };
  const fields = axisAnglePFields({
    words: text,
    lang,
    value: state,
    onChange: (patch) => setState({ ...state, ...patch }),
  });
  const { axis: axisField, angle: angleField, p: pField } = fields;

  // ------------------------------------------------------------------ numbers and readout
  const formulas = {
    q: math.box(),
    symbolic: math.box("mx-matrix mx-symbolic"),
    numeric: math.box("mx-matrix"),
    product: math.box(),
    sandwich: math.box(),
  };
  const columnList = el("ul", { class: "mx-columns" });
  const agreement = el("p", { class: "fig-note" });
  showLiveFormula(formulas.symbolic, HTML.symbolic, {});

  figure.mount([
    el("p", { class: "fig-hint" }, text.dragHint),
    el("div", { class: "fig-controls" }, axisField.element, pField.element, angleField.element),
    el(
      "section",
      { class: "fig-numbers", "aria-label": text.numbersHeading },
      formulas.q,
      el("div", { class: "mx-matrices" }, formulas.symbolic, formulas.numeric),
      el("p", { class: "fig-note" }, text.columnsHeading),
      columnList,
      formulas.product,
      formulas.sandwich,
      agreement,
    ),
  ]);

  const stopDrag = enableDrag(view, {
    handle: grab,
    point: () => state.p,
    onDrag: (to) => {
      const length = norm3(to);
      const limited = length > DRAG_LIMIT ? scale3(to, DRAG_LIMIT / length) : to;
      const p: Vec3 = [
        roundTo(limited[0], DRAG_DIGITS),
        roundTo(limited[1], DRAG_DIGITS),
        roundTo(limited[2], DRAG_DIGITS),
      ];
      if (norm3(sub3(p, state.p)) === 0) return;
      pField.set(p);
      setState({ ...state, p });
    },
  });

  // ------------------------------------------------------------------ updating
  function update(): void {
    const n = matrixNumbers(state);
    const unitAxis = scale3(state.axis, 1 / norm3(state.axis));
    axisArrow.setVector(scale3(unitAxis, 3), scale3(unitAxis, -1.4));
    n.columns.forEach((column, c) => {
      columns[c].setVector(column);
    });
    pArrow.setVector(state.p);
    rpArrow.setVector(n.matrixTimesP);
    grab.setPoint(state.p);
    view.frameContent([state.p, n.matrixTimesP, scale3(unitAxis, 1.6), scale3(unitAxis, -1.4)]);
    view.requestRender();

    const { s, x, y, z } = n.q;
    showLiveFormula(formulas.q, HTML.q, {
      ...numberValues("half", state.angleDeg / 2, 1),
      ...quaternionValues("q", n.q),
      ...numberValues("s", s),
      ...numberValues("x", x),
      ...numberValues("y", y),
      ...numberValues("z", z),
    });
    showLiveFormula(formulas.numeric, HTML.numeric, matrixValues("R", n.matrix));
    columnList.replaceChildren(
      ...n.columns.map((column, c) => {
        const swatch = el("span", { class: "three-legend-swatch", "aria-hidden": "true" });
        swatch.style.setProperty("--swatch", cssColour(axisColours()[c]));
        return el("li", {}, swatch, text.columnNote(BASIS[c], formatVector(column)));
      }),
    );
    showLiveFormula(formulas.product, HTML.product, {
      ...matrixValues("R", n.matrix),
      ...vectorValues("p", state.p),
      ...vectorValues("Rp", n.matrixTimesP),
    });
    showLiveFormula(formulas.sandwich, HTML.sandwich, quaternionValues("r", n.sandwich));
    const agree = n.difference <= AGREEMENT;
    agreement.dataset.agree = String(agree);
    agreement.textContent = !agree
      ? text.differ(tinyNumber(n.difference))
      : n.difference === 0
        ? text.agreeExactly
        : text.agree(tinyNumber(n.difference));
    readout.textContent = describeMatrix(state, lang);
    math.refresh();
  }

  function getState(): MatrixState {
    return { axis: [...state.axis], angleDeg: state.angleDeg, p: [...state.p] };
  }

  update();

  return {
    setState(patch) {
      state = mergeMatrixState(state, patch);
      fields.set(state);
      update();
    },
    getState,
    describe: () => describeMatrix(state, lang),
    render: () => view.requestRender(),
    dispose() {
      stopDrag();
      figure.dispose();
    },
  };
}

export const matrixScene: SceneDefinition<MatrixState> = {
  id: "matrix",
  usesWebGL: true,
  defaultState: defaultMatrixState,
  create: (container, initial, context) => createMatrixScene(container, initial, context),
};
