// @vitest-environment happy-dom
import fc from "fast-check";
import { BufferGeometry, Material, type Object3D } from "three";
import { afterEach, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { Quaternion } from "../../src/math/quaternion";
import {
  describeNoncommutative,
  type NoncommutativeState,
  noncommutativeNumbers,
  noncommutativeScene,
  orientationAt,
} from "../../src/scenes/noncommutative";
import { Airplane } from "../../src/scenes/three/airplane";
import { ThreeView } from "../../src/scenes/three/view";
import { formulaText } from "./formula-text";

const H = Math.SQRT1_2;

function close(actual: Quaternion, expected: readonly number[], eps = 1e-12): void {
  actual.toArray().forEach((c, n) => {
    expect(Math.abs(c - expected[n]), `component ${n} of ${actual}`).toBeLessThanOrEqual(eps);
  });
}

function state(
  q1: [number, number, number, number],
  q2: [number, number, number, number],
): NoncommutativeState {
  return {
    q1: { axis: [q1[0], q1[1], q1[2]], angleDeg: q1[3] },
    q2: { axis: [q2[0], q2[1], q2[2]], angleDeg: q2[3] },
    step: 2,
  };
}

describe("the numbers", () => {
  it("90° about x then 90° about y: q₂q₁ and q₁q₂ worked out by hand", () => {
    const n = noncommutativeNumbers(noncommutativeScene.defaultState());
    close(n.q1, [H, H, 0, 0]);
    close(n.q2, [H, 0, H, 0]);
    // [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁ × v₂] with v₁ = (½√2)i, v₂ = (½√2)j: i × j = k, j × i = −k.
    close(n.q2q1, [0.5, 0.5, 0.5, -0.5]);
    close(n.q1q2, [0.5, 0.5, 0.5, 0.5]);
    close(n.difference, [0, 0, 0, -1]);
    expect(n.relation).toBe("differ");
  });

  it("q₂q₁ − q₁q₂ is always [0, 2(v₂ × v₁)]", () => {
    const axis = fc.tuple(
      fc.integer({ min: -5, max: 5 }),
      fc.integer({ min: -5, max: 5 }),
      fc.integer({ min: -5, max: 5 }),
    );
    const rotation = fc
      .record({ axis, angleDeg: fc.integer({ min: -180, max: 180 }) })
      .filter((r) => r.axis.some((c) => c !== 0));
    fc.assert(
      fc.property(rotation, rotation, (r1, r2) => {
        const n = noncommutativeNumbers({ q1: r1, q2: r2, step: 0 });
        const [a, b] = [n.q2.vector, n.q1.vector];
        const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        close(n.difference, [0, 2 * cross[0], 2 * cross[1], 2 * cross[2]], 1e-12);
      }),
      { numRuns: 300 },
    );
  });

  it("q₂q₁ is q₁ then q₂: it turns a vector as q₂(q₁ p q₁⁻¹)q₂⁻¹ does", () => {
    const n = noncommutativeNumbers(state([1, 2, 0, 70], [0, -1, 3, -130]));
    const p = [0.3, -1, 2] as const;
    const stepwise = n.q2.rotate(n.q1.rotate(p));
    n.q2q1.rotate(p).forEach((c, i) => {
      expect(c).toBeCloseTo(stepwise[i], 12);
    });
  });

  it("rotations about one axis commute, and the figure says so", () => {
    const s = state([1, 1, 0, 40], [2, 2, 0, -75]);
    expect(noncommutativeNumbers(s).relation).toBe("shared-axis");
    expect(describeNoncommutative(s, "en")).toContain("commute");
    expect(describeNoncommutative(s, "pl")).toContain("są przemienne");
    expect(describeNoncommutative(s, "en")).toContain("q₂q₁ = q₁q₂");
  });

  it("a turn by 0° commutes with anything", () => {
    expect(noncommutativeNumbers(state([1, 0, 0, 0], [0, 1, 1, 50])).relation).toBe("identity");
  });

  it("two half turns about x and y: the quaternions differ in sign only, the rotation is the same", () => {
    const n = noncommutativeNumbers(state([1, 0, 0, 180], [0, 1, 0, 180]));
    // q₁ ≈ i, q₂ ≈ j: q₂q₁ = ji = −k, q₁q₂ = ij = k.
    close(n.q2q1, [0, 0, 0, -1]);
    close(n.q1q2, [0, 0, 0, 1]);
    expect(n.relation).toBe("opposite");
  });

  it("orientationAt walks from the rest pose through q₁ to q₂q₁", () => {
    const first = { axis: [0, 0, 1] as const, angleDeg: 90 };
    const second = { axis: [1, 0, 0] as const, angleDeg: -60 };
    const q1 = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    const q2 = Quaternion.fromAxisAngle([1, 0, 0], -Math.PI / 3);
    close(orientationAt(first, second, 0), [1, 0, 0, 0]);
    close(orientationAt(first, second, 0.5), Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 4).toArray());
    close(orientationAt(first, second, 1), q1.toArray());
    close(
      orientationAt(first, second, 1.5),
      Quaternion.fromAxisAngle([1, 0, 0], -Math.PI / 6)
        .mul(q1)
        .toArray(),
    );
    close(orientationAt(first, second, 2), q2.mul(q1).toArray());
  });
});

