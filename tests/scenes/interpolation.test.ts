// @vitest-environment happy-dom
import fc from "fast-check";
import { Quaternion as ThreeQuaternion } from "three";
import { afterEach, describe, expect, it, vi } from "vitest";
import { fromEuler } from "../../src/math/euler-angles";
import type { Vec3 } from "../../src/math/quaternion";
import { fromXYZW, toXYZW } from "../../src/math/xyzw";
import {
  anglesAt,
  describeInterpolation,
  type InterpolationState,
  interpolationNumbers,
  interpolationScene,
  mergeInterpolationState,
  slerpAt,
} from "../../src/scenes/interpolation";
import { TEXT } from "../../src/scenes/text/interpolation";
import { readSceneParams } from "../../src/url/scene-params";

const DEG = Math.PI / 180;
const anglesArb = fc.tuple(
  fc.double({ min: -180, max: 180, noNaN: true }),
  fc.double({ min: -89, max: 89, noNaN: true }),
  fc.double({ min: -180, max: 180, noNaN: true }),
);

describe("the numbers", () => {
  it("both ways start at A and end at B", () => {
    fc.assert(
      fc.property(anglesArb, anglesArb, (from, to) => {
        const state: InterpolationState = { from, to, t: 1 };
        const a = fromEuler([from[0] * DEG, from[1] * DEG, from[2] * DEG], "ZYX");
        const b = fromEuler([to[0] * DEG, to[1] * DEG, to[2] * DEG], "ZYX");
        for (const at of [anglesAt, slerpAt]) {
          expect(at(state, 0).sameRotation(a, 1e-9)).toBe(true);
          expect(at(state, 1).sameRotation(b, 1e-9)).toBe(true);
        }
      }),
    );
  });

  it("slerp's way is three.js's slerp, and never turns further in all than the angles' way", () => {
    fc.assert(
      fc.property(anglesArb, anglesArb, fc.double({ min: 0, max: 1, noNaN: true }), (from, to, t) => {
        const state: InterpolationState = { from, to, t };
        const a = new ThreeQuaternion(...toXYZW(slerpAt(state, 0)));
        const b = new ThreeQuaternion(...toXYZW(slerpAt(state, 1)));
        expect(fromXYZW(a.slerp(b, t).toArray()).sameRotation(slerpAt(state, t), 1e-9)).toBe(true);
        const n = interpolationNumbers(state);
        expect(n.slerpTurnDeg).toBeLessThanOrEqual(n.anglesTurnDeg + 1e-6);
      }),
      { numRuns: 40 },
    );
  });

  it("the default: the angles turn 165.5° in all and unevenly; slerp turns 158.9° at an even rate", () => {
    const state = interpolationScene.defaultState();
    const n = interpolationNumbers(state);
    expect(n.anglesTurnDeg).toBeCloseTo(165.5, 1);
    expect(n.slerpTurnDeg).toBeCloseTo(158.9, 1);
    expect(n.anglesSpeedRatio).toBeCloseTo(1.26, 2);
    // Slerp's eighths are equal: the same turn between each pair of dots.
    const steps = [0, 1, 2, 3, 4, 5, 6, 7].map((k) =>
      slerpAt(state, k / 8).angleTo(slerpAt(state, (k + 1) / 8)),
    );
    for (const step of steps) expect(step).toBeCloseTo(steps[0], 12);
    // Halfway, the two ways are 20° and more apart.
    expect(anglesAt(state, 0.5).angleTo(slerpAt(state, 0.5)) / DEG).toBeGreaterThan(20);
  });

  it("Polish counts the times as Polish does: 1.26 raza, 2 razy, ∞ razy", () => {
    expect(TEXT.pl.comparison("165.5", "158.9", "1.26")).toContain("obraca się 1.26 raza dalej");
    expect(TEXT.pl.comparison("165.5", "158.9", "2")).toContain("obraca się 2 razy dalej");
    expect(TEXT.pl.comparison("165.5", "158.9", "∞")).toContain("obraca się ∞ razy dalej");
  });

  it("the readout in both languages", () => {
    const state = interpolationScene.defaultState();
    expect(describeInterpolation(state, "en")).toBe(
      "From (0°, 0°, 0°) to (90°, -60°, 90°), shown at t = 0.5: interpolating the angles turns the airplane through 165.5° in all, slerp through 158.9°.",
    );
    expect(describeInterpolation(state, "pl")).toContain("przy slerpie o 158.9°");
  });

  it("keeps what is not an angle or a t in [0, 1]", async () => {
    const base = interpolationScene.defaultState();
    expect(mergeInterpolationState(base, { t: 2 }).t).toBe(base.t);
    expect(mergeInterpolationState(base, { from: [1, Number.NaN, 0] as unknown as Vec3 }).from).toEqual(
      base.from,
    );
    const { patch, errors } = await readSceneParams(
      "interpolation",
      new URLSearchParams("from=10,20,30&to=1,2&t=0.25"),
      "pl",
    );
    expect(patch).toEqual({ from: [10, 20, 30], t: 0.25 });
    expect(errors).toHaveLength(1);
  });
});

const mounted: { dispose(): void }[] = [];
afterEach(() => {
  for (const m of mounted.splice(0)) m.dispose();
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

describe("the figure in a page", { timeout: 20_000 }, () => {
  it("typing an angle of B changes both ways and the comparison; t moves both airplanes", () => {
    const container = document.createElement("div");
    document.body.append(container);
    const onStateChange = vi.fn();
    const instance = interpolationScene.create(container, interpolationScene.defaultState(), {
      lang: "en",
      onStateChange,
    });
    mounted.push(instance);
    const fields = container.querySelectorAll<HTMLFieldSetElement>(".euler-field");
    expect(fields).toHaveLength(2);
    expect(container.querySelector(".euler-field select"), "the order is fixed").toBeNull();
    const input = fields[1].querySelectorAll("input")[2];
    input.value = "0";
    input.dispatchEvent(new Event("input"));
    expect(instance.getState().to).toEqual([90, -60, 0]);
    expect(onStateChange).toHaveBeenCalled();
    // Two angles about perpendicular axes turn at a steady rate: no "fastest eighth" then.
    expect(container.querySelector(".fig-numbers")?.textContent).not.toContain("fastest");
    // One angle alone: the two ways are the same, and the figure says so.
    const second = fields[1].querySelectorAll("input")[1];
    second.value = "0";
    second.dispatchEvent(new Event("input"));
    expect(container.querySelector(".fig-numbers")?.textContent).toContain("the two ways are the same");
    // One angle alone, the long way round: one fixed axis still, not an axis that changes.
    instance.setState({ from: [170, 0, 0], to: [-170, 0, 0] });
    const note = container.querySelector(".fig-numbers")?.textContent;
    expect(note).toContain("one fixed axis");
    expect(note).toContain("340°");
    expect(note).toContain("20°");
    expect(note).not.toContain("keeps changing");
    const t = container.querySelector<HTMLInputElement>('input[type="range"]') as HTMLInputElement;
    t.value = "0.25";
    t.dispatchEvent(new Event("input"));
    expect(instance.getState().t).toBe(0.25);
    expect(container.querySelector('[role="status"]')?.textContent).toContain("shown at t = 0.25");
  });
});
