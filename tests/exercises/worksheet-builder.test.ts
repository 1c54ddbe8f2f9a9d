// @vitest-environment happy-dom
/**
 * The lesson's worksheet builder: links to the sheet and its key for what the form says, and,
 * while the form cannot make a sheet, no links and a message about the form's own fields (not
 * about an address, which the instructor never typed).
 */
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import { KIND_IDS } from "../../src/exercises/kinds";
import { mountWorksheetBuilder } from "../../src/exercises/worksheet-builder";
import type { Lang } from "../../src/i18n/lang";
import { MAX_COUNT, MAX_WORKSHEET_PROBLEMS, readWorksheet } from "../../src/url/exercise-params";

let panel: HTMLElement;
let unmount: () => void;

function mount(lang: Lang): void {
  panel = document.createElement("section");
  document.body.append(panel);
  unmount = mountWorksheetBuilder(panel, lang);
}

beforeEach(() => {
  document.documentElement.dataset.siteRoot = "../";
});

afterEach(() => {
  unmount();
  panel.remove();
});

const boxes = () => [...panel.querySelectorAll<HTMLInputElement>("input[type=checkbox]")];
const field = (type: "number" | "text") =>
  panel.querySelector<HTMLInputElement>(`input[type=${type}]`) as HTMLInputElement;
const messages = () => [...panel.querySelectorAll(".sheet-builder-errors p")].map((p) => p.textContent ?? "");
const links = () => panel.querySelector<HTMLElement>(".sheet-builder-links") as HTMLElement;
const href = (which: "problems" | "key") =>
  new URL(panel.querySelector<HTMLAnchorElement>(`[data-sheet=${which}]`)?.href ?? "");

function set(input: HTMLInputElement, value: string | boolean): void {
  if (typeof value === "boolean") input.checked = value;
  else input.value = value;
  input.dispatchEvent(new Event("input", { bubbles: true }));
}

describe("the worksheet builder", () => {
  it("links to the sheet and to its key, with the kinds, count and sheet number chosen", () => {
    mount("en");
    for (const box of boxes()) set(box, box.value === "norm" || box.value === "product");
    set(field("number"), "3");
    set(field("text"), "77");
    expect(messages()).toEqual([]);
    expect(links().hidden).toBe(false);
    const sheet = href("problems");
    expect(sheet.pathname).toMatch(/\/worksheet\.html$/);
    // The page the link opens reads the same sheet from it.
    expect(readWorksheet(sheet.searchParams, KIND_IDS, "en")).toEqual({
      value: { kinds: ["product", "norm"], count: 3, seed: 77, key: false },
      errors: [],
    });
    expect(readWorksheet(href("key").searchParams, KIND_IDS, "en").value?.key).toBe(true);
  });

  for (const lang of ["pl", "en"] as const) {
    it(`speaks of its own fields when they cannot make a sheet (${lang})`, () => {
      mount(lang);
      const seen: string[] = [];
      const shown = (): string[] => {
        seen.push(...messages());
        return messages();
      };
      for (const box of boxes()) set(box, false);
      expect(links().hidden).toBe(true);
      expect(shown()).toHaveLength(1);
      expect(messages()[0]).toMatch(lang === "pl" ? /rodzaj zadań/ : /kind of problem/);

      set(boxes()[0], true);
      set(field("number"), "0");
      expect(links().hidden).toBe(true);
      expect(shown()[0]).toContain(`1 ${lang === "pl" ? "do" : "to"} ${MAX_COUNT}`);

      for (const box of boxes().slice(0, 5)) set(box, true);
      set(field("number"), String(MAX_COUNT));
      expect(links().hidden).toBe(true);
      expect(shown()[0]).toContain(String(5 * MAX_COUNT));
      expect(messages()[0]).toContain(String(MAX_WORKSHEET_PROBLEMS));

      set(field("number"), "1");
      set(field("text"), "abc");
      expect(links().hidden).toBe(true);
      expect(shown()).toHaveLength(1);

      set(field("text"), "12");
      expect(messages()).toEqual([]);
      expect(links().hidden).toBe(false);
      expect(seen).toHaveLength(4);
      for (const message of seen) expect(message).not.toMatch(/adres|address|parametr|parameter/i);
    });
  }

  it("never says address or parameter, whatever the form holds", () => {
    mount("pl");
    const seen: string[] = [];
    for (const count of ["", "-1", "1.5", "11", "9999", "<b>2</b>"]) {
      for (const seed of ["", "x", "-3", "99999999999", "5"]) {
        set(field("number"), count);
        set(field("text"), seed);
        seen.push(...messages());
        expect(links().hidden).toBe(messages().length > 0);
      }
    }
    expect(seen.length).toBeGreaterThan(20);
    for (const message of seen) expect(message).not.toMatch(/adres|parametr|</i);
  });
});
