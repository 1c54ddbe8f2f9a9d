/**
 * Rotating a vector with a quaternion (lecture rows 16 and 17): q = [cos ½θ, sin ½θ v̂] and
 * the pure quaternion p = [0, p] give q p q⁻¹, the pure quaternion of p turned by θ about v̂;
 * q⁻¹ p q turns it by −θ.
 *
 * The figure shows why both factors are needed: q p alone has the scalar part
 * −sin ½θ (v̂ · p), which is 0 only when p is perpendicular to the axis (or θ is a multiple of
 * 360°), so q p is in general no vector at all; the q⁻¹ on the right brings the scalar back to
 * 0. In 3D, p travels to q p q⁻¹ along its circle about v̂ at constant angular speed, leaving
 * its arc behind.
 *
 * Every number on screen comes from src/math/quaternion.ts; three.js only places meshes.
 */
import type { Lang } from "../i18n/lang";
import { DRAG_DIGITS, degToRad, roundTo } from "../input/domain";
import { formatVector, roundedNumber } from "../math/notation";
import { Quaternion, type Vec3 } from "../math/quaternion";
import { add3, dot3, norm3, scale3, sub3 } from "../math/vec3";
import { toggle } from "../ui/controls";
import { el, hideKeepingFocus, setAvailable } from "../ui/dom";
import { axisAnglePFields } from "./axis-angle";

import type ROTATION_FORMULAS from "./formulas/rotation";
import rotationFormulas from "./formulas/rotation.ts?prerendered";
import {
  numberText,
  numberValues,
  type Prerendered,
  quaternionValues,
  showLiveFormula,
  vectorValues,
} from "./live-tex";
import { PALETTE } from "./palette";
import {
  defaultRotationState,
  mergeRotationState,
  type RotationState,
  sameAxisAngleP,
} from "./rotation-state";
import type { SceneContext, SceneDefinition, SceneInstance } from "./scene";
import { TEXT } from "./text/rotation";
import { enableDrag, GrabHandle } from "./three/drag";
import type { ViewEnvironment } from "./three/environment";
import { Figure3D, figureButton, playbackGroup } from "./three/figure";
import { Arrow, Axes, circleAbout, Polyline, Trail } from "./three/helpers";
import { axisLegendItems, type LegendItem } from "./three/legend";

export { defaultRotationState, mergeRotationState, type RotationState } from "./rotation-state";

const HTML = rotationFormulas as Prerendered<typeof ROTATION_FORMULAS>;

/** Steps of the "step" buttons: the turn is shown in eighths. */
const STEPS = 8;
const PLAY_MS = 1000;
/** A dragged p stays within this length, so it cannot leave the picture. */
const DRAG_LIMIT = 2.5;
/** The axis line runs from −AXIS_BACK·v̂ to AXIS_FRONT·v̂, past the axes' tips. */
const AXIS_BACK = 1.5;
const AXIS_FRONT = 1.75;

/** Everything the figure shows, computed by the quaternion module. */
export interface RotationNumbers {
  /** v̂ = axis / ‖axis‖ */
  unitAxis: Vec3;
  /** q = [cos ½θ, sin ½θ v̂] */
  q: Quaternion;
  /** q⁻¹ = q* / |q|² */
  qInverse: Quaternion;
  /** [0, p] */
  pure: Quaternion;
  /** The left product: q p, or q⁻¹ p when inverse. */
  half: Quaternion;
  /** The sandwich: q p q⁻¹, or q⁻¹ p q when inverse, multiplied out as Hamilton products. */
  sandwich: Quaternion;
  /** The rotated vector: the vector part of the sandwich. */
  rotated: Vec3;
  /** The signed angle actually turned: θ, or −θ when inverse (degrees). */
  turnDeg: number;
}

export function rotationNumbers(state: RotationState): RotationNumbers {
  const theta = degToRad(state.angleDeg);
  const q = Quaternion.fromAxisAngle(state.axis, theta);
  const qInverse = q.inverse();
  const pure = Quaternion.pure(state.p);
  const [left, right] = state.inverse ? [qInverse, q] : [q, qInverse];
  const half = left.mul(pure);
  const sandwich = half.mul(right);
  return {
    unitAxis: scale3(state.axis, 1 / norm3(state.axis)),
    q,
    qInverse,
    pure,
    half,
    sandwich,
    rotated: sandwich.vector,
    turnDeg: state.inverse ? -state.angleDeg : state.angleDeg,
  };
}

