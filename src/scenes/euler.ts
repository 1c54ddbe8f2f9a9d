/**
 * Euler angles and gimbal lock (beyond the lecture): the airplane held by three nested rings.
 * For the order "ABC" (the matrix R_A(α) R_B(β) R_C(γ), as three.js names it) the outer ring
 * turns about the world's A, the middle ring, mounted in it, about its own B, and the inner
 * ring, mounted in the middle one, about its own C; the airplane sits in the inner ring. Each
 * ring is drawn in the plane perpendicular to its axis, with its angle's letter on it.
 *
 * When the middle angle is ±90°, the inner ring's axis lies along the outer ring's: both
 * rings turn the airplane about the same axis, and no ring turns it about the axis
 * perpendicular to that one and to the middle ring's (drawn dashed red). "Try it" turns the
 * outer ring and then the inner one and draws the nose's path: one circle for both turns.
 */
import type { Lang } from "../i18n/lang";
import { ANGLE_DIGITS, degToRad, roundTo } from "../input/domain";
import { formatDegrees, formatRounded, roundedNumber } from "../math/notation";
import {
  AXIS_UNITS,
  AXIS_VECTORS,
  EULER_ORDERS,
  type EulerOrder,
  lockedCombination,
  Quaternion,
  type Vec3,
} from "../math/quaternion";
import { cross3, norm3 } from "../math/vec3";
import { toXYZW } from "../math/xyzw";
import { slider } from "../ui/controls";
import { el, hideKeepingFocus, uniqueId } from "../ui/dom";
import type EULER_FORMULAS from "./formulas/euler";
import eulerFormulas from "./formulas/euler.ts?prerendered";
import { type Prerendered, quaternionValues, showLiveFormula } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { TEXT } from "./text/euler";
import { Airplane, airplaneLegendItems, airplaneLights, FIN_TIP, NOSE_TIP } from "./three/airplane";
import { Figure3D, figureButton, playbackGroup } from "./three/figure";
import { Axes, AxisLine, axisColours, circleAbout, Trail } from "./three/helpers";
import { Label } from "./three/labels";
import type { LegendItem } from "./three/legend";
import "./euler.css";

export interface EulerState {
  /** Degrees, in the order of the letters of `order`: α (outer ring), β (middle), γ (inner). */
  angles: Vec3;
  order: EulerOrder;
}

/** Yaw about z, pitch about y, roll about x: the order that suits the figures' z-up world. */
export const DEFAULT_ORDER: EulerOrder = "ZYX";
const MIDDLE_LIMIT = 90;
const OUTER_LIMIT = 180;
const RING_RADII = [1.95, 1.7, 1.45] as const;
const TRY_DEG = 45;
const TRY_MS = 900;

/**
 * Whether "try it" follows the tail fin's tip rather than the nose: where the inner ring turns
 * about x (ZYX, YZX), it turns the airplane about its own nose, and at the lock the outer ring
 * turns it about that same line, so the nose would not move at all.
 */
export function followsFin(order: EulerOrder): boolean {
  return order[2] === "X";
}
const HTML = eulerFormulas as Prerendered<typeof EULER_FORMULAS>;

export interface EulerNumbers {
  /** The orientation: q_A(α) q_B(β) q_C(γ). */
  q: Quaternion;
  /** Each ring's orientation: q_A(α); q_A(α) q_B(β); q. */
  rings: [Quaternion, Quaternion, Quaternion];
  /** Each ring's axis in the world. */
  axes: [Vec3, Vec3, Vec3];
  /** The middle angle shows as ±90°. */
  locked: boolean;
  /** At the lock, whether only α + γ or only α − γ matters. */
  lock: "sum" | "difference";
  /** The direction no ring turns about at the lock: outer axis × middle axis. */
  lostAxis: Vec3;
}

function turn(axis: string, deg: number): Quaternion {
  return Quaternion.fromAxisAngle(AXIS_VECTORS[axis], degToRad(deg));
}

