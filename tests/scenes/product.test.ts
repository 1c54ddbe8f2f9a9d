// @vitest-environment happy-dom

import { quat } from "gl-matrix";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { parseQuaternion } from "../../src/math/parse";
import { Quaternion } from "../../src/math/quaternion";
import { productScene } from "../../src/scenes/product";
import {
  BAD_QUATERNION_MESSAGES,
  BAD_QUATERNION_TEXTS,
  inputLabelled,
  messageOf,
  mount,
  readout,
  shownMath,
  shownQuaternion,
  type,
} from "./calculator-helpers";

// The lecture's worked example (row 6) and its stated results.
const QA = [2, -2, 3, -4];
const QB = [1, -2, 5, -6];
const LECTURE_QA_QB = [-41, -4, 9, -20];
const LECTURE_QB_QA = [-41, -8, 17, -12];

const add = (u: number[], v: number[]): number[] => u.map((x, n) => x + v[n]);
const sub = (u: number[], v: number[]): number[] => u.map((x, n) => x - v[n]);

/** The Hamilton product by gl-matrix, an independent library ([x, y, z, w] order). */
function oracleProduct(a: number[], b: number[]): number[] {
  const out = quat.multiply(
    quat.create(),
    quat.fromValues(a[1], a[2], a[3], a[0]),
    quat.fromValues(b[1], b[2], b[3], b[0]),
  );
  return [out[3], out[0], out[1], out[2]];
}

let errors: ReturnType<typeof vi.spyOn>;
beforeEach(() => {
  errors = vi.spyOn(console, "error").mockImplementation(() => {});
});
afterEach(() => {
  expect(errors).not.toHaveBeenCalled();
  errors.mockRestore();
  document.body.replaceChildren();
});

function fields(container: HTMLElement) {
  return {
    a: inputLabelled(container, /^Quaternionqa$|^Kwaternionqa$/),
    b: inputLabelled(container, /^Quaternionqb$|^Kwaternionqb$/),
    lambda: inputLabelled(container, /^Scalarλ$|^Skalarλ$/),
  };
}

