/**
 * Composition of rotations (lecture rows 19–20): first q₁, then q₂, is the single rotation
 * q₂q₁, because q₂(q₁ p q₁⁻¹)q₂⁻¹ = (q₂q₁) p (q₂q₁)⁻¹.
 *
 * The picture: p turned by q₁ and then by q₂ (two arcs) against p turned once by q₂q₁ (one
 * arc), reaching the same vector; the numbers of both ways are shown and compared. Below, the
 * cost of composing as quaternions and as matrices: operation counts found by running the
 * formulas (./composition-counts.ts) and a live timing in the reader's browser
 * (./composition-timing.ts).
 */
import type { Lang } from "../i18n/lang";
import { proseNumber } from "../i18n/numbers";
import {
  type AxisAngle,
  degToRad,
  MAX_ANGLE_DEG,
  radToDeg,
  readAxisAngle,
  readVector,
} from "../input/domain";
import { toQuaternion } from "../input/rotation";
import { formatRounded, formatVector, tinyNumber } from "../math/notation";
import { Quaternion, type Vec3 } from "../math/quaternion";
import { norm3 } from "../math/vec3";
import { vectorField } from "../ui/controls";
import { el, setAvailable } from "../ui/dom";
import { axisAngleControls, formatAxisAngle } from "./axis-angle";
import { type CompositionCosts, compositionCosts, type OperationCounts } from "./composition-counts";
import type { TimingResult } from "./composition-timing";
import type COMPOSITION_FORMULAS from "./formulas/composition";
import compositionFormulas from "./formulas/composition.ts?prerendered";
import { numberValues, type Prerendered, quaternionValues, showLiveFormula } from "./live-tex";
import { PALETTE } from "./palette";
import type { SceneDefinition } from "./scene";
import { Figure3D, figureButton } from "./three/figure";
import { Arrow, Axes, AxisLine, Trail } from "./three/helpers";
import { axisLegendItems } from "./three/legend";
import "./composition.css";
import { TEXT } from "./text/composition";

export interface CompositionState {
  q1: AxisAngle;
  q2: AxisAngle;
  p: Vec3;
}

const HTML = compositionFormulas as Prerendered<typeof COMPOSITION_FORMULAS>;

const PLAY_MS = 2600;
/**
 * Compositions per side per round, and timed rounds: 5 000 000 each way. A chunk takes a few
 * milliseconds, long against the coarse clock browsers give pages (0.1 ms) and short enough
 * that the page stays responsive between chunks.
 */
const TIMING_CHUNK = 250_000;
const TIMING_ROUNDS = 20;

export interface CompositionNumbers {
  q1: Quaternion;
  q2: Quaternion;
  /** The single rotation: q₁ then q₂. */
  q2q1: Quaternion;
  /** q₁ p q₁⁻¹ */
  afterFirst: Vec3;
  /** q₂ (q₁ p q₁⁻¹) q₂⁻¹ */
  stepwise: Vec3;
  /** (q₂q₁) p (q₂q₁)⁻¹ */
  single: Vec3;
  /** (q₁q₂) p (q₁q₂)⁻¹: the wrong order, q₂ first. */
  wrongOrder: Vec3;
  /** The wrong order lands elsewhere (false when the two rotations commute). */
  wrongDiffers: boolean;
  /** Largest component of |stepwise − single|. */
  difference: number;
  /** The two ways agree to rounding. */
  agree: boolean;
  /** q₂q₁ as one rotation, with the angle in [0°, 180°]. */
  combined: { axis: Vec3; angleDeg: number };
}

/** The rotation q describes, as an axis and an angle from 0° to 180° (−q gives the same). */
export function asRotation(q: Quaternion): { axis: Vec3; angleDeg: number } {
  const { axis, angle } = q.toAxisAngle();
  // toAxisAngle gives θ in [0, 2π]; θ > π about v̂ is the same rotation as 2π − θ about −v̂.
  if (angle > Math.PI) {
    return { axis: [-axis[0], -axis[1], -axis[2]], angleDeg: radToDeg(2 * Math.PI - angle) };
  }
  return { axis, angleDeg: radToDeg(angle) };
}