describe("the readout", () => {
  it("names both rotations, both products and the stage, in English", () => {
    const text = describeNoncommutative(noncommutativeScene.defaultState(), "en");
    expect(text).toContain("q₁: rotation by 90° about (1, 0, 0)");
    expect(text).toContain("q₂: rotation by 90° about (0, 1, 0)");
    expect(text).toContain("q₂q₁ = [0.5, 0.5i + 0.5j - 0.5k]");
    expect(text).toContain("q₁q₂ = [0.5, 0.5i + 0.5j + 0.5k]");
    expect(text).toContain("q₂q₁ ≠ q₁q₂");
    expect(text).toContain("[0, 0i + 0j - k]");
    expect(text).toContain("after both rotations");
  });

  it("and in Polish, with the lecture's terms", () => {
    const text = describeNoncommutative({ ...noncommutativeScene.defaultState(), step: 1 }, "pl");
    expect(text).toContain("q₁: obrót o 90° wokół osi (1, 0, 0)");
    expect(text).toContain("mnożenie nie jest przemienne");
    expect(text).toContain("q₂q₁ = [0.5, 0.5i + 0.5j - 0.5k]");
    expect(text).toContain("po pierwszym obrocie");
  });
});

// ---------------------------------------------------------------- the mounted figure

const mounted: { dispose(): void }[] = [];
afterEach(() => {
  for (const m of mounted.splice(0)) m.dispose();
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

function mount(lang: Lang, initial: Partial<NoncommutativeState> = {}) {
  const container = document.createElement("div");
  document.body.append(container);
  const onStateChange = vi.fn();
  const instance = noncommutativeScene.create(
    container,
    { ...noncommutativeScene.defaultState(), ...initial },
    { lang, onStateChange },
  );
  mounted.push(instance);
  return { container, instance, onStateChange };
}

function type(input: HTMLInputElement, value: string): void {
  input.value = value;
  input.dispatchEvent(new Event("input"));
}

function axisInputs(container: HTMLElement, n: number): HTMLInputElement[] {
  const fieldset = container.querySelectorAll<HTMLFieldSetElement>("fieldset.vector-field")[n];
  return [...fieldset.querySelectorAll<HTMLInputElement>("input")];
}

// Generous: these mount the figure and typeset its formulas (KaTeX) on every change, and CI
// machines can be busy.
describe("the figure in a page", { timeout: 20_000 }, () => {
  it("shows the readout in a status element, the same text as describe()", () => {
    for (const lang of ["en", "pl"] as const) {
      const { container, instance } = mount(lang);
      const status = container.querySelector('[role="status"]');
      expect(status?.textContent).toBe(instance.describe());
      expect(status?.textContent).toBe(describeNoncommutative(noncommutativeScene.defaultState(), lang));
    }
  });

  it("shows the products with ≠ as formulas", () => {
    const { container } = mount("en");
    const math = formulaText(container);
    expect(math).toContain("q2=[0.707,0i+0.707j+0k]");
    expect(math).toContain("q2q1=[0.5,0.5i+0.5j−0.5k]");
    expect(math).toContain("q1q2=[0.5,0.5i+0.5j+0.5k]");
    expect(math).toContain("q2q1≠q1q2");
    expect(math).toContain("=[0,0i+0j−k]");
  });

  it("shows = when the rotations commute (one axis)", () => {
    const { container } = mount("en", { q2: { axis: [1, 0, 0], angleDeg: 30 } });
    const math = formulaText(container);
    expect(math).toContain("q2q1=q1q2");
    expect(math).toContain("=[0,0i+0j+0k]");
  });

  it("a new angle updates the state, the readout and the page's listener", () => {
    const { container, instance, onStateChange } = mount("en");
    const slider = container.querySelector<HTMLInputElement>('input[type="range"]');
    if (!slider) throw new Error("no slider");
    type(slider, "-45");
    expect(instance.getState().q1.angleDeg).toBe(-45);
    expect(onStateChange).toHaveBeenLastCalledWith(instance.getState());
    expect(container.querySelector('[role="status"]')?.textContent).toContain(
      "q₁: rotation by -45° about (1, 0, 0)",
    );
  });

  it("a zero axis or text is refused beside the field, in the page's language, and the state stays", async () => {
    for (const [lang, message] of [
      ["en", "cannot be the zero vector"],
      ["pl", "nie może być wektorem zerowym"],
    ] as const) {
      const { container, instance } = mount(lang);
      const before = instance.getState();
      const [x, y, z] = axisInputs(container, 1);
      type(x, "0");
      type(y, "0");
      type(z, "0");
      expect(y.getAttribute("aria-invalid")).toBe("true");
      const alert = y.closest(".vector-field")?.querySelector('[role="alert"]');
      // The first error of the page loads the sentences (src/i18n/describe.ts).
      await vi.waitFor(() => expect(alert?.textContent).toContain(message));
      expect(instance.getState()).toEqual(before);
      type(y, "<script>alert(1)</script>");
      expect(instance.getState()).toEqual(before);
      expect(container.querySelector("script")).toBeNull();
      type(y, "2");
      expect(y.hasAttribute("aria-invalid")).toBe(false);
      expect(instance.getState().q2.axis).toEqual([0, 2, 0]);
    }
  });

  it("setState ignores invalid parts and keeps the last valid state", () => {
    const { instance } = mount("en");
    const before = instance.getState();
    const bad = [
      { q1: { axis: [0, 0, 0], angleDeg: 90 } },
      { q1: { axis: [1, 0, 0], angleDeg: 999 } },
      { q2: { axis: [1, Number.NaN, 0], angleDeg: 10 } },
      { q2: "<script>" },
      { q1: { axis: [1, 0], angleDeg: 10 } },
      { step: 7 },
      { q2: { axis: [1e300, 0, 0], angleDeg: 10 } },
    ];
    for (const patch of bad) {
      instance.setState(patch as unknown as Partial<NoncommutativeState>);
      expect(instance.getState()).toEqual(before);
    }
    instance.setState({ q2: { axis: [0, 0, 1], angleDeg: 30 }, step: 0 });
    expect(instance.getState()).toEqual({ ...before, q2: { axis: [0, 0, 1], angleDeg: 30 }, step: 0 });
    expect(instance.describe()).toContain("Shown: the start.");
  });

  it("the step buttons are real buttons that set the stage and report it", () => {
    const { container, instance, onStateChange } = mount("pl");
    const buttons = [...container.querySelectorAll<HTMLButtonElement>(".fig-buttons button")];
    const first = buttons.find((b) => b.textContent === "Po pierwszym obrocie");
    expect(first?.type).toBe("button");
    first?.click();
    expect(instance.getState().step).toBe(1);
    expect(first?.getAttribute("aria-pressed")).toBe("true");
    expect(onStateChange).toHaveBeenCalledTimes(1);
    expect(instance.describe()).toContain("Widok: po pierwszym obrocie.");
    buttons.find((b) => b.textContent === "Odtwórz")?.click();
    expect(instance.getState().step).toBe(2);
  });

  it("without WebGL the canvas is replaced by an explanation in the page's language", () => {
    // No IntersectionObserver: the view wakes at once, and happy-dom has no WebGL.
    vi.stubGlobal("IntersectionObserver", undefined);
    const { container } = mount("pl");
    expect(container.querySelector("canvas")).toBeNull();
    expect(container.querySelector(".three-fallback")?.textContent).toContain("wymaga WebGL");
    // The numbers still follow the controls.
    const slider = container.querySelector<HTMLInputElement>('input[type="range"]');
    if (slider) type(slider, "30");
    expect(container.querySelector('[role="status"]')?.textContent).toContain("obrót o 30°");
  });

  it("a formula box is a named tab stop only while its formula is wider than the box", () => {
    // The one focus rule of every figure's formulas (src/ui/math-boxes.ts).
    const { container, instance } = mount("en");
    const boxes = [...container.querySelectorAll<HTMLElement>(".fig-math")];
    expect(boxes.length).toBe(5);
    for (const box of boxes) expect(box.hasAttribute("tabindex")).toBe(false);
    const wide = boxes[2];
    Object.defineProperty(wide, "scrollWidth", { value: 500, configurable: true });
    Object.defineProperty(wide, "clientWidth", { value: 300, configurable: true });
    instance.setState({ q1: { axis: [0, 1, 0], angleDeg: 45 } });
    expect(wide.getAttribute("tabindex")).toBe("0");
    expect(wide.getAttribute("aria-label")).toBe("Formula (scrolls sideways)");
    expect(wide.classList.contains("fig-math-scrolls")).toBe(true);
    expect(boxes[0].hasAttribute("tabindex")).toBe(false);
  });

  it("dispose frees every geometry and material and empties the container", () => {
    const added: Object3D[] = [];
    const add = ThreeView.prototype.add;
    vi.spyOn(ThreeView.prototype, "add").mockImplementation(function (this: ThreeView, ...objects) {
      added.push(...objects);
      return add.apply(this, objects);
    });
    const geometryDispose = vi.spyOn(BufferGeometry.prototype, "dispose");
    const materialDispose = vi.spyOn(Material.prototype, "dispose");
    const { container, instance } = mount("en");
    const geometries = new Set<BufferGeometry>();
    const materials = new Set<Material>();
    for (const object of added) {
      object.traverse((child) => {
        const { geometry, material } = child as { geometry?: BufferGeometry; material?: Material };
        if (geometry) geometries.add(geometry);
        if (material) materials.add(material);
      });
    }
    // Axes (arrows, dashed lines, labels), two airplanes (surface, edges each), two axis lines.
    expect(geometries.size).toBeGreaterThan(5);
    instance.dispose();
    mounted.pop();
    const freedGeometries = new Set(geometryDispose.mock.contexts);
    const freedMaterials = new Set(materialDispose.mock.contexts);
    for (const geometry of geometries) expect(freedGeometries.has(geometry)).toBe(true);
    for (const material of materials) expect(freedMaterials.has(material)).toBe(true);
    expect(container.childNodes.length).toBe(0);
  });
});

describe("the airplane", () => {
  it("turns by the project's quaternion, converted to three.js's [x, y, z, w]", () => {
    const plane = new Airplane();
    const q = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    plane.setOrientation(q);
    expect([plane.quaternion.x, plane.quaternion.y, plane.quaternion.z, plane.quaternion.w]).toEqual([
      q.x,
      q.y,
      q.z,
      q.s,
    ]);
    plane.dispose();
  });
});