export function eulerNumbers(state: EulerState): EulerNumbers {
  const [a, b, c] = state.order;
  const [alpha, beta, gamma] = state.angles;
  const outer = turn(a, alpha);
  const middle = outer.mul(turn(b, beta));
  const inner = middle.mul(turn(c, gamma));
  const axes: [Vec3, Vec3, Vec3] = [
    AXIS_VECTORS[a],
    outer.rotate(AXIS_VECTORS[b]),
    middle.rotate(AXIS_VECTORS[c]),
  ];
  const lost = cross3(axes[0], axes[1]);
  const length = norm3(lost);
  return {
    q: inner,
    rings: [outer, middle, inner],
    axes,
    locked: roundedNumber(Math.abs(beta), ANGLE_DIGITS) === String(MIDDLE_LIMIT),
    lock: lockedCombination(state.order, beta),
    lostAxis: [lost[0] / length, lost[1] / length, lost[2] / length],
  };
}

export function describeEuler(state: EulerState, lang: Lang): string {
  const text = TEXT[lang];
  const { q, locked } = eulerNumbers(state);
  const sentence = text.sentence(
    state.order,
    formatDegrees(state.angles, ANGLE_DIGITS),
    formatRounded(q.s, q.x, q.y, q.z),
  );
  return locked ? sentence + text.sentenceLocked(state.order[0], state.order[2]) : sentence;
}

function isAngleWithin(value: unknown, limit: number): value is number {
  return typeof value === "number" && Number.isFinite(value) && Math.abs(value) <= limit;
}

/** `patch` over `base`, keeping what is not a valid angle or order. */
export function mergeEulerState(base: EulerState, patch: Partial<EulerState>): EulerState {
  const order = EULER_ORDERS.includes(patch.order as EulerOrder) ? (patch.order as EulerOrder) : base.order;
  const given = Array.isArray(patch.angles) && patch.angles.length === 3 ? patch.angles : base.angles;
  const limits = [OUTER_LIMIT, MIDDLE_LIMIT, OUTER_LIMIT];
  const angles = base.angles.map((old, n) =>
    isAngleWithin(given[n], limits[n]) ? roundTo(given[n], ANGLE_DIGITS) : old,
  ) as unknown as Vec3;
  return { angles, order };
}

/** A ring: a tube around its axis, and its angle's letter at the point that started on the next axis. */
class Ring {
  readonly tube: Trail;
  readonly label: Label;
  private letter = "";
  private colour = "";
  /** Where the ring meets the next coordinate axis, before any turn. */
  private start: Vec3 = [0, 0, 0];
  constructor(
    private readonly radius: number,
    name: string,
  ) {
    this.tube = new Trail({ colour: PALETTE.ink, radius: 0.035 });
    this.label = new Label(name, { colour: PALETTE.ink, pixelHeight: 18 });
  }

  /**
   * The ring of axis `axisLetter` turned by `orientation`, in `colour`. The tube is built once
   * for its axis (again only for a new order) and then only turned, so dragging a slider or
   * playing "try it" rebuilds no geometry.
   */
  set(orientation: Quaternion, axisLetter: string, colour: string): void {
    if (axisLetter !== this.letter) {
      this.letter = axisLetter;
      const next = AXIS_VECTORS["YZX"["XYZ".indexOf(axisLetter)]];
      this.start = [next[0] * this.radius, next[1] * this.radius, next[2] * this.radius];
      this.tube.setPath(circleAbout(AXIS_VECTORS[axisLetter], this.start, 96));
    }
    this.tube.quaternion.set(...toXYZW(orientation));
    if (colour !== this.colour) {
      this.colour = colour;
      this.tube.material.color.set(colour);
    }
    const at = orientation.rotate(this.start);
    this.label.position.set(at[0] * 1.08, at[1] * 1.08, at[2] * 1.08);
  }

  get objects(): [Trail, Label] {
    return [this.tube, this.label];
  }
}

const colourOf = (axis: string): string => axisColours()["XYZ".indexOf(axis)];

