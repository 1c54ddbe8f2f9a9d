// @vitest-environment happy-dom
import { afterEach, describe, expect, it, vi } from "vitest";
import { QuaternionError } from "../../src/math/errors";
import { Quaternion } from "../../src/math/quaternion";
import {
  isRounded,
  plainNum,
  plainQ,
  requireFinite,
  texFactor,
  texNum,
  texQ,
} from "../../src/scenes/calculator";
import { mathBox, numberField, textQuaternionField } from "../../src/ui/calculator";
import { texToHtml } from "../../src/ui/tex";
import { type } from "./calculator-helpers";

afterEach(() => {
  document.body.replaceChildren();
});

describe("numbers for reading", () => {
  it("writes ordinary numbers with at most three decimals and large ones as powers of ten", () => {
    expect(texNum(-41)).toBe("-41");
    expect(texNum(Math.sqrt(33))).toBe("5.745");
    expect(texNum(-0.0001)).toBe("0");
    expect(texNum(1e200)).toBe("1 \\cdot 10^{200}");
    expect(texNum(-1.23456e21)).toBe("-1.235 \\cdot 10^{21}");
    expect(plainNum(1.5e200)).toBe("1.5 × 10^200");
    expect(plainNum(-0.5)).toBe("-0.5");
  });

  it("puts negative numbers and powers of ten in parentheses as factors", () => {
    expect(texFactor(3)).toBe("3");
    expect(texFactor(-2)).toBe("(-2)");
    expect(texFactor(2e300)).toBe("(2 \\cdot 10^{300})");
    // A power of ten as a base must be parenthesised, or KaTeX refuses the double superscript.
    expect(() => texToHtml(`${texFactor(2e300)}^2`)).not.toThrow();
  });

  it("writes quaternions in the lecture's notation, every term present", () => {
    const q = new Quaternion(2, -2, 3, -4);
    expect(texQ(q)).toBe("[2,\\ -2i + 3j - 4k]");
    expect(plainQ(q)).toBe("[2, -2i + 3j - 4k]");
    expect(plainQ(new Quaternion(0, 0, 0, 1))).toBe("[0, 0i + 0j + k]");
    // A coefficient of 1 is the unit alone, as the lecture writes i − 2j + k.
    expect(plainQ(new Quaternion(3, 1, -2, 1))).toBe("[3, i - 2j + k]");
    expect(texQ(new Quaternion(0, -1, 1, 0.5))).toBe("[0,\\ -i + j + 0.5k]");
  });

  it("tells rounded values from exact ones", () => {
    expect(isRounded(33, -4, 0.5)).toBe(false);
    expect(isRounded(Math.sqrt(33))).toBe(true);
    expect(isRounded(2e6)).toBe(true);
  });

  it("refuses non-finite intermediate values with a QuaternionError", () => {
    expect(() => requireFinite("product", 1, 2)).not.toThrow();
    expect(() => requireFinite("product", 1, Number.POSITIVE_INFINITY)).toThrow(QuaternionError);
    expect(() => requireFinite("product", Number.NaN)).toThrow(QuaternionError);
  });
});

describe("fields", () => {
  it("a number field reads decimals, a decimal comma and the Unicode minus, and refuses the rest", () => {
    const onValid = vi.fn();
    const field = numberField({ label: "λ", value: 2, lang: "pl", onValid });
    document.body.append(field.element);
    const input = field.element.querySelector("input") as HTMLInputElement;
    const message = field.element.querySelector(".field-error") as HTMLElement;
    for (const [text, value] of [
      ["1,5", 1.5],
      ["\u22122", -2],
      [" 3e2 ", 300],
      [".5", 0.5],
    ] as const) {
      type(input, text);
      expect(onValid).toHaveBeenLastCalledWith(value);
      expect(message.hidden).toBe(true);
    }
    const calls = onValid.mock.calls.length;
    for (const bad of ["", "abc", "0x10", "1e400", "Infinity", "1 2", "--1"]) {
      type(input, bad);
      expect(message.hidden).toBe(false);
      expect(message.textContent).toBe("Podaj skończoną liczbę, np. 2 lub -0,5.");
      expect(input.getAttribute("aria-invalid")).toBe("true");
    }
    expect(onValid).toHaveBeenCalledTimes(calls);
    expect(field.showText("7")).toBe(7);
    expect(input.hasAttribute("aria-invalid")).toBe(false);
    expect(field.showText("NaN")).toBeUndefined();
    expect(input.value).toBe("NaN");
    expect(message.hidden).toBe(false);
  });

  it("a quaternion field shows outside text as typed, and the scene's own reasons", () => {
    const field = textQuaternionField({
      label: "q",
      value: new Quaternion(1, 0, 0, 0),
      lang: "en",
      onValid: () => {},
    });
    document.body.append(field.element);
    const input = field.element.querySelector("input") as HTMLInputElement;
    const message = field.element.querySelector(".field-error") as HTMLElement;
    expect(field.showText("2 - 2i")?.toArray()).toEqual([2, -2, 0, 0]);
    expect(input.value).toBe("[2, -2i + 0j + 0k]");
    expect(field.showText("<b>bold</b>")).toBeUndefined();
    expect(input.value).toBe("<b>bold</b>");
    expect(field.element.querySelector("b")).toBeNull();
    expect(message.textContent).toMatch(/^Cannot read a quaternion at “<b>bold<\/b>”/);
    field.showError("Too large.");
    expect(message.textContent).toBe("Too large.");
    expect(input.getAttribute("aria-invalid")).toBe("true");
    field.set(new Quaternion(0, 1, 0, 0));
    expect(message.hidden).toBe(true);
    expect(input.hasAttribute("aria-invalid")).toBe(false);
  });

  it("a formula box is focusable and named, so it can be scrolled from the keyboard", () => {
    const box = mathBox("The product");
    expect(box.getAttribute("tabindex")).toBe("0");
    expect(box.getAttribute("role")).toBe("group");
    expect(box.getAttribute("aria-label")).toBe("The product");
  });
});