export function compositionNumbers(state: CompositionState): CompositionNumbers {
  const q1 = toQuaternion(state.q1);
  const q2 = toQuaternion(state.q2);
  const q2q1 = q2.mul(q1);
  const afterFirst = q1.rotate(state.p);
  const stepwise = q2.rotate(afterFirst);
  const single = q2q1.rotate(state.p);
  const wrongOrder = q1.mul(q2).rotate(state.p);
  const difference = Math.max(...stepwise.map((c, n) => Math.abs(c - single[n])));
  const size = Math.max(1, norm3(state.p));
  const wrongDifference = Math.max(...wrongOrder.map((c, n) => Math.abs(c - single[n])));
  return {
    q1,
    q2,
    q2q1,
    afterFirst,
    stepwise,
    single,
    difference,
    agree: difference <= 1e-12 * size,
    combined: asRotation(q2q1),
    wrongOrder,
    wrongDiffers: wrongDifference > 1e-9 * size,
  };
}

/** Points along the turn of p by `rotation`, from p (fraction 0) to its image (fraction 1). */
export function arcPoints(
  rotation: AxisAngle | { axis: Vec3; angleDeg: number },
  p: Vec3,
  count = 48,
): Vec3[] {
  const points: Vec3[] = [];
  for (let n = 0; n <= count; n++) {
    const angle = degToRad((n / count) * rotation.angleDeg);
    points.push(Quaternion.fromAxisAngle(rotation.axis, angle).rotate(p));
  }
  return points;
}

const roundedQ = (q: Quaternion): string => formatRounded(q.s, q.x, q.y, q.z);

function rotationText(r: { axis: Vec3; angleDeg: number }, lang: Lang): string {
  return formatAxisAngle(r, lang);
}

export function describeComposition(state: CompositionState, lang: Lang): string {
  const text = TEXT[lang];
  const n = compositionNumbers(state);
  const sentence = text.describe({
    p: formatVector(state.p),
    q1: rotationText(state.q1, lang),
    q2: rotationText(state.q2, lang),
    afterFirst: formatVector(n.afterFirst),
    stepwise: formatVector(n.stepwise),
    q2q1: roundedQ(n.q2q1),
    combined: text.combined(rotationText(n.combined, lang)),
    single: formatVector(n.single),
    agree: n.agree,
    wrong: formatVector(n.wrongOrder),
    wrongDiffers: n.wrongDiffers,
  });
  return norm3(state.p) === 0 ? `${sentence} ${text.zeroVector}` : sentence;
}

/** The timing result as a sentence in the page's language. */
export function describeTiming(result: TimingResult, lang: Lang): string {
  const text = TEXT[lang];
  if (!(result.quaternionNs > 0) || !(result.matrixNs > 0) || !Number.isFinite(result.ratio))
    return text.tooFast;
  return text.timingResult({
    quaternion: proseNumber(result.quaternionNs, lang, { decimals: 1 }),
    matrix: proseNumber(result.matrixNs, lang, { decimals: 1 }),
    ratio: proseNumber(result.ratio, lang, { decimals: 2 }),
    compositions: proseNumber(result.compositions, lang),
    rounds: proseNumber(TIMING_ROUNDS, lang),
    difference: tinyNumber(result.maxDifference),
    agree: result.maxDifference < 1e-6,
  });
}

/**
 * The length every vector is drawn with (rotations keep lengths, so one scale fits all): shorter
 * than the axes, so that a vector along an axis keeps its label apart from the axis' label.
 */
const DRAWN_LENGTH = 1.15;
const AXIS_LINE = { length: 1.75, labelGap: 0.2, opacity: 0.9 };

/** Where a point moving along `points` is at fraction t (0..1), linearly between samples. */
function along(points: readonly Vec3[], t: number): Vec3 {
  const f = Math.min(1, Math.max(0, t)) * (points.length - 1);
  const n = Math.min(points.length - 2, Math.floor(f));
  const u = f - n;
  const a = points[n];
  const b = points[n + 1];
  return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
}

/** An arc too short to draw as a tube (turn by 0°, or p on the axis). */
function degenerate(points: readonly Vec3[]): boolean {
  const a = points[0];
  return points.every((b) => Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]) < 1e-6);
}

