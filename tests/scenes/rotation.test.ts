// @vitest-environment happy-dom
import fc from "fast-check";
import { Vector3 } from "three";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { roundedNumber } from "../../src/math/notation";
import type { Vec3 } from "../../src/math/quaternion";
import {
  createRotationScene,
  defaultRotationState,
  describeRotation,
  mergeRotationState,
  partialRotation,
  type RotationState,
  rotationNumbers,
  rotationScene,
  sandwichCase,
  suggestedP,
} from "../../src/scenes/rotation";
import { NEEDS_WEBGL } from "../../src/scenes/text/common";
import { mathBoxes } from "../../src/ui/math-boxes";
import { formulaText, slotElement } from "./formula-text";
import { fakeEnvironment } from "./three/fake-environment";

const DEG = Math.PI / 180;

/** The oracle: three.js's own axis–angle rotation, which knows nothing of quaternions here. */
function threeRotate(axis: Vec3, angleDeg: number, p: Vec3): Vec3 {
  const v = new Vector3(...p).applyAxisAngle(new Vector3(...axis).normalize(), angleDeg * DEG);
  return [v.x, v.y, v.z];
}

function vectorText(v: Vec3): string {
  return `(${v.map((c) => roundedNumber(c)).join(", ")})`;
}

function closeAll(actual: ArrayLike<number>, expected: readonly number[], digits: number): void {
  expect(actual.length).toBe(expected.length);
  for (const [i, c] of expected.entries()) expect(actual[i]).toBeCloseTo(c, digits);
}

const state = (patch: Partial<RotationState>): RotationState => ({ ...defaultRotationState(), ...patch });

let container: HTMLElement;
const errors: unknown[] = [];

beforeEach(() => {
  container = document.createElement("div");
  document.body.append(container);
  errors.length = 0;
  vi.spyOn(console, "error").mockImplementation((...args) => errors.push(args));
  vi.spyOn(console, "warn").mockImplementation((...args) => errors.push(args));
});

afterEach(() => {
  container.remove();
  vi.restoreAllMocks();
});

describe("the numbers", () => {
  it("the default is the lecture's simplest case: i turned by 90° about k is j", () => {
    const n = rotationNumbers(defaultRotationState());
    const h = Math.SQRT1_2;
    closeAll(n.q.toArray(), [h, 0, 0, h], 15);
    closeAll(n.sandwich.toArray(), [0, 0, 1, 0], 15);
    // q p = [cos45°, sin45° k][0, i] = [0, cos45° i + sin45° ki] = [0, 0.707i + 0.707j].
    closeAll(n.half.toArray(), [0, h, h, 0], 15);
  });

  it("q p q⁻¹ rotates like three.js's axis–angle rotation, q⁻¹ p q the other way, and stays pure", () => {
    const component = fc.double({ min: -5, max: 5, noNaN: true });
    const vec = fc.tuple(component, component, component);
    const axis = vec.filter((v) => Math.hypot(...v) > 1e-3);
    fc.assert(
      fc.property(axis, fc.integer({ min: -360, max: 360 }), vec, fc.boolean(), (a, angleDeg, p, inverse) => {
        const n = rotationNumbers({ axis: a, angleDeg, p, inverse });
        const expected = threeRotate(a, inverse ? -angleDeg : angleDeg, p);
        for (let c = 0; c < 3; c++) expect(Math.abs(n.rotated[c] - expected[c])).toBeLessThan(1e-9);
        expect(Math.abs(n.sandwich.s)).toBeLessThan(1e-9);
        expect(n.turnDeg).toBe(inverse ? -angleDeg : angleDeg);
      }),
    );
  });

  it("the left product's scalar is −sin ½θ (v̂ · p) for q p and +sin ½θ (v̂ · p) for q⁻¹ p", () => {
    const component = fc.double({ min: -3, max: 3, noNaN: true });
    const vec = fc.tuple(component, component, component);
    fc.assert(
      fc.property(
        vec.filter((v) => Math.hypot(...v) > 1e-3),
        fc.integer({ min: -360, max: 360 }),
        vec,
        fc.boolean(),
        (a, angleDeg, p, inverse) => {
          const length = Math.hypot(...a);
          const along = (a[0] * p[0] + a[1] * p[1] + a[2] * p[2]) / length;
          const expected = (inverse ? 1 : -1) * Math.sin((angleDeg * DEG) / 2) * along;
          expect(rotationNumbers({ axis: a, angleDeg, p, inverse }).half.s).toBeCloseTo(expected, 10);
        },
      ),
    );
  });

  it("the animation turns p at constant angular speed, from p to the result", () => {
    const s = state({ axis: [1, 1, 1], angleDeg: 120, p: [1, 0, 0] });
    expect(partialRotation(s, 0).map((c) => Number(c.toFixed(12)))).toEqual([1, 0, 0]);
    // 120° about (1, 1, 1) sends x to y; a quarter of the way is 30°.
    const end = partialRotation(s, 1);
    closeAll(end, [0, 1, 0], 12);
    const quarter = partialRotation(s, 0.25);
    const expected = threeRotate([1, 1, 1], 30, [1, 0, 0]);
    for (const [i, c] of quarter.entries()) expect(c).toBeCloseTo(expected[i], 12);
    const inverse = partialRotation({ ...s, inverse: true }, 0.5);
    for (const [i, c] of threeRotate([1, 1, 1], -60, [1, 0, 0]).entries())
      expect(inverse[i]).toBeCloseTo(c, 12);
  });
});

