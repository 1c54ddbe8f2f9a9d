/**
 * Interpolating Euler angles against slerp (beyond the lecture): the same two orientations A
 * and B, given as ZYX Euler angles, and two ways between them. On the left each angle goes
 * from its value in A to its value in B at a constant rate; on the right slerp goes along the
 * great-circle arc of the unit quaternions. Each half draws the nose's path with a dot every
 * eighth of t, so the uneven speed of the angles shows as uneven gaps.
 *
 * The numbers compare how far each way turns the airplane in all (the sum of the angles between
 * nearby orientations): slerp's is the angle from A to B, the least any way can turn; the
 * angles' is never less, and its steps are not equal.
 */
import { BufferAttribute, BufferGeometry, Points, PointsMaterial } from "three";
import type { Lang } from "../i18n/lang";
import { ANGLE_DIGITS, degToRad, isAngle, roundTo } from "../input/domain";
import { fromEuler } from "../math/euler-angles";
import { formatDegrees, roundedNumber } from "../math/notation";
import type { EulerOrder, Quaternion, Vec3 } from "../math/quaternion";
import { slider } from "../ui/controls";
import { el } from "../ui/dom";
import { eulerField } from "../ui/rotation-fields";
import type INTERPOLATION_FORMULAS from "./formulas/interpolation";
import interpolationFormulas from "./formulas/interpolation.ts?prerendered";
import { numberValues, type Prerendered, quaternionValues, showLiveFormula } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { TEXT } from "./text/interpolation";
import { Airplane, airplaneLegendItems, airplaneLights, nosePath } from "./three/airplane";
import { Figure3D, figureButton, playbackGroup } from "./three/figure";
import { Axes, Polyline, Trail } from "./three/helpers";
import { axisLegendItems } from "./three/legend";
import { SPLIT_ASPECT, SPLIT_NARROW_ASPECT, SplitViews } from "./three/split-views";

export interface InterpolationState {
  /** ZYX Euler angles of A and B, degrees. */
  from: Vec3;
  to: Vec3;
  /** 0..1: where between A and B both airplanes are shown. */
  t: number;
}

const ORDER: EulerOrder = "ZYX";
const SAMPLES = 64;
/** Dots on the paths every eighth of t. */
const TICKS = 8;
const PLAY_MS = 2400;
const HTML = interpolationFormulas as Prerendered<typeof INTERPOLATION_FORMULAS>;

const orientation = (angles: Vec3): Quaternion =>
  fromEuler([degToRad(angles[0]), degToRad(angles[1]), degToRad(angles[2])], ORDER);

/** The orientation reached by moving each angle a fraction t of the way from A to B. */
export function anglesAt(state: InterpolationState, t: number): Quaternion {
  const { from, to } = state;
  return orientation([
    from[0] + (to[0] - from[0]) * t,
    from[1] + (to[1] - from[1]) * t,
    from[2] + (to[2] - from[2]) * t,
  ]);
}

export function slerpAt(state: InterpolationState, t: number): Quaternion {
  return orientation(state.from).slerp(orientation(state.to), t);
}

export interface InterpolationNumbers {
  /** Degrees turned in all along each way. */
  anglesTurnDeg: number;
  slerpTurnDeg: number;
  /** The angles' largest turn in one eighth of t over their smallest (1 for slerp). */
  anglesSpeedRatio: number;
  /** A and B are the same orientation. */
  same: boolean;
  /**
   * Only one of the three angles changes: the airplane then turns about one fixed axis at a
   * constant speed, as slerp does, though maybe the long way round (170° to −170°: 340°).
   */
  oneAngle: boolean;
}

/** Degrees turned between consecutive orientations of `at`, over `steps` equal steps of t. */
function turns(at: (t: number) => Quaternion, steps: number): number[] {
  const out: number[] = [];
  let last = at(0);
  for (let k = 1; k <= steps; k++) {
    const next = at(k / steps);
    out.push((last.angleTo(next) * 180) / Math.PI);
    last = next;
  }
  return out;
}

export function interpolationNumbers(state: InterpolationState): InterpolationNumbers {
  const fine = (at: (t: number) => Quaternion) => turns(at, 8 * SAMPLES).reduce((a, b) => a + b, 0);
  const eighths = turns((t) => anglesAt(state, t), TICKS);
  const slowest = Math.min(...eighths);
  return {
    anglesTurnDeg: fine((t) => anglesAt(state, t)),
    slerpTurnDeg: (orientation(state.from).angleTo(orientation(state.to)) * 180) / Math.PI,
    anglesSpeedRatio: slowest > 1e-9 ? Math.max(...eighths) / slowest : Number.POSITIVE_INFINITY,
    same: orientation(state.from).angleTo(orientation(state.to)) < 1e-9,
    oneAngle: state.from.filter((a, n) => a !== state.to[n]).length === 1,
  };
}

/**
 * The readout. `numbers` may be passed when already computed: they do not depend on t, and
 * they cost a thousand slerps, so the figure computes them once per change of A or B.
 */
