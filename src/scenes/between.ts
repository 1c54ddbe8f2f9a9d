/**
 * Turning one direction into another (beyond the lecture): the nose of the airplane, along
 * a = (1, 0, 0) at rest, turned onto a target direction b by the shortest rotation,
 * `Quaternion.fromUnitVectors(a, b)`: the axis a × b, the angle between them. The target can be
 * dragged or typed. For b straight back (−a) the cross product is zero and every axis
 * perpendicular to a gives a half turn: the figure says which one the module chooses.
 */
import type { Lang } from "../i18n/lang";
import { DRAG_DIGITS, readVector, roundTo } from "../input/domain";
import { formatRounded, formatVector, roundedNumber } from "../math/notation";
import { Quaternion, type Vec3 } from "../math/quaternion";
import { cross3, dot3, norm3, scale3 } from "../math/vec3";
import { vectorField } from "../ui/controls";
import { el, hideKeepingFocus } from "../ui/dom";
import type BETWEEN_FORMULAS from "./formulas/between";
import betweenFormulas from "./formulas/between.ts?prerendered";
import { numberValues, type Prerendered, quaternionValues, showLiveFormula, vectorValues } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { TEXT } from "./text/between";
import { Airplane, airplaneLegendItems, airplaneLights } from "./three/airplane";
import { enableDrag, GrabHandle } from "./three/drag";
import { Figure3D, figureButton } from "./three/figure";
import { Arrow, Axes, AxisLine, Trail } from "./three/helpers";

export interface BetweenState {
  /** The target direction b (any non-zero length). */
  to: Vec3;
}

/** The nose at rest. */
export const FROM: Vec3 = [1, 0, 0];
const DRAWN = 1.45;
const DRAG_LIMIT = 2.5;
const HTML = betweenFormulas as Prerendered<typeof BETWEEN_FORMULAS>;
/**
 * The airplane and the axes use all eight colours of the colour-blind-safe palette, so a and b
 * and the arc are told apart by the page's ink, grey and style instead: b a solid arrow in ink
 * (black on a light page, near-white on a dark one), the axis a dashed line, a a faint grey
 * arrow, the arc a grey tube.
 */

export type BetweenCase = "turn" | "same" | "opposite";

export interface BetweenNumbers {
  q: Quaternion;
  /** θ in degrees, 0..180. */
  angleDeg: number;
  /** The rotation's unit axis: (a × b̂)/‖a × b̂‖, or the chosen one when that is 0. */
  axis: Vec3;
  cross: number;
  dot: number;
  kind: BetweenCase;
}

export function betweenNumbers(state: BetweenState): BetweenNumbers {
  const q = Quaternion.fromUnitVectors(FROM, state.to);
  const b = scale3(state.to, 1 / norm3(state.to));
  const crossLength = norm3(cross3(FROM, b));
  const { angle } = q.toAxisAngle();
  const angleDeg = (angle * 180) / Math.PI;
  // Decided as the module decides: only an exactly zero cross product leaves the axis to choose.
  const along = dot3(FROM, b);
  const kind: BetweenCase = crossLength > 0 ? "turn" : along > 0 ? "same" : "opposite";
  // The turn's axis is a × b̂ made a unit vector; straight back, the one the module chose.
  const c = cross3(FROM, b);
  // Divided, not multiplied by 1/length: a subnormal length has no finite reciprocal.
  const axis: Vec3 =
    kind === "turn" ? [c[0] / crossLength, c[1] / crossLength, c[2] / crossLength] : q.toAxisAngle().axis;
  return { q, angleDeg, axis, cross: crossLength, dot: along, kind };
}

export function describeBetween(state: BetweenState, lang: Lang): string {
  const n = betweenNumbers(state);
  return TEXT[lang].sentence(
    formatVector(state.to),
    roundedNumber(n.angleDeg, 1),
    formatVector(n.axis),
    formatRounded(n.q.s, n.q.x, n.q.y, n.q.z),
  );
}

export function mergeBetweenState(base: BetweenState, patch: Partial<BetweenState>): BetweenState {
  const to = readVector(patch.to);
  return { to: to && norm3(to) > 0 ? to : base.to };
}

/** Where the view looks from, and at. */
export const CAMERA: { position: Vec3; target: Vec3 } = { position: [4.6, 3.6, 3.2], target: [0, 0, 0.2] };