describe("the readout", () => {
  it("says the documented sentence in both languages", () => {
    expect(describeRotation(defaultRotationState(), "en")).toBe(
      "p = (1, 0, 0) rotated by 90° about (0, 0, 1) gives (0, 1, 0)",
    );
    expect(describeRotation(defaultRotationState(), "pl")).toBe(
      "p = (1, 0, 0) obrócony o 90° wokół osi (0, 0, 1) daje (0, 1, 0)",
    );
  });

  it("names the inverse rotation and its angle −θ", () => {
    const s = state({ inverse: true });
    expect(describeRotation(s, "en")).toBe(
      "q⁻¹ p q: p = (1, 0, 0) rotated by -90° about (0, 0, 1) gives (0, -1, 0)",
    );
    expect(describeRotation(s, "pl")).toBe(
      "q⁻¹ p q: p = (1, 0, 0) obrócony o -90° wokół osi (0, 0, 1) daje (0, -1, 0)",
    );
  });

  it("rounds to 3 decimals and never writes -0", () => {
    // 180° about z: the exact result (−1, 1.2e-16, 0) must read (−1, 0, 0).
    expect(describeRotation(state({ angleDeg: 180 }), "en")).toMatch(/gives \(-1, 0, 0\)$/);
    const s = state({ axis: [1, 1, 1], angleDeg: 90, p: [1, 0, 0] });
    const text = describeRotation(s, "en");
    expect(text).toBe(
      `p = (1, 0, 0) rotated by 90° about (1, 1, 1) gives ${vectorText(threeRotate([1, 1, 1], 90, [1, 0, 0]))}`,
    );
    expect(text).toContain("(0.333, 0.911, -0.244)");
    fc.assert(
      fc.property(fc.integer({ min: -360, max: 360 }), (angleDeg) => {
        for (const lang of ["en", "pl"] as Lang[]) {
          expect(describeRotation(state({ angleDeg }), lang)).not.toMatch(/-0(?![.\d])/);
        }
      }),
    );
  });
});

