// @vitest-environment happy-dom
import fc from "fast-check";
import { Euler, Quaternion as ThreeQuaternion } from "three";
import { afterEach, beforeAll, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { loadReader } from "../../src/input/load-reader";
import { fromEuler } from "../../src/math/euler-angles";
import { parseQuaternion } from "../../src/math/parse";
import { EULER_ORDERS, type EulerOrder, Quaternion } from "../../src/math/quaternion";
import {
  type ConvertState,
  convertNumbers,
  convertScene,
  DEFAULT_ORDER,
  describeConvert,
  mergeConvertState,
  RECOVERY,
} from "../../src/scenes/convert";
import { readSceneParams, writeSceneParams } from "../../src/url/scene-params";
import { unitQuaternionArb } from "../test-utils";
import { formulaText, slotElement } from "./formula-text";

const DEG = Math.PI / 180;
const stateOf = (q: Quaternion, order: EulerOrder = DEFAULT_ORDER): ConvertState => ({
  q: [q.s, q.x, q.y, q.z],
  order,
});

describe("the numbers", () => {
  it("the default half turn about (1, 1, 0), by hand", () => {
    const n = convertNumbers(convertScene.defaultState());
    // q = [cos 90°, sin 90° (1, 1, 0)/√2] = [0, ½√2 i + ½√2 j]; R swaps x and y and turns z over.
    const expected = [0, 1, 0, 1, 0, 0, 0, 0, -1];
    n.matrix.forEach((entry, k) => {
      expect(entry).toBeCloseTo(expected[k], 14);
    });
    // 4s² = 1 + 0 + 0 − 1 = 0: the trace alone would divide by zero; 4x² = 4y² = 2.
    n.squares.forEach((square, k) => {
      expect(square).toBeCloseTo([0, 2, 2, 0][k], 14);
    });
    expect(n.largest).toBe(1);
    expect(n.fromMatrix.sameRotation(n.q, 1e-12)).toBe(true);
    // ZYX: Rz(90°) Rx(180°) = [[0, 1, 0], [1, 0, 0], [0, 0, −1]].
    n.eulerDeg.forEach((angle, k) => {
      expect(Math.abs(angle)).toBeCloseTo([90, 0, 180][k], 9);
    });
    expect(n.axisAngle.angleDeg).toBeCloseTo(180, 12);
    expect(n.locked).toBe(false);
  });

  it("every form is the same rotation, in every order (against three.js's Euler angles)", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), fc.constantFrom(...EULER_ORDERS), (q, order) => {
        const n = convertNumbers(stateOf(q, order));
        expect(n.fromMatrix.sameRotation(q, 1e-9)).toBe(true);
        expect(n.fromMatrix.s).toBeGreaterThanOrEqual(0);
        const byEuler = fromEuler([n.eulerDeg[0] * DEG, n.eulerDeg[1] * DEG, n.eulerDeg[2] * DEG], order);
        expect(byEuler.sameRotation(q, 1e-9)).toBe(true);
        const axisAngle = Quaternion.fromAxisAngle(n.axisAngle.axis, n.axisAngle.angleDeg * DEG);
        expect(axisAngle.sameRotation(q, 1e-9)).toBe(true);
        // three.js's Euler holds the angle about X first, whatever the order.
        const byAxis = { X: 0, Y: 0, Z: 0 };
        [...order].forEach((axis, k) => {
          byAxis[axis as "X" | "Y" | "Z"] = n.eulerDeg[k] * DEG;
        });
        const t = new ThreeQuaternion().setFromEuler(new Euler(byAxis.X, byAxis.Y, byAxis.Z, order));
        expect(Quaternion.fromArray([t.w, t.x, t.y, t.z]).sameRotation(q, 1e-9)).toBe(true);
      }),
    );
  });

  it("the recovery rows the figure shows compute Shepperd's components, in every case", () => {
    fc.assert(
      fc.property(unitQuaternionArb(), (q) => {
        const n = convertNumbers(stateOf(q));
        const m = n.matrix;
        const r = (rc: string) => m[3 * (Number(rc[0]) - 1) + (Number(rc[1]) - 1)];
        const big = n.shepperd[n.largest];
        expect(big).toBeCloseTo(0.5 * Math.sqrt(n.squares[n.largest]), 12);
        for (const [component, plus, sign, minus] of RECOVERY[n.largest]) {
          const value = (sign === "+" ? r(plus) + r(minus) : r(plus) - r(minus)) / (4 * big);
          expect(value).toBeCloseTo(n.shepperd[component], 12);
        }
      }),
    );
  });

  it("at ±90° only the sum (+) or the difference (−) of the outer angles matters, as the note says", () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(90, -90),
        fc.double({ min: -170, max: 170, noNaN: true }),
        fc.double({ min: -170, max: 170, noNaN: true }),
        fc.double({ min: -40, max: 40, noNaN: true }),
        (order, middle, a, c, shift) => {
          const q = fromEuler([a * DEG, middle * DEG, c * DEG], order);
          const n = convertNumbers(stateOf(q, order));
          expect(n.locked).toBe(true);
          // Move the first angle by `shift` and the third so that the sum (or difference) stays.
          const third = n.lock === "sum" ? c - shift : c + shift;
          const moved = fromEuler([(a + shift) * DEG, middle * DEG, third * DEG], order);
          expect(moved.sameRotation(q, 1e-9)).toBe(true);
        },
      ),
    );
  });

  it("a middle angle that prints as 90° is the lock the note describes, even a little short of it", () => {
    const q = fromEuler([0.3, 89.96 * DEG, 0.2], "ZYX");
    const n = convertNumbers(stateOf(q));
    expect(n.locked).toBe(true);
    // The angles read back still give q (the module keeps the third angle exact off the lock).
    const back = fromEuler([n.eulerDeg[0] * DEG, n.eulerDeg[1] * DEG, n.eulerDeg[2] * DEG], "ZYX");
    expect(back.sameRotation(q, 1e-9)).toBe(true);
  });

  it("a middle angle short of 90° is no lock", () => {
    const q = fromEuler([0.3, 89.9 * DEG, 0.2], "ZYX");
    expect(convertNumbers(stateOf(q)).locked).toBe(false);
  });

  it("the readout, in both languages", () => {
    expect(describeConvert(convertScene.defaultState(), "en")).toBe(
      "A rotation by 180° about (0.707, 0.707, 0): q = [0, 0.707i + 0.707j + 0k]; Euler angles in the order ZYX: (90°, 0°, 180°).",
    );
    expect(describeConvert(convertScene.defaultState(), "pl")).toContain("kąty Eulera w kolejności ZYX");
  });
});

