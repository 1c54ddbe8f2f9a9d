// @vitest-environment happy-dom
/**
 * The quaternion field loads the reader when it is first needed (src/input/load-reader.ts).
 * Each test imports the field afresh, so the reader is not yet loaded when it types.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import type { Quaternion } from "../../src/math/quaternion";

type FieldModule = typeof import("../../src/ui/quaternion-field");
type QuaternionModule = typeof import("../../src/math/quaternion");

async function freshField(lang: "pl" | "en" = "en"): Promise<{
  input: HTMLInputElement;
  message: HTMLElement;
  onValid: ReturnType<typeof vi.fn>;
  set: (q: Quaternion) => void;
}> {
  const { quaternionField }: FieldModule = await import("../../src/ui/quaternion-field");
  const { Quaternion }: QuaternionModule = await import("../../src/math/quaternion");
  const onValid = vi.fn<(q: Quaternion) => void>();
  const field = quaternionField({ label: "q", value: new Quaternion(1, 0, 0, 0), lang, onValid });
  document.body.replaceChildren(field.element);
  const input = field.element.querySelector("input") as HTMLInputElement;
  const message = field.element.querySelector(".field-error") as HTMLElement;
  return { input, message, onValid, set: (q) => field.set(q) };
}

function type(input: HTMLInputElement, text: string): void {
  input.value = text;
  input.dispatchEvent(new Event("input"));
}

const componentsOf = (q: Quaternion): number[] => [q.s, q.x, q.y, q.z];

beforeEach(() => {
  vi.resetModules();
});

afterEach(() => {
  vi.doUnmock("../../src/input/reader");
  vi.resetModules();
});

describe("a quaternion field before its reader has loaded", () => {
  it("reads what was typed once the reader arrives, fractions and roots included", async () => {
    const { input, message, onValid } = await freshField();
    type(input, "[1/2, √2 i]");
    expect(onValid).not.toHaveBeenCalled();
    await vi.waitFor(() => expect(onValid).toHaveBeenCalledTimes(1));
    expect(componentsOf(onValid.mock.calls[0][0])).toEqual([0.5, Math.SQRT2, 0, 0]);
    expect(message.hidden).toBe(true);
    // Loaded now: the next text is read at once.
    type(input, "[3, 1, -2, 1]");
    expect(componentsOf(onValid.mock.calls[1][0])).toEqual([3, 1, -2, 1]);
  });

  it("keeps only the answer to the latest text typed while it loads", async () => {
    const { input, onValid } = await freshField();
    type(input, "[1, 2i]");
    type(input, "[nope");
    type(input, "[4, 3k]");
    await vi.waitFor(() => expect(onValid).toHaveBeenCalled());
    await new Promise((done) => setTimeout(done, 20));
    expect(onValid).toHaveBeenCalledTimes(1);
    expect(componentsOf(onValid.mock.calls[0][0])).toEqual([4, 0, 0, 3]);
    expect(input.hasAttribute("aria-invalid")).toBe(false);
  });

  it("a value set while a text is being read wins over the late answer", async () => {
    const { input, onValid, set } = await freshField();
    const { Quaternion }: QuaternionModule = await import("../../src/math/quaternion");
    type(input, "[1, 2i]");
    set(new Quaternion(0, 0, 0, 1));
    await import("../../src/input/reader");
    await new Promise((done) => setTimeout(done, 20));
    expect(onValid).not.toHaveBeenCalled();
    expect(input.value).toBe("[0, 0i + 0j + k]");
  });

  it("a field taken off the page (its figure disposed) hears nothing of a late answer", async () => {
    const { input, onValid } = await freshField();
    type(input, "[1, 2i]");
    document.body.replaceChildren();
    await import("../../src/input/reader");
    await new Promise((done) => setTimeout(done, 20));
    expect(onValid).not.toHaveBeenCalled();
  });

  it("shows a bad text's message once the reader arrives, in the page's language", async () => {
    const { input, message, onValid } = await freshField("pl");
    type(input, "[1, 2");
    await vi.waitFor(() => expect(message.hidden).toBe(false));
    expect(message.textContent).toBe("Nawias „[” nie został zamknięty.");
    expect(input.getAttribute("aria-invalid")).toBe("true");
    expect(onValid).not.toHaveBeenCalled();
  });

  it("says so when the reader cannot be loaded, and tries again on the next text", async () => {
    vi.doMock("../../src/input/reader", () => {
      throw new Error("offline");
    });
    const { input, message, onValid } = await freshField("pl");
    input.dispatchEvent(new Event("focus"));
    type(input, "[1, 2i]");
    await vi.waitFor(() => expect(message.hidden).toBe(false));
    expect(message.textContent).toBe(
      "Nie udało się wczytać kodu, który odczytuje kwaterniony. Sprawdź połączenie i odśwież stronę.",
    );
    expect(onValid).not.toHaveBeenCalled();

    vi.doUnmock("../../src/input/reader");
    type(input, "[1, 2i]");
    await vi.waitFor(() => expect(onValid).toHaveBeenCalledTimes(1));
    expect(componentsOf(onValid.mock.calls[0][0])).toEqual([1, 2, 0, 0]);
    expect(message.hidden).toBe(true);
  });
});
