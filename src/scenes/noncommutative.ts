/**
 * "Order matters" (lecture rows 6 and 19): the same airplane turned by q₁ then q₂, beside the
 * same airplane turned by q₂ then q₁. One renderer draws two viewports (scissor + viewport)
 * that share the camera, so orbiting one orbits both and the two results stay comparable.
 *
 * The orientations are q₂q₁ and q₁q₂. By the product formula
 *   [s₁, v₁][s₂, v₂] = [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁ × v₂]
 * only the cross product changes sign when the factors swap, so q₂q₁ − q₁q₂ = [0, 2(v₂ × v₁)]:
 * the products agree exactly when the vector parts are parallel (a shared axis, or a turn by
 * 0° whose vector part is zero). The figure says which case it is in.
 */
import type { Lang } from "../i18n/lang";
import { type AxisAngle, degToRad, MAX_ANGLE_DEG, readAxisAngle } from "../input/domain";
import { toQuaternion } from "../input/rotation";
import { formatRounded } from "../math/notation";
import { Quaternion } from "../math/quaternion";
import { norm3 } from "../math/vec3";
import { el } from "../ui/dom";
import { axisAngleControls, formatAxisAngle } from "./axis-angle";
import type NONCOMMUTATIVE_FORMULAS from "./formulas/noncommutative";
import noncommutativeFormulas from "./formulas/noncommutative.ts?prerendered";
import { type Prerendered, quaternionValues, showLiveFormula } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { TEXT } from "./text/noncommutative";
import { Airplane, airplaneLegendItems, airplaneLights } from "./three/airplane";
import { buttonGroup, Figure3D, figureButton } from "./three/figure";
import { Axes, AxisLine } from "./three/helpers";
import { axisLegendItems } from "./three/legend";
import { SPLIT_ASPECT, SPLIT_NARROW_ASPECT, SplitViews } from "./three/split-views";

/** 0: the start; 1: after the first rotation; 2: after both. */
export type Step = 0 | 1 | 2;

export interface NoncommutativeState {
  q1: AxisAngle;
  q2: AxisAngle;
  step: Step;
}

/** Milliseconds per rotation step when animated. */
const STEP_MS = 1100;

/**
 * How the two products relate:
 * - "differ": different quaternions and different orientations;
 * - "opposite": q₂q₁ = −q₁q₂, different quaternions but the same rotation (double cover);
 * - "shared-axis": equal, because the axes are parallel;
 * - "identity": equal, because one rotation is by 0° (no vector part at all).
 */
export type Relation = "differ" | "opposite" | "shared-axis" | "identity";

export interface NoncommutativeNumbers {
  q1: Quaternion;
  q2: Quaternion;
  /** q₁ then q₂. */
  q2q1: Quaternion;
  /** q₂ then q₁. */
  q1q2: Quaternion;
  /** q₂q₁ − q₁q₂, which is [0, 2(v₂ × v₁)]. */
  difference: Quaternion;
  relation: Relation;
}

/** Below this, a vector part or a difference is rounding noise (e.g. sin 180° in doubles). */
const EPS = 1e-12;

export function noncommutativeNumbers(state: NoncommutativeState): NoncommutativeNumbers {
  const q1 = toQuaternion(state.q1);
  const q2 = toQuaternion(state.q2);
  const q2q1 = q2.mul(q1);
  const q1q2 = q1.mul(q2);
  const difference = q2q1.sub(q1q2);
  let relation: Relation;
  if (q2q1.equals(q1q2, EPS)) {
    relation = norm3(q1.vector) <= EPS || norm3(q2.vector) <= EPS ? "identity" : "shared-axis";
  } else {
    relation = q2q1.sameRotation(q1q2, EPS) ? "opposite" : "differ";
  }
  return { q1, q2, q2q1, q1q2, difference, relation };
}

/**
 * The orientation of one of the two airplanes at `progress` 0..2: 0 is the rest pose, 1 is
 * after `first`, 2 after `first` then `second`. In between, the current rotation is partly
 * done, about its own axis (which is what the airplane is seen to do).
 */
export function orientationAt(first: AxisAngle, second: AxisAngle, progress: number): Quaternion {
  const turn = (r: AxisAngle, fraction: number): Quaternion =>
    Quaternion.fromAxisAngle(r.axis, degToRad(fraction * r.angleDeg));
  if (progress <= 0) return Quaternion.ONE;
  if (progress <= 1) return turn(first, progress);
  return turn(second, Math.min(progress, 2) - 1).mul(toQuaternion(first));
}