// KaTeX builds thousands of nodes per redraw, which happy-dom does slowly (browsers do not).
describe("product scene", { timeout: 30_000 }, () => {
  it("keeps its id, needs no WebGL and starts from the lecture's example", () => {
    expect(productScene.id).toBe("product");
    expect(productScene.usesWebGL).toBe(false);
    const { container, scene } = mount(productScene, "en");
    expect(scene.getState()).toEqual({ a: "[2, -2i + 3j - 4k]", b: "[1, -2i + 5j - 6k]", lambda: 2 });
    expect(fields(container).a.value).toBe("[2, -2i + 3j - 4k]");
    expect(fields(container).b.value).toBe("[1, -2i + 5j - 6k]");
  });

  it("shows the lecture's results q_a q_b and q_b q_a, and their difference 2(a × b)", () => {
    const { container } = mount(productScene, "en");
    const math = shownMath(container);
    expect(math).toContain(`qaqb=${shownQuaternion(LECTURE_QA_QB)}`);
    expect(math).toContain(`qbqa=${shownQuaternion(LECTURE_QB_QA)}`);
    const difference = sub(LECTURE_QA_QB, LECTURE_QB_QA); // [0, 4i − 8j − 8k]
    expect(difference[0]).toBe(0);
    expect(math).toContain(`=${shownQuaternion(difference)}`);
    // a × b is half the difference of the vector parts.
    const cross = difference.slice(1).map((x) => x / 2);
    expect(math).toContain(`=[0,2(${cross[0]}i${cross[1]}j${cross[2]}k)]`);
    expect(container.textContent).toContain("differ by twice the cross product");
    expect(container.textContent).toContain("(the vectors are not parallel)");
  });

  it("writes the product out as on the slide, each term labelled", () => {
    const { container } = mount(productScene, "en");
    const math = shownMath(container);
    // The slide's own expansion of q_a q_b, number for number.
    expect(math).toContain("2·1-((-2)·(-2)+3·5+(-4)·(-6))");
    expect(math).toContain("2(-2i+5j-6k)");
    expect(math).toContain("1(-2i+3j-4k)");
    expect(math).toContain("(3·(-6)-(-4)·5)i");
    expect(math).toContain("-((-2)·(-6)-(-4)·(-2))j+((-2)·5-3·(-2))k");
    // Each term's value: s_a s_b − a·b, s_a b, s_b a, a × b.
    const dot = QA[1] * QB[1] + QA[2] * QB[2] + QA[3] * QB[3];
    expect(math).toContain(`sasb-a·b=${QA[0] * QB[0]}-${dot}=${LECTURE_QA_QB[0]}`);
    expect(math).toContain("sab=2(-2i+5j-6k)=-4i+10j-12k");
    expect(math).toContain("sba=1(-2i+3j-4k)=-2i+3j-4k");
    expect(math).toContain("a×b=2i-4j-4k");
    // The four terms are named in words too, not only by colour.
    const names = Array.from(container.querySelectorAll(".term-name")).map((n) => n.textContent);
    expect(names).toHaveLength(4);
    expect(names[0]).toContain("scalar part");
    expect(names[3]).toContain("cross product");
  });

  it("shows the matrix form L(q_a)·q_b with the lecture's numbers, equal to q_a q_b", () => {
    const { container } = mount(productScene, "en");
    const [s, x, y, z] = QA;
    // The slide's L(q_a), row by row.
    const rows = [
      [s, -x, -y, -z],
      [x, s, -z, y],
      [y, z, s, -x],
      [z, -y, x, s],
    ];
    const math = shownMath(container);
    expect(math).toContain(`[${rows.map((r) => r.join("")).join("")}]`);
    expect(math).toContain(`=[${LECTURE_QA_QB.join("")}]`);
    expect(container.querySelector(".verdict-yes")?.textContent).toContain("same quaternion as");
  });

  it("shows the sum, the difference and λ q_a", () => {
    const { container } = mount(productScene, "en");
    const math = shownMath(container);
    expect(math).toContain(`=${shownQuaternion(add(QA, QB))}`);
    expect(math).toContain(`=${shownQuaternion(sub(QA, QB))}`);
    expect(math).toContain(`=${shownQuaternion(QA.map((c) => 2 * c))}`);
    expect(math).toContain("=[2+1,(-2+(-2))i+(3+5)j+(-4+(-6))k]");
  });

  it("typing a new q_a updates every number and the readout", () => {
    const { container, scene, changes } = mount(productScene, "en");
    const a = [1, 2, 3, 4];
    type(fields(container).a, "1 + 2i + 3j + 4k");
    expect(scene.getState().a).toBe("[1, 2i + 3j + 4k]");
    expect(changes.at(-1)).toEqual({ a: "[1, 2i + 3j + 4k]", b: "[1, -2i + 5j - 6k]", lambda: 2 });
    const ab = oracleProduct(a, QB);
    const ba = oracleProduct(QB, a);
    const math = shownMath(container);
    expect(math).toContain(`qaqb=${shownQuaternion(ab)}`);
    expect(math).toContain(`qbqa=${shownQuaternion(ba)}`);
    expect(math).toContain(`=${shownQuaternion(add(a, QB))}`);
    // By hand: 1·1 − (−4 + 15 − 24) = 14; (0, 8, −2) + (2, 3, 4) × (−2, 5, −6) = (−38, 12, 14).
    expect(ab).toEqual([14, -38, 12, 14]);
    expect(readout(container)).toContain("q_a q_b = [14, -38i + 12j + 14k]");
    expect(scene.describe()).toBe(readout(container));
  });

  it("parallel vectors commute, and the page says so", () => {
    const { container } = mount(productScene, "en");
    type(fields(container).a, "[3, 1i + 2j + 3k]");
    type(fields(container).b, "[-1, 2i + 4j + 6k]");
    const ab = oracleProduct([3, 1, 2, 3], [-1, 2, 4, 6]);
    expect(ab).toEqual(oracleProduct([-1, 2, 4, 6], [3, 1, 2, 3]));
    const math = shownMath(container);
    expect(math).toContain(`qaqb=${shownQuaternion(ab)}`);
    expect(math).toContain(`qbqa=${shownQuaternion(ab)}`);
    expect(container.querySelector(".calc-verdict")?.textContent).toMatch(/^Here .*, so .*\.$/);
    expect(math).toContain("qaqb=qbqa");
  });

  for (const bad of BAD_QUATERNION_TEXTS) {
    it(`refuses ${JSON.stringify(bad)} with a message and keeps the last valid result`, () => {
      const { container, scene, changes } = mount(productScene, "en");
      const before = readout(container);
      const input = fields(container).a;
      type(input, bad);
      const message = messageOf(container, input);
      expect(message.getAttribute("role")).toBe("alert");
      expect(message.hidden).toBe(false);
      expect(message.textContent).toMatch(BAD_QUATERNION_MESSAGES[bad]);
      expect(input.getAttribute("aria-invalid")).toBe("true");
      expect(input.value).toBe(bad);
      expect(scene.getState().a).toBe("[2, -2i + 3j - 4k]");
      expect(changes).toEqual([]);
      expect(readout(container)).toBe(before);
      expect(shownMath(container)).toContain(`qaqb=${shownQuaternion(LECTURE_QA_QB)}`);
      expect(container.querySelector("script")).toBeNull();
      // A valid text afterwards clears the message.
      type(input, "[2, -2i + 3j - 4k]");
      expect(message.hidden).toBe(true);
      expect(input.hasAttribute("aria-invalid")).toBe(false);
    });
  }

  it("numbers too large to multiply safely are refused as typed; no NaN or Infinity reaches the screen", () => {
    const { container, scene } = mount(productScene, "pl");
    const { a, b } = fields(container);
    // The largest numbers a field takes multiply well within the doubles.
    type(a, "[1e9, 1e9i + 1e9j + 1e9k]");
    expect(scene.getState().a).toBe("[1000000000, 1000000000i + 1000000000j + 1000000000k]");
    expect(a.hasAttribute("aria-invalid")).toBe(false);
    const before = readout(container);
    // 1e200 would: two of them multiply to 1e400, beyond the doubles.
    type(b, "[1e200, 1e200i + 1e200j + 1e200k]");
    const message = messageOf(container, b);
    expect(message.hidden).toBe(false);
    expect(message.textContent).toBe(
      "„1e200” to za duża liczba: każda liczba może wynosić co najwyżej 1\u00a0000\u00a0000\u00a0000.",
    );
    expect(b.getAttribute("aria-invalid")).toBe("true");
    expect(scene.getState().b).toBe("[1, -2i + 5j - 6k]");
    expect(readout(container)).toBe(before);
    // The message may mention NaN (it says numbers must not be NaN); the results must not.
    expect(shownMath(container)).not.toMatch(/NaN|Infinity|∞/);
    expect(readout(container)).not.toMatch(/NaN|Infinity|∞/);
  });

  it("reads what an exercise's answer field reads: fractions, roots, and [s, x, y, z]", () => {
    const { container, scene } = mount(productScene, "en");
    const { a, b } = fields(container);
    type(a, "[1/2, √2 i]");
    expect(a.hasAttribute("aria-invalid")).toBe(false);
    expect(parseQuaternion(scene.getState().a).equals(new Quaternion(0.5, Math.SQRT2, 0, 0), 1e-12)).toBe(
      true,
    );
    type(b, "[3, 1, -2, 1]");
    expect(b.hasAttribute("aria-invalid")).toBe(false);
    expect(scene.getState().b).toBe("[3, i - 2j + k]");
    // And the product of the two, computed from what was read.
    const ab = new Quaternion(0.5, Math.SQRT2, 0, 0).mul(new Quaternion(3, 1, -2, 1));
    expect(shownMath(container)).toContain(`qaqb=${shownQuaternion(ab.toArray())}`);
  });

  it("λ takes numbers and refuses the rest", () => {
    const { container, scene } = mount(productScene, "en");
    const { lambda } = fields(container);
    type(lambda, "-0.5");
    expect(scene.getState().lambda).toBe(-0.5);
    expect(shownMath(container)).toContain(`=${shownQuaternion(QA.map((c) => -0.5 * c))}`);
    for (const bad of ["", "abc", "1e400", "<script>alert(1)</script>", "2 3"]) {
      type(lambda, bad);
      const message = messageOf(container, lambda);
      expect(message.hidden).toBe(false);
      expect(message.textContent).toBe("Enter a finite number, e.g. 2 or -0.5.");
      expect(lambda.getAttribute("aria-invalid")).toBe("true");
      expect(scene.getState().lambda).toBe(-0.5);
    }
    expect(container.querySelector("script")).toBeNull();
    type(lambda, "3");
    expect(scene.getState().lambda).toBe(3);
    expect(messageOf(container, lambda).hidden).toBe(true);
  });

  it("setState shows outside text in the fields and refuses bad text the same way", () => {
    const { container, scene, changes } = mount(productScene, "en");
    scene.setState({ b: "[0, i]" });
    expect(scene.getState().b).toBe("[0, i + 0j + 0k]");
    expect(fields(container).b.value).toBe("[0, i + 0j + 0k]");
    expect(shownMath(container)).toContain(`qaqb=${shownQuaternion(oracleProduct(QA, [0, 1, 0, 0]))}`);
    scene.setState({ a: "[1, 2" });
    expect(scene.getState().a).toBe("[2, -2i + 3j - 4k]");
    expect(fields(container).a.value).toBe("[1, 2");
    expect(fields(container).a.getAttribute("aria-invalid")).toBe("true");
    expect(messageOf(container, fields(container).a).hidden).toBe(false);
    expect(changes).toEqual([]);
  });

  it("a bad initial state (from a URL) starts from the lecture's example with the message shown", () => {
    const { container, scene } = mount(productScene, "pl", { a: "<img src=x onerror=alert(1)>" });
    expect(scene.getState().a).toBe("[2, -2i + 3j - 4k]");
    expect(container.querySelector("img")).toBeNull();
    expect(messageOf(container, fields(container).a).textContent).toContain("Nie można odczytać kwaternionu");
    expect(shownMath(container)).toContain(`qaqb=${shownQuaternion(LECTURE_QA_QB)}`);
  });

  it("speaks both languages", () => {
    const pl = mount(productScene, "pl");
    const en = mount(productScene, "en");
    expect(readout(pl.container)).toContain("q_a q_b = [-41, -4i + 9j - 20k]");
    expect(readout(pl.container)).toContain("różnica q_a q_b − q_b q_a = [0, 4i - 8j - 8k]");
    expect(readout(en.container)).toContain("their difference q_a q_b − q_b q_a = [0, 4i - 8j - 8k]");
    expect(pl.container.textContent).toContain("Mnożenie nie jest przemienne");
    expect(pl.scene.describe()).toBe(readout(pl.container));
    expect(en.scene.describe()).toBe(readout(en.container));
  });

  it("wide formulas scroll in their own labelled, focusable boxes", () => {
    const { container } = mount(productScene, "en");
    const boxes = Array.from(container.querySelectorAll(".math-scroll"));
    expect(boxes.length).toBeGreaterThan(0);
    for (const box of boxes) {
      expect(box.getAttribute("tabindex")).toBe("0");
      expect(box.getAttribute("aria-label")).not.toBe("");
      expect(box.getAttribute("role")).toBe("group");
    }
  });

  it("dispose empties the container", () => {
    const { container, scene } = mount(productScene, "en");
    scene.dispose();
    expect(container.childNodes).toHaveLength(0);
    scene.setState({ a: "[1, 0]" });
    expect(container.childNodes).toHaveLength(0);
  });
});
