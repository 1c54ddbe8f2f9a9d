/**
 * One rotation in four forms (beyond the lecture): axis and angle, the unit quaternion, the
 * 3×3 rotation matrix and the Euler angles in a chosen order. Editing any form rewrites the
 * other three and turns the airplane; a form that is not a rotation (a matrix that is not
 * orthonormal, or a mirror) gets a message and the figure keeps the last valid rotation.
 *
 * Below the forms: how the quaternion is read back off the matrix (Shepperd's method, with the
 * largest of the four squares on the diagonal), ready lines for the engines students use, and
 * a table of their conventions. Every number comes from the quaternion module.
 */
import type { Lang } from "../i18n/lang";
import { ANGLE_DIGITS, type AxisAngle, degToRad, radToDeg, roundTo, VECTOR_DIGITS } from "../input/domain";
import { ENGINES, type Engine, engineLine } from "../math/engines";
import { type Components, formatDegrees, formatRounded, formatVector, roundedNumber } from "../math/notation";
import { EULER_ORDERS, type EulerOrder, lockedCombination, Quaternion, type Vec3 } from "../math/quaternion";
import { fromMatrix3, largestSquare, shepperdComponents, squaresOfMatrix3 } from "../math/rotation-matrix";
import { button, el } from "../ui/dom";
import { mathBoxes } from "../ui/math-boxes";
import { quaternionField } from "../ui/quaternion-field";
import { eulerField, matrixField } from "../ui/rotation-fields";
import { axisAngleControls } from "./axis-angle";
import type CONVERT_FORMULAS from "./formulas/convert";
import convertFormulas from "./formulas/convert.ts?prerendered";
import { numberValues, type Prerendered, quaternionValues, showLiveFormula, vectorValues } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { ENGINE_NAMES, TEXT } from "./text/convert";
import { Airplane, airplaneLegendItems, airplaneLights } from "./three/airplane";
import { Figure3D } from "./three/figure";
import { Axes, AxisLine } from "./three/helpers";
import { axisLegendItems } from "./three/legend";
import "./convert.css";
import { fromEuler, toEuler } from "../math/euler-angles";

export interface ConvertState {
  /** The rotation as a unit quaternion, sign as given (q and −q are the same rotation). */
  q: Components;
  /** The order of the Euler angles shown. */
  order: EulerOrder;
}

/** The order that suits the figures' z-up world: yaw about z, then pitch about y, then roll about x. */
export const DEFAULT_ORDER: EulerOrder = "ZYX";

const HTML = convertFormulas as Prerendered<typeof CONVERT_FORMULAS>;
/**
 * Shepperd's four cases as the recovery template shows them: for the largest square, the other
 * three components in order, each with the entries of R (row and column, from 1) whose sum or
 * difference over 4c gives it, as in `shepperdComponents`.
 */
export const RECOVERY: readonly (readonly [number, string, "+" | "−", string][])[] = [
  [
    [1, "32", "−", "23"],
    [2, "13", "−", "31"],
    [3, "21", "−", "12"],
  ],
  [
    [0, "32", "−", "23"],
    [2, "12", "+", "21"],
    [3, "13", "+", "31"],
  ],
  [
    [0, "13", "−", "31"],
    [1, "12", "+", "21"],
    [3, "23", "+", "32"],
  ],
  [
    [0, "21", "−", "12"],
    [1, "13", "+", "31"],
    [2, "23", "+", "32"],
  ],
];

/** The recovery template's slots for the case of the largest square. */
function recoverValues(n: ConvertNumbers): Record<string, string> {
  const big = COMPONENT_NAMES[n.largest];
  const values: Record<string, string> = {
    "row.0": big,
    "big.0": big,
    "val.0": numberValues("v", n.shepperd[n.largest]).v,
  };
  RECOVERY[n.largest].forEach(([component, plus, sign, minus], index) => {
    const k = index + 1;
    Object.assign(values, {
      [`row.${k}`]: COMPONENT_NAMES[component],
      [`big.${k}`]: big,
      [`p.${k}.r`]: plus[0],
      [`p.${k}.c`]: plus[1],
      [`op.${k}`]: sign,
      [`m.${k}.r`]: minus[0],
      [`m.${k}.c`]: minus[1],
      [`val.${k}`]: numberValues("v", n.shepperd[component]).v,
    });
  });
  return { ...values, ...quaternionValues("q", n.fromMatrix) };
}
const COMPONENT_NAMES = ["s", "x", "y", "z"] as const;

