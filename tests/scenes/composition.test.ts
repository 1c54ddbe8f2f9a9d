// @vitest-environment happy-dom
import fc from "fast-check";
import { BufferGeometry, Material, type Object3D } from "three";
import { afterEach, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import {
  arcPoints,
  asRotation,
  type CompositionState,
  compositionNumbers,
  compositionScene,
  describeComposition,
  describeTiming,
} from "../../src/scenes/composition";
import type { TimingOptions, TimingResult } from "../../src/scenes/composition-timing";
import { ThreeView } from "../../src/scenes/three/view";
import { formulaText } from "./formula-text";

// The figure's measurement is replaced by a stand-in: no test here times anything.
const timing = vi.hoisted(() => ({
  calls: [] as TimingOptions[],
  result: undefined as TimingResult | undefined,
  release: () => {},
}));
vi.mock("../../src/scenes/composition-timing", async (original) => ({
  ...(await original<typeof import("../../src/scenes/composition-timing")>()),
  timeCompositions: (options: TimingOptions) => {
    timing.calls.push(options);
    options.onProgress?.(0.5);
    return new Promise<TimingResult | undefined>((resolve) => {
      timing.release = () => resolve(options.signal?.aborted ? undefined : timing.result);
    });
  },
}));

/** Rodrigues' formula, independent of the quaternion module: v turned by θ about the axis k. */
function rodrigues(axis: Vec3, degrees: number, v: Vec3): Vec3 {
  const n = Math.hypot(...axis);
  const k = axis.map((c) => c / n);
  const theta = (degrees * Math.PI) / 180;
  const kxv = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]];
  const kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return [0, 1, 2].map((i) => v[i] * c + kxv[i] * s + k[i] * kv * (1 - c)) as unknown as Vec3;
}

function closeVec(actual: readonly number[], expected: readonly number[], eps = 1e-12): void {
  actual.forEach((c, n) => {
    expect(Math.abs(c - expected[n]), `component ${n}: ${actual} vs ${expected}`).toBeLessThanOrEqual(eps);
  });
}

