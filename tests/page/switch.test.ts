// @vitest-environment happy-dom
/**
 * What the language switch leaves for the other page is read back as untrusted: only what is
 * meant for that page, only well-formed entries, and only once.
 */
import { beforeEach, describe, expect, it } from "vitest";
import { takeCarried } from "../../src/page/switch";

const KEY = "kwaterniony:switch";

beforeEach(() => sessionStorage.clear());

describe("takeCarried", () => {
  it("reads what the other page left, once", () => {
    sessionStorage.setItem(
      KEY,
      JSON.stringify({
        lang: "pl",
        states: [["rotation", { angle: 45 }]],
        seeds: [["norm", 7]],
        section: "norm",
        block: 3,
        depth: 0.4,
      }),
    );
    const carried = takeCarried("pl");
    expect(carried?.states.get("rotation")).toEqual({ angle: 45 });
    expect(carried?.seeds.get("norm")).toBe(7);
    expect([carried?.section, carried?.block, carried?.depth]).toEqual(["norm", 3, 0.4]);
    expect(takeCarried("pl")).toBeUndefined();
  });

  it("ignores what was meant for the other language's page", () => {
    sessionStorage.setItem(KEY, JSON.stringify({ lang: "en", states: [], seeds: [], section: "", depth: 0 }));
    expect(takeCarried("pl")).toBeUndefined();
    expect(sessionStorage.getItem(KEY)).toBeNull();
  });

  it.each([
    ["not JSON", "{"],
    ["not an object", "42"],
    ["no lists", JSON.stringify({ lang: "pl", states: 1, seeds: "x" })],
  ])("gives nothing for %s", (_, text) => {
    sessionStorage.setItem(KEY, text);
    expect(takeCarried("pl")).toBeUndefined();
  });

  it("drops entries of the wrong shape and keeps the rest", () => {
    sessionStorage.setItem(
      KEY,
      JSON.stringify({
        lang: "en",
        states: [["nope", {}], ["units", null], ["units", { a: "i" }], "junk", ["product"]],
        seeds: [
          ["norm", "7"],
          [3, 4],
          ["inverse", 12],
        ],
        section: { id: "x" },
        block: -1,
        depth: 7,
      }),
    );
    const carried = takeCarried("en");
    expect([...(carried?.states ?? [])]).toEqual([["units", { a: "i" }]]);
    expect([...(carried?.seeds ?? [])]).toEqual([["inverse", 12]]);
    expect([carried?.section, carried?.block, carried?.depth]).toEqual(["", 0, 0]);
  });
});