export function describeInterpolation(
  state: InterpolationState,
  lang: Lang,
  n: InterpolationNumbers = interpolationNumbers(state),
): string {
  return TEXT[lang].sentence(
    formatDegrees(state.from, ANGLE_DIGITS),
    formatDegrees(state.to, ANGLE_DIGITS),
    roundedNumber(state.t, 2),
    roundedNumber(n.anglesTurnDeg, 1),
    roundedNumber(n.slerpTurnDeg, 1),
  );
}

function readAngles(value: unknown, fallback: Vec3): Vec3 {
  if (!Array.isArray(value) || value.length !== 3 || !value.every((a) => isAngle(a))) return fallback;
  return [roundTo(value[0], ANGLE_DIGITS), roundTo(value[1], ANGLE_DIGITS), roundTo(value[2], ANGLE_DIGITS)];
}

export function mergeInterpolationState(
  base: InterpolationState,
  patch: Partial<InterpolationState>,
): InterpolationState {
  const t = typeof patch.t === "number" && patch.t >= 0 && patch.t <= 1 ? patch.t : base.t;
  return { from: readAngles(patch.from, base.from), to: readAngles(patch.to, base.to), t };
}

/** A dot's diameter in CSS pixels. */
const DOT_PX = 10;
/**
 * How far (world units) a dot stands out towards the camera when depths are compared, as the
 * front of a ball would: the dot at the nose's tip sits on the nose, which would hide half of it.
 */
const DOT_DEPTH = 0.045;

/**
 * The dots on a path: one point each, drawn as a round sprite a fixed number of pixels
 * across, in one draw call per view. A point is one vertex, where a ball of 8 sides by 6
 * rings was 96 triangles; on SwiftShader the balls were the figure's dearest part
 * (docs/PERFORMANCE.md). Unlit, a ball and a disc look the same.
 */
class Dots extends Points<BufferGeometry, PointsMaterial> {
  constructor() {
    const material = new PointsMaterial({
      color: PALETTE.ink,
      size: DOT_PX,
      sizeAttenuation: false,
      transparent: true,
      // The corners outside the disc are left out, depth too: a square's invisible corner
      // would cut a bite out of the next dot or of the faint path behind it.
      alphaTest: 0.01,
    });
    // Round, with an edge one pixel soft: a point sprite is a square, and multisampling does
    // not smooth an edge the fragment shader draws.
    material.onBeforeCompile = (shader) => {
      shader.vertexShader = shader.vertexShader.replace(
        "#include <project_vertex>",
        `#include <project_vertex>
mvPosition.xyz += normalize(-mvPosition.xyz) * ${DOT_DEPTH.toFixed(3)};
gl_Position = projectionMatrix * mvPosition;`,
      );
      shader.fragmentShader = shader.fragmentShader.replace(
        "#include <color_fragment>",
        `#include <color_fragment>
float dotRadius = length(gl_PointCoord - 0.5);
diffuseColor.a *= 1.0 - smoothstep(0.5 - fwidth(dotRadius), 0.5, dotRadius);`,
      );
    };
    super(new BufferGeometry(), material);
  }

  setPoints(points: readonly Vec3[]): void {
    const position = this.geometry.getAttribute("position");
    if (position?.count === points.length) {
      position.array.set(points.flat());
      position.needsUpdate = true;
    } else {
      // A new count needs a new buffer: a new geometry, so that the old one's is freed.
      this.geometry.dispose();
      this.geometry = new BufferGeometry();
      this.geometry.setAttribute("position", new BufferAttribute(new Float32Array(points.flat()), 3));
    }
    this.geometry.computeBoundingSphere();
  }

  override dispose(): void {
    super.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }
}

/** One half of the figure: an airplane, its nose's whole path faint, the part travelled, and the dots. */
class Way {
  readonly airplane = new Airplane();
  readonly path = new Polyline({ colour: PALETTE.vector, opacity: 0.35, capacity: SAMPLES + 1 });
  readonly trail = new Trail({ colour: PALETTE.vector, radius: 0.018 });
  readonly dots = new Dots();

  constructor(private readonly at: (t: number) => Quaternion) {}

  setPath(): void {
    const points = nosePath(this.at, SAMPLES);
    this.path.setPoints(points);
    this.trail.setPath(points);
    this.dots.setPoints(nosePath(this.at, TICKS));
  }

  show(t: number): void {
    this.airplane.setOrientation(this.at(t));
    this.trail.setProgress(t);
  }

  get objects() {
    return [this.airplane, this.path, this.trail, this.dots];
  }
}