const rounded = (q: Quaternion): string => formatRounded(q.s, q.x, q.y, q.z);
const HTML = noncommutativeFormulas as Prerendered<typeof NONCOMMUTATIVE_FORMULAS>;

/** The readout: the state and the result as one plain sentence per idea. */
export function describeNoncommutative(state: NoncommutativeState, lang: Lang): string {
  const text = TEXT[lang];
  const n = noncommutativeNumbers(state);
  const rotation = (name: string, r: AxisAngle): string => text.rotationLine(name, formatAxisAngle(r, lang));
  return [
    `${rotation("q₁", state.q1)}; ${rotation("q₂", state.q2)}.`,
    text.products(rounded(n.q2q1), rounded(n.q1q2)),
    text.relation[n.relation](rounded(n.difference)),
    text.shown[state.step],
  ].join(" ");
}

function isStep(value: unknown): value is Step {
  return value === 0 || value === 1 || value === 2;
}

/** Smooth start and stop within each step, so the animation pauses at "after the first". */
function easeSteps(progress: number): number {
  const whole = Math.floor(progress);
  const f = progress - whole;
  return whole + f * f * (3 - 2 * f);
}

/** Beyond the coordinate axes' own labels, which a rotation about x, y or z would cover. */
const AXIS_LINE = { length: 1.85, labelGap: 0.45, opacity: 0.85 };

