// @vitest-environment happy-dom
import { quat } from "gl-matrix";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { propertiesScene } from "../../src/scenes/properties";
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
  visibleText,
} from "./calculator-helpers";

// The lecture's worked example (row 6) and its stated products.
const QA = [2, -2, 3, -4];
const QB = [1, -2, 5, -6];
const LECTURE_QA_QB = [-41, -4, 9, -20];
const LECTURE_QB_QA = [-41, -8, 17, -12];

const conj = (q: number[]): number[] => [q[0], -q[1], -q[2], -q[3]];
const normSquared = (q: number[]): number => q.reduce((sum, c) => sum + c * c, 0);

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
    a: inputLabelled(container, /q\(=qa\)$/),
    b: inputLabelled(container, /qb$/),
  };
}

function verdicts(container: HTMLElement): string[] {
  return Array.from(container.querySelectorAll(".check .calc-verdict")).map((v) => v.textContent ?? "");
}

// KaTeX builds thousands of nodes per redraw, which happy-dom does slowly (browsers do not).
describe("properties scene", { timeout: 30_000 }, () => {
  it("keeps its id, needs no WebGL and starts from the lecture's q_a and q_b", () => {
    expect(propertiesScene.id).toBe("properties");
    expect(propertiesScene.usesWebGL).toBe(false);
    const { container, scene } = mount(propertiesScene, "en");
    expect(scene.getState()).toEqual({ a: "[2, -2i + 3j - 4k]", b: "[1, -2i + 5j - 6k]" });
    expect(fields(container).a.value).toBe("[2, -2i + 3j - 4k]");
  });

  it("shows q*, |q| with the numbers under the root, q/|q| and q⁻¹ = q*/|q|² for q_a", () => {
    const { container } = mount(propertiesScene, "en");
    const math = shownMath(container);
    const n2 = normSquared(QA); // 4 + 4 + 9 + 16 = 33
    const n = Math.sqrt(n2);
    expect(math).toContain(`q*=[s,-v]=${shownQuaternion(conj(QA))}`);
    // |q| = √(2² + (−2)² + 3² + (−4)²) = √33 ≈ 5.745; MathML gives the root as its radicand.
    expect(math).toContain(`=22+(-2)2+32+(-4)2=${n2}≈${n.toFixed(3)}`);
    expect(math).toContain(`≈${shownQuaternion(QA.map((c) => c / n))}`);
    expect(math).toContain(`≈${shownQuaternion(conj(QA).map((c) => c / n2))}`);
    expect(container.textContent).toContain("is not a pure quaternion");
    expect(container.textContent).toContain("is not a unit quaternion");
    expect(container.textContent).toContain("Strictly, that is a pure unit quaternion");
    // Nothing is "not defined" for a non-zero q.
    for (const note of Array.from(container.querySelectorAll<HTMLElement>(".calc-undefined"))) {
      expect(note.hidden).toBe(true);
    }
  });

  it("checks every property of the lecture on the numbers, both sides shown", () => {
    const { container } = mount(propertiesScene, "en");
    expect(verdicts(container)).toEqual(["✓ equal", "✓ equal", "✓ equal", "✓ equal"]);
    const math = shownMath(container);
    // q q* = q* q = |q|² = 33
    expect(math).toContain(`=${shownQuaternion([normSquared(QA), 0, 0, 0])}`);
    expect(math).toContain(`|q|2=${normSquared(QA)}`);
    // (q_a q_b)* from the lecture's product, and q_b* q_a* from gl-matrix.
    expect(math).toContain(
      `(qaqb)*=${shownQuaternion(LECTURE_QA_QB)}*=${shownQuaternion(conj(LECTURE_QA_QB))}`,
    );
    expect(oracleProduct(conj(QB), conj(QA))).toEqual(conj(LECTURE_QA_QB));
    // |q_a q_b| = |q_a| |q_b| = √2178
    const normAB = Math.sqrt(normSquared(LECTURE_QA_QB));
    expect(normSquared(QA) * normSquared(QB)).toBe(normSquared(LECTURE_QA_QB));
    expect(math).toContain(`≈${normAB.toFixed(3)}`);
    expect(math).toContain(
      `≈${Math.sqrt(normSquared(QA)).toFixed(3)}·${Math.sqrt(normSquared(QB)).toFixed(3)}`,
    );
    // (q_a q_b)⁻¹ = (q_a q_b)*/|q_a q_b|², to four decimals.
    expect(math).toContain(`=[-41,4i-9j+20k]${normSquared(LECTURE_QA_QB)}`);
    expect(math).toContain(
      `≈${shownQuaternion(
        conj(LECTURE_QA_QB).map((c) => c / normSquared(LECTURE_QA_QB)),
        4,
      )}`,
    );
  });

  it("shows the counter-example (q_a q_b)* ≠ q_a* q_b*", () => {
    const { container } = mount(propertiesScene, "en");
    // q_a* q_b* = (q_b q_a)*, which the lecture states: [−41, 8i − 17j + 12k].
    const aConjBConj = conj(LECTURE_QB_QA);
    expect(oracleProduct(conj(QA), conj(QB))).toEqual(aConjBConj);
    const math = shownMath(container);
    expect(math).toContain(`=${shownQuaternion(aConjBConj)}`);
    expect(math).toContain("(qaqb)*≠qa*qb*");
    expect(readout(container)).toContain("But (q_a q_b)* ≠ q_a* q_b*.");
  });

  it("typing q updates every number and the readout", () => {
    const { container, scene, changes } = mount(propertiesScene, "en");
    type(fields(container).a, "[0, 0.6i + 0.8k]");
    expect(scene.getState().a).toBe("[0, 0.6i + 0j + 0.8k]");
    expect(changes.at(-1)?.a).toBe("[0, 0.6i + 0j + 0.8k]");
    const math = shownMath(container);
    expect(math).toContain(`q*=[s,-v]=${shownQuaternion([0, -0.6, 0, -0.8])}`);
    expect(container.textContent).toContain("is a pure quaternion");
    expect(container.textContent).toContain("is a pure unit quaternion, exactly the form");
    expect(readout(container)).toContain("q is a pure quaternion and a unit quaternion.");
    const ab = oracleProduct([0, 0.6, 0, 0.8], QB);
    expect(math).toContain(`(qaqb)*=${shownQuaternion(ab)}*`);

    type(fields(container).a, "[0.6, 0.8i]");
    expect(container.textContent).toContain("is a unit quaternion (but not a pure one");
    expect(scene.describe()).toBe(readout(container));
  });

  it("parallel vector parts make (q_a q_b)* = q_a* q_b* hold, and the page says why", () => {
    const { container } = mount(propertiesScene, "en");
    type(fields(container).b, "[3, -1i + 1.5j - 2k]");
    expect(shownMath(container)).toContain("(qaqb)*=qa*qb*");
    expect(visibleText(container)).toContain("areparalleloroneofthemiszero");
  });

  it("the zero quaternion is valid: norm 0, no normalised form and no inverse, with the reason", () => {
    const { container, scene } = mount(propertiesScene, "pl");
    const input = fields(container).a;
    type(input, "[0, 0]");
    expect(input.hasAttribute("aria-invalid")).toBe(false);
    expect(messageOf(container, input).hidden).toBe(true);
    expect(scene.getState().a).toBe("[0, 0i + 0j + 0k]");
    const math = shownMath(container);
    expect(math).toContain("=02+02+02+02");
    const notes = Array.from(container.querySelectorAll<HTMLElement>(".calc-undefined"));
    expect(notes.map((n) => n.hidden)).toEqual([false, false]);
    expect(notes[0].textContent).toContain("Kwaternion znormalizowany nie jest określony");
    expect(notes[1].textContent).toContain("Kwaternion zerowy nie ma odwrotności");
    expect(verdicts(container)[3]).toContain("Nieokreślone.");
    expect(readout(container)).toContain("kwaternion znormalizowany i kwaternion odwrotny nie są określone");
    expect(math).not.toMatch(/NaN|Infinity|∞/);
  });

  for (const bad of BAD_QUATERNION_TEXTS) {
    it(`refuses ${JSON.stringify(bad)} with a message and keeps the last valid state`, () => {
      const { container, scene, changes } = mount(propertiesScene, "en");
      const before = readout(container);
      const input = fields(container).b;
      type(input, bad);
      const message = messageOf(container, input);
      expect(message.getAttribute("role")).toBe("alert");
      expect(message.hidden).toBe(false);
      expect(message.textContent).toMatch(BAD_QUATERNION_MESSAGES[bad]);
      expect(input.getAttribute("aria-invalid")).toBe("true");
      expect(scene.getState().b).toBe("[1, -2i + 5j - 6k]");
      expect(changes).toEqual([]);
      expect(readout(container)).toBe(before);
      expect(container.querySelector("script")).toBeNull();
    });
  }

  it("a q whose |q|² would overflow is refused as typed, and the last result stays", () => {
    const { container, scene } = mount(propertiesScene, "en");
    const before = readout(container);
    const input = fields(container).a;
    type(input, "[1e200, 1e200i]");
    const message = messageOf(container, input);
    expect(message.hidden).toBe(false);
    expect(message.textContent).toBe(
      "“1e200” is too large: each number can be at most 1,000,000,000 in size.",
    );
    expect(input.getAttribute("aria-invalid")).toBe("true");
    expect(scene.getState().a).toBe("[2, -2i + 3j - 4k]");
    expect(readout(container)).toBe(before);
    expect(shownMath(container)).not.toMatch(/NaN|Infinity|∞/);
  });

  it("setState applies valid text and refuses bad text next to the field", () => {
    const { container, scene, changes } = mount(propertiesScene, "en");
    scene.setState({ b: "1 + i" });
    expect(scene.getState().b).toBe("[1, i + 0j + 0k]");
    expect(fields(container).b.value).toBe("[1, i + 0j + 0k]");
    scene.setState({ a: "abc" });
    expect(scene.getState().a).toBe("[2, -2i + 3j - 4k]");
    expect(fields(container).a.value).toBe("abc");
    expect(messageOf(container, fields(container).a).hidden).toBe(false);
    expect(changes).toEqual([]);
  });

  it("speaks both languages", () => {
    const pl = mount(propertiesScene, "pl");
    const en = mount(propertiesScene, "en");
    expect(readout(pl.container)).toContain(
      "q nie jest czystym kwaternionem i nie jest kwaternionem jednostkowym.",
    );
    expect(readout(pl.container)).toContain("spełnione są własności");
    expect(readout(en.container)).toContain("hold.");
    expect(pl.container.textContent).toContain("Kwaternion sprzężony, norma");
    expect(verdicts(pl.container)[0]).toBe("✓ równe");
    expect(pl.scene.describe()).toBe(readout(pl.container));
  });

  it("dispose empties the container", () => {
    const { container, scene } = mount(propertiesScene, "en");
    scene.dispose();
    expect(container.childNodes).toHaveLength(0);
  });
});
