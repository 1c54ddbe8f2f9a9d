// @vitest-environment happy-dom
/** The fields of several numbers: one message for the group, and each entry read as typed. */
import { afterEach, describe, expect, it, vi } from "vitest";
import type { Vec3 } from "../../src/math/vec3";
import { vectorField } from "../../src/ui/controls";
import { type EulerAngles, eulerField } from "../../src/ui/rotation-fields";

function type(input: HTMLInputElement, text: string): void {
  input.value = text;
  input.dispatchEvent(new Event("input"));
}

afterEach(() => {
  document.body.replaceChildren();
});

describe("a vector field", () => {
  it("a valid vector clears the marks of all three inputs, not only of the one edited", () => {
    const onValid = vi.fn<(v: Vec3) => void>();
    const field = vectorField({ label: "p", value: [1, 0, 0], lang: "en", onValid });
    document.body.append(field.element);
    const [x, y] = [...field.element.querySelectorAll("input")];
    type(x, "abc");
    type(y, "5");
    expect(x.getAttribute("aria-invalid")).toBe("true");
    expect(y.getAttribute("aria-invalid")).toBe("true");
    type(x, "0,5");
    expect(onValid).toHaveBeenLastCalledWith([0.5, 5, 0]);
    expect([x, y].map((input) => input.hasAttribute("aria-invalid"))).toEqual([false, false]);
    expect((field.element.querySelector(".field-error") as HTMLElement).hidden).toBe(true);
  });
});

describe("Euler angles", () => {
  it("an angle beyond ±360° is refused with the angles' own limit, in the page's language", async () => {
    for (const [lang, expected] of [
      ["pl", "Kąt może mieć co najwyżej 360° co do wartości bezwzględnej."],
      ["en", "An angle can be at most 360° in absolute value."],
    ] as const) {
      const onValid = vi.fn<(value: EulerAngles) => void>();
      const field = eulerField({
        label: "angles",
        value: { anglesDeg: [0, 0, 0], order: "ZYX" },
        lang,
        angleLabel: (n, axis) => `${n} ${axis}`,
        onValid,
      });
      document.body.replaceChildren(field.element);
      const first = field.element.querySelector("input") as HTMLInputElement;
      type(first, "400");
      // The first error of the page loads the sentences (src/i18n/describe.ts).
      await vi.waitFor(() => expect(field.element.querySelector(".field-error")?.textContent).toBe(expected));
      expect(onValid).not.toHaveBeenCalled();
      type(first, "-12,5");
      expect(onValid).toHaveBeenLastCalledWith({ anglesDeg: [-12.5, 0, 0], order: "ZYX" });
    }
  });
});