export interface ConvertNumbers {
  q: Quaternion;
  axisAngle: AxisAngle;
  /** Row-major, R·p = q p q⁻¹. */
  matrix: number[];
  /** Degrees, in the order of the letters of `order`. */
  eulerDeg: Vec3;
  /** The middle angle shows as ±90°: the first and third axes coincide. */
  locked: boolean;
  /** At the lock, whether only the sum or only the difference of the outer angles matters. */
  lock: "sum" | "difference";
  /** [4s², 4x², 4y², 4z²] read off the diagonal of R. */
  squares: [number, number, number, number];
  largest: 0 | 1 | 2 | 3;
  /** Shepperd's components before the sign is fixed. */
  shepperd: Components;
  /** The quaternion of the matrix, s ≥ 0: q or −q. */
  fromMatrix: Quaternion;
}

export function convertNumbers(state: ConvertState): ConvertNumbers {
  const q = Quaternion.fromArray(state.q).normalize();
  const { axis, angle } = q.toAxisAngle();
  const matrix = q.toMatrix3();
  const euler = toEuler(q, state.order);
  const eulerDeg: Vec3 = [radToDeg(euler[0]), radToDeg(euler[1]), radToDeg(euler[2])];
  const locked = roundedNumber(Math.abs(eulerDeg[1]), ANGLE_DIGITS) === "90";
  const squares = squaresOfMatrix3(matrix);
  return {
    q,
    axisAngle: { axis, angleDeg: radToDeg(angle) },
    matrix,
    eulerDeg,
    locked,
    lock: lockedCombination(state.order, euler[1]),
    squares,
    largest: largestSquare(squares),
    shepperd: shepperdComponents(matrix),
    fromMatrix: fromMatrix3(matrix),
  };
}

/** The readout: the rotation in words, its quaternion and its Euler angles. */
export function describeConvert(state: ConvertState, lang: Lang): string {
  const n = convertNumbers(state);
  const { q } = n;
  return TEXT[lang].sentence(
    roundedNumber(n.axisAngle.angleDeg, ANGLE_DIGITS),
    formatVector(n.axisAngle.axis),
    formatRounded(q.s, q.x, q.y, q.z),
    state.order,
    formatDegrees(n.eulerDeg, ANGLE_DIGITS),
  );
}

/** The state with a usable quaternion and order, or `base` where a value is not one. */
export function mergeConvertState(base: ConvertState, patch: Partial<ConvertState>): ConvertState {
  let q = base.q;
  if (Array.isArray(patch.q) && patch.q.length === 4) {
    try {
      const unit = Quaternion.fromArray(patch.q).normalize();
      q = [unit.s, unit.x, unit.y, unit.z];
    } catch {
      // A zero or non-finite quaternion is no rotation: keep the last one.
    }
  }
  const order = EULER_ORDERS.includes(patch.order as EulerOrder) ? (patch.order as EulerOrder) : base.order;
  return { q, order };
}

/** The angle rounded as the fields show it (so an untouched form reads back the same). */
const shownDeg = (deg: number): number => roundTo(deg, ANGLE_DIGITS + 1);

