/**
 * Beyond the lecture: the double cover and slerp.
 *
 * q and −q turn every vector alike (q p q⁻¹ has q twice), so every orientation has two
 * quaternions, and between two orientations qa, qb there are two great arcs on the unit
 * sphere of quaternions: towards qb and towards −qb. Quaternion.slerp takes the shorter one
 * (it replaces qb by −qb when qa·qb < 0) and moves along it at constant speed:
 *   slerp(qa, qb′, t) = sin((1 − t)Ω)/sin Ω · qa + sin(tΩ)/sin Ω · qb′,  cos Ω = qa·qb′ ≥ 0,
 * which turns the object by 2Ω in all. The other arc turns it by 360° − 2Ω, the long way round.
 *
 * The figure animates an airplane by slerp(qa, qb, t), lets the reader put −qb in place of qb
 * (the numbers change sign, the orientation does not) and compares the short arc with the
 * long one by the path the nose tip takes along each.
 */
import type { Lang } from "../i18n/lang";
import { type AxisAngle, MAX_ANGLE_DEG, radToDeg, readAxisAngle } from "../input/domain";
import { toQuaternion } from "../input/rotation";
import { formatRounded, roundedNumber } from "../math/notation";
import { Quaternion, type Vec3 } from "../math/quaternion";
import { slider, toggle } from "../ui/controls";
import { el } from "../ui/dom";
import { axisAngleControls, formatAxisAngle } from "./axis-angle";
import type SLERP_FORMULAS from "./formulas/slerp";
import slerpFormulas from "./formulas/slerp.ts?prerendered";
import { numberValues, type Prerendered, quaternionValues, showLiveFormula } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { TEXT } from "./text/slerp";
import { Airplane, airplaneLegendItems, airplaneLights, NOSE_TIP, nosePath } from "./three/airplane";
import { Figure3D, figureButton } from "./three/figure";
import { Axes, Polyline, Trail } from "./three/helpers";
import { Label } from "./three/labels";
import { axisLegendItems } from "./three/legend";
import { SPLIT_ASPECT, SPLIT_NARROW_ASPECT, SplitViews } from "./three/split-views";

export interface SlerpState {
  qa: AxisAngle;
  qb: AxisAngle;
  /** 0 at qa, 1 at qb. */
  t: number;
  /** Use −qb in place of qb: the same orientation, the opposite quaternion. */
  negateB: boolean;
}

const PLAY_MS = 2400;
/**
 * While playing, the t slider follows at most every this many ms of the playback. Each move of
 * a native range input makes Chromium lay out and repaint the page: 1.5 to 2.6 ms of CPU a
 * frame here, more than a third of what this figure costs above a bare three.js page
 * (bench:page). A thumb that shows progress needs no more than 30 moves a second: every other
 * frame at 60 Hz, the 4 ms spare absorbing the frames' jitter. The end always lands.
 */
const SLIDER_FOLLOW_MS = 1000 / 30 - 4;
/** The same as a step of t: the playback's t runs from 0 to 1 in PLAY_MS. */
const SLIDER_FOLLOW_T = SLIDER_FOLLOW_MS / PLAY_MS;
const PATH_SAMPLES = 64;

export interface SlerpNumbers {
  qa: Quaternion;
  /** qb, or −qb when `negateB`: the end the reader chose. */
  end: Quaternion;
  /** qa·end, the 4D dot product. */
  dot: number;
  /** The end slerp actually heads for: `end`, or −end when dot < 0. */
  nearEnd: Quaternion;
  /** The other one, the end of the long arc. */
  farEnd: Quaternion;
  /** Ω, half the turn along the short arc, in degrees: cos Ω = |qa·qb|. */
  omegaDeg: number;
  /** The whole turn along the short arc (2Ω) and along the long one (360° − 2Ω), degrees. */
  shortTurnDeg: number;
  longTurnDeg: number;
  /** slerp(qa, end, t), and the rotation it describes (angle in [0°, 360°]). */
  q: Quaternion;
  qRotation: { axis: Vec3; angleDeg: number };
  /** The same moment on the long arc. */
  qLong: Quaternion;
  /** q by powers: qa (qa⁻¹ nearEnd)^t, the same point as `q`. */
  byPower: Quaternion;
}

/**
 * The point at fraction t of the turn from qa to `to`, without any shortest-arc flip: the
 * relative turn d = to·qa⁻¹ as an axis and angle (0..360°, so more than 180° goes the long way),
 * a fraction t of it, applied after qa. For the near end this is exactly slerp (tested).
 */