describe("state from outside (URLs, setState)", () => {
  const base = state({ axis: [1, 2, 3], angleDeg: 45, p: [0, 1, 0], inverse: true });

  it("takes valid values", () => {
    expect(
      mergeRotationState(base, { axis: [0, 0, 2], angleDeg: -360, p: [0, 0, 0], inverse: false }),
    ).toEqual({
      axis: [0, 0, 2],
      angleDeg: -360,
      p: [0, 0, 0],
      inverse: false,
    });
  });

  it.each([
    ["a zero axis", { axis: [0, 0, 0] }],
    ["a short axis", { axis: [1, 2] }],
    ["an axis with NaN", { axis: [Number.NaN, 1, 0] }],
    ["an axis of text", { axis: ["1", "0", "0"] }],
    ["an angle beyond the slider", { angleDeg: 361 }],
    ["an infinite angle", { angleDeg: Number.POSITIVE_INFINITY }],
    ["an angle as text", { angleDeg: "90" }],
    ["a huge p", { p: [1e7, 0, 0] }],
    ["p as a script", { p: "<script>alert(1)</script>" }],
    ["inverse as text", { inverse: "yes" }],
    ["not an object", "axis=0,0,0"],
    ["null", null],
  ])("keeps the last valid state for %s", (_, patch) => {
    expect(mergeRotationState(base, patch)).toEqual(base);
  });
});

describe("why the sandwich", () => {
  it("tells the cases apart", () => {
    expect(sandwichCase(defaultRotationState())).toBe("perpendicular");
    expect(sandwichCase(state({ p: [1, 0, 1] }))).toBe("not-pure");
    expect(sandwichCase(state({ angleDeg: 0 }))).toBe("whole-turn");
    expect(sandwichCase(state({ angleDeg: 360, p: [1, 0, 1] }))).toBe("whole-turn");
    expect(sandwichCase(state({ p: [0, 0, 0] }))).toBe("zero-vector");
  });

  it("suggests a p with a part along the axis when p is perpendicular to it", () => {
    expect(suggestedP(defaultRotationState())).toEqual([1, 0, 1]);
    const s = state({ axis: [0, 2, 0], p: [0, 0, 3] });
    expect(suggestedP(s)).toEqual([0, 3, 3]);
    expect(sandwichCase({ ...s, p: suggestedP(s) })).toBe("not-pure");
  });
});

function mount(lang: Lang, initial: Partial<RotationState> = {}, env = fakeEnvironment({ webgl: false })) {
  const changes: RotationState[] = [];
  const scene = createRotationScene(
    container,
    { ...rotationScene.defaultState(), ...initial },
    { lang, onStateChange: (s) => changes.push(s) },
    env.environment,
  );
  const stage = container.querySelector<HTMLElement>(".three-stage");
  if (stage) env.setVisible(stage, true);
  const readout = container.querySelector<HTMLElement>('[role="status"]');
  return { scene, changes, readout, env };
}

function fieldset(name: string): HTMLFieldSetElement {
  const legend = [...container.querySelectorAll("legend")].find((l) => l.textContent === name);
  if (!legend?.parentElement) throw new Error(`no fieldset ${name}`);
  return legend.parentElement as HTMLFieldSetElement;
}

function type(input: HTMLInputElement, value: string): void {
  input.value = value;
  input.dispatchEvent(new Event("input", { bubbles: true }));
}