export const eulerScene: SceneDefinition<EulerState> = {
  id: "euler",
  usesWebGL: true,
  defaultState: () => ({ angles: [40, -25, 15], order: DEFAULT_ORDER }),
  create(container, initial, context) {
    const { lang } = context;
    const text = TEXT[lang];
    let state = mergeEulerState(eulerScene.defaultState(), initial);
    /** The angles drawn now: differ from state.angles only while "try it" plays. */
    let shown: Vec3 = [...state.angles];

    // ------------------------------------------------------------------ the 3D view
    /** Whether the nose's (or the fin's) path of the last "try it" is drawn. */
    let pathShown = false;
    /**
     * The nose's path in the nose's orange, as in the other figures; the fin's in grey, since
     * the fin's yellow would hardly show on a light page and the orange would name the nose.
     */
    const pathColour = (): string => (followsFin(state.order) ? PALETTE.guide : PALETTE.vector);
    /**
     * The key: the lock's colours always, so that it keeps its height as the middle slider
     * reaches the lock and the slider stays under the finger; the path only once "try it"
     * drew one (a press, not a drag). Nine lines took most of a phone's screen under the view.
     */
    const legendNow = (): LegendItem[] => [
      ...[0, 1, 2].map((n) => ({ colour: colourOf(state.order[n]), label: text.ring(n, state.order[n]) })),
      { colour: PALETTE.ink, label: text.legendLockedRings },
      ...airplaneLegendItems(lang),
      { colour: PALETTE.lost, label: text.legendLost, style: "dashed" },
      ...(pathShown
        ? [{ colour: pathColour(), label: followsFin(state.order) ? text.legendFin : text.legendNose }]
        : []),
    ];
    /** Draws the path of "try it", or none, and lists it in the key or not. */
    const showPath = (path: readonly Vec3[]): void => {
      nosePath.setPath(path);
      if (pathShown === path.length > 0) return;
      pathShown = path.length > 0;
      view.setLegend(legendNow());
    };
    const figure = new Figure3D(container, {
      lang,
      name: "eu",
      view: {
        label: text.canvasLabel,
        camera: { position: [4.8, 7.2, 3.9], target: [0, 0, 0] },
        narrowAspect: 1,
        legend: legendNow(),
      },
    });
    const { view, math, readout } = figure;
    const airplane = new Airplane();
    const rings = [0, 1, 2].map((n) => new Ring(RING_RADII[n], ["α", "β", "γ"][n]));
    const lost = new AxisLine(text.lostLabel, {
      colour: PALETTE.lost,
      length: 2.3,
      labelGap: 0.25,
      opacity: 0.95,
    });
    const nosePath = new Trail({ colour: PALETTE.vector, radius: 0.02 });
    view.add(new Axes({ length: 2.4, opacity: 0.45 }), airplaneLights(), airplane, nosePath, ...lost.objects);
    for (const ring of rings) view.add(...ring.objects);

    // ------------------------------------------------------------------ controls
    const limits = [OUTER_LIMIT, MIDDLE_LIMIT, OUTER_LIMIT];
    const sliders = [0, 1, 2].map((n) =>
      slider({
        label: text.angle(n, state.order[n]),
        min: -limits[n],
        max: limits[n],
        step: 1,
        value: state.angles[n],
        unit: "°",
        digits: ANGLE_DIGITS,
        lang,
        onInput: (value) => {
          figure.stopAnimation();
          const [a, b, c] = state.angles.map((old, k) => (k === n ? value : old));
          setState({ ...state, angles: [a, b, c] });
        },
      }),
    );
    const orderId = uniqueId("order");
    const orderSelect = el("select", { id: orderId });
    for (const o of EULER_ORDERS) orderSelect.append(el("option", { value: o }, o));
    orderSelect.value = state.order;
    orderSelect.addEventListener("change", () => {
      figure.stopAnimation();
      setState({ ...state, order: orderSelect.value as EulerOrder });
    });
    const orderField = el(
      "div",
      { class: "field eu-order" },
      el("label", { for: orderId }, text.order),
      orderSelect,
    );
    const intrinsicNote = el("p", { class: "fig-small" });
    const tryButton = figureButton(text.tryIt, () => tryIt(), { action: "play" });
    const lockNote = el("p", { class: "fig-note eu-lock", "aria-live": "polite" });
    // Below the button, so that nothing above it changes height as "try it" ends; always in
    // the page (empty between tries), so that a screen reader hears what is written into it.
    const tryNote = el("p", { class: "fig-note eu-try", "aria-live": "polite" });
    const controls = el(
      "section",
      { class: "eu-controls", "aria-label": text.anglesHeading },
      el("div", { class: "fig-controls" }, orderField, ...sliders.map((s) => s.element)),
      intrinsicNote,
      lockNote,
      playbackGroup(text.tryIt, tryButton),
      tryNote,
    );

    const formula = math.box();
    const numbers = el(
      "section",
      { class: "fig-numbers" },
      el("h3", { class: "fig-heading" }, text.numbersHeading),
      formula,
    );
    figure.mount([controls, numbers]);

    // ------------------------------------------------------------------ behaviour
    function setState(next: EulerState): void {
      show(next);
      context.onStateChange?.(getState());
    }

    /** Shows a new state at rest: no path or result of "try it" left from the last one. */
    function show(next: EulerState): void {
      const orderChanged = next.order !== state.order;
      state = next;
      shown = [...state.angles];
      showPath([]);
      tryNote.textContent = "";
      if (orderChanged) relabel();
      update();
    }

    /** For a new order: the sliders' names and the key (both are made for the first one). */
    function relabel(): void {
      sliders.forEach((s, n) => {
        s.relabel(text.angle(n, state.order[n]));
      });
      view.setLegend(legendNow());
    }

    /** Turns the outer ring by TRY_DEG, then the inner one, drawing the nose's path (or the fin's: followsFin). */
    function tryIt(): void {
      const start: Vec3 = [...state.angles];
      const point = followsFin(state.order) ? FIN_TIP : NOSE_TIP;
      const noseAt = (angles: Vec3): Vec3 => eulerNumbers({ angles, order: state.order }).q.rotate(point);
      const at = (t: number): Vec3 => [
        start[0] + TRY_DEG * Math.min(1, 2 * t),
        start[1],
        start[2] + TRY_DEG * Math.max(0, 2 * t - 1),
      ];
      const path: Vec3[] = [];
      for (let k = 0; k <= 64; k++) path.push(noseAt(at(k / 64)));
      nosePath.material.color.set(pathColour());
      showPath(path);
      tryNote.textContent = "";
      nosePath.setProgress(0);
      figure.animate(
        TRY_MS * 2,
        (t) => {
          shown = at(t);
          nosePath.setProgress(t);
          draw();
        },
        () => {
          // The outer and inner angles stay within ±180° as the sliders show them.
          const wrap = (a: number): number => ((((a + 180) % 360) + 360) % 360) - 180;
          const end = at(1);
          state = { ...state, angles: [wrap(end[0]), end[1], wrap(end[2])] };
          shown = [...state.angles];
          sliders.forEach((s, n) => {
            s.set(state.angles[n]);
          });
          update();
          tryNote.textContent = text.tryDone(state.order[0], state.order[2], followsFin(state.order));
          context.onStateChange?.(getState());
        },
      );
    }

    /** Puts the rings and the airplane where `shown` says. */
    function draw(): void {
      const n = eulerNumbers({ angles: shown, order: state.order });
      rings.forEach((ring, k) => {
        ring.set(n.rings[k], state.order[k], n.locked && k !== 1 ? PALETTE.ink : colourOf(state.order[k]));
      });
      airplane.setOrientation(n.q);
      lost.visible = n.locked;
      if (n.locked) lost.set(n.lostAxis);
      view.requestRender();
    }

    function update(): void {
      draw();
      const n = eulerNumbers(state);
      const [first, second, third] = state.order;
      intrinsicNote.textContent = text.intrinsic(state.order, first, second, third);
      // Written only when it changes: a live region says again whatever is written into it.
      const note = n.locked ? text.locked(first, third, n.lock) : text.free;
      if (lockNote.textContent !== note) lockNote.textContent = note;
      lockNote.dataset.locked = String(n.locked);
      hideKeepingFocus(tryButton, !n.locked, () => sliders[1].element.querySelector("input"));
      showLiveFormula(formula, HTML.product, {
        ...Object.fromEntries(
          state.angles.map((a, k) => [`h.${k}`, roundedNumber(a / 2, 2).replace("-", "−")]),
        ),
        ...Object.fromEntries([...state.order].map((axis, k) => [`u.${k}`, AXIS_UNITS[axis]])),
        ...quaternionValues("q", n.q),
      });
      readout.textContent = describeEuler(state, lang);
      math.refresh();
    }

    function getState(): EulerState {
      return { angles: [...state.angles], order: state.order };
    }

    update();

    return {
      setState(patch) {
        figure.stopAnimation();
        show(mergeEulerState(state, patch));
        orderSelect.value = state.order;
        sliders.forEach((s, n) => {
          s.set(state.angles[n]);
        });
      },
      getState,
      describe: () => describeEuler(state, lang),
      render: () => view.requestRender(),
      dispose: () => figure.dispose(),
    };
  },
};