export const convertScene: SceneDefinition<ConvertState> = {
  id: "convert",
  usesWebGL: true,
  // A half turn about (1, 1, 0)/√2: its matrix has whole entries, and its s is 0, the case
  // where reading s off the trace alone fails and the largest square is needed.
  defaultState: () => {
    const q = Quaternion.fromAxisAngle([1, 1, 0], degToRad(180));
    return { q: [q.s, q.x, q.y, q.z], order: DEFAULT_ORDER };
  },
  create(container, initial, context) {
    const { lang } = context;
    const text = TEXT[lang];
    let state = mergeConvertState(convertScene.defaultState(), initial);

    // ------------------------------------------------------------------ the 3D view
    const figure = new Figure3D(container, {
      lang,
      name: "cv",
      view: {
        label: text.canvasLabel,
        camera: { position: [5.2, 3.4, 3], target: [0, 0, 0.2] },
        narrowAspect: 1,
        legend: [
          ...axisLegendItems(lang),
          ...airplaneLegendItems(lang),
          { colour: PALETTE.rotationAxis, label: text.legendAxis, style: "dashed" },
        ],
      },
    });
    const { view, math, readout } = figure;
    const airplane = new Airplane();
    const axisLine = new AxisLine("v̂", {
      colour: PALETTE.rotationAxis,
      length: 1.85,
      labelGap: 0.35,
      opacity: 0.85,
    });
    view.add(new Axes({ length: 1.6 }), airplaneLights(), airplane, ...axisLine.objects);

    // ------------------------------------------------------------------ the four forms
    type Form = "axisAngle" | "quaternion" | "matrix" | "euler";
    /** Sets the rotation from one form; the other three are rewritten, the edited one is left as typed. */
    const setRotation = (q: Quaternion, from: Form): void => {
      state = { ...state, q: [q.s, q.x, q.y, q.z] };
      update(from);
      context.onStateChange?.(getState());
    };
    const normNote = el("p", { class: "fig-small cv-norm", "aria-live": "polite" });
    const axisAngleField = axisAngleControls({
      name: "q",
      labels: { axis: text.axis, angle: text.angle },
      lang,
      value: { axis: [1, 1, 0], angleDeg: 180 },
      maxDeg: 360,
      onChange: (r) => setRotation(Quaternion.fromAxisAngle(r.axis, degToRad(r.angleDeg)), "axisAngle"),
    });
    const quaternion = quaternionField({
      label: text.quaternion,
      lang,
      value: Quaternion.fromArray(state.q),
      nonZero: true,
      onValid: (q) => {
        // Said only when |q| does not print as 1: "|q| was 1, so the figure uses q/|q|" would puzzle.
        const norm = roundedNumber(q.norm());
        normNote.textContent = norm === "1" ? "" : text.normalised(norm);
        setRotation(q.normalize(), "quaternion");
      },
    });
    const matrix = matrixField({
      label: text.matrix,
      lang,
      value: Quaternion.fromArray(state.q),
      onValid: (q) => setRotation(q, "matrix"),
    });
    const euler = eulerField({
      label: text.euler,
      lang,
      value: { anglesDeg: [0, 0, 0], order: state.order },
      angleLabel: text.eulerAngle,
      onValid: ({ anglesDeg, order }) =>
        setRotation(
          fromEuler([degToRad(anglesDeg[0]), degToRad(anglesDeg[1]), degToRad(anglesDeg[2])], order),
          "euler",
        ),
      onOrder: (order) => {
        state = { ...state, order };
        update("order");
        context.onStateChange?.(getState());
      },
    });
    const lockNote = el("p", { class: "fig-note cv-lock", "aria-live": "polite" });
    // The matrix and the angles are fieldsets of their own: framed like the other two forms.
    matrix.element.classList.add("fig-group");
    euler.element.classList.add("fig-group");
    euler.element.append(lockNote);
    const forms = el(
      "div",
      { class: "cv-forms" },
      el("h3", { class: "fig-heading" }, text.formsHeading),
      el(
        "div",
        { class: "fig-controls" },
        el("fieldset", { class: "fig-group" }, el("legend", {}, text.axisAngle), axisAngleField.element),
        el(
          "fieldset",
          { class: "fig-group" },
          el("legend", {}, text.quaternionForm),
          quaternion.element,
          normNote,
        ),
        matrix.element,
        euler.element,
      ),
    );

    // ------------------------------------------------------------------ numbers
    const formulas = { q: math.box(), squares: math.box("cv-squares"), recover: math.box() };
    const largestNote = el("p", { class: "fig-note" });
    const numbers = el(
      "section",
      { class: "fig-numbers" },
      el("h3", { class: "fig-heading" }, text.numbersHeading),
      formulas.q,
      el("p", { class: "fig-note" }, text.squaresIntro),
      formulas.squares,
      largestNote,
      formulas.recover,
      el("p", { class: "fig-small" }, text.signNote),
    );

    // ------------------------------------------------------------------ copy for engines
    const copyStatus = el("p", { class: "fig-small cv-copy-status", role: "status" });
    const lines = new Map<Engine, HTMLElement>();
    // A long line scrolls sideways on a phone, and is then a tab stop (the formulas' rule).
    const lineBoxes = mathBoxes(text.lineRegion, "cv-line-wrap");
    const copyRows = ENGINES.map((engine) => {
      const code = el("code", { class: "cv-line" });
      lines.set(engine, code);
      const wrap = lineBoxes.box("scroll-cue");
      wrap.append(code);
      const copy = button(text.copy, () => void copyLine(engine, code), {
        class: "fig-button cv-copy",
        "aria-label": text.copyFor(ENGINE_NAMES[engine]),
        "data-engine": engine,
      });
      return el(
        "li",
        { class: "cv-engine" },
        el("span", { class: "cv-engine-name" }, ENGINE_NAMES[engine]),
        wrap,
        copy,
        el("p", { class: "fig-small cv-engine-note" }, text.engineNotes[engine]),
      );
    });
    const copySection = el(
      "section",
      // What a reader came for, not formulas: a short embed does not fold it away.
      { class: "fig-numbers cv-copy-section", "data-fold": "never" },
      el("h3", { class: "fig-heading" }, text.copyHeading),
      el("p", { class: "fig-note" }, text.copyIntro),
      el("ul", { class: "cv-engines" }, ...copyRows),
      copyStatus,
    );

    const conventions = el(
      "section",
      { class: "fig-numbers cv-conventions", "data-fold": "never" },
      el("h3", { class: "fig-heading" }, text.conventionsHeading),
      el(
        "div",
        {
          class: "cv-table-wrap scroll-cue",
          tabindex: "0",
          role: "region",
          "aria-label": text.conventionsHeading,
        },
        el(
          "table",
          { class: "cv-table" },
          el("thead", {}, el("tr", {}, ...text.conventionsColumns.map((c) => el("th", { scope: "col" }, c)))),
          el(
            "tbody",
            {},
            ...ENGINES.map((engine) => {
              const row = text.conventions[engine];
              return el(
                "tr",
                {},
                el("th", { scope: "row" }, ENGINE_NAMES[engine]),
                el("td", {}, el("code", {}, row.order)),
                el("td", {}, row.world),
                el("td", {}, row.product),
                el("td", {}, row.sequence),
              );
            }),
          ),
        ),
      ),
    );

    figure.mount([forms, numbers], [copySection, conventions]);

    async function copyLine(engine: Engine, code: HTMLElement): Promise<void> {
      const line = code.textContent ?? "";
      try {
        if (!navigator.clipboard) throw new Error("no clipboard");
        await navigator.clipboard.writeText(line);
        copyStatus.textContent = text.copied(ENGINE_NAMES[engine]);
      } catch {
        // Without the clipboard (an iframe without permission, an old browser), select the
        // line so that the reader's own Ctrl+C copies it.
        const selection = globalThis.getSelection?.();
        if (selection) {
          const range = document.createRange();
          range.selectNodeContents(code);
          selection.removeAllRanges();
          selection.addRange(range);
        }
        copyStatus.textContent = text.copyFailed;
      }
    }

    // ------------------------------------------------------------------ updating
    function update(from?: Form | "order"): void {
      const n = convertNumbers(state);
      const { q } = n;
      airplane.setOrientation(q);
      const turns = n.axisAngle.angleDeg > 1e-9 && n.axisAngle.angleDeg < 360 - 1e-9;
      axisLine.visible = turns;
      if (turns) axisLine.set(n.axisAngle.axis);
      view.requestRender();

      if (from !== "axisAngle") {
        const [x, y, z] = n.axisAngle.axis;
        axisAngleField.set({
          axis: [roundTo(x, VECTOR_DIGITS), roundTo(y, VECTOR_DIGITS), roundTo(z, VECTOR_DIGITS)],
          angleDeg: shownDeg(n.axisAngle.angleDeg),
        });
      }
      if (from !== "quaternion") {
        quaternion.set(new Quaternion(roundTo(q.s, 6), roundTo(q.x, 6), roundTo(q.y, 6), roundTo(q.z, 6)));
        normNote.textContent = "";
      }
      if (from !== "matrix") matrix.set(q);
      if (from !== "euler") {
        const [a, b, c] = n.eulerDeg;
        euler.set({ anglesDeg: [shownDeg(a), shownDeg(b), shownDeg(c)], order: state.order });
      }
      const [first, , third] = state.order;
      lockNote.textContent = n.locked ? text.locked(state.order, first, third, n.lock) : "";
      lockNote.dataset.locked = String(n.locked);

      const half = n.axisAngle.angleDeg / 2;
      showLiveFormula(formulas.q, HTML.q, {
        ...numberValues("half", half, 2),
        ...vectorValues("v", n.axisAngle.axis),
        ...quaternionValues("q", q),
      });
      showLiveFormula(
        formulas.squares,
        HTML.squares,
        Object.fromEntries(n.squares.map((v, k) => [`sq.${k}`, numberValues("x", v).x])),
      );
      for (const pick of formulas.squares.querySelectorAll<HTMLElement>("[data-pick]")) {
        pick.dataset.chosen = String(pick.dataset.pick === String(n.largest));
      }
      largestNote.textContent = text.largest(COMPONENT_NAMES[n.largest], roundedNumber(n.squares[n.largest]));
      showLiveFormula(formulas.recover, HTML.recover, recoverValues(n));
      for (const [engine, code] of lines) code.textContent = engineLine(engine, q);
      lineBoxes.refresh();
      readout.textContent = describeConvert(state, lang);
      math.refresh();
    }

    function getState(): ConvertState {
      return { q: [...state.q], order: state.order };
    }

    update();

    return {
      setState(patch) {
        state = mergeConvertState(state, patch);
        update();
      },
      getState,
      describe: () => describeConvert(state, lang),
      render: () => view.requestRender(),
      dispose() {
        lineBoxes.dispose();
        figure.dispose();
      },
    };
  },
};