export function turnTowards(qa: Quaternion, to: Quaternion, t: number): Quaternion {
  const { axis, angle } = to.normalize().mul(qa.normalize().inverse()).toAxisAngle();
  return Quaternion.fromAxisAngle(axis, t * angle).mul(qa.normalize());
}

export function slerpNumbers(state: SlerpState): SlerpNumbers {
  const qa = toQuaternion(state.qa);
  const qb = toQuaternion(state.qb);
  const end = state.negateB ? qb.negate() : qb;
  const dot = qa.dot(end);
  const nearEnd = dot < 0 ? end.negate() : end;
  const farEnd = nearEnd.negate();
  const omega = Math.acos(Math.min(1, Math.abs(dot)));
  const omegaDeg = radToDeg(omega);
  const q = qa.slerp(end, state.t);
  const { axis, angle } = q.toAxisAngle();
  return {
    qa,
    end,
    dot,
    nearEnd,
    farEnd,
    omegaDeg,
    shortTurnDeg: 2 * omegaDeg,
    longTurnDeg: 360 - 2 * omegaDeg,
    q,
    qRotation: { axis, angleDeg: radToDeg(angle) },
    qLong: turnTowards(qa, farEnd, state.t),
    byPower: qa.mul(qa.inverse().mul(nearEnd).pow(state.t)),
  };
}

const rounded = (q: Quaternion): string => formatRounded(q.s, q.x, q.y, q.z);
const HTML = slerpFormulas as Prerendered<typeof SLERP_FORMULAS>;
const other = (name: string): string => (name === "qb" ? "−qb" : "qb");

export function describeSlerp(state: SlerpState, lang: Lang): string {
  const n = slerpNumbers(state);
  const endName = state.negateB ? "−qb" : "qb";
  const nearName = n.dot < 0 ? other(endName) : endName;
  const withQ = (r: AxisAngle): string => `${formatAxisAngle(r, lang)} = ${rounded(toQuaternion(r))}`;
  return TEXT[lang].describe({
    qa: withQ(state.qa),
    qb: withQ(state.qb),
    t: roundedNumber(state.t, 2),
    q: rounded(n.q),
    qRotation: formatAxisAngle(n.qRotation, lang),
    negated: state.negateB ? rounded(n.end) : undefined,
    endName,
    dot: roundedNumber(n.dot),
    towardsNear: n.dot >= 0,
    nearName,
    farName: other(nearName),
    shortTurn: roundedNumber(n.shortTurnDeg, 1),
    longTurn: roundedNumber(n.longTurnDeg, 1),
  });
}

function readT(value: unknown): number | undefined {
  return typeof value === "number" && Number.isFinite(value) && value >= 0 && value <= 1 ? value : undefined;
}

function readFlag(value: unknown): boolean | undefined {
  return typeof value === "boolean" ? value : undefined;
}