describe("the scene without WebGL", () => {
  it("shows the explanation in place of the canvas, and the numbers and readout still work", () => {
    const { scene, readout } = mount("en");
    expect(container.querySelector("canvas")).toBeNull();
    // The one sentence every 3D figure shows (src/scenes/text/common.ts).
    expect(container.querySelector(".three-fallback")?.textContent).toBe(NEEDS_WEBGL.en);
    expect(NEEDS_WEBGL.en).toContain("needs WebGL");
    expect(readout?.textContent).toBe("p = (1, 0, 0) rotated by 90° about (0, 0, 1) gives (0, 1, 0)");
    expect(scene.describe()).toBe(readout?.textContent);
    expect(container.querySelectorAll('[role="status"]').length).toBe(1);
    expect(errors).toEqual([]);
  });

  it("the Polish page explains in Polish", () => {
    const { readout } = mount("pl");
    expect(container.querySelector(".three-fallback")?.textContent).toBe(NEEDS_WEBGL.pl);
    expect(NEEDS_WEBGL.pl).toContain("wymaga WebGL");
    expect(readout?.textContent).toBe("p = (1, 0, 0) obrócony o 90° wokół osi (0, 0, 1) daje (0, 1, 0)");
  });

  it("the angle's number field shows the angle the readout states, also one between the slider's steps", () => {
    const { scene, readout } = mount("en", { angleDeg: 12.3 });
    const number = container.querySelector<HTMLInputElement>(".slider-field input.slider-number");
    expect(number?.value).toBe("12.3");
    expect(container.querySelector('input[type="range"]')?.getAttribute("aria-valuetext")).toBe("12.3°");
    expect(readout?.textContent).toContain("rotated by 12.3°");
    scene.setState({ angleDeg: 45 });
    expect(number?.value).toBe("45");
  });

  it("an angle typed into the number field moves the slider and the figure; a bad one is refused", () => {
    const { scene, readout } = mount("pl");
    const number = container.querySelector<HTMLInputElement>(".slider-field input.slider-number");
    const range = container.querySelector<HTMLInputElement>('.slider-field input[type="range"]');
    if (!number || !range) throw new Error("no angle field");
    const type = (text: string) => {
      number.value = text;
      number.dispatchEvent(new Event("input", { bubbles: true }));
    };
    type("60");
    expect(scene.getState().angleDeg).toBe(60);
    expect(range.value).toBe("60");
    expect(readout?.textContent).toContain("o 60°");
    type("12,5");
    expect(scene.getState().angleDeg).toBe(12.5);
    const message = container.querySelector<HTMLElement>(".slider-field .field-error");
    for (const bad of ["abc", "400", "", "1e3", "<b>5</b>"]) {
      type(bad);
      expect(scene.getState().angleDeg).toBe(12.5);
      expect(message?.hidden).toBe(false);
      expect(message?.textContent).toMatch(/^Wpisz liczbę od -\d+° do \d+°/);
      expect(number.getAttribute("aria-invalid")).toBe("true");
    }
    expect(container.querySelector("b")).toBeNull();
    range.value = "30";
    range.dispatchEvent(new Event("input", { bubbles: true }));
    expect(message?.hidden).toBe(true);
    expect(number.value).toBe("30");
  });

  it("the angle slider, the fields and the toggle change state, numbers and readout", () => {
    const { scene, readout, changes } = mount("en");
    const range = container.querySelector<HTMLInputElement>('input[type="range"]');
    expect(range?.min).toBe("-360");
    expect(range?.max).toBe("360");
    expect(range?.step).toBe("1");
    if (!range) throw new Error("no slider");
    type(range, "180");
    expect(readout?.textContent).toBe("p = (1, 0, 0) rotated by 180° about (0, 0, 1) gives (-1, 0, 0)");
    const pInputs = fieldset("Vector p").querySelectorAll("input");
    type(pInputs[2], "1");
    expect(scene.getState().p).toEqual([1, 0, 1]);
    expect(readout?.textContent).toBe("p = (1, 0, 1) rotated by 180° about (0, 0, 1) gives (-1, 0, 1)");
    const toggle = container.querySelector<HTMLInputElement>('input[type="checkbox"]');
    if (!toggle) throw new Error("no toggle");
    toggle.checked = true;
    toggle.dispatchEvent(new Event("change"));
    expect(readout?.textContent).toContain("q⁻¹ p q: ");
    expect(changes.at(-1)).toEqual({ axis: [0, 0, 1], angleDeg: 180, p: [1, 0, 1], inverse: true });
  });

  it("bad input shows a message beside the field, keeps the last valid state and inserts nothing as HTML", async () => {
    const { scene, readout, changes } = mount("pl");
    const before = scene.getState();
    const text = readout?.textContent;
    const axisInputs = fieldset("Oś obrotu v̂").querySelectorAll("input");
    for (const input of axisInputs) type(input, "0");
    const alert = fieldset("Oś obrotu v̂").querySelector<HTMLElement>('[role="alert"]');
    // The first error of the page loads the sentences (src/i18n/describe.ts).
    await vi.waitFor(() =>
      expect(alert?.textContent).toBe(
        "Oś obrotu nie może być wektorem zerowym: podaj choć jedną składową równą co najmniej 0,001 co do wartości bezwzględnej.",
      ),
    );
    expect(alert?.hidden).toBe(false);
    expect(axisInputs[2].getAttribute("aria-invalid")).toBe("true");
    // Nor one so short that the readout would print it as (0, 0, 0).
    type(axisInputs[0], "1e-300");
    expect(alert?.hidden).toBe(false);
    expect(axisInputs[0].getAttribute("aria-invalid")).toBe("true");
    const pInput = fieldset("Wektor p").querySelector("input") as HTMLInputElement;
    for (const bad of ["", "abc", "<script>alert(1)</script>", "1e400", "NaN"]) {
      type(pInput, bad);
      expect(fieldset("Wektor p").querySelector<HTMLElement>('[role="alert"]')?.hidden).toBe(false);
    }
    expect(scene.getState()).toEqual(before);
    expect(readout?.textContent).toBe(text);
    expect(changes).toEqual([]);
    expect(container.querySelector("script")).toBeNull();
    expect(errors).toEqual([]);
  });

  it("setState merges what is valid and ignores the rest", () => {
    const { scene, readout } = mount("en");
    scene.setState({ axis: [0, 0, 0], angleDeg: 45 } as Partial<RotationState>);
    expect(scene.getState()).toEqual({ ...defaultRotationState(), angleDeg: 45 });
    expect(readout?.textContent).toBe(
      `p = (1, 0, 0) rotated by 45° about (0, 0, 1) gives ${vectorText(threeRotate([0, 0, 1], 45, [1, 0, 0]))}`,
    );
    expect(container.querySelector<HTMLInputElement>('input[type="range"]')?.value).toBe("45");
  });

  it("shows q and q p with numbers, and boxes q p's scalar part when it is not 0", () => {
    mount("en", { p: [1, 0, 1] });
    const shown = formulaText(container);
    expect(shown).toContain("=[0.707,0i+0j+0.707k]");
    // q p = [cos45°, sin45° k][0, i + k] = [−sin45°, cos45°(i + k) + sin45° j].
    expect(shown).toContain("qp=[−0.707,0.707i+0.707j+0.707k]");
    const scalar = slotElement(container, "half.s");
    expect(scalar?.closest(".vlist-t")?.querySelector(".fbox"), "boxed").not.toBeNull();
    // Red: the page's error colour, which follows the theme.
    expect(scalar?.closest(".tex-error"), "red").not.toBeNull();
    const why = container.querySelector<HTMLElement>('.fig-note[data-case="not-pure"]');
    expect(why?.textContent).toContain("The scalar part of q p is -0.707, not 0");
    expect(why?.textContent).toContain("Multiplying by q⁻¹ on the right brings the scalar back to 0");
  });

  it("boxes q p's scalar part in black when it is 0 (p perpendicular to the axis)", () => {
    mount("en");
    expect(formulaText(container)).toContain("qp=[0,0.707i+0.707j+0k]");
    const scalar = slotElement(container, "half.s");
    expect(scalar?.closest(".vlist-t")?.querySelector(".fbox"), "boxed").not.toBeNull();
    expect(scalar?.closest(".tex-error")).toBeNull();
  });

  it("the try button gives p a part along the axis", () => {
    const { readout } = mount("en");
    const tryButton = [...container.querySelectorAll("button")].find((b) =>
      b.textContent?.startsWith("Try p"),
    );
    expect(tryButton?.textContent).toBe("Try p = (1, 0, 1)");
    tryButton?.focus();
    tryButton?.click();
    expect(readout?.textContent).toBe("p = (1, 0, 1) rotated by 90° about (0, 0, 1) gives (0, 1, 1)");
    expect(tryButton?.hidden).toBe(true);
    // The focus went with it to p's field, not to <body>.
    const focused = document.activeElement;
    expect(focused?.tagName).toBe("INPUT");
    expect(focused?.closest(".field")?.textContent).toContain("Vector p");
  });

  it("dispose empties the container", () => {
    const { scene } = mount("en");
    scene.dispose();
    expect(container.childNodes.length).toBe(0);
  });
});