export const noncommutativeScene: SceneDefinition<NoncommutativeState> = {
  id: "noncommutative",
  usesWebGL: true,
  defaultState: () => ({
    q1: { axis: [1, 0, 0], angleDeg: 90 },
    q2: { axis: [0, 1, 0], angleDeg: 90 },
    step: 2,
  }),
  create(container, initial, context) {
    const lang = context.lang;
    const text = TEXT[lang];
    const defaults = noncommutativeScene.defaultState();
    let state: NoncommutativeState = {
      q1: readAxisAngle(initial.q1, MAX_ANGLE_DEG) ?? defaults.q1,
      q2: readAxisAngle(initial.q2, MAX_ANGLE_DEG) ?? defaults.q2,
      step: isStep(initial.step) ? initial.step : defaults.step,
    };
    /** The stage drawn now, 0..2; differs from state.step only while animating. */
    let progress: number = state.step;

    // ------------------------------------------------------------------ the 3D view
    const split = new SplitViews([text.captionLeft, text.captionRight]);
    const airplanes = [new Airplane(), new Airplane()] as const;
    const figure = new Figure3D(container, {
      lang,
      name: "nc",
      view: {
        label: text.canvasLabel,
        aspect: SPLIT_ASPECT,
        narrowAspect: SPLIT_NARROW_ASPECT,
        camera: { position: [6.6, 4.1, 3.4], target: [0, 0, 0.3] },
        legend: [
          ...axisLegendItems(lang),
          ...airplaneLegendItems(lang),
          { colour: PALETTE.rotationAxis, label: text.rotationAxis("q₁, q₂"), style: "dashed" },
        ],
        draw: (renderer, width, height) => split.draw(renderer, width, height),
      },
    });
    const { view, readout } = figure;
    view.add(new Axes({ length: 1.6 }), airplaneLights(), ...airplanes);
    split.attach(view, figure.figure, [[airplanes[0]], [airplanes[1]]]);
    const axisLine = { ...AXIS_LINE, colour: PALETTE.rotationAxis };
    const axisLines = [new AxisLine("q₁", axisLine), new AxisLine("q₂", axisLine)] as const;
    for (const axis of axisLines) view.add(...axis.objects);

    // ------------------------------------------------------------------ controls
    const changed = (): void => {
      update();
      context.onStateChange?.(getState());
    };
    const rotationFields = (["q1", "q2"] as const).map((key) =>
      axisAngleControls({
        name: key === "q1" ? "q₁" : "q₂",
        lang,
        value: state[key],
        maxDeg: MAX_ANGLE_DEG,
        onChange: (rotation) => {
          state = { ...state, [key]: rotation };
          figure.stopAnimation();
          progress = state.step;
          changed();
        },
      }),
    );
    const rotationGroups = rotationFields.map((field, n) =>
      el(
        "fieldset",
        { class: "fig-group" },
        el("legend", {}, `${text.rotation} ${n === 0 ? "q₁" : "q₂"}`),
        field.element,
      ),
    );
    const stepButtons = ([0, 1, 2] as const).map((step) =>
      figureButton(text.stepButtons[step], () => {
        if (state.step === step && !figure.animating) return;
        state = { ...state, step };
        animateTo(step, progress);
        changed();
      }),
    );
    const playButton = figureButton(
      text.play,
      () => {
        state = { ...state, step: 2 };
        animateTo(2, 0);
        changed();
      },
      { action: "play" },
    );
    const steps = buttonGroup(text.stepGroup, playButton, ...stepButtons);

    // ------------------------------------------------------------------ numbers and readout
    const boxes = figure.math;
    const formulas = {
      q1: boxes.box(),
      q2: boxes.box(),
      q2q1: boxes.box(),
      q1q2: boxes.box(),
      relation: boxes.box(),
    };
    const relationNote = el("p", { class: "fig-note" });
    const numbers = el(
      "section",
      { class: "fig-numbers" },
      el("h3", { class: "fig-heading" }, text.numbersHeading),
      formulas.q1,
      formulas.q2,
      formulas.q2q1,
      formulas.q1q2,
      formulas.relation,
      relationNote,
      el("details", { class: "fig-details" }, el("summary", {}, text.whyHeading), el("p", {}, text.why)),
    );

    figure.mount([el("div", { class: "fig-controls" }, ...rotationGroups, steps), numbers]);

    // ------------------------------------------------------------------ updating
    function animateTo(step: Step, from: number): void {
      figure.stopAnimation();
      const distance = Math.abs(step - from);
      if (distance === 0) {
        progress = step;
        showProgress();
        return;
      }
      figure.animate(STEP_MS * distance, (t) => {
        progress = t >= 1 ? step : easeSteps(from + (step - from) * t);
        showProgress();
      });
    }

    /** Puts both airplanes where `progress` says and names the stage in the captions. */
    function showProgress(): void {
      airplanes[0].setOrientation(orientationAt(state.q1, state.q2, progress));
      airplanes[1].setOrientation(orientationAt(state.q2, state.q1, progress));
      // Even entries are the stages themselves, odd ones the turns between them.
      const whole = Math.floor(progress);
      const stage = progress === whole ? 2 * whole : 2 * whole + 1;
      split.setStages(text.captionStep.left[stage], text.captionStep.right[stage]);
      view.requestRender();
    }

    function update(): void {
      const n = noncommutativeNumbers(state);
      axisLines[0].set(state.q1.axis);
      axisLines[1].set(state.q2.axis);
      showProgress();
      showLiveFormula(formulas.q1, HTML.q1, quaternionValues("q1", n.q1));
      showLiveFormula(formulas.q2, HTML.q2, quaternionValues("q2", n.q2));
      showLiveFormula(formulas.q2q1, HTML.q2q1, quaternionValues("q2q1", n.q2q1));
      showLiveFormula(formulas.q1q2, HTML.q1q2, quaternionValues("q1q2", n.q1q2));
      const differ = n.relation === "differ" || n.relation === "opposite";
      showLiveFormula(
        formulas.relation,
        differ ? HTML.differ : HTML.equal,
        quaternionValues("d", n.difference),
      );
      relationNote.textContent = text.verdict[n.relation];
      relationNote.dataset.relation = n.relation;
      stepButtons.forEach((b, step) => {
        b.setAttribute("aria-pressed", String(state.step === step));
      });
      readout.textContent = describeNoncommutative(state, lang);
      boxes.refresh();
    }

    function getState(): NoncommutativeState {
      return {
        q1: { axis: [...state.q1.axis], angleDeg: state.q1.angleDeg },
        q2: { axis: [...state.q2.axis], angleDeg: state.q2.angleDeg },
        step: state.step,
      };
    }

    update();

    return {
      setState(patch) {
        const q1 = patch.q1 === undefined ? state.q1 : (readAxisAngle(patch.q1, MAX_ANGLE_DEG) ?? state.q1);
        const q2 = patch.q2 === undefined ? state.q2 : (readAxisAngle(patch.q2, MAX_ANGLE_DEG) ?? state.q2);
        const step = isStep(patch.step) ? patch.step : state.step;
        state = { q1, q2, step };
        rotationFields[0].set(q1);
        rotationFields[1].set(q2);
        figure.stopAnimation();
        progress = step;
        update();
      },
      getState,
      describe: () => describeNoncommutative(state, lang),
      render: () => view.requestRender(),
      dispose: () => figure.dispose(),
    };
  },
};
