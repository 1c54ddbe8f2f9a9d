/** Both languages say the same things: same keys, same order, nothing empty or untranslated. */
import { describe, expect, it } from "vitest";
import { SECTION_IDS, SECTIONS } from "../../src/lesson/sections";
import { en } from "../../src/lesson/text/en";
import { pl } from "../../src/lesson/text/pl";
import { SCENE_IDS } from "../../src/scenes/registry";

/** Every path to a string, in key order, e.g. "sections.product.paragraphs.formula". */
function leafPaths(value: unknown, prefix = ""): string[] {
  if (typeof value === "string") return [prefix];
  if (value === null || typeof value !== "object") throw new Error(`Unexpected ${typeof value} at ${prefix}`);
  return Object.entries(value).flatMap(([key, child]) =>
    leafPaths(child, prefix === "" ? key : `${prefix}.${key}`),
  );
}

function at(table: unknown, path: string): string {
  return path
    .split(".")
    .reduce<unknown>((node, key) => (node as Record<string, unknown>)[key], table) as string;
}

describe("lesson text parity", () => {
  it("has exactly the same keys, recursively and in the same order, in Polish and English", () => {
    expect(leafPaths(pl)).toEqual(leafPaths(en));
    expect(leafPaths(en).length).toBeGreaterThan(100);
  });

  it("has no empty strings", () => {
    for (const table of [pl, en]) {
      for (const path of leafPaths(table)) expect(at(table, path).trim(), path).not.toBe("");
    }
  });

  it("translates every paragraph and caption rather than copying the other language", () => {
    for (const path of leafPaths(en)) {
      if (path.startsWith("sections.") || path.startsWith("figures.")) {
        expect(at(pl, path), path).not.toBe(at(en, path));
      }
    }
  });

  it("has text for every section of sections.ts, in the lesson's order, and for no other", () => {
    expect(Object.keys(en.sections)).toEqual([...SECTION_IDS]);
    expect(Object.keys(pl.sections)).toEqual([...SECTION_IDS]);
  });

  it("has exactly the paragraphs each section's layout names, in reading order", () => {
    for (const section of SECTIONS) {
      const keys = section.body.flatMap((block) => (block.kind === "p" ? [block.key] : []));
      expect(new Set(keys).size, `${section.id}: a paragraph used twice`).toBe(keys.length);
      for (const table of [pl, en]) {
        expect(Object.keys(table.sections[section.id].paragraphs), section.id).toEqual(keys);
      }
    }
  });

  it("has one caption per registered figure", () => {
    for (const table of [pl, en]) {
      expect(Object.keys(table.figures).sort()).toEqual([...SCENE_IDS].sort());
    }
  });

  it("keeps markup out of the strings that are rendered as plain text", () => {
    for (const table of [pl, en]) {
      const plain = [
        ...Object.entries(table.chrome)
          .filter(([key]) => key !== "lead" && key !== "credit")
          .map(([, value]) => value),
        ...Object.values(table.sections).map((section) => section.title),
      ];
      for (const text of plain) expect(text, text).not.toMatch(/[$*]/);
    }
  });

  it("names each language in that language for the switch", () => {
    expect(pl.chrome.languageName).toBe("Polski");
    expect(en.chrome.languageName).toBe("English");
  });
});