describe("the scene with a (fake) renderer", () => {
  const progress = () => container.querySelector(".fig-progress")?.textContent;
  const buttonNamed = (name: string) =>
    [...container.querySelectorAll("button")].find((b) => b.textContent?.includes(name)) as HTMLButtonElement;

  it("plays the turn once when first seen, over about a second, then draws nothing more", () => {
    const env = fakeEnvironment();
    mount("en", {}, env);
    expect(progress()).toBe("Shown: 0° of 90°");
    const frames = env.frames.runAll(20);
    expect(frames).toBeGreaterThanOrEqual(45);
    expect(frames).toBeLessThanOrEqual(55);
    expect(progress()).toBe("Shown: 90° of 90°");
    const canvas = container.querySelector("canvas");
    const drawn = canvas?.dataset.frames;
    for (let n = 0; n < 20; n++) env.frames.tick();
    expect(canvas?.dataset.frames).toBe(drawn);
  });

  it("with reduced motion it shows the end at once", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    mount("en", {}, env);
    expect(progress()).toBe("Shown: 90° of 90°");
    expect(env.frames.runAll()).toBe(1);
  });

  it("steps through the turn in eighths, the buttons unavailable at the ends but keeping the focus", () => {
    const env = fakeEnvironment({ reducedMotion: true });
    mount("en", { angleDeg: 80 }, env);
    const back = buttonNamed("Step back");
    const forward = buttonNamed("Step forward");
    const unavailable = (b: HTMLButtonElement) => b.getAttribute("aria-disabled") === "true";
    expect(unavailable(forward)).toBe(true);
    forward.click();
    expect(progress()).toBe("Shown: 80° of 80°");
    back.focus();
    back.click();
    expect(progress()).toBe("Shown: 70° of 80°");
    expect(unavailable(forward)).toBe(false);
    for (let n = 0; n < 10; n++) back.click();
    expect(progress()).toBe("Shown: 0° of 80°");
    expect(unavailable(back)).toBe(true);
    expect(document.activeElement).toBe(back);
    forward.click();
    forward.click();
    expect(progress()).toBe("Shown: 20° of 80°");
    buttonNamed("Play").click();
    expect(progress()).toBe("Shown: 80° of 80°");
  });

  it("a change shows the new end state at once, stopping the animation", () => {
    const env = fakeEnvironment();
    const { scene } = mount("en", {}, env);
    env.frames.tick(20);
    env.frames.tick(20);
    scene.setState({ angleDeg: 30 });
    expect(progress()).toBe("Shown: 30° of 30°");
    env.frames.runAll();
    expect(progress()).toBe("Shown: 30° of 30°");
  });

  it("dispose frees the renderer and every observer", () => {
    const env = fakeEnvironment();
    const { scene } = mount("en", {}, env);
    env.frames.runAll();
    scene.dispose();
    expect(env.renderers[0].disposed).toBe(true);
    expect(env.observers).toBe(0);
    expect(container.childNodes.length).toBe(0);
  });
});

describe("formula boxes", () => {
  it("scroll, as a focusable named group, only when the formula is wider than the box", () => {
    const math = mathBoxes("Formula (scrolls sideways)");
    const box = math.box();
    const size = (scroll: number, client: number) => {
      Object.defineProperty(box, "scrollWidth", { value: scroll, configurable: true });
      Object.defineProperty(box, "clientWidth", { value: client, configurable: true });
      math.refresh();
    };
    size(400, 300);
    expect(box.classList.contains("fig-math-scrolls")).toBe(true);
    expect(box.getAttribute("tabindex")).toBe("0");
    expect(box.getAttribute("role")).toBe("group");
    expect(box.getAttribute("aria-label")).toBe("Formula (scrolls sideways)");
    // KaTeX's last pixel or two past the edge is no reason to scroll.
    size(302, 300);
    expect(box.classList.contains("fig-math-scrolls")).toBe(false);
    expect(box.hasAttribute("tabindex")).toBe(false);
    expect(box.hasAttribute("role")).toBe(false);
    math.dispose();
  });
});