export const slerpScene: SceneDefinition<SlerpState> = {
  id: "slerp",
  usesWebGL: true,
  defaultState: () => ({
    qa: { axis: [0, 0, 1], angleDeg: 30 },
    qb: { axis: [1, 1, 1], angleDeg: 150 },
    t: 0.5,
    negateB: false,
  }),
  create(container, initial, context) {
    const lang = context.lang;
    const text = TEXT[lang];
    const defaults = slerpScene.defaultState();
    let state: SlerpState = {
      qa: readAxisAngle(initial.qa, MAX_ANGLE_DEG) ?? defaults.qa,
      qb: readAxisAngle(initial.qb, MAX_ANGLE_DEG) ?? defaults.qb,
      t: readT(initial.t) ?? defaults.t,
      negateB: readFlag(initial.negateB) ?? defaults.negateB,
    };
    /** The t drawn now: differs from state.t only while playing. */
    let shownT = state.t;
    /** The playback's t the slider last moved to. */
    let sliderT = Number.NEGATIVE_INFINITY;

    // ------------------------------------------------------------------ the 3D view
    const split = new SplitViews(text.captions);
    const figure = new Figure3D(container, {
      lang,
      name: "slerp",
      view: {
        label: text.canvasLabel,
        aspect: SPLIT_ASPECT,
        narrowAspect: SPLIT_NARROW_ASPECT,
        camera: { position: [5.8, 3.6, 3.2], target: [0, 0, 0.3] },
        legend: [
          ...axisLegendItems(lang),
          ...airplaneLegendItems(lang),
          { colour: PALETTE.rotationAxis, label: text.legend.short },
          { colour: PALETTE.rotationAxis, label: text.legend.long, style: "dashed" },
          { colour: PALETTE.muted, label: text.legend.ends },
        ],
        draw: (renderer, width, height) => split.draw(renderer, width, height),
      },
    });
    const { view, readout } = figure;
    const plane = new Airplane();
    const longPlane = new Airplane();
    const labelA = new Label("qa", { colour: PALETTE.muted });
    const labelB = new Label("qb", { colour: PALETTE.muted });
    // The whole path faintly, and the part travelled up to t as a tube.
    const shortPath = new Polyline({
      colour: PALETTE.rotationAxis,
      opacity: 0.35,
      capacity: PATH_SAMPLES + 1,
    });
    const shortTrail = new Trail({ colour: PALETTE.rotationAxis, radius: 0.016 });
    const longPath = new Polyline({
      colour: PALETTE.rotationAxis,
      dashed: true,
      opacity: 0.8,
      capacity: PATH_SAMPLES + 1,
    });
    const longTrail = new Trail({ colour: PALETTE.rotationAxis, radius: 0.016, opacity: 0.35 });
    view.add(new Axes({ length: 1.6 }), airplaneLights(), plane, longPlane);
    view.add(labelA, labelB, shortPath, shortTrail, longPath, longTrail);
    split.attach(view, figure.figure, [
      [plane, shortPath, shortTrail],
      [longPlane, longPath, longTrail],
    ]);

    // ------------------------------------------------------------------ controls
    const changed = (): void => {
      update();
      context.onStateChange?.(getState());
    };
    const orientationFields = (["qa", "qb"] as const).map((key) =>
      axisAngleControls({
        name: key,
        lang,
        value: state[key],
        maxDeg: MAX_ANGLE_DEG,
        onChange: (rotation) => {
          state = { ...state, [key]: rotation };
          changed();
        },
      }),
    );
    const tField = slider({
      label: text.t,
      min: 0,
      max: 1,
      step: 0.01,
      value: state.t,
      onInput: (t) => {
        figure.stopAnimation();
        state = { ...state, t };
        changed();
      },
    });
    const negateField = toggle({
      label: text.negate,
      checked: state.negateB,
      onChange: (negateB) => {
        state = { ...state, negateB };
        changed();
      },
    });
    const playButton = figureButton(
      text.play,
      () => {
        state = { ...state, t: 1 };
        figure.stopAnimation();
        update();
        shownT = 0;
        sliderT = Number.NEGATIVE_INFINITY;
        showT();
        figure.animate(
          PLAY_MS,
          (t) => {
            shownT = t;
            showT();
          },
          () => tField.set(state.t),
        );
        context.onStateChange?.(getState());
      },
      { action: "play" },
    );
    const controls = el(
      "div",
      { class: "fig-controls" },
      ...orientationFields.map((field, n) =>
        el(
          "fieldset",
          { class: "fig-group" },
          el("legend", {}, `${text.orientation} ${n === 0 ? "qa" : "qb"}`),
          field.element,
        ),
      ),
      el("div", { class: "fig-group slerp-t" }, tField.element, negateField.element),
      el("div", { class: "fig-buttons" }, playButton),
    );

    // ------------------------------------------------------------------ numbers and readout
    // One formula per line: a phone may wrap a line at "=", which reads badly inside a list.
    const boxes = figure.math;
    const math = {
      qa: boxes.box(),
      end: boxes.box(),
      dot: boxes.box(),
      formula: boxes.box(),
      omega: boxes.box(),
      q: boxes.box(),
      power: boxes.box(),
      angles: boxes.box(),
      long: boxes.box(),
      longAngle: boxes.box(),
    };
    const flipNote = el("p", { class: "fig-note" });
    const numbers = el(
      "section",
      { class: "fig-numbers" },
      el("h3", { class: "fig-heading" }, text.numbersHeading),
      math.qa,
      math.end,
      math.dot,
      flipNote,
      math.formula,
      math.omega,
      math.q,
      math.power,
      math.angles,
      math.long,
      math.longAngle,
      el("p", { class: "fig-small" }, text.doubleCoverNote),
    );
    figure.mount([controls, numbers]);

    // ------------------------------------------------------------------ updating
    let numbersNow = slerpNumbers(state);

    /** Everything that follows t: both airplanes, both trails, the slider while playing. */
    function showT(): void {
      const n = numbersNow;
      plane.setOrientation(shownT === state.t ? n.q : n.qa.slerp(n.end, shownT));
      longPlane.setOrientation(turnTowards(n.qa, n.farEnd, shownT));
      shortTrail.setProgress(shownT);
      longTrail.setProgress(shownT);
      if (figure.animating) followSlider();
      view.requestRender();
    }

    /** The slider shows the playback's t, at most every SLIDER_FOLLOW_MS of it. */
    function followSlider(): void {
      if (shownT < 1 && shownT - sliderT < SLIDER_FOLLOW_T) return;
      sliderT = shownT;
      tField.set(Math.round(shownT * 100) / 100);
    }

    function update(): void {
      const n = slerpNumbers(state);
      numbersNow = n;
      const endName = state.negateB ? "−qb" : "qb";
      const tip = (q: Quaternion): Vec3 => q.rotate([NOSE_TIP[0] * 1.3, NOSE_TIP[1], NOSE_TIP[2]]);
      labelA.position.set(...tip(n.qa));
      labelB.position.set(...tip(n.end));
      const short = nosePath((t) => n.qa.slerp(n.end, t));
      const long = nosePath((t) => turnTowards(n.qa, n.farEnd, t));
      // A path that goes nowhere (the nose on the turn's axis, or qa = ±qb) has no tube.
      const moves = (path: Vec3[]): boolean =>
        path.some((p) => Math.hypot(p[0] - path[0][0], p[1] - path[0][1], p[2] - path[0][2]) > 1e-6);
      shortPath.setPoints(short);
      shortTrail.setPath(moves(short) ? short : []);
      longPath.setPoints(long);
      longTrail.setPath(moves(long) ? long : []);
      shownT = state.t;
      showT();
      const nearName = n.dot < 0 ? other(endName) : endName;
      split.setStages(
        text.towards(nearName, roundedNumber(n.shortTurnDeg, 1)),
        text.towards(other(nearName), roundedNumber(n.longTurnDeg, 1)),
      );

      const t = numberValues("t", state.t, 2);
      const degrees = (name: string, x: number) => numberValues(name, x, 1);
      showLiveFormula(math.qa, HTML.qa, quaternionValues("qa", n.qa));
      showLiveFormula(math.end, state.negateB ? HTML.endNegated : HTML.end, quaternionValues("end", n.end));
      showLiveFormula(math.dot, state.negateB ? HTML.dotNegated : HTML.dot, {
        ...numberValues("dot", n.dot),
        "dot.relation": n.dot < 0 ? "<" : "≥",
      });
      // q(t) heads for whichever of q_b and −q_b is nearer to q_a: the end shown, flipped if
      // the dot product is negative.
      const towardsNegated = state.negateB !== n.dot < 0;
      showLiveFormula(math.formula, towardsNegated ? HTML.formulaNegated : HTML.formula, {});
      showLiveFormula(math.omega, HTML.omega, degrees("omega", n.omegaDeg));
      showLiveFormula(math.q, HTML.q, { ...t, ...quaternionValues("q", n.q) });
      showLiveFormula(math.power, towardsNegated ? HTML.powerNegated : HTML.power, {
        ...t,
        ...quaternionValues("power", n.byPower),
      });
      showLiveFormula(math.angles, HTML.angles, {
        ...t,
        ...degrees("theta", n.qRotation.angleDeg),
        ...degrees("short", n.shortTurnDeg),
      });
      showLiveFormula(math.long, HTML.long, { ...t, ...quaternionValues("long", n.qLong) });
      showLiveFormula(math.longAngle, HTML.longAngle, degrees("long", n.longTurnDeg));
      flipNote.textContent =
        n.dot < 0
          ? text.flipNote({ endName, nearName: other(endName), dot: roundedNumber(n.dot) })
          : text.straightNote({ endName, dot: roundedNumber(n.dot) });
      readout.textContent = describeSlerp(state, lang);
      boxes.refresh();
    }

    function getState(): SlerpState {
      return {
        qa: { axis: [...state.qa.axis], angleDeg: state.qa.angleDeg },
        qb: { axis: [...state.qb.axis], angleDeg: state.qb.angleDeg },
        t: state.t,
        negateB: state.negateB,
      };
    }

    update();

    return {
      setState(patch) {
        state = {
          qa: patch.qa === undefined ? state.qa : (readAxisAngle(patch.qa, MAX_ANGLE_DEG) ?? state.qa),
          qb: patch.qb === undefined ? state.qb : (readAxisAngle(patch.qb, MAX_ANGLE_DEG) ?? state.qb),
          t: readT(patch.t) ?? state.t,
          negateB: readFlag(patch.negateB) ?? state.negateB,
        };
        orientationFields[0].set(state.qa);
        orientationFields[1].set(state.qb);
        tField.set(state.t);
        negateField.set(state.negateB);
        figure.stopAnimation();
        update();
      },
      getState,
      describe: () => describeSlerp(state, lang),
      render: () => view.requestRender(),
      dispose: () => figure.dispose(),
    };
  },
};