/** p turned by the fraction `t` of the figure's rotation (0: p itself, 1: the result). */
export function partialRotation(state: RotationState, t: number): Vec3 {
  const turn = degToRad((state.inverse ? -state.angleDeg : state.angleDeg) * t);
  return Quaternion.fromAxisAngle(state.axis, turn).rotate(state.p);
}

/** The readout: "p = (1, 0, 0) rotated by 90° about (0, 0, 1) gives (0, 1, 0)". */
export function describeRotation(state: RotationState, lang: Lang): string {
  const { rotated, turnDeg } = rotationNumbers(state);
  return TEXT[lang].sentence(
    formatVector(state.p),
    roundedNumber(turnDeg, 1),
    formatVector(state.axis),
    formatVector(rotated),
    state.inverse,
  );
}

/** Which sentence explains the left product: see `sandwichCase`. */
export type SandwichCase = "not-pure" | "perpendicular" | "whole-turn" | "zero-vector";

/**
 * Why q p is, or happens not to be, a non-vector. Decided on the rounded numbers the reader
 * sees, so the sentence never contradicts the formula above it.
 */
export function sandwichCase(state: RotationState): SandwichCase {
  const { half, q } = rotationNumbers(state);
  if (norm3(state.p) === 0) return "zero-vector";
  if (roundedNumber(half.s) !== "0") return "not-pure";
  if (norm3(q.vector) < 5e-4) return "whole-turn";
  return "perpendicular";
}

/**
 * A p with a part along the axis, for the "try" button shown when p is perpendicular to it:
 * p + ‖p‖ v̂, rounded for the fields. From (1, 0, 0) about (0, 0, 1) this is (1, 0, 1).
 */
export function suggestedP(state: RotationState): Vec3 {
  const { unitAxis } = rotationNumbers(state);
  const v = add3(state.p, scale3(unitAxis, norm3(state.p)));
  return [Number(v[0].toFixed(3)), Number(v[1].toFixed(3)), Number(v[2].toFixed(3))];
}

/** Unicode names of the products, for text. */
function names(inverse: boolean) {
  return inverse
    ? { first: "q⁻¹ p", closing: "q", sandwich: "q⁻¹ p q" }
    : { first: "q p", closing: "q⁻¹", sandwich: "q p q⁻¹" };
}