export const compositionScene: SceneDefinition<CompositionState> = {
  id: "composition",
  usesWebGL: true,
  defaultState: () => ({
    q1: { axis: [0, 0, 1], angleDeg: 90 },
    q2: { axis: [1, 0, 0], angleDeg: 90 },
    p: [1, 0, 0],
  }),
  create(container, initial, context) {
    const lang = context.lang;
    const text = TEXT[lang];
    const defaults = compositionScene.defaultState();
    let state: CompositionState = {
      q1: readAxisAngle(initial.q1, MAX_ANGLE_DEG) ?? defaults.q1,
      q2: readAxisAngle(initial.q2, MAX_ANGLE_DEG) ?? defaults.q2,
      p: readVector(initial.p) ?? defaults.p,
    };
    /** Animation progress, 0..1; 1 at rest: both paths fully drawn, both arrows at the end. */
    let progress = 1;
    const timing = new AbortController();

    // ------------------------------------------------------------------ the 3D view
    const figure = new Figure3D(container, {
      lang,
      name: "cmp",
      view: {
        label: text.canvasLabel,
        // Looking a little down on the upper half, where p travels by default.
        camera: { position: [4.6, 3.0, 3.1], target: [0, 0, 0.35] },
        legend: [
          ...axisLegendItems(lang),
          { colour: PALETTE.vector, label: text.legend.p },
          { colour: PALETTE.first, label: text.legend.first },
          { colour: PALETTE.first, label: text.legend.afterFirst, style: "faint" },
          { colour: PALETTE.second, label: text.legend.second },
          { colour: PALETTE.result, label: text.legend.single, style: "faint" },
          { colour: PALETTE.faint, label: text.legend.wrong },
          { colour: PALETTE.rotationAxis, label: text.legend.axes, style: "dashed" },
        ],
      },
    });
    const { view, readout } = figure;
    const arrowP = new Arrow({ colour: PALETTE.vector, label: "p" });
    const arrowFirst = new Arrow({ colour: PALETTE.first, label: "p₁", opacity: 0.55 });
    const arrowStepwise = new Arrow({ colour: PALETTE.second, label: "p₂" });
    // Wide and faint, so that where the two ways agree the thin arrow shows inside it.
    const arrowSingle = new Arrow({ colour: PALETTE.result, label: "p′", opacity: 0.45, radius: 0.05 });
    const arrowWrong = new Arrow({ colour: PALETTE.faint, label: "p″", opacity: 0.7 });
    const arcFirst = new Trail({ colour: PALETTE.first });
    const arcSecond = new Trail({ colour: PALETTE.second });
    const arcSingle = new Trail({ colour: PALETTE.result, radius: 0.028, opacity: 0.45 });
    const axisLines = [
      new AxisLine("q₁", { colour: PALETTE.rotationAxis, ...AXIS_LINE }),
      new AxisLine("q₂", { colour: PALETTE.rotationAxis, ...AXIS_LINE }),
      new AxisLine("q₂q₁", { colour: PALETTE.result, ...AXIS_LINE }),
    ] as const;
    view.add(new Axes({ length: 1.6 }), arcFirst, arcSecond, arcSingle);
    view.add(arrowP, arrowFirst, arrowStepwise, arrowSingle, arrowWrong);
    for (const axis of axisLines) view.add(...axis.objects);
    let paths: { first: Vec3[]; second: Vec3[]; single: Vec3[] } = { first: [], second: [], single: [] };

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
          changed();
        },
      }),
    );
    const pField = vectorField({
      label: text.vector,
      value: state.p,
      lang,
      onValid: (p) => {
        state = { ...state, p };
        changed();
      },
    });
    const playButton = figureButton(text.play, () => play(), { action: "play" });
    const controls = el(
      "div",
      { class: "fig-controls" },
      ...rotationFields.map((field, n) =>
        el(
          "fieldset",
          { class: "fig-group" },
          el("legend", {}, `${text.rotation} ${n === 0 ? "q₁" : "q₂"}`),
          field.element,
        ),
      ),
      el("div", { class: "fig-group cmp-vector" }, pField.element),
      el("div", { class: "fig-buttons" }, playButton),
    );

    // ------------------------------------------------------------------ numbers
    // One formula per line: a phone may wrap a line at "=", which reads badly inside a list.
    const boxes = figure.math;
    const math = {
      q1: boxes.box(),
      first: boxes.box(),
      q2: boxes.box(),
      second: boxes.box(),
      product: boxes.box(),
      single: boxes.box(),
      wrong: boxes.box(),
      wrongVerdict: boxes.box(),
    };
    const verdict = el("p", { class: "fig-note" });
    const numbers = el(
      "section",
      { class: "fig-numbers" },
      el("h3", { class: "fig-heading" }, text.numbersHeading),
      math.q1,
      math.first,
      math.q2,
      math.second,
      math.product,
      math.single,
      verdict,
      math.wrong,
      math.wrongVerdict,
    );

    // ------------------------------------------------------------------ costs
    const costs = compositionCosts();
    const cell = (counts: OperationCounts, key: keyof OperationCounts): HTMLElement =>
      el("td", {}, counts[key] === 0 ? "–" : String(counts[key]));
    const table = el(
      "table",
      { class: "cmp-table" },
      el(
        "thead",
        {},
        el(
          "tr",
          {},
          el("th", { scope: "col" }, text.costColumns[0]),
          // The words for wide tables and screen readers, the symbols on narrow screens.
          ...text.costSymbols.map((symbol, n) =>
            el(
              "th",
              { scope: "col" },
              el("span", { class: "cmp-long" }, text.costColumns[n + 1]),
              el("span", { class: "cmp-short", "aria-hidden": "true" }, symbol),
            ),
          ),
        ),
      ),
      el(
        "tbody",
        {},
        ...(Object.keys(text.costRows) as (keyof CompositionCosts)[]).map((key) =>
          el(
            "tr",
            {},
            el("th", { scope: "row" }, text.costRows[key]),
            cell(costs[key], "multiplications"),
            cell(costs[key], "additions"),
            cell(costs[key], "doublings"),
          ),
        ),
      ),
    );
    const timingOutput = el("p", { class: "cmp-timing-result", "aria-live": "polite" });
    const measureButton = figureButton(text.measure, () => void measure(), { primary: true });
    const cost = el(
      "section",
      { class: "fig-numbers cmp-cost" },
      el("h3", { class: "fig-heading" }, text.costHeading),
      el("p", { class: "fig-note" }, text.costIntro),
      el("div", { class: "cmp-table-wrap" }, table),
      el("p", { class: "fig-small" }, text.costNote),
      el("h3", { class: "fig-heading" }, text.timingHeading),
      el("p", {}, text.timingIntro(proseNumber(TIMING_CHUNK * TIMING_ROUNDS, lang))),
      el("div", { class: "fig-buttons" }, measureButton),
      timingOutput,
    );

    figure.mount([controls, numbers], [cost]);

    // ------------------------------------------------------------------ behaviour
    async function measure(): Promise<void> {
      setAvailable(measureButton, false);
      timingOutput.textContent = text.measuring("0%");
      try {
        // The timing code loads when a reader asks for a measurement: most never do, and an
        // embedded figure should not carry it (see the README's Performance section).
        const { timeCompositions } = await import("./composition-timing");
        const result = await timeCompositions({
          chunk: TIMING_CHUNK,
          rounds: TIMING_ROUNDS,
          signal: timing.signal,
          onProgress: (fraction) => {
            timingOutput.textContent = text.measuring(`${Math.round(fraction * 100)}%`);
          },
        });
        if (result) timingOutput.textContent = describeTiming(result, lang);
      } finally {
        setAvailable(measureButton, true);
      }
    }

    function play(): void {
      figure.animate(PLAY_MS, (t) => {
        progress = t;
        showProgress();
      });
    }

    /** Puts the moving arrows and the growing arcs where `progress` says. */
    function showProgress(): void {
      const t = progress;
      // The two-step path spends the first half on q₁ and the second on q₂.
      const firstShare = Math.min(1, 2 * t);
      const secondShare = Math.max(0, 2 * t - 1);
      arcFirst.setProgress(firstShare);
      arcSecond.setProgress(secondShare);
      arcSingle.setProgress(t);
      const stepwiseTip = t < 0.5 ? along(paths.first, firstShare) : along(paths.second, secondShare);
      arrowStepwise.setVector(stepwiseTip);
      arrowSingle.setVector(along(paths.single, t));
      arrowFirst.visible = t >= 0.5;
      // At rest the two final arrows coincide: one label for both then.
      const together = t >= 1;
      arrowStepwise.label?.setText(together ? "p₂ = p′" : "p₂");
      if (arrowSingle.label) arrowSingle.label.visible = !together;
      view.requestRender();
    }

    function update(): void {
      const n = compositionNumbers(state);
      const length = norm3(state.p);
      const scale = length > 0 ? DRAWN_LENGTH / length : 0;
      const drawn = (v: Vec3): Vec3 => [v[0] * scale, v[1] * scale, v[2] * scale];
      const p = drawn(state.p);
      paths = {
        first: arcPoints(state.q1, p),
        second: arcPoints(state.q2, drawn(n.afterFirst)),
        single: arcPoints(n.combined, p),
      };
      arcFirst.setPath(degenerate(paths.first) ? [] : paths.first);
      arcSecond.setPath(degenerate(paths.second) ? [] : paths.second);
      arcSingle.setPath(degenerate(paths.single) ? [] : paths.single);
      arrowP.setVector(p);
      arrowFirst.setVector(drawn(n.afterFirst));
      arrowWrong.setVector(drawn(n.wrongOrder));
      // Where the order does not matter it would sit on the right answer, label over label.
      arrowWrong.visible = n.wrongDiffers;
      // It can also land on p₁ (it does by default): then one label names both.
      const onFirst =
        Math.max(...n.wrongOrder.map((c, k) => Math.abs(c - n.afterFirst[k]))) <= 1e-9 * Math.max(1, length);
      arrowWrong.label?.setText(onFirst ? "p″ = p₁" : "p″");
      if (arrowFirst.label) arrowFirst.label.visible = !onFirst || !n.wrongDiffers;
      axisLines[0].set(state.q1.axis);
      axisLines[1].set(state.q2.axis);
      const combinedVisible = n.combined.angleDeg > 1e-9;
      axisLines[2].visible = combinedVisible;
      if (combinedVisible) axisLines[2].set(n.combined.axis);
      figure.stopAnimation();
      progress = 1;
      showProgress();

      const pure = (name: string, v: Vec3) => quaternionValues(name, { s: 0, x: v[0], y: v[1], z: v[2] });
      showLiveFormula(math.q1, HTML.q1, quaternionValues("q1", n.q1));
      showLiveFormula(math.first, HTML.first, pure("first", n.afterFirst));
      showLiveFormula(math.q2, HTML.q2, quaternionValues("q2", n.q2));
      showLiveFormula(math.second, HTML.second, pure("second", n.stepwise));
      showLiveFormula(math.product, HTML.product, {
        ...quaternionValues("q2q1", n.q2q1),
        ...numberValues("angle", n.combined.angleDeg, 1),
      });
      showLiveFormula(math.single, HTML.single, pure("single", n.single));
      showLiveFormula(math.wrong, HTML.wrong, pure("wrong", n.wrongOrder));
      showLiveFormula(math.wrongVerdict, n.wrongDiffers ? HTML.wrongDiffers : HTML.wrongSame, {});
      const difference = tinyNumber(n.difference);
      verdict.textContent = !n.agree
        ? text.disagree(difference)
        : n.difference === 0
          ? text.agreeExactly
          : text.agree(difference);
      verdict.dataset.agree = String(n.agree);
      readout.textContent = describeComposition(state, lang);
      boxes.refresh();
    }

    function getState(): CompositionState {
      return {
        q1: { axis: [...state.q1.axis], angleDeg: state.q1.angleDeg },
        q2: { axis: [...state.q2.axis], angleDeg: state.q2.angleDeg },
        p: [...state.p],
      };
    }

    update();

    return {
      setState(patch) {
        state = {
          q1: patch.q1 === undefined ? state.q1 : (readAxisAngle(patch.q1, MAX_ANGLE_DEG) ?? state.q1),
          q2: patch.q2 === undefined ? state.q2 : (readAxisAngle(patch.q2, MAX_ANGLE_DEG) ?? state.q2),
          p: patch.p === undefined ? state.p : (readVector(patch.p) ?? state.p),
        };
        rotationFields[0].set(state.q1);
        rotationFields[1].set(state.q2);
        pField.set(state.p);
        update();
      },
      getState,
      describe: () => describeComposition(state, lang),
      render: () => view.requestRender(),
      dispose() {
        timing.abort();
        figure.dispose();
      },
    };
  },
};
