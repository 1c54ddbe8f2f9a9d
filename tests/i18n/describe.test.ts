// @vitest-environment happy-dom
/**
 * describeErrorSoon: the sentences for the module's errors load on the first error; an error
 * that says itself is said at once; a failed load is said as such, and the next error asks
 * again. And a field shows a sentence that arrives late only for the text it refused.
 */
import { afterEach, describe, expect, it, vi } from "vitest";

/**
 * describe.ts as a page that has not yet shown an error has it, and the error class of the
 * same module graph (after resetModules, an error made from the file's own import would not be
 * a QuaternionError to errors.ts).
 */
async function fresh() {
  vi.resetModules();
  const soon = await import("../../src/i18n/describe");
  const { QuaternionError } = await import("../../src/math/errors");
  return { soon, QuaternionError };
}

afterEach(() => {
  vi.doUnmock("../../src/i18n/errors");
  vi.resetModules();
  document.body.replaceChildren();
});

describe("describeErrorSoon", () => {
  it("says a WordedError at once, without loading the sentences", async () => {
    vi.resetModules();
    vi.doMock("../../src/i18n/errors", () => {
      throw new Error("must not be loaded");
    });
    const { WordedError, describeErrorSoon } = await import("../../src/i18n/describe");
    class Offline extends WordedError {
      describe(lang: "pl" | "en"): string {
        return lang === "pl" ? "Brak sieci." : "No network.";
      }
    }
    expect(describeErrorSoon(new Offline("offline"), "pl")).toBe("Brak sieci.");
    expect(describeErrorSoon(new Offline("offline"), "en")).toBe("No network.");
  });

  it("gives the sentence of errors.ts: first as a promise, once loaded as a string", async () => {
    const { soon, QuaternionError } = await fresh();
    const error = new QuaternionError("reflection", "matrix", "det -1");
    const first = soon.describeErrorSoon(error, "pl");
    expect(first).toBeInstanceOf(Promise);
    const sentences = await import("../../src/i18n/errors");
    expect(await first).toBe(sentences.describeError(error, "pl"));
    expect(await first).toContain("wyznacznik −1");
    const later = soon.describeErrorSoon(error, "en");
    expect(later).toBe(sentences.describeError(error, "en"));
  });

  it("says that the sentences could not be loaded, in the page's language, and asks again next time", async () => {
    vi.resetModules();
    vi.doMock("../../src/i18n/errors", () => {
      throw new Error("offline");
    });
    const { describeErrorSoon } = await import("../../src/i18n/describe");
    const { QuaternionError } = await import("../../src/math/errors");
    const error = new QuaternionError("zero-quaternion", "rotation", "zero");
    expect(await describeErrorSoon(error, "pl")).toContain("nie udało się wczytać");
    expect(await describeErrorSoon(error, "en")).toContain("could not be loaded");
    vi.doUnmock("../../src/i18n/errors");
    expect(await describeErrorSoon(error, "en")).toBe(
      "The zero quaternion has no inverse and no direction: enter a non-zero quaternion.",
    );
  });
});

describe("a field's late sentence", () => {
  /** A number field as a page that has shown no error has it; "w" is refused by a WordedError, said at once. */
  async function field() {
    vi.resetModules();
    const { entryInput, fieldMessage, validatedInput } = await import("../../src/ui/controls");
    const { readEntry } = await import("../../src/input/domain");
    const { WordedError } = await import("../../src/i18n/describe");
    class SaidAtOnce extends WordedError {
      describe(): string {
        return "Said at once.";
      }
    }
    const input = entryInput("f", "x");
    const message = fieldMessage("f");
    document.body.append(input, message);
    const onValid = vi.fn();
    const read = (): number => {
      if (input.value === "w") throw new SaidAtOnce("said");
      return readEntry(input.value, "number", "x");
    };
    validatedInput(input, message, read, {
      label: "x",
      value: 0,
      lang: "pl",
      onValid,
    });
    const type = (text: string): void => {
      input.value = text;
      input.dispatchEvent(new Event("input"));
    };
    return { input, message, onValid, type };
  }

  it("is shown when the refused text is still there", async () => {
    const { input, message, type } = await field();
    type("abc");
    expect(input.getAttribute("aria-invalid")).toBe("true");
    await vi.waitFor(() =>
      expect(message.textContent).toBe("W każdym polu ma być liczba, np. 2; -0,5 albo 1e3."),
    );
    expect(message.hidden).toBe(false);
  });

  it("of an earlier error does not stand for a later one while that one's loads", async () => {
    const { message, type } = await field();
    type("w");
    expect(message.textContent).toBe("Said at once.");
    type("");
    expect(message.textContent, "the earlier sentence is gone while the later one loads").toBe("");
    expect(message.hidden).toBe(true);
    await vi.waitFor(() => expect(message.textContent).toBe("Wpisz liczbę w każde pole."));
    expect(message.hidden).toBe(false);
  });

  it("is dropped when a valid text came first, and a later error is said at once", async () => {
    const { input, message, onValid, type } = await field();
    type("abc");
    type("2");
    expect(onValid).toHaveBeenLastCalledWith(2);
    // Long enough for the sentences to have arrived: the refusal of "abc" must not show.
    await import("../../src/i18n/errors");
    await new Promise((resolve) => setTimeout(resolve, 50));
    expect(message.hidden).toBe(true);
    expect(message.textContent).toBe("");
    expect(input.hasAttribute("aria-invalid")).toBe(false);
    type("");
    expect(message.textContent).toBe("Wpisz liczbę w każde pole.");
  });
});