export function createRotationScene(
  container: HTMLElement,
  initial: RotationState,
  context: SceneContext<RotationState>,
  environment?: Partial<ViewEnvironment>,
): SceneInstance<RotationState> {
  const { lang } = context;
  const text = TEXT[lang];
  let state = mergeRotationState(defaultRotationState(), initial);
  /** How much of the turn the picture shows, 0..1; the numbers always show the whole turn. */
  let progress = 1;

  // ------------------------------------------------------------------ the 3D view
  const resultName = (): string => names(state.inverse).sandwich;
  function legendItems(): LegendItem[] {
    return [
      ...axisLegendItems(lang),
      { colour: PALETTE.rotationAxis, label: text.legendAxis },
      { colour: PALETTE.vector, label: text.legendP },
      { colour: PALETTE.result, label: text.legendResult(resultName()) },
      { colour: PALETTE.result, label: text.legendTrail, style: "faint" },
      { colour: PALETTE.guide, label: text.legendCircle, style: "dashed" },
    ];
  }
  const figure = new Figure3D(container, {
    lang,
    name: "rot",
    view: {
      label: text.canvasLabel,
      camera: { position: [4.8, 3, 3], target: [0, 0, 0.25] },
      narrowAspect: 1,
      legend: legendItems(),
      environment,
    },
  });
  const { view, math, readout } = figure;
  const axisArrow = new Arrow({ colour: PALETTE.rotationAxis, label: "v̂", radius: 0.012, headLength: 0.14 });
  const pArrow = new Arrow({ colour: PALETTE.vector, label: "p" });
  const resultArrow = new Arrow({ colour: PALETTE.result, label: resultName() });
  const ghost = new Arrow({ colour: PALETTE.result, opacity: 0.3 });
  const trail = new Trail({ colour: PALETTE.result, opacity: 0.75, radius: 0.014 });
  const circle = new Polyline({ colour: PALETTE.guide, opacity: 0.7, dashed: true, capacity: 97 });
  // The grab target: anywhere within a finger's width of p's tip on screen, not just the arrowhead.
  const grab = new GrabHandle();
  view.add(new Axes({ length: 1.4 }), circle, trail, axisArrow, ghost, pArrow, resultArrow, grab);

  // ------------------------------------------------------------------ controls
  let shownInverse = state.inverse;
  const changed = (): void => {
    update();
    context.onStateChange?.(getState());
  };
  const setState = (next: RotationState, animate = false): void => {
    // Retyping the same number is no change: no redraw, no message to the page.
    if (sameAxisAngleP(next, state) && next.inverse === state.inverse && !animate) return;
    state = next;
    figure.stopAnimation();
    progress = 1;
    if (animate) play();
    changed();
  };
  const fields = axisAnglePFields({
    words: text,
    lang,
    value: state,
    onChange: (patch) => setState({ ...state, ...patch }),
  });
  const { axis: axisField, angle: angleField, p: pField } = fields;
  const inverseField = toggle({
    label: text.inverse,
    checked: state.inverse,
    onChange: (inverse) => setState({ ...state, inverse }),
  });

  const playButton = figureButton(text.play, () => play(), { primary: true, action: "play" });
  const backButton = figureButton(text.stepBack, () => stepBy(-1), { action: "step-back" });
  const forwardButton = figureButton(text.stepForward, () => stepBy(1), { action: "step-forward" });
  const progressText = el("p", { class: "fig-progress" });
  const animationGroup = playbackGroup(text.animation, playButton, backButton, forwardButton, progressText);

  // ------------------------------------------------------------------ numbers and readout
  const formulas = { q: math.box(), half: math.box(), sandwich: math.box() };
  const why = el("p", { class: "fig-note" });
  const tryButton = figureButton("", () => setState({ ...state, p: suggestedP(state) }, true));
  const resultNote = el("p", { class: "fig-note" });

  figure.mount([
    el("p", { class: "fig-hint" }, text.dragHint),
    animationGroup,
    el(
      "div",
      { class: "fig-controls" },
      axisField.element,
      pField.element,
      angleField.element,
      inverseField.element,
    ),
    el(
      "section",
      { class: "fig-numbers", "aria-label": text.numbersHeading },
      formulas.q,
      formulas.half,
      why,
      tryButton,
      formulas.sandwich,
      resultNote,
    ),
  ]);

  const stopDrag = enableDrag(view, {
    handle: grab,
    point: () => state.p,
    onStart: () => figure.stopAnimation(),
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

  // ------------------------------------------------------------------ animation
  function play(): void {
    progress = 0;
    drawProgress();
    figure.animate(
      PLAY_MS,
      (t) => {
        progress = t;
        drawProgress();
      },
      showProgressText,
    );
  }

  function stepBy(direction: 1 | -1): void {
    figure.stopAnimation();
    const step =
      direction > 0 ? Math.floor(progress * STEPS + 1e-9) + 1 : Math.ceil(progress * STEPS - 1e-9) - 1;
    progress = Math.min(STEPS, Math.max(0, step)) / STEPS;
    drawProgress();
  }

  // ------------------------------------------------------------------ updating
  /** Rebuilds the paths that depend on the state (not on the animation's progress). */
  function updatePaths(numbers: RotationNumbers): void {
    const { unitAxis } = numbers;
    axisArrow.setVector(scale3(unitAxis, AXIS_BACK + AXIS_FRONT), scale3(unitAxis, -AXIS_BACK));
    const along = dot3(unitAxis, state.p);
    const radius = norm3(sub3(state.p, scale3(unitAxis, along)));
    const turns = radius > 1e-6 && Math.abs(numbers.turnDeg) > 1e-9;
    if (turns) {
      const points: Vec3[] = [];
      for (let n = 0; n <= 96; n++) points.push(partialRotation(state, n / 96));
      trail.setPath(points);
      circle.setPoints(circleAbout(unitAxis, state.p));
    } else {
      trail.setPath([]);
      circle.setPoints([]);
    }
    circle.visible = turns;
    ghost.setVector(numbers.rotated);
    resultArrow.label?.setText(resultName());
    pArrow.setVector(state.p);
    grab.setPoint(state.p);
    // Long vectors (p = (10, 0, 0)) and tilted axes must stay in view, labels and arc too.
    view.frameContent([
      state.p,
      numbers.rotated,
      scale3(unitAxis, AXIS_FRONT),
      scale3(unitAxis, -AXIS_BACK),
      ...(turns ? circleAbout(unitAxis, state.p, 24) : []),
    ]);
  }

  /** Places what moves with the animation: the turning vector, the trail, the ghost. */
  function drawProgress(): void {
    resultArrow.setVector(progress >= 1 ? rotationNumbers(state).rotated : partialRotation(state, progress));
    trail.setProgress(progress);
    ghost.visible = progress < 1;
    showProgressText();
    setAvailable(backButton, progress > 0);
    setAvailable(forwardButton, progress < 1);
    view.requestRender();
  }

  function showProgressText(): void {
    const total = rotationNumbers(state).turnDeg;
    progressText.textContent = text.shown(roundedNumber(total * progress, 1), roundedNumber(total, 1));
  }

  function updateNumbers(numbers: RotationNumbers): void {
    const { q, qInverse, pure, half, sandwich, unitAxis } = numbers;
    const n = names(state.inverse);
    showLiveFormula(formulas.q, HTML.q, {
      ...vectorValues("v", unitAxis),
      ...quaternionValues("p", pure),
      ...numberValues("half", state.angleDeg / 2, 1),
      ...quaternionValues("q", q),
      ...quaternionValues("qi", qInverse),
    });
    // The scalar of the half product is boxed either way, to point at where it lives; red
    // only when it is not 0.
    const pureHalf = numberText(half.s) === "0";
    const halfTemplate = state.inverse
      ? pureHalf
        ? HTML.halfInversePure
        : HTML.halfInverse
      : pureHalf
        ? HTML.halfPure
        : HTML.half;
    showLiveFormula(formulas.half, halfTemplate, quaternionValues("half", half));
    showLiveFormula(
      formulas.sandwich,
      state.inverse ? HTML.sandwichInverse : HTML.sandwich,
      quaternionValues("r", sandwich),
    );
    const kind = sandwichCase(state);
    why.dataset.case = kind;
    const halfTurn = roundedNumber(numbers.turnDeg / 2, 1);
    const scalarFormula = state.inverse ? "sin ½θ (v̂ · p)" : "−sin ½θ (v̂ · p)";
    why.textContent =
      kind === "not-pure"
        ? text.notPure(n.first, roundedNumber(half.s), n.closing)
        : kind === "perpendicular"
          ? text.perpendicular(n.first, halfTurn, scalarFormula, n.closing)
          : kind === "whole-turn"
            ? text.wholeTurn(roundedNumber(state.angleDeg, 1), n.first, n.sandwich)
            : text.zeroVector;
    // After "Try p", p is no longer perpendicular and the button goes: the focus goes to p's field.
    hideKeepingFocus(tryButton, kind !== "perpendicular", () => pField.element.querySelector("input"));
    if (kind === "perpendicular") tryButton.textContent = text.tryP(formatVector(suggestedP(state)));
    resultNote.textContent = text.result(n.sandwich, formatVector(numbers.rotated));
    math.refresh();
  }

  function update(): void {
    const numbers = rotationNumbers(state);
    updatePaths(numbers);
    drawProgress();
    updateNumbers(numbers);
    readout.textContent = describeRotation(state, lang);
    if (state.inverse !== shownInverse) {
      shownInverse = state.inverse;
      view.setLegend(legendItems());
    }
  }

  function getState(): RotationState {
    return { axis: [...state.axis], angleDeg: state.angleDeg, p: [...state.p], inverse: state.inverse };
  }

  update();
  // Play once when the figure is first seen (the view runs animations only while awake);
  // with reduced motion the tween jumps straight to the end.
  play();

  return {
    setState(patch) {
      const next = mergeRotationState(state, patch);
      state = next;
      fields.set(state);
      inverseField.set(state.inverse);
      figure.stopAnimation();
      progress = 1;
      update();
    },
    getState,
    describe: () => describeRotation(state, lang),
    render: () => view.requestRender(),
    dispose() {
      stopDrag();
      figure.dispose();
    },
  };
}

export const rotationScene: SceneDefinition<RotationState> = {
  id: "rotation",
  usesWebGL: true,
  defaultState: defaultRotationState,
  create: (container, initial, context) => createRotationScene(container, initial, context),
};