describe("state from outside (URLs, setState)", () => {
  it("reads q in the lecture's notation and the order, and writes them back", async () => {
    const { patch, errors } = await readSceneParams(
      "convert",
      new URLSearchParams("q=[0.5,0.5i+0.5j+0.5k]&order=xyz"),
      "en",
    );
    expect(errors).toEqual([]);
    expect(patch).toEqual({ q: [0.5, 0.5, 0.5, 0.5], order: "XYZ" });
    const written = new URLSearchParams(
      writeSceneParams("convert", { q: [0.5, 0.5, 0.5, 0.5], order: "XYZ" }),
    );
    expect(written.get("q")).toBe("[0.5, 0.5i + 0.5j + 0.5k]");
    expect(written.get("order")).toBe("XYZ");
  });

  it("refuses the zero quaternion and an unknown order, with a message in the page's language", async () => {
    const pl = await readSceneParams("convert", new URLSearchParams("q=[0,0]&order=xyy"), "pl");
    expect(pl.patch).toEqual({});
    expect(pl.errors[0]).toContain("Kwaternion zerowy");
    expect(pl.errors[1]).toContain("XYZ, YXZ, ZXY, ZYX, YZX, XZY");
  });

  it("normalises q and keeps the last state for what is no rotation", () => {
    const base = convertScene.defaultState();
    expect(mergeConvertState(base, { q: [2, 0, 0, 0] }).q).toEqual([1, 0, 0, 0]);
    expect(mergeConvertState(base, { q: [0, 0, 0, 0] }).q).toEqual(base.q);
    expect(mergeConvertState(base, { q: [Number.NaN, 0, 0, 1] }).q).toEqual(base.q);
    expect(mergeConvertState(base, { order: "ABC" as EulerOrder }).order).toBe(base.order);
  });
});

// ---------------------------------------------------------------- the mounted figure

const mounted: { dispose(): void }[] = [];
afterEach(() => {
  for (const m of mounted.splice(0)) m.dispose();
  vi.restoreAllMocks();
  vi.unstubAllGlobals();
  document.body.replaceChildren();
});

function mount(lang: Lang, initial: Partial<ConvertState> = {}) {
  const container = document.createElement("div");
  document.body.append(container);
  const onStateChange = vi.fn();
  const instance = convertScene.create(
    container,
    { ...convertScene.defaultState(), ...initial },
    { lang, onStateChange },
  );
  mounted.push(instance);
  const matrixInputs = [...container.querySelectorAll<HTMLInputElement>(".matrix-grid input")];
  const eulerInputs = [...container.querySelectorAll<HTMLInputElement>(".euler-field input")];
  const quaternionInput = container.querySelector<HTMLInputElement>(".quaternion-input") as HTMLInputElement;
  return { container, instance, onStateChange, matrixInputs, eulerInputs, quaternionInput };
}