export const interpolationScene: SceneDefinition<InterpolationState> = {
  id: "interpolation",
  usesWebGL: true,
  // All three angles change: the angles' way bends away from slerp's (by up to 23° at the
  // default) and turns unevenly (its fastest eighth turns about 1.26 times its slowest).
  defaultState: () => ({ from: [0, 0, 0], to: [90, -60, 90], t: 0.5 }),
  create(container, initial, context) {
    const { lang } = context;
    const text = TEXT[lang];
    let state = mergeInterpolationState(interpolationScene.defaultState(), initial);
    let shownT = state.t;
    /** The totals of the two ways for the current A and B (they do not depend on t). */
    let numbersNow: InterpolationNumbers;

    // ------------------------------------------------------------------ the 3D view
    const split = new SplitViews(text.captions);
    const figure = new Figure3D(container, {
      lang,
      name: "ip",
      view: {
        label: text.canvasLabel,
        aspect: SPLIT_ASPECT,
        narrowAspect: SPLIT_NARROW_ASPECT,
        camera: { position: [4.6, 5.2, 3.4], target: [0, 0, 0.3] },
        legend: [
          ...axisLegendItems(lang),
          ...airplaneLegendItems(lang),
          { colour: PALETTE.vector, label: text.legendPath },
          { colour: PALETTE.ink, label: text.legendTicks },
        ],
        draw: (renderer, width, height) => split.draw(renderer, width, height),
      },
    });
    const { view, math, readout } = figure;
    const angles = new Way((t) => anglesAt(state, t));
    const slerp = new Way((t) => slerpAt(state, t));
    view.add(new Axes({ length: 1.6 }), airplaneLights(), ...angles.objects, ...slerp.objects);
    split.attach(view, figure.figure, [angles.objects, slerp.objects]);

    // ------------------------------------------------------------------ controls
    const changed = (): void => {
      update();
      context.onStateChange?.(getState());
    };
    const ends = (["from", "to"] as const).map((key) =>
      eulerField({
        label: key === "from" ? text.from : text.to,
        lang,
        value: { anglesDeg: state[key], order: ORDER },
        angleLabel: text.eulerAngle,
        onValid: ({ anglesDeg }) => {
          figure.stopAnimation();
          state = { ...state, [key]: readAngles(anglesDeg, state[key]) };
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
        shownT = t;
        show();
        showNumbersAt();
        context.onStateChange?.(getState());
      },
    });
    const playButton = figureButton(text.play, () => play(), { primary: true, action: "play" });
    for (const end of ends) end.element.classList.add("fig-group");
    const comparison = el("p", { class: "fig-note" });
    const formula = math.box();
    figure.mount([
      el("div", { class: "fig-controls" }, ...ends.map((end) => end.element), tField.element),
      playbackGroup(text.play, playButton),
      el(
        "section",
        { class: "fig-numbers" },
        el("h3", { class: "fig-heading" }, text.numbersHeading),
        formula,
        comparison,
      ),
    ]);

    function play(): void {
      // The slider stays where it is until the end, as in slerp: a form control redrawn while
      // the views play costs more than the views themselves.
      figure.animate(
        PLAY_MS,
        (t) => {
          shownT = t;
          show();
        },
        () => {
          state = { ...state, t: 1 };
          tField.set(1);
          showNumbersAt();
          context.onStateChange?.(getState());
        },
      );
    }

    function show(): void {
      angles.show(shownT);
      slerp.show(shownT);
      view.requestRender();
    }

    function update(): void {
      angles.setPath();
      slerp.setPath();
      shownT = state.t;
      show();
      const n = interpolationNumbers(state);
      numbersNow = n;
      comparison.textContent = n.same
        ? text.same
        : n.anglesTurnDeg - n.slerpTurnDeg < 0.05
          ? text.coincide(roundedNumber(n.slerpTurnDeg, 1))
          : n.oneAngle
            ? text.longWay(roundedNumber(n.anglesTurnDeg, 1), roundedNumber(n.slerpTurnDeg, 1))
            : text.comparison(
                roundedNumber(n.anglesTurnDeg, 1),
                roundedNumber(n.slerpTurnDeg, 1),
                // Two of the angles alone turn about perpendicular axes at a steady rate.
                n.anglesSpeedRatio < 1.005
                  ? undefined
                  : Number.isFinite(n.anglesSpeedRatio)
                    ? roundedNumber(n.anglesSpeedRatio, 2)
                    : "∞",
              );
      showNumbersAt();
    }

    /** The formula and the readout at the state's t. */
    function showNumbersAt(): void {
      const [a, b, c] = [0, 1, 2].map((k) => state.from[k] + (state.to[k] - state.from[k]) * state.t);
      showLiveFormula(formula, HTML.at, {
        ...numberValues("t", state.t, 2),
        ...numberValues("e.0", a, 1),
        ...numberValues("e.1", b, 1),
        ...numberValues("e.2", c, 1),
        ...quaternionValues("qe", anglesAt(state, state.t)),
        ...quaternionValues("qs", slerpAt(state, state.t)),
      });
      readout.textContent = describeInterpolation(state, lang, numbersNow);
      math.refresh();
    }

    function getState(): InterpolationState {
      return { from: [...state.from], to: [...state.to], t: state.t };
    }

    update();

    return {
      setState(patch) {
        state = mergeInterpolationState(state, patch);
        figure.stopAnimation();
        ends[0].set({ anglesDeg: state.from, order: ORDER });
        ends[1].set({ anglesDeg: state.to, order: ORDER });
        tField.set(state.t);
        update();
      },
      getState,
      describe: () => describeInterpolation(state, lang, numbersNow),
      render: () => view.requestRender(),
      dispose: () => figure.dispose(),
    };
  },
};
