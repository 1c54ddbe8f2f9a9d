// @vitest-environment happy-dom
import fc from "fast-check";
import { Euler, Quaternion as ThreeQuaternion, Vector3 } from "three";
import { afterEach, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { fromEuler } from "../../src/math/euler-angles";
import { EULER_ORDERS, Quaternion, type Vec3 } from "../../src/math/quaternion";
import { cross3, dot3 } from "../../src/math/vec3";
import {
  describeEuler,
  type EulerState,
  eulerNumbers,
  eulerScene,
  followsFin,
  mergeEulerState,
} from "../../src/scenes/euler";
import { TEXT } from "../../src/scenes/text/euler";
import { FIN_TIP, NOSE_TIP } from "../../src/scenes/three/airplane";
import { readSceneParams } from "../../src/url/scene-params";
import { formulaText } from "./formula-text";

const DEG = Math.PI / 180;
const angle = (limit: number) => fc.double({ min: -limit, max: limit, noNaN: true });

describe("the numbers", () => {
  it("the airplane's orientation is three.js's for the same Euler angles, in every order", () => {
    fc.assert(
      fc.property(fc.constantFrom(...EULER_ORDERS), angle(180), angle(90), angle(180), (order, a, b, c) => {
        const n = eulerNumbers({ angles: [a, b, c], order });
        const byAxis = { X: 0, Y: 0, Z: 0 };
        [a, b, c].forEach((value, k) => {
          byAxis[order[k] as "X" | "Y" | "Z"] = value * DEG;
        });
        const t = new ThreeQuaternion().setFromEuler(new Euler(byAxis.X, byAxis.Y, byAxis.Z, order));
        expect(Quaternion.fromArray([t.w, t.x, t.y, t.z]).sameRotation(n.q, 1e-12)).toBe(true);
        expect(n.q.equals(fromEuler([a * DEG, b * DEG, c * DEG], order), 1e-12)).toBe(true);
      }),
    );
  });

  it("each ring turns what it holds: the middle ring's axis is the outer ring's turn of its own", () => {
    fc.assert(
      fc.property(fc.constantFrom(...EULER_ORDERS), angle(180), angle(90), angle(180), (order, a, b, c) => {
        const n = eulerNumbers({ angles: [a, b, c], order });
        // The inner ring's turn about its own axis leaves that axis where it is, so the
        // airplane (the inner ring's content) turns about it: q = rings[1] · turn(c).
        const inner = n.rings[1].mul(Quaternion.fromAxisAngle(basis(order[2]), c * DEG));
        expect(inner.equals(n.q, 1e-12)).toBe(true);
        // Each axis is perpendicular to the next (a gimbal's pivots are at right angles).
        expect(Math.abs(dot3(n.axes[0], n.axes[1]))).toBeLessThan(1e-12);
        expect(Math.abs(dot3(n.axes[1], n.axes[2]))).toBeLessThan(1e-12);
      }),
    );
  });

  it("at ±90° the inner axis lies along the outer one, and the lost axis is perpendicular to both rings' axes", () => {
    for (const order of EULER_ORDERS) {
      for (const middle of [90, -90]) {
        const n = eulerNumbers({ angles: [25, middle, -40], order });
        expect(n.locked).toBe(true);
        expect(Math.abs(Math.abs(dot3(n.axes[0], n.axes[2])) - 1)).toBeLessThan(1e-12);
        expect(Math.abs(dot3(n.lostAxis, n.axes[0]))).toBeLessThan(1e-12);
        expect(Math.abs(dot3(n.lostAxis, n.axes[1]))).toBeLessThan(1e-12);
        // The rings' axes span only a plane: the lost axis is out of it.
        const spanNormal = cross3(n.axes[0], n.axes[1]);
        expect(Math.abs(dot3(spanNormal, n.axes[2]))).toBeLessThan(1e-12);
        // The note's "α + γ" or "α − γ": moving both so that it stays gives the same orientation.
        const shift = 30;
        const third = n.lock === "sum" ? -40 - shift : -40 + shift;
        const moved = eulerNumbers({ angles: [25 + shift, middle, third], order });
        expect(moved.q.sameRotation(n.q, 1e-12)).toBe(true);
      }
    }
    expect(eulerNumbers({ angles: [25, 89, -40], order: "ZYX" }).locked).toBe(false);
  });

  it("the readout names the order, the angles and q, and the lock when there is one", () => {
    expect(describeEuler({ angles: [90, 0, 0], order: "ZYX" }, "en")).toBe(
      "Euler angles ZYX (90°, 0°, 0°): q = [0.707, 0i + 0j + 0.707k].",
    );
    expect(describeEuler({ angles: [0, 90, 0], order: "ZYX" }, "pl")).toContain(
      "Blokada przegubu: obroty wokół Z i X pokrywają się.",
    );
  });

  it("keeps what is not an angle within its range, or not an order, from a URL or setState", async () => {
    const base = eulerScene.defaultState();
    expect(mergeEulerState(base, { angles: [10, 95, 0] }).angles).toEqual([10, base.angles[1], 0]);
    expect(mergeEulerState(base, { angles: [Number.NaN, 0, 0] }).angles[0]).toBe(base.angles[0]);
    expect(mergeEulerState(base, { order: "XXY" as EulerState["order"] }).order).toBe(base.order);
    const { patch, errors } = await readSceneParams(
      "euler",
      new URLSearchParams("angles=10,91,0&order=zxy"),
      "en",
    );
    expect(patch).toEqual({ order: "ZXY" });
    expect(errors[0]).toContain("the middle one from −90 to 90");
  });
});

function basis(letter: string): Vec3 {
  return letter === "X" ? [1, 0, 0] : letter === "Y" ? [0, 1, 0] : [0, 0, 1];
}

// ---------------------------------------------------------------- the mounted figure

const mounted: { dispose(): void }[] = [];
afterEach(() => {
  for (const m of mounted.splice(0)) m.dispose();
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

function mount(lang: Lang, initial: Partial<EulerState> = {}) {
  const container = document.createElement("div");
  document.body.append(container);
  const onStateChange = vi.fn();
  const instance = eulerScene.create(
    container,
    { ...eulerScene.defaultState(), ...initial },
    { lang, onStateChange },
  );
  mounted.push(instance);
  const sliders = [...container.querySelectorAll<HTMLInputElement>('input[type="range"]')];
  return { container, instance, onStateChange, sliders };
}

/** The reader asks for reduced motion: "try it" jumps to its end at once. */
function reduceMotion(): void {
  vi.spyOn(window, "matchMedia").mockImplementation(
    (query: string) =>
      ({
        matches: query.includes("reduce"),
        media: query,
        addEventListener() {},
        removeEventListener() {},
      }) as unknown as MediaQueryList,
  );
}

function slide(input: HTMLInputElement, value: number): void {
  input.value = String(value);
  input.dispatchEvent(new Event("input"));
}

describe("the figure in a page", { timeout: 20_000 }, () => {
  it("moving the middle slider to 90° shows the lock, its note and the try-it button", () => {
    const { container, instance, sliders, onStateChange } = mount("en");
    const tryButton = container.querySelector<HTMLButtonElement>(
      'button[data-action="play"]',
    ) as HTMLButtonElement;
    expect(tryButton.hidden).toBe(true);
    slide(sliders[1], 90);
    expect(instance.getState().angles[1]).toBe(90);
    expect(onStateChange).toHaveBeenLastCalledWith(instance.getState());
    const note = container.querySelector<HTMLElement>(".eu-lock") as HTMLElement;
    expect(note.dataset.locked).toBe("true");
    expect(note.textContent).toContain(
      "Turning the outer ring (about Z) and turning the inner ring (about X)",
    );
    expect(tryButton.hidden).toBe(false);
    expect(container.querySelector('[role="status"]')?.textContent).toBe(
      describeEuler(instance.getState(), "en"),
    );
  });

  it("try it turns the outer ring, then the inner one (reduced motion: at once), and says which point kept one circle", () => {
    reduceMotion();
    const { container, instance } = mount("pl", { angles: [10, 90, 5] });
    const lockNote = container.querySelector(".eu-lock")?.textContent;
    expect(lockNote).toContain("Blokada przegubu");
    container.querySelector<HTMLButtonElement>('button[data-action="play"]')?.click();
    const [a, b, c] = instance.getState().angles;
    expect([a, b, c]).toEqual([55, 90, 50]);
    // ZYX's inner ring turns about the nose itself: the note follows the fin's tip instead.
    const result = container.querySelector<HTMLElement>(".eu-try") as HTMLElement;
    expect(result.textContent).toContain("czubku statecznika");
    expect(result.textContent).toContain("po tym samym okręgu");
    // The lock's note above the button stays as it was, so nothing above the button moves.
    expect(container.querySelector(".eu-lock")?.textContent).toBe(lockNote);
    expect(
      container.querySelector('button[data-action="play"]')?.compareDocumentPosition(result),
      "the result comes after the button",
    ).toBe(Node.DOCUMENT_POSITION_FOLLOWING);
  });

  it("a new order renames each slider and its number field, for a screen reader too", () => {
    const { container } = mount("pl", { order: "ZYX" });
    const select = container.querySelector("select") as HTMLSelectElement;
    select.value = "XZY";
    select.dispatchEvent(new Event("change"));
    const fields = [...container.querySelectorAll<HTMLElement>(".slider-field")];
    expect(fields).toHaveLength(3);
    fields.forEach((field, n) => {
      const name = TEXT.pl.angle(n, "XZY"[n] as "X" | "Y" | "Z");
      expect(field.querySelector("label")?.textContent).toBe(name);
      expect(field.querySelector(".slider-number")?.getAttribute("aria-label")).toBe(name);
    });
  });

  it("the result of try it goes with the next change of angles, order or state", () => {
    reduceMotion();
    const { container, instance, sliders } = mount("en", { angles: [10, 90, 5] });
    const result = container.querySelector<HTMLElement>(".eu-try") as HTMLElement;
    const tryIt = () => container.querySelector<HTMLButtonElement>('button[data-action="play"]')?.click();
    expect(result.textContent).toBe("");
    tryIt();
    expect(result.textContent).toContain("the same circle");
    slide(sliders[0], 20);
    expect(result.textContent).toBe("");
    tryIt();
    expect(result.textContent).not.toBe("");
    instance.setState({ order: "XYZ" });
    expect(result.textContent).toBe("");
  });

  it("the key keeps its lines as the middle slider reaches the lock, and lists the path once try it drew one", () => {
    reduceMotion();
    const text = TEXT.en;
    const { container, sliders } = mount("en", { angles: [10, 30, 5], order: "ZYX" });
    const key = () => [...container.querySelectorAll(".three-legend li")].map((li) => li.textContent);
    const free = key();
    expect(free.slice(0, 3)).toEqual([0, 1, 2].map((n) => text.ring(n, "ZYX"[n] as "X" | "Y" | "Z")));
    expect(free).toContain(text.legendLockedRings);
    expect(free).toContain(text.legendLost);
    for (const label of [text.legendFin, text.legendNose]) expect(free).not.toContain(label);

    slide(sliders[1], 90);
    expect(key(), "the same lines at the lock").toEqual(free);

    container.querySelector<HTMLButtonElement>('button[data-action="play"]')?.click();
    // ZYX's try it follows the fin's tip.
    expect(key()).toEqual([...free, text.legendFin]);

    slide(sliders[1], 40);
    expect(key()).toEqual(free);
  });

  it("at the lock, in every order, the point try it follows moves, and both turns keep it on one circle", () => {
    for (const order of EULER_ORDERS) {
      const point: Vec3 = followsFin(order) ? FIN_TIP : NOSE_TIP;
      const at = (angles: Vec3) => new Vector3(...eulerNumbers({ angles, order }).q.rotate(point));
      const [start, middle, end] = [at([10, 90, 5]), at([55, 90, 5]), at([55, 90, 50])];
      expect(start.distanceTo(middle), `${order}: the outer turn moves it`).toBeGreaterThan(0.3);
      expect(middle.distanceTo(end), `${order}: the inner turn moves it`).toBeGreaterThan(0.3);
      const axis = new Vector3(...eulerNumbers({ angles: [10, 90, 5], order }).axes[0]);
      for (const p of [middle, end]) expect(p.dot(axis), order).toBeCloseTo(start.dot(axis), 12);
    }
  });

  it("a new order relabels the sliders and keeps the angles", () => {
    const { container, instance } = mount("en");
    const select = container.querySelector<HTMLSelectElement>("select") as HTMLSelectElement;
    select.value = "XYZ";
    select.dispatchEvent(new Event("change"));
    expect(instance.getState()).toEqual({ angles: eulerScene.defaultState().angles, order: "XYZ" });
    expect(container.querySelector(".slider-field label")?.textContent).toBe("α: outer ring, about X");
    // A negative half angle in brackets: "cos −12.5°" would read as cos minus 12.5°.
    expect(formulaText(container)).toMatch(/^q=\[cos\(20∘\),sin\(20∘\)i\]\[cos\(−12\.5∘\),sin\(−12\.5∘\)j\]/);
  });

  it("setState from a URL moves the sliders; dispose empties the container", () => {
    const { container, instance, sliders } = mount("en");
    instance.setState({ angles: [-30, 45, 60], order: "YXZ" });
    expect(sliders.map((s) => Number(s.value))).toEqual([-30, 45, 60]);
    expect(container.querySelector("select")?.value).toBe("YXZ");
    instance.dispose();
    mounted.length = 0;
    expect(container.childNodes.length).toBe(0);
  });
});
