// @vitest-environment happy-dom
import fc from "fast-check";
import { BufferGeometry, Material, Quaternion as ThreeQuaternion } from "three";
import { afterEach, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import { fromXYZW, toXYZW } from "../../src/math/xyzw";
import {
  describeSlerp,
  type SlerpState,
  slerpNumbers,
  slerpScene,
  turnTowards,
} from "../../src/scenes/slerp";
import { nosePath } from "../../src/scenes/three/airplane";
import { ThreeView } from "../../src/scenes/three/view";
import { formulaText } from "./formula-text";

function close(actual: Quaternion, expected: Quaternion, eps = 1e-12): void {
  actual.toArray().forEach((c, n) => {
    expect(Math.abs(c - expected.toArray()[n]), `${actual} vs ${expected}`).toBeLessThanOrEqual(eps);
  });
}

/** three.js as an independent oracle for slerp (it also takes the shorter arc). */
function threeSlerp(a: Quaternion, b: Quaternion, t: number): Quaternion {
  const qa = new ThreeQuaternion(...toXYZW(a));
  const qb = new ThreeQuaternion(...toXYZW(b));
  const out = qa.clone().slerp(qb, t);
  return fromXYZW([out.x, out.y, out.z, out.w]);
}

/** qa (qa* qb)^t, taking qb or −qb, whichever is nearer: slerp by its definition. */
function slerpByPower(a: Quaternion, b: Quaternion, t: number): Quaternion {
  const d = a.conjugate().mul(a.dot(b) < 0 ? b.scale(-1) : b);
  const length = Math.hypot(d.x, d.y, d.z);
  if (length === 0) return a;
  const half = t * Math.atan2(length, d.s);
  const k = Math.sin(half) / length;
  return a.mul(new Quaternion(Math.cos(half), k * d.x, k * d.y, k * d.z));
}

function pathLength(points: readonly Vec3[]): number {
  let sum = 0;
  for (let n = 1; n < points.length; n++) {
    sum += Math.hypot(
      points[n][0] - points[n - 1][0],
      points[n][1] - points[n - 1][1],
      points[n][2] - points[n - 1][2],
    );
  }
  return sum;
}

const deg = Math.PI / 180;
const rotation = fc
  .record({
    axis: fc.tuple(
      fc.integer({ min: -3, max: 3 }),
      fc.integer({ min: -3, max: 3 }),
      fc.integer({ min: -3, max: 3 }),
    ),
    angleDeg: fc.integer({ min: -360, max: 360 }),
  })
  .filter((r) => r.axis.some((c) => c !== 0));

describe("the numbers", () => {
  it("q(t) is slerp along the shorter arc, as three.js computes it", () => {
    fc.assert(
      fc.property(
        rotation,
        rotation,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (qa, qb, t, negateB) => {
          const n = slerpNumbers({ qa, qb, t, negateB });
          const a = Quaternion.fromAxisAngle(qa.axis, qa.angleDeg * deg);
          const b = Quaternion.fromAxisAngle(qb.axis, qb.angleDeg * deg);
          // three.js may return −q for the same orientation; compare as rotations. The
          // tolerance is three.js's: it takes sin ½θ as √(1 − cos² ½θ), which loses digits when
          // the two are close (qa = 358° about (1, 0, −1), qb = 2° about (1, 1, 0), t = 0.029:
          // three.js is 1.2e-7 off, ours 1e-16). So the exact answer is checked on its own, as
          // qa (qa* qb)^t with the angle of qa* qb from atan2, which keeps every digit.
          expect(n.q.sameRotation(threeSlerp(a, b, t), 1e-6)).toBe(true);
          expect(n.q.sameRotation(slerpByPower(a, b, t), 1e-12)).toBe(true);
        },
      ),
      { numRuns: 300 },
    );
  });

  it("the power form qa (qa⁻¹ qb)^t shown beside q(t) is the same quaternion, sign and all", () => {
    fc.assert(
      fc.property(
        rotation,
        rotation,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (qa, qb, t, negateB) => {
          const n = slerpNumbers({ qa, qb, t, negateB });
          close(n.byPower, n.q, 1e-9);
        },
      ),
      { numRuns: 300 },
    );
  });

  it("turnTowards the near end is exactly slerp; towards the far end it arrives at the same orientation", () => {
    fc.assert(
      fc.property(rotation, rotation, fc.double({ min: 0, max: 1, noNaN: true }), (qa, qb, t) => {
        const n = slerpNumbers({ qa, qb, t, negateB: false });
        close(turnTowards(n.qa, n.nearEnd, t), n.q, 1e-9);
        expect(turnTowards(n.qa, n.farEnd, 1).sameRotation(n.qa.slerp(n.end, 1), 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it("the default: 30° about z to 150° about (1, 1, 1), with the dot product worked out by hand", () => {
    const state = slerpScene.defaultState();
    const n = slerpNumbers(state);
    // qa = [cos 15°, sin 15° k], qb = [cos 75°, sin 75° (i + j + k)/√3]
    const dot =
      Math.cos(15 * deg) * Math.cos(75 * deg) + (Math.sin(15 * deg) * Math.sin(75 * deg)) / Math.sqrt(3);
    expect(n.dot).toBeCloseTo(dot, 12);
    expect(n.shortTurnDeg).toBeCloseTo((2 * Math.acos(dot)) / deg, 9);
    expect(n.longTurnDeg).toBeCloseTo(360 - n.shortTurnDeg, 12);
    expect(slerpNumbers({ ...state, t: 0 }).qRotation.angleDeg).toBeCloseTo(30, 9);
    expect(slerpNumbers({ ...state, t: 1 }).qRotation.angleDeg).toBeCloseTo(150, 9);
  });

  it("−qb changes every number of the end, not the path or the final orientation", () => {
    const state = slerpScene.defaultState();
    const plain = slerpNumbers(state);
    const negated = slerpNumbers({ ...state, negateB: true });
    close(negated.end, plain.end.negate());
    expect(negated.dot).toBeCloseTo(-plain.dot, 15);
    // slerp flips −qb back: the same q(t), so the same airplane at every t.
    close(negated.q, plain.q);
    const at1 = slerpNumbers({ ...state, t: 1, negateB: true });
    const m1 = at1.q.toMatrix3();
    const m2 = at1.end.toMatrix3();
    m1.forEach((c, k) => {
      expect(c).toBeCloseTo(m2[k], 12);
    });
  });

  it("the long arc takes the nose tip further round than the short one, to the same place", () => {
    const n = slerpNumbers(slerpScene.defaultState());
    const short = nosePath((t) => n.qa.slerp(n.end, t));
    const long = nosePath((t) => turnTowards(n.qa, n.farEnd, t));
    expect(pathLength(long)).toBeGreaterThan(pathLength(short) * 1.2);
    short[0].forEach((c, k) => {
      expect(c).toBeCloseTo(long[0][k], 12);
    });
    short.at(-1)?.forEach((c, k) => {
      expect(c).toBeCloseTo(long.at(-1)?.[k] ?? Number.NaN, 9);
    });
  });
});

describe("the readout", () => {
  it("in English names the ends, q(t), its angle and both arcs", () => {
    const text = describeSlerp(slerpScene.defaultState(), "en");
    expect(text).toContain("qa: rotation by 30° about (0, 0, 1) = [0.966, 0i + 0j + 0.259k]");
    expect(text).toContain("qb: rotation by 150° about (1, 1, 1)");
    expect(text).toContain("At t = 0.5, q(t) = slerp(qa, qb, t) = [");
    expect(text).toContain("heads straight for qb");
    const n = slerpNumbers(slerpScene.defaultState());
    expect(text).toContain(`turning by ${n.shortTurnDeg.toFixed(1)}° in all`);
    expect(text).toContain(`towards −qb, would turn by ${n.longTurnDeg.toFixed(1)}°`);
  });

  it("in Polish, with −qb in place of qb", () => {
    const text = describeSlerp({ ...slerpScene.defaultState(), negateB: true }, "pl");
    expect(text).toContain("qa: obrót o 30° wokół osi (0, 0, 1)");
    expect(text).toContain("Zamiast qb ilustracja używa −qb = [-0.259, -0.558i - 0.558j - 0.558k]");
    expect(text).toContain("orientacja pozostaje ta sama");
    expect(text).toContain("zmierza zamiast tego do qb, tej samej orientacji");
    expect(text).toContain("Dłuższy łuk, do −qb");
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

function mount(lang: Lang, initial: Partial<SlerpState> = {}) {
  const container = document.createElement("div");
  document.body.append(container);
  const onStateChange = vi.fn();
  const instance = slerpScene.create(
    container,
    { ...slerpScene.defaultState(), ...initial },
    { lang, onStateChange },
  );
  mounted.push(instance);
  return { container, instance, onStateChange };
}

// Generous: these mount the figure and typeset its formulas (KaTeX) on every change, and CI
// machines can be busy.
describe("the figure in a page", { timeout: 20_000 }, () => {
  it("the status element says what describe() says", () => {
    for (const lang of ["en", "pl"] as const) {
      const { container, instance } = mount(lang);
      expect(container.querySelector('[role="status"]')?.textContent).toBe(instance.describe());
    }
  });

  it("the t slider and the −qb toggle change the state, the numbers and the readout", () => {
    const { container, instance, onStateChange } = mount("en");
    const t = container.querySelector<HTMLInputElement>('.slerp-t input[type="range"]');
    if (!t) throw new Error("no t slider");
    t.value = "0.25";
    t.dispatchEvent(new Event("input"));
    expect(instance.getState().t).toBe(0.25);
    expect(instance.describe()).toContain("At t = 0.25");
    expect(formulaText(container).split("\n")).toContainEqual(expect.stringMatching(/^qa⋅qb=0\.\d+≥0$/));
    const negate = container.querySelector<HTMLInputElement>('.slerp-t input[type="checkbox"]');
    if (!negate) throw new Error("no toggle");
    negate.checked = true;
    negate.dispatchEvent(new Event("change"));
    expect(instance.getState().negateB).toBe(true);
    expect(onStateChange).toHaveBeenLastCalledWith(instance.getState());
    const math = formulaText(container).split("\n");
    expect(math.find((line) => line.startsWith("qa⋅(−qb)="))).toMatch(/^qa⋅\(−qb\)=−0\.\d+<0$/);
    expect(math.find((line) => line.startsWith("−qb="))).toMatch(/^−qb=\[−0\.259,/);
    // With −qb the dot product is negative, so slerp heads for −(−qb) = qb.
    expect(math.find((line) => line.startsWith("q(t)="))).toMatch(/qb$/);
    expect(math.filter((line) => /^(q|qlong)\(0\.25\)=\[/.test(line)).length, "t in q(t) and q_long(t)").toBe(
      2,
    );
    expect(container.querySelector('[role="status"]')?.textContent).toContain("−qb = [-0.259");
  });

  it("invalid patches leave the last valid state", () => {
    const { instance } = mount("en");
    const before = instance.getState();
    for (const patch of [
      { t: 2 },
      { t: Number.NaN },
      { t: "0.5" },
      { negateB: "yes" },
      { qa: { axis: [0, 0, 0], angleDeg: 1 } },
      { qb: { axis: [1, 1, 1], angleDeg: 720 } },
      { qb: null },
    ]) {
      instance.setState(patch as unknown as Partial<SlerpState>);
      expect(instance.getState()).toEqual(before);
    }
    instance.setState({ t: 0, qb: { axis: [0, 1, 0], angleDeg: -90 } });
    expect(instance.getState()).toEqual({ ...before, t: 0, qb: { axis: [0, 1, 0], angleDeg: -90 } });
  });

  it("a zero axis typed into a field is refused there, in Polish", async () => {
    const { container, instance } = mount("pl");
    const before = instance.getState();
    const inputs = [
      ...container.querySelectorAll<HTMLInputElement>("fieldset.vector-field")[0].querySelectorAll("input"),
    ];
    for (const input of inputs) {
      input.value = "0";
      input.dispatchEvent(new Event("input"));
    }
    // The first error of the page loads the sentences (src/i18n/describe.ts).
    await vi.waitFor(() =>
      expect(container.querySelector('[role="alert"]')?.textContent).toContain(
        "Oś obrotu nie może być wektorem zerowym",
      ),
    );
    expect(instance.getState()).toEqual(before);
  });

  it("Play is a real button and ends at t = 1", () => {
    const { container, instance } = mount("en", { t: 0.3 });
    const play = [...container.querySelectorAll("button")].find((b) => b.textContent === "Play from t = 0");
    expect(play?.type).toBe("button");
    play?.click();
    expect(instance.getState().t).toBe(1);
    expect(instance.describe()).toContain("At t = 1,");
  });

  it("without WebGL (or with reduced motion) Play jumps to the end, and the t slider with it", () => {
    vi.stubGlobal("IntersectionObserver", undefined);
    const { container } = mount("en", { t: 0.3 });
    expect(container.querySelector("canvas")).toBeNull();
    const slider = container.querySelector<HTMLInputElement>('.slerp-t input[type="range"]');
    expect(slider?.value).toBe("0.3");
    container.querySelector<HTMLButtonElement>('[data-action="play"]')?.click();
    expect(slider?.value).toBe("1");
  });

  it("without WebGL there is an explanation in the page's language", () => {
    vi.stubGlobal("IntersectionObserver", undefined);
    const { container } = mount("en");
    expect(container.querySelector(".three-fallback")?.textContent).toContain("needs WebGL");
    expect(container.querySelector("canvas")).toBeNull();
  });

  it("dispose frees every geometry and material and empties the container", () => {
    const views: ThreeView[] = [];
    const add = ThreeView.prototype.add;
    vi.spyOn(ThreeView.prototype, "add").mockImplementation(function (this: ThreeView, ...objects) {
      views.push(this);
      return add.apply(this, objects);
    });
    const geometryDispose = vi.spyOn(BufferGeometry.prototype, "dispose");
    const materialDispose = vi.spyOn(Material.prototype, "dispose");
    const { container, instance } = mount("en");
    const geometries = new Set<BufferGeometry>();
    const materials = new Set<Material>();
    // The whole scene: the figure's objects and what the view adds itself (the label batch).
    views[0].scene.traverse((child) => {
      const { geometry, material } = child as { geometry?: BufferGeometry; material?: Material };
      if (geometry) geometries.add(geometry);
      if (material) materials.add(material);
    });
    // The axes' arrows and dashes, two airplanes, two paths, two trails and the label batch.
    expect(geometries.size).toBeGreaterThanOrEqual(9);
    instance.dispose();
    mounted.pop();
    const freedGeometries = new Set(geometryDispose.mock.contexts);
    const freedMaterials = new Set(materialDispose.mock.contexts);
    for (const geometry of geometries) expect(freedGeometries.has(geometry)).toBe(true);
    for (const material of materials) expect(freedMaterials.has(material)).toBe(true);
    expect(container.childNodes.length).toBe(0);
  });
});