function type(input: HTMLInputElement, value: string): void {
  input.value = value;
  input.dispatchEvent(new Event("input"));
}

function typeMatrix(inputs: HTMLInputElement[], rows: readonly number[]): void {
  rows.forEach((entry, n) => {
    type(inputs[n], String(entry));
  });
}

describe("the figure in a page", { timeout: 20_000 }, () => {
  // The quaternion field loads its reader on first focus; here it is loaded up front, so that
  // typing reads at once (tests/ui/quaternion-field.test.ts types before it has arrived).
  beforeAll(async () => {
    await loadReader();
  });

  it("shows one rotation in all four forms", () => {
    const { container, matrixInputs, eulerInputs, quaternionInput } = mount("en");
    expect(matrixInputs.map((input) => Number(input.value))).toEqual([0, 1, 0, 1, 0, 0, 0, 0, -1]);
    expect(eulerInputs.map((input) => Math.abs(Number(input.value)))).toEqual([90, 0, 180]);
    expect(
      parseQuaternion(quaternionInput.value).sameRotation(Quaternion.fromAxisAngle([1, 1, 0], Math.PI), 1e-6),
    ).toBe(true);
    expect(container.querySelector('[role="status"]')?.textContent).toBe(
      describeConvert(convertScene.defaultState(), "en"),
    );
    // The largest square is 4x² = 2, boxed, and the case that divides by 4x is shown.
    const formulas = formulaText(container);
    expect(formulas).toContain("=1+r11−r22−r33=2");
    const chosen = (name: string) =>
      slotElement(container, name)?.closest<HTMLElement>("[data-pick]")?.dataset.chosen;
    expect(chosen("sq.1"), "4x² framed").toBe("true");
    expect(["sq.0", "sq.2", "sq.3"].map(chosen), "the others not").toEqual(["false", "false", "false"]);
    // x's case: x = ½√(4x²) = ½√2 first, then s = (r₃₂ − r₂₃)/4x = 0, y = (r₁₂ + r₂₁)/4x = ½√2,
    // z = (r₁₃ + r₃₁)/4x = 0.
    const slots = (names: string[]) => names.map((name) => slotElement(container, name)?.textContent);
    expect(slots(["row.0", "row.1", "row.2", "row.3"])).toEqual(["x", "s", "y", "z"]);
    expect(slots(["val.0", "val.1", "val.2", "val.3"])).toEqual(["0.707", "0", "0.707", "0"]);
    expect(slots(["p.1.r", "p.1.c", "op.1", "m.1.r", "m.1.c", "big.1"])).toEqual([
      "3",
      "2",
      "−",
      "2",
      "3",
      "x",
    ]);
    expect(slots(["p.2.r", "p.2.c", "op.2", "m.2.r", "m.2.c"])).toEqual(["1", "2", "+", "2", "1"]);
  });

  it("a typed matrix turns the figure and rewrites the other forms", () => {
    const { instance, matrixInputs, quaternionInput, onStateChange } = mount("en");
    // 90° about z: columns i → j, j → −i.
    typeMatrix(matrixInputs, [0, -1, 0, 1, 0, 0, 0, 0, 1]);
    const q = Quaternion.fromArray(instance.getState().q);
    expect(q.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2), 1e-9)).toBe(true);
    expect(parseQuaternion(quaternionInput.value).sameRotation(q, 1e-6)).toBe(true);
    expect(onStateChange).toHaveBeenCalled();
  });

  it("a reflection or a matrix that is not orthonormal gets a message, and the rotation stays", () => {
    for (const lang of ["en", "pl"] as const) {
      const { container, instance, matrixInputs } = mount(lang);
      const before = instance.getState();
      const message = container.querySelector<HTMLElement>(".matrix-field .field-error") as HTMLElement;
      typeMatrix(matrixInputs, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
      expect(message.hidden).toBe(false);
      expect(message.textContent).toMatch(lang === "en" ? /mirror image/i : /odbicie/i);
      expect(instance.getState()).toEqual(before);
      type(matrixInputs[0], "2");
      expect(message.textContent).toMatch(
        lang === "en" ? /not a rotation matrix/ : /nie jest macierz obrotu/,
      );
      expect(instance.getState()).toEqual(before);
      // A fixed matrix clears the marks of every entry, not only of the one edited last.
      type(matrixInputs[3], "");
      expect(matrixInputs[3].getAttribute("aria-invalid")).toBe("true");
      typeMatrix(matrixInputs, [0, 1, 0, 1, 0, 0, 0, 0, -1]);
      expect(matrixInputs.filter((input) => input.hasAttribute("aria-invalid"))).toEqual([]);
      expect(message.hidden).toBe(true);
      const fixed = instance.getState();
      // Text that is never put into the page as HTML:
      type(matrixInputs[4], "<img src=x onerror=alert(1)>");
      expect(container.querySelector("img")).toBeNull();
      expect(instance.getState()).toEqual(fixed);
    }
  });

  it("Euler angles set the rotation, and a new order keeps the rotation and shows its angles", () => {
    const { instance, eulerInputs, container } = mount("en");
    type(eulerInputs[0], "30");
    type(eulerInputs[1], "0");
    type(eulerInputs[2], "0");
    const q = Quaternion.fromArray(instance.getState().q);
    expect(q.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], 30 * DEG), 1e-9)).toBe(true);
    const select = container.querySelector<HTMLSelectElement>(".euler-field select") as HTMLSelectElement;
    select.value = "XYZ";
    select.dispatchEvent(new Event("change"));
    expect(instance.getState().order).toBe("XYZ");
    expect(Quaternion.fromArray(instance.getState().q).sameRotation(q, 1e-12)).toBe(true);
    expect(eulerInputs.map((input) => Number(input.value))).toEqual([0, 0, 30]);
    expect(container.querySelector(".euler-field")?.textContent).toContain("α about X");
  });

  it("a middle angle of 90° names the lock and the axes that now coincide", () => {
    const { eulerInputs, container } = mount("pl");
    type(eulerInputs[0], "10");
    type(eulerInputs[2], "20");
    type(eulerInputs[1], "90");
    // The typed angles stay as typed; the note claims nothing about them.
    expect(eulerInputs.map((input) => input.value)).toEqual(["10", "90", "20"]);
    expect(container.querySelector(".cv-lock")?.textContent).not.toContain("na 0");
    const note = container.querySelector<HTMLElement>(".cv-lock") as HTMLElement;
    expect(note.dataset.locked).toBe("true");
    expect(note.textContent).toContain("Blokada przegubu");
    expect(note.textContent).toContain("wokół Z i wokół X");
  });

  it("a quaternion of any length is normalised and said to be; the zero quaternion is refused", () => {
    const { container, instance, quaternionInput } = mount("en");
    type(quaternionInput, "[2, 0i + 0j + 2k]");
    const [s, x, y, z] = instance.getState().q;
    expect([s, z]).toEqual([Math.SQRT1_2, Math.SQRT1_2].map((c) => expect.closeTo(c, 14)));
    expect([x, y]).toEqual([0, 0]);
    expect(container.querySelector(".cv-norm")?.textContent).toContain("|q| was 2.828");
    // Typed to four decimals, |q| = 0.99999 prints as 1: nothing to say.
    type(quaternionInput, "[0.7071, 0.7071 i]");
    expect(instance.getState().q[1]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(container.querySelector(".cv-norm")?.textContent).toBe("");
    const before = instance.getState();
    type(quaternionInput, "[0, 0]");
    expect(instance.getState()).toEqual(before);
    expect(container.querySelector(".quaternion-input + .field-error")?.textContent).toContain(
      "zero quaternion",
    );
  });

  it("copies a line for each engine, or selects it where the clipboard is refused", async () => {
    const writeText = vi.fn().mockResolvedValue(undefined);
    vi.stubGlobal("navigator", { ...navigator, clipboard: { writeText } });
    const { container } = mount("en");
    const unity = container.querySelector<HTMLButtonElement>(
      'button[data-engine="unity"]',
    ) as HTMLButtonElement;
    unity.click();
    await vi.waitFor(() =>
      expect(writeText).toHaveBeenCalledWith("new Quaternion(-0.707107f, 0f, -0.707107f, 0f)"),
    );
    await vi.waitFor(() =>
      expect(container.querySelector(".cv-copy-status")?.textContent).toBe("Copied the line for Unity."),
    );
    writeText.mockRejectedValue(new Error("denied"));
    container.querySelector<HTMLButtonElement>('button[data-engine="css"]')?.click();
    await vi.waitFor(() =>
      expect(container.querySelector(".cv-copy-status")?.textContent).toContain("Ctrl+C"),
    );
    expect(getSelection()?.toString()).toContain("rotate3d(");
  });

  it("setState takes a URL's state and dispose empties the container", () => {
    const { container, instance, matrixInputs } = mount("en");
    instance.setState({ q: [0, 0, 0, 1], order: "XYZ" });
    expect(matrixInputs.map((input) => Number(input.value))).toEqual([-1, 0, 0, 0, -1, 0, 0, 0, 1]);
    instance.dispose();
    mounted.length = 0;
    expect(container.childNodes.length).toBe(0);
  });
});
