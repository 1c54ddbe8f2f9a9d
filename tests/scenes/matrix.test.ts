// @vitest-environment happy-dom
import fc from "fast-check";
import { Matrix4, Vector3 } from "three";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import type { Lang } from "../../src/i18n/lang";
import { roundedNumber } from "../../src/math/notation";
import type { Vec3 } from "../../src/math/quaternion";
import {
  createMatrixScene,
  defaultMatrixState,
  describeMatrix,
  type MatrixState,
  matrixNumbers,
  matrixScene,
  mergeMatrixState,
} from "../../src/scenes/matrix";
import { formulaText, slotElement } from "./formula-text";
import { fakeEnvironment } from "./three/fake-environment";

const DEG = Math.PI / 180;
const H = Math.SQRT1_2;

/** The oracle: three.js's rotation matrix about an axis (column-major elements). */
function threeMatrix(axis: Vec3, angleDeg: number): number[] {
  const e = new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), angleDeg * DEG).elements;
  // Row-major 3×3 from the column-major 4×4.
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
}

function threeRotate(axis: Vec3, angleDeg: number, p: Vec3): Vec3 {
  const v = new Vector3(...p).applyAxisAngle(new Vector3(...axis).normalize(), angleDeg * DEG);
  return [v.x, v.y, v.z];
}

const vectorText = (v: Vec3): string => `(${v.map((c) => roundedNumber(c)).join(", ")})`;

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
  it("the default quarter turn about (1, 0, 1) by hand: q = [½√2, ½i + ½k]", () => {
    const n = matrixNumbers(defaultMatrixState());
    // s = x = … from [cos 45°, sin 45° (1, 0, 1)/√2] = [½√2, ½, 0, ½]; then the slide's formula:
    // 1 − 2(y² + z²) = ½, 2(xy − sz) = −½√2, 2(xz + sy) = ½, …
    const expected = [0.5, -H, 0.5, H, 0, -H, 0.5, H, 0.5];
    for (const [i, c] of expected.entries()) expect(n.matrix[i]).toBeCloseTo(c, 15);
    expect(n.columns[0].map((c) => Number(c.toFixed(12)))).toEqual([0.5, Number(H.toFixed(12)), 0.5]);
  });

  it("R agrees with three.js's axis rotation matrix, its columns are R·i, R·j, R·k, and R·p = q p q⁻¹", () => {
    const component = fc.double({ min: -4, max: 4, noNaN: true });
    const vec = fc.tuple(component, component, component);
    fc.assert(
      fc.property(
        vec.filter((v) => Math.hypot(...v) > 1e-3),
        fc.integer({ min: -360, max: 360 }),
        vec,
        (axis, angleDeg, p) => {
          const n = matrixNumbers({ axis, angleDeg, p });
          const oracle = threeMatrix(axis, angleDeg);
          for (let i = 0; i < 9; i++) expect(Math.abs(n.matrix[i] - oracle[i])).toBeLessThan(1e-12);
          const basis: Vec3[] = [
            [1, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
          ];
          basis.forEach((e, c) => {
            const image = threeRotate(axis, angleDeg, e);
            for (let r = 0; r < 3; r++) expect(Math.abs(n.columns[c][r] - image[r])).toBeLessThan(1e-12);
          });
          const rp = threeRotate(axis, angleDeg, p);
          for (let r = 0; r < 3; r++) expect(Math.abs(n.matrixTimesP[r] - rp[r])).toBeLessThan(1e-9);
          expect(n.difference).toBeLessThan(1e-9);
        },
      ),
    );
  });
});

describe("the readout", () => {
  it("reads the columns and R·p in both languages", () => {
    const s: MatrixState = { axis: [0, 0, 1], angleDeg: 90, p: [1, 2, 3] };
    // The lesson's quarter turn about k: i → j, j → −i, k → k; R·(1, 2, 3) = (−2, 1, 3).
    expect(describeMatrix(s, "en")).toBe(
      "R for 90° about (0, 0, 1) has the columns R·i = (0, 1, 0), R·j = (-1, 0, 0), R·k = (0, 0, 1); R·p = (-2, 1, 3) for p = (1, 2, 3), the same as q p q⁻¹",
    );
    expect(describeMatrix(s, "pl")).toBe(
      "Macierz obrotu R dla obrotu o 90° wokół osi (0, 0, 1) ma kolumny R·i = (0, 1, 0), R·j = (-1, 0, 0), R·k = (0, 0, 1); R·p = (-2, 1, 3) dla p = (1, 2, 3), tak samo jak q p q⁻¹",
    );
  });

  it("rounds to 3 decimals without -0", () => {
    const s = defaultMatrixState();
    const text = describeMatrix(s, "en");
    expect(text).toContain(`R·p = ${vectorText(threeRotate(s.axis, s.angleDeg, s.p))}`);
    expect(text).toContain("R·j = (-0.707, 0, 0.707)");
    expect(text).not.toMatch(/-0(?![.\d])/);
  });
});