describe("the numbers", () => {
  it("90° about z, then 90° about x, takes (1, 0, 0) to (0, 1, 0) and then to (0, 0, 1)", () => {
    const n = compositionNumbers(compositionScene.defaultState());
    closeVec(n.afterFirst, [0, 1, 0]);
    closeVec(n.stepwise, [0, 0, 1]);
    closeVec(n.single, [0, 0, 1]);
    expect(n.agree).toBe(true);
    // By the product formula with q₁ = [h, hk], q₂ = [h, hi], h = ½√2: [½, ½i − ½j + ½k].
    closeVec(n.q2q1.toArray(), [0.5, 0.5, -0.5, 0.5]);
    // … which is one turn by 120° about (1, −1, 1)/√3.
    expect(n.combined.angleDeg).toBeCloseTo(120, 10);
    closeVec(n.combined.axis, [1 / Math.sqrt(3), -1 / Math.sqrt(3), 1 / Math.sqrt(3)]);
    closeVec(rodrigues(n.combined.axis, n.combined.angleDeg, [1, 0, 0]), [0, 0, 1]);
  });

  it("the wrong order q₁q₂ turns p about x first (nothing moves), then about z: to (0, 1, 0)", () => {
    const n = compositionNumbers(compositionScene.defaultState());
    closeVec(n.wrongOrder, [0, 1, 0]);
    expect(n.wrongDiffers).toBe(true);
    const sameAxis = compositionNumbers({
      q1: { axis: [0, 0, 1], angleDeg: 30 },
      q2: { axis: [0, 0, 2], angleDeg: 50 },
      p: [1, 2, 3],
    });
    expect(sameAxis.wrongDiffers).toBe(false);
    closeVec(sameAxis.single, rodrigues([0, 0, 1], 80, [1, 2, 3]));
  });

  it("step by step and in one step agree with Rodrigues' formula applied twice", () => {
    const component = fc.integer({ min: -4, max: 4 });
    const axis = fc.tuple(component, component, component).filter((v) => v.some((c) => c !== 0));
    const rotation = fc.record({ axis, angleDeg: fc.integer({ min: -360, max: 360 }) });
    const p = fc.tuple(component, component, component);
    fc.assert(
      fc.property(rotation, rotation, p, (q1, q2, v) => {
        const n = compositionNumbers({ q1, q2, p: v });
        const expected = rodrigues(q2.axis, q2.angleDeg, rodrigues(q1.axis, q1.angleDeg, v));
        closeVec(n.stepwise, expected, 1e-11);
        closeVec(n.single, expected, 1e-11);
        expect(n.agree).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it("asRotation names the same rotation with an angle from 0° to 180°", () => {
    const q = Quaternion.fromAxisAngle([0, 1, 0], (300 * Math.PI) / 180);
    const r = asRotation(q);
    expect(r.angleDeg).toBeCloseTo(60, 10);
    closeVec(r.axis, [0, -1, 0]);
    expect(Quaternion.fromAxisAngle(r.axis, (r.angleDeg * Math.PI) / 180).sameRotation(q, 1e-12)).toBe(true);
  });

  it("an arc runs from p to its image, keeping the length", () => {
    const points = arcPoints({ axis: [0, 0, 2], angleDeg: 90 }, [2, 0, 0], 8);
    expect(points).toHaveLength(9);
    closeVec(points[0], [2, 0, 0]);
    closeVec(points[4], [Math.SQRT2, Math.SQRT2, 0]);
    closeVec(points[8], [0, 2, 0]);
    for (const point of points) expect(Math.hypot(...point)).toBeCloseTo(2, 12);
  });
});

describe("the readout and the timing sentence", () => {
  it("tells both ways in English", () => {
    const text = describeComposition(compositionScene.defaultState(), "en");
    expect(text).toContain("p = (1, 0, 0)");
    expect(text).toContain(
      "First q₁: rotation by 90° about (0, 0, 1), then q₂: rotation by 90° about (1, 0, 0)",
    );
    expect(text).toContain("q₁ takes p to (0, 1, 0) and q₂ takes that to (0, 0, 1)");
    expect(text).toContain("q₂q₁ = [0.5, 0.5i - 0.5j + 0.5k]");
    expect(text).toContain("one rotation by 120° about (0.577, -0.577, 0.577)");
    expect(text).toContain("the same vector");
    expect(text).toContain(
      "The other order, q₁q₂, takes p to (0, 1, 0), a different vector: the order matters.",
    );
  });

  it("and in Polish", () => {
    const text = describeComposition(compositionScene.defaultState(), "pl");
    expect(text).toContain(
      "Najpierw q₁: obrót o 90° wokół osi (0, 0, 1), potem q₂: obrót o 90° wokół osi (1, 0, 0)",
    );
    expect(text).toContain("q₁ przenosi p na (0, 1, 0)");
    expect(text).toContain("czyli jeden obrót o 120° wokół osi (0.577, -0.577, 0.577)");
    expect(text).toContain("ten sam wektor");
    expect(text).toContain(
      "Odwrotna kolejność, q₁q₂, przenosi p na (0, 1, 0), inny wektor: kolejność ma znaczenie.",
    );
  });

  it("says when p is the zero vector", () => {
    const state = { ...compositionScene.defaultState(), p: [0, 0, 0] as Vec3 };
    expect(describeComposition(state, "en")).toContain("p is the zero vector");
    expect(describeComposition(state, "pl")).toContain("p jest wektorem zerowym");
  });

  it("writes the measurement with the language's numbers", () => {
    const result: TimingResult = {
      compositions: 5_000_000,
      quaternionNs: 4.25,
      matrixNs: 8.5,
      ratio: 2,
      maxDifference: 1.7e-10,
    };
    const en = describeTiming(result, "en");
    expect(en).toContain("Quaternions: 4.3 ns per composition");
    expect(en).toContain("3×3 matrices: 8.5 ns per composition");
    expect(en).toContain("2.00× as long");
    expect(en).toContain("5,000,000 compositions");
    expect(en).toContain("largest difference 1.7 × 10⁻¹⁰");
    const pl = describeTiming(result, "pl");
    expect(pl).toContain("Kwaterniony: 4,3 ns na złożenie");
    expect(pl).toContain("2,00 raza więcej czasu");
    expect(pl).toContain("największa różnica 1.7 × 10⁻¹⁰");
    expect(pl.replace(/\s/g, " ")).toContain("5 000 000 złożeń");
    expect(describeTiming({ ...result, quaternionNs: 0, ratio: Number.NaN }, "en")).toContain("too coarse");
  });
});

// ---------------------------------------------------------------- the mounted figure

const mounted: { dispose(): void }[] = [];
afterEach(() => {
  for (const m of mounted.splice(0)) m.dispose();
  timing.calls.length = 0;
  vi.unstubAllGlobals();
  document.body.replaceChildren();
});

function mount(lang: Lang, initial: Partial<CompositionState> = {}) {
  const container = document.createElement("div");
  document.body.append(container);
  const onStateChange = vi.fn();
  const instance = compositionScene.create(
    container,
    { ...compositionScene.defaultState(), ...initial },
    { lang, onStateChange },
  );
  mounted.push(instance);
  return { container, instance, onStateChange };
}

function type(input: HTMLInputElement, value: string): void {
  input.value = value;
  input.dispatchEvent(new Event("input"));
}

// Generous: these mount the figure and typeset its formulas (KaTeX) on every change, and CI
// machines can be busy.
describe("the figure in a page", { timeout: 20_000 }, () => {
  it("the status element says what describe() says, in both languages", () => {
    for (const lang of ["en", "pl"] as const) {
      const { container, instance } = mount(lang);
      expect(container.querySelector('[role="status"]')?.textContent).toBe(instance.describe());
      expect(instance.describe()).toBe(describeComposition(compositionScene.defaultState(), lang));
    }
  });

  it("the table shows the operation counts of the lecture's outline", () => {
    const { container } = mount("en");
    const rows = [...container.querySelectorAll(".cmp-table tbody tr")].map((row) =>
      [...row.querySelectorAll("td")].map((cell) => cell.textContent),
    );
    expect(rows).toEqual([
      ["16", "12", "–"],
      ["27", "18", "–"],
      ["9", "12", "3"],
      ["25", "24", "3"],
      ["45", "42", "6"],
    ]);
  });

  it("the formulas show both ways with the same result", () => {
    const { container } = mount("en");
    const numbers = container.querySelector(".fig-numbers")?.textContent ?? "";
    const math = formulaText(container).split("\n");
    expect(math).toContain("q1=[0.707,0i+0j+0.707k]");
    expect(math).toContain("q1pq1−1=[0,0i+j+0k]");
    expect(math).toContain("q2(q1pq1−1)q2−1=[0,0i+0j+k]");
    expect(math).toContain("q2q1=[0.5,0.5i−0.5j+0.5k](θ=120∘)");
    expect(math).toContain("(q2q1)p(q2q1)−1=[0,0i+0j+k]");
    expect(math).toContain("(q1q2)p(q1q2)−1=[0,0i+j+0k]");
    expect(math).toContain("(q1q2)p(q1q2)−1≠(q2q1)p(q2q1)−1");
    expect(numbers).toContain("Exactly the same vector both ways.");
  });

  it("a new p updates everything; text in p is refused beside the field and the state stays", async () => {
    const { container, instance, onStateChange } = mount("pl");
    const inputs = [...container.querySelectorAll<HTMLInputElement>(".cmp-vector input")];
    type(inputs[1], "2");
    expect(instance.getState().p).toEqual([1, 2, 0]);
    expect(onStateChange).toHaveBeenLastCalledWith(instance.getState());
    expect(instance.describe()).toContain("p = (1, 2, 0)");
    type(inputs[2], "abc");
    expect(inputs[2].getAttribute("aria-invalid")).toBe("true");
    // The first error of the page loads the sentences (src/i18n/describe.ts).
    await vi.waitFor(() =>
      expect(container.querySelector(".cmp-vector [role='alert']")?.textContent).toBe(
        "W każdym polu ma być liczba, np. 2; -0,5 albo 1e3.",
      ),
    );
    expect(instance.getState().p).toEqual([1, 2, 0]);
    // A decimal comma, as a Polish keyboard types it, is a decimal and not a digit lost.
    type(inputs[2], "0,5");
    expect(instance.getState().p).toEqual([1, 2, 0.5]);
    expect(inputs[2].hasAttribute("aria-invalid")).toBe(false);
  });

  it("setState keeps the last valid state for invalid parts", () => {
    const { instance } = mount("en");
    const before = instance.getState();
    for (const patch of [
      { p: [1, 2] },
      { p: [Number.POSITIVE_INFINITY, 0, 0] },
      { p: "1,0,0" },
      { p: [2e6, 0, 0] },
      { q1: { axis: [0, 0, 0], angleDeg: 10 } },
      { q2: { axis: [1, 0, 0], angleDeg: -361 } },
    ]) {
      instance.setState(patch as unknown as Partial<CompositionState>);
      expect(instance.getState()).toEqual(before);
    }
    instance.setState({ p: [0, 0, 3], q1: { axis: [1, 1, 1], angleDeg: -120 } });
    expect(instance.getState()).toEqual({ ...before, p: [0, 0, 3], q1: { axis: [1, 1, 1], angleDeg: -120 } });
  });

  it("Measure runs the timing once at a time and shows its result", async () => {
    const { container } = mount("en");
    const measure = [...container.querySelectorAll("button")].find((b) => b.textContent === "Measure");
    if (!measure) throw new Error("no Measure button");
    timing.result = { compositions: 5_000_000, quaternionNs: 5, matrixNs: 7.5, ratio: 1.5, maxDifference: 0 };
    measure.focus();
    measure.click();
    // Unavailable while it runs, but still focused: a disabled button would drop the focus.
    expect(measure.getAttribute("aria-disabled")).toBe("true");
    expect(document.activeElement).toBe(measure);
    measure.click();
    // The timing code loads on the first click; the second click, during the run, is ignored.
    await vi.waitFor(() => expect(timing.calls).toHaveLength(1));
    const output = container.querySelector(".cmp-timing-result");
    expect(output?.textContent).toBe("Measuring… 50% done.");
    timing.release();
    await vi.waitFor(() => expect(measure.hasAttribute("aria-disabled")).toBe(false));
    expect(timing.calls).toHaveLength(1);
    expect(output?.textContent).toContain("1.50× as long");
  });

  it("dispose stops a measurement in progress and empties the container", async () => {
    const { container, instance } = mount("en");
    [...container.querySelectorAll("button")].find((b) => b.textContent === "Measure")?.click();
    await vi.waitFor(() => expect(timing.calls).toHaveLength(1));
    const signal = timing.calls[0]?.signal;
    expect(signal?.aborted).toBe(false);
    instance.dispose();
    mounted.pop();
    expect(signal?.aborted).toBe(true);
    expect(container.childNodes.length).toBe(0);
  });

  it("dispose frees every geometry and material the figure made", () => {
    const added: Object3D[] = [];
    const add = ThreeView.prototype.add;
    const spy = vi.spyOn(ThreeView.prototype, "add").mockImplementation(function (
      this: ThreeView,
      ...objects
    ) {
      added.push(...objects);
      return add.apply(this, objects);
    });
    const geometryDispose = vi.spyOn(BufferGeometry.prototype, "dispose");
    const materialDispose = vi.spyOn(Material.prototype, "dispose");
    const { instance } = mount("en");
    const geometries = new Set<BufferGeometry>();
    const materials = new Set<Material>();
    for (const object of added) {
      object.traverse((child) => {
        const { geometry, material } = child as { geometry?: BufferGeometry; material?: Material };
        if (geometry) geometries.add(geometry);
        if (material) materials.add(material);
      });
    }
    expect(geometries.size).toBeGreaterThan(10);
    instance.dispose();
    mounted.pop();
    const freedGeometries = new Set(geometryDispose.mock.contexts);
    const freedMaterials = new Set(materialDispose.mock.contexts);
    for (const geometry of geometries) expect(freedGeometries.has(geometry)).toBe(true);
    for (const material of materials) expect(freedMaterials.has(material)).toBe(true);
    for (const mock of [spy, geometryDispose, materialDispose]) mock.mockRestore();
  });

  it("without WebGL the picture becomes an explanation and the rest still works", () => {
    vi.stubGlobal("IntersectionObserver", undefined);
    const { container, instance } = mount("en");
    expect(container.querySelector(".three-fallback")?.textContent).toContain("needs WebGL");
    instance.setState({ p: [0, 1, 0] });
    expect(container.querySelector('[role="status"]')?.textContent).toContain("p = (0, 1, 0)");
  });
});
