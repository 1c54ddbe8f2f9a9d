// @vitest-environment happy-dom
import fc from "fast-check";
import katex from "katex";
import { describe, expect, it } from "vitest";
import { Quaternion } from "../../src/math/quaternion";
import {
  columnSlots,
  matrixSlots,
  numberText,
  quaternionSlots,
  quaternionValues,
  relationSlot,
  showLiveFormula,
  slot,
  vectorSlots,
  vectorValues,
} from "../../src/scenes/live-tex";
import { templateToHtml, texToHtml } from "../../src/ui/tex";
import { formulaText } from "./formula-text";

/** What KaTeX itself draws for `tex`, in formulaText's form: the oracle for filled templates. */
function katexText(tex: string): string {
  const div = document.createElement("div");
  div.innerHTML = katex.renderToString(tex, { output: "html" });
  return formulaText(div);
}

function filled(tex: string, values: Record<string, string>): HTMLElement {
  const div = document.createElement("div");
  showLiveFormula(div, templateToHtml(tex), values);
  return div;
}

const component = fc.double({ min: -1e4, max: 1e4, noNaN: true });

describe("live formulas", () => {
  it("a filled quaternion template reads as KaTeX's own rendering of the same numbers", () => {
    const tex = `q = ${quaternionSlots("q")}`;
    fc.assert(
      fc.property(component, component, component, component, (s, x, y, z) => {
        const q = new Quaternion(s, x, y, z);
        const expected = katexText(`q = [${texOf(q.s)},\\ ${texOf(q.x)}i ${signed(q.y)}j ${signed(q.z)}k]`);
        expect(formulaText(filled(tex, quaternionValues("q", q)))).toBe(expected);
      }),
      { numRuns: 200 },
    );
  });

  it("writes the lecture's worked example with true minus signs", () => {
    const div = filled(
      `q_a q_b = ${quaternionSlots("q")}`,
      quaternionValues("q", new Quaternion(-41, -4, 9, -20)),
    );
    expect(formulaText(div)).toBe("qaqb=[−41,−4i+9j−20k]");
  });

  it("keeps a sign slot a binary operator, with its spacing, whether it shows + or −", () => {
    const div = filled(quaternionSlots("q"), quaternionValues("q", new Quaternion(1, 2, -3, 4)));
    const minus = div.querySelector('[data-slot="q.y±"]');
    expect(minus?.textContent).toBe("−");
    expect(minus?.querySelector(".mbin")).not.toBeNull();
    expect(div.querySelector('[data-slot="q.z±"] .mbin')?.textContent).toBe("+");
  });

  it("keeps a relation slot a relation, whichever relation it shows", () => {
    const div = filled(`d = ${slot("d")} ${relationSlot("r")} 0`, { d: "0.5", r: "≥" });
    expect(formulaText(div)).toBe("d=0.5≥0");
    expect(div.querySelector('[data-slot="r"] .mrel')?.textContent).toBe("≥");
  });

  it("fills vectors, columns, matrices and a slot used twice", () => {
    const tex = `${vectorSlots("v")} ${columnSlots("c")} ${matrixSlots("m")} ${slot("h")} ${slot("h")}`;
    const div = filled(tex, {
      ...vectorValues("v", [1, -0.5, 0]),
      ...vectorValues("c", [0.25, 0, -1]),
      ...Object.fromEntries([...Array(9).keys()].map((k) => [`m.${k}`, String(k)])),
      h: "45",
    });
    // KaTeX lays matrices out column by column, so read the matrix slot by slot.
    expect(formulaText(div)).toMatch(/^\(1,−0\.5,0\)0\.250−1\d{9}4545$/);
    for (let k = 0; k < 9; k += 1)
      expect(div.querySelector(`[data-slot="m.${k}"]`)?.textContent).toBe(String(k));
    expect([...div.querySelectorAll('[data-slot="h"]')].map((e) => e.textContent)).toEqual(["45", "45"]);
  });

  it("rewrites only text on an update, and the whole template only for another variant", () => {
    const div = document.createElement("div");
    const html = templateToHtml(`x = ${slot("x")}`);
    showLiveFormula(div, html, { x: "1" });
    const katexNode = div.firstElementChild;
    showLiveFormula(div, html, { x: "2" });
    expect(div.firstElementChild).toBe(katexNode);
    expect(formulaText(div)).toBe("x=2");
    showLiveFormula(div, templateToHtml(`y = ${slot("x")}`), { x: "3" });
    expect(formulaText(div)).toBe("y=3");
  });

  it("writes values as text, never as HTML", () => {
    const div = filled(`x = ${slot("x")}`, { x: "<img src=x onerror=alert(1)>" });
    expect(div.querySelector("img")).toBeNull();
    expect(div.textContent).toContain("<img src=x onerror=alert(1)>");
  });

  it("throws on a slot without a value and on a value without a slot: a figure's bug", () => {
    const html = templateToHtml(`${slot("a")} + ${slot("b")}`);
    expect(() => showLiveFormula(document.createElement("div"), html, { a: "1" })).toThrow(
      /slot b has no value/,
    );
    expect(() => showLiveFormula(document.createElement("div"), html, { a: "1", b: "2", c: "3" })).toThrow(
      /no slot c/,
    );
  });

  it("numberText rounds like the readouts and never shows −0", () => {
    expect(numberText(-Math.SQRT1_2)).toBe("−0.707");
    expect(numberText(-0.0001)).toBe("0");
    expect(numberText(1 / 3, 1)).toBe("0.3");
  });

  it("allows the HTML extension only in templates: lesson formulas stay strict", () => {
    expect(() => texToHtml(slot("a"))).toThrow(/\\htmlData is not allowed/);
    expect(templateToHtml(slot("a"))).toContain('data-slot="a"');
    expect(() => templateToHtml("\\href{https://example.com}{x}")).toThrow(/\\href is not allowed/);
  });
});

function texOf(n: number): string {
  return numberText(n).replace("−", "-");
}

function signed(n: number): string {
  const text = texOf(n);
  return text.startsWith("-") ? `- ${text.slice(1)}` : `+ ${text}`;
}

describe("live formulas for screen readers", () => {
  it("are not hidden: without a MathML copy the drawn text is what a screen reader reads", () => {
    const html = templateToHtml(`q = ${quaternionSlots("q")}`);
    expect(html).not.toContain("aria-hidden");
    expect(html).not.toContain("<math");
  });
});

describe("the live formulas follow the lesson's notation", () => {
  const modules = import.meta.glob<{ default: Record<string, { tex: string }> }>(
    "../../src/scenes/formulas/*.ts",
    {
      eager: true,
    },
  );

  it("write vectors bold, as the lesson states: v̂ is \\hat{\\mathbf{v}}, p's vector \\mathbf{p}", () => {
    const all = Object.entries(modules).flatMap(([file, module]) =>
      Object.entries(module.default).map(([key, template]) => [`${file} ${key}`, template.tex] as const),
    );
    expect(all.length).toBeGreaterThan(20);
    for (const [name, tex] of all) {
      // Every hat sits on a bold vector: \hat{\mathbf{v}}, never \hat v.
      expect(tex, name).not.toMatch(/\\hat(?!\{\\mathbf\{)/);
      expect(tex, name).not.toMatch(/\[0,\\ p\]/);
      expect(tex, name).not.toMatch(/R\\,p\b/);
    }
  });
});
