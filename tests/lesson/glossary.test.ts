/**
 * One term per idea in each language. Polish calls a figure "ilustracja" everywhere: the
 * lesson, the figures, their readouts and fallbacks. A second word for it (rycina, rysunek)
 * in any source file's text fails here. Two rotations one after the other are their
 * "złożenie" (the lecture's term) and the act "składanie", never "łączenie".
 */
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { describe, expect, it } from "vitest";
import { renderLessonHtml } from "../../src/lesson/render";
import { NEEDS_WEBGL } from "../../src/scenes/text/common";

const SRC = new URL("../../src", import.meta.url).pathname;

function* sources(dir: string): Generator<string> {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* sources(path);
    else if (/\.(ts|html|css)$/.test(name)) yield path;
  }
}

/** Other Polish words for "figure", in any case and form (rycina, ryciny, rysunek, rysunkiem…). */
const OTHER_FIGURE_WORDS = /(?<![\p{L}])(ryci\p{L}*|rysun\p{L}*|rysunk\p{L}*)/giu;

describe("the Polish glossary", () => {
  it("calls a figure 'ilustracja', never 'rycina' or 'rysunek', in any source", () => {
    const found: string[] = [];
    for (const file of sources(SRC)) {
      for (const match of readFileSync(file, "utf8").matchAll(OTHER_FIGURE_WORDS)) {
        found.push(`${relative(SRC, file)}: ${match[0]}`);
      }
    }
    expect(found).toEqual([]);
  });

  it("composes rotations ('złożenie', 'składanie obrotów'), never 'łączy' them", () => {
    // Forms of łączyć said of rotations or quaternions; not łączność (associativity), łącznie
    // (in all) or połączenie (a network connection).
    const joining = /(?<![\p{L}])łącz\p{L}*\s+(obrot\p{L}*|kwaternion\p{L}*|je\s)/giu;
    const found: string[] = [];
    for (const file of sources(SRC)) {
      for (const match of readFileSync(file, "utf8").matchAll(joining))
        found.push(`${relative(SRC, file)}: ${match[0]}`);
    }
    expect(found).toEqual([]);
    expect(renderLessonHtml("pl")).toMatch(/Składanie obrotów/);
  });

  it("uses 'ilustracja' on the Polish page and in the shared figure words", () => {
    const html = renderLessonHtml("pl");
    expect(html).toMatch(/ilustracj/);
    expect(html).not.toMatch(OTHER_FIGURE_WORDS);
    expect(NEEDS_WEBGL.pl).toContain("ilustracja");
  });
});