export const betweenScene: SceneDefinition<BetweenState> = {
  id: "between",
  usesWebGL: true,
  // The plane of a and this b faces the CAMERA: a, b and the arc between them do not draw
  // as one line, as they would for b = (0, 1, 1).
  defaultState: () => ({ to: [0, 1, -1] }),
  create(container, initial, context) {
    const { lang } = context;
    const text = TEXT[lang];
    let state = mergeBetweenState(betweenScene.defaultState(), initial);

    // ------------------------------------------------------------------ the 3D view
    const figure = new Figure3D(container, {
      lang,
      name: "bt",
      view: {
        label: text.canvasLabel,
        camera: CAMERA,
        narrowAspect: 1,
        legend: [
          { colour: PALETTE.muted, label: text.legendFrom, style: "faint" },
          { colour: PALETTE.ink, label: text.legendTo },
          { colour: PALETTE.rotationAxis, label: text.legendAxis, style: "dashed" },
          { colour: PALETTE.muted, label: text.legendArc },
          ...airplaneLegendItems(lang),
        ],
      },
    });
    const { view, math, readout } = figure;
    const airplane = new Airplane();
    const fromArrow = new Arrow({ colour: PALETTE.muted, label: "a", opacity: 0.5 });
    const toArrow = new Arrow({ colour: PALETTE.ink, label: "b" });
    const axisLine = new AxisLine("a × b", {
      colour: PALETTE.rotationAxis,
      length: 1.7,
      labelGap: 0.3,
      opacity: 0.9,
    });
    const arc = new Trail({ colour: PALETTE.muted, radius: 0.02 });
    const grab = new GrabHandle();
    view.add(
      new Axes({ length: 1.6, opacity: 0.5 }),
      airplaneLights(),
      airplane,
      fromArrow,
      toArrow,
      arc,
      grab,
    );
    view.add(...axisLine.objects);
    fromArrow.setVector(scale3(FROM, DRAWN));

    // ------------------------------------------------------------------ controls
    const setTarget = (to: Vec3): void => {
      state = { to };
      update();
      context.onStateChange?.(getState());
    };
    const targetField = vectorField({
      label: text.target,
      value: state.to,
      lang,
      nonZero: "direction",
      onValid: setTarget,
    });
    const oppositeButton = figureButton(text.opposite, () => {
      const back: Vec3 = [-1, 0, 0];
      targetField.set(back);
      setTarget(back);
    });
    const turnNote = el("p", { class: "fig-note", "aria-live": "polite" });
    const formulas = { angle: math.box(), axis: math.box(), q: math.box() };
    figure.mount([
      el("p", { class: "fig-hint" }, text.dragHint),
      el(
        "div",
        { class: "fig-controls" },
        targetField.element,
        el("div", { class: "fig-buttons" }, oppositeButton),
      ),
      el(
        "section",
        { class: "fig-numbers" },
        el("h3", { class: "fig-heading" }, text.numbersHeading),
        formulas.angle,
        formulas.axis,
        formulas.q,
        turnNote,
      ),
    ]);

    const stopDrag = enableDrag(view, {
      handle: grab,
      point: () => scale3(state.to, DRAWN / norm3(state.to)),
      onDrag: (to) => {
        const length = norm3(to);
        if (length < 0.05) return;
        const limited = length > DRAG_LIMIT ? scale3(to, DRAG_LIMIT / length) : to;
        const b: Vec3 = [
          roundTo(limited[0], DRAG_DIGITS),
          roundTo(limited[1], DRAG_DIGITS),
          roundTo(limited[2], DRAG_DIGITS),
        ];
        if (norm3(b) === 0) return;
        targetField.set(b);
        setTarget(b);
      },
    });

    // ------------------------------------------------------------------ updating
    function update(): void {
      const n = betweenNumbers(state);
      const tip = scale3(state.to, DRAWN / norm3(state.to));
      toArrow.setVector(tip);
      grab.setPoint(tip);
      airplane.setOrientation(n.q);
      axisLine.visible = n.kind !== "same";
      if (n.kind !== "same") axisLine.set(n.axis);
      const path: Vec3[] = [];
      for (let k = 0; k <= 48; k++) {
        const step = Quaternion.fromAxisAngle(n.axis, ((n.angleDeg * Math.PI) / 180) * (k / 48));
        path.push(step.rotate(scale3(FROM, DRAWN)));
      }
      arc.setPath(n.kind === "same" ? [] : path);
      view.requestRender();

      showLiveFormula(formulas.angle, HTML.angle, {
        ...numberValues("cross", n.cross),
        ...numberValues("dot", n.dot),
        ...numberValues("angle", n.angleDeg, 1),
      });
      showLiveFormula(
        formulas.axis,
        n.kind === "turn" ? HTML.axis : HTML.axisChosen,
        vectorValues("v", n.axis),
      );
      showLiveFormula(formulas.q, HTML.q, quaternionValues("q", n.q));
      // a × b only names the axis when it is not 0; else the axis is the one the module chose.
      axisLine.label.setText(n.kind === "turn" ? "a × b" : "v̂");
      const axisText = formatVector(n.axis);
      turnNote.textContent =
        n.kind === "same"
          ? text.same
          : n.kind === "opposite"
            ? text.oppositeNote(axisText)
            : text.turn(roundedNumber(n.angleDeg, 1), axisText);
      turnNote.dataset.case = n.kind;
      hideKeepingFocus(oppositeButton, n.kind === "opposite", () =>
        targetField.element.querySelector("input"),
      );
      readout.textContent = describeBetween(state, lang);
      math.refresh();
    }

    function getState(): BetweenState {
      return { to: [...state.to] };
    }

    update();

    return {
      setState(patch) {
        state = mergeBetweenState(state, patch);
        targetField.set(state.to);
        update();
      },
      getState,
      describe: () => describeBetween(state, lang),
      render: () => view.requestRender(),
      dispose() {
        stopDrag();
        figure.dispose();
      },
    };
  },
};