describe("state from outside", () => {
  const base: MatrixState = { axis: [0, 1, 0], angleDeg: 30, p: [1, 1, 1] };
  it.each([
    ["a zero axis", { axis: [0, 0, 0] }],
    ["an angle beyond ±360°", { angleDeg: -400 }],
    ["NaN", { angleDeg: Number.NaN }],
    ["p as text", { p: "1,0,0" }],
    ["a stray key", { inverse: true }],
  ])("keeps the last valid state for %s", (_, patch) => {
    expect(mergeMatrixState(base, patch)).toEqual(base);
  });
  it("takes valid values", () => {
    expect(mergeMatrixState(base, { axis: [1, 0, 0], p: [0, 0, 0] })).toEqual({
      axis: [1, 0, 0],
      angleDeg: 30,
      p: [0, 0, 0],
    });
  });
});

function mount(lang: Lang, initial: Partial<MatrixState> = {}, env = fakeEnvironment({ webgl: false })) {
  const changes: MatrixState[] = [];
  const scene = createMatrixScene(
    container,
    { ...matrixScene.defaultState(), ...initial },
    { lang, onStateChange: (s) => changes.push(s) },
    env.environment,
  );
  const stage = container.querySelector<HTMLElement>(".three-stage");
  if (stage) env.setVisible(stage, true);
  return { scene, changes, env, readout: container.querySelector<HTMLElement>('[role="status"]') };
}

function type(input: HTMLInputElement, value: string): void {
  input.value = value;
  input.dispatchEvent(new Event("input", { bubbles: true }));
}

/** The live R's entries as shown, row by row (KaTeX lays a matrix out column by column). */
const shownR = (): (string | null | undefined)[][] =>
  [0, 1, 2].map((r) => [0, 1, 2].map((c) => slotElement(container, `R.${3 * r + c}`)?.textContent));

describe("the scene", () => {
  it("shows the slide's symbolic R, the live R, and that R·p equals q p q⁻¹", () => {
    const { readout, scene } = mount("en");
    // The slide's first column, as KaTeX lays it out.
    expect(formulaText(container)).toContain("R=1−2(y2+z2)2(xy+sz)2(xz−sy)");
    expect(shownR()).toEqual([
      ["0.5", "−0.707", "0.5"],
      ["0.707", "0", "−0.707"],
      ["0.5", "0.707", "0.5"],
    ]);
    const note = container.querySelector<HTMLElement>(".fig-note[data-agree]");
    expect(note?.dataset.agree).toBe("true");
    expect(note?.textContent).toMatch(/^✓ R·p and q p q⁻¹ are (exactly )?the same vector/);
    expect(readout?.textContent).toBe(scene.describe());
    expect(container.querySelectorAll('[role="status"]').length).toBe(1);
    expect(container.querySelector(".three-fallback")?.textContent).toContain("needs WebGL");
    expect(errors).toEqual([]);
  });

  it("writes the rounding difference as a power of ten, with the point its vectors have in either language", () => {
    const { scene } = mount("pl");
    const note = container.querySelector<HTMLElement>(".fig-note[data-agree]");
    const written: string[] = [];
    for (const angleDeg of [37, 61, 113, 157]) {
      scene.setState({ axis: [1, 2, 3], angleDeg, p: [0.3, -1.7, 2.9] });
      const text = note?.textContent ?? "";
      if (!text.includes("dokładnie")) written.push(text);
    }
    expect(written.length, "some state's two vectors differ by rounding").toBeGreaterThan(0);
    for (const text of written) expect(text).toMatch(/różnią się co najwyżej o \d\.\d × 10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+,/);
  });

  it("follows the slider and the fields, and refuses bad input beside the field", async () => {
    const { scene, readout, changes } = mount("pl");
    const range = container.querySelector<HTMLInputElement>('input[type="range"]') as HTMLInputElement;
    type(range, "0");
    expect(shownR()).toEqual([
      ["1", "0", "0"],
      ["0", "1", "0"],
      ["0", "0", "1"],
    ]);
    expect(readout?.textContent).toContain("R·p = (1, 0.5, 0) dla p = (1, 0.5, 0)");
    expect(changes.at(-1)?.angleDeg).toBe(0);
    const before = scene.getState();
    const axisInputs = container.querySelectorAll<HTMLInputElement>("fieldset")[0].querySelectorAll("input");
    type(axisInputs[0], "");
    const alert = container.querySelectorAll("fieldset")[0].querySelector<HTMLElement>('[role="alert"]');
    // The first error of the page loads the sentences (src/i18n/describe.ts).
    await vi.waitFor(() => expect(alert?.textContent).toBe("Wpisz liczbę w każde pole."));
    expect(alert?.hidden).toBe(false);
    type(axisInputs[0], "2e6");
    expect(alert?.textContent).toBe(
      "Każda liczba może mieć co najwyżej 1\u00a0000\u00a0000 co do wartości bezwzględnej.",
    );
    expect(scene.getState()).toEqual(before);
  });

  it("draws with a renderer once, then nothing while nothing changes; dispose frees it", () => {
    const env = fakeEnvironment();
    const { scene } = mount("en", {}, env);
    env.frames.runAll();
    const canvas = container.querySelector("canvas");
    expect(canvas?.dataset.frames).toBe("1");
    for (let n = 0; n < 10; n++) env.frames.tick();
    expect(canvas?.dataset.frames).toBe("1");
    scene.setState({ angleDeg: 45 });
    env.frames.runAll();
    expect(canvas?.dataset.frames).toBe("2");
    scene.dispose();
    expect(env.renderers[0].disposed).toBe(true);
    expect(container.childNodes.length).toBe(0);
  });
});
