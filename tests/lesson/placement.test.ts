/**
 * One map from the lecture to the site: for every row of the lecture's record, the sections
 * that teach it, the figures that show it and the exercises that practise it. Printed, and
 * checked: every row has a section; every row from 2 on that a figure or exercise can serve
 * has one; each figure and exercise is placed where its rows are taught.
 */
import { describe, expect, it } from "vitest";
import { KIND_IDS, type KindId, kindInfo } from "../../src/exercises/kinds";
import { renderLessonHtml } from "../../src/lesson/render";
import { SECTIONS, sectionOfExercise, sectionOfScene } from "../../src/lesson/sections";
import { SCENE_IDS, SCENE_ROWS } from "../../src/scenes/registry";
import { readOutline } from "./outline";

interface RowMap {
  row: number;
  idea: string;
  sections: string[];
  figures: string[];
  exercises: string[];
}

function lectureMap(): RowMap[] {
  return readOutline().map(({ number, idea }) => ({
    row: number,
    idea,
    sections: SECTIONS.filter((s) => s.rows.includes(number)).map((s) => s.id),
    figures: SCENE_IDS.filter((id) => SCENE_ROWS[id].includes(number)),
    exercises: KIND_IDS.filter((id) => kindInfo(id).rows.includes(number)),
  }));
}

describe("the map from the lecture to the site", () => {
  const map = lectureMap();

  it("prints the map (row → section, figures, exercises)", () => {
    const lines = map.map(
      (r) =>
        `${String(r.row).padStart(2)}  ${r.sections.join(", ").padEnd(18)} ${r.figures.join(", ").padEnd(28)} ${r.exercises.join(", ")}`,
    );
    console.info(["row section            figures                      exercises", ...lines].join("\n"));
    expect(lines).toHaveLength(20);
  });

  it("teaches every row in a section, and practises every row but the history and the efficiency claim", () => {
    for (const r of map) {
      expect(r.sections.length, `row ${r.row}`).toBeGreaterThan(0);
      if (r.row !== 1 && r.row !== 20)
        expect(r.exercises.length, `row ${r.row}: ${r.idea}`).toBeGreaterThan(0);
    }
    // The efficiency claim is shown (the composition figure counts and times it), not drilled.
    expect(map[19].figures).toContain("composition");
  });

  it("places each figure once, in a section that teaches one of its rows", () => {
    for (const id of SCENE_IDS) {
      const placed = SECTIONS.filter((s) => s.scenes.includes(id));
      expect(placed, id).toHaveLength(1);
      const rows = SCENE_ROWS[id];
      if (rows.length === 0) expect(placed[0].beyondLecture, `${id} is beyond the lecture`).toBe(true);
      else
        expect(
          placed[0].rows.some((row) => rows.includes(row)),
          `${id} in ${sectionOfScene(id)}`,
        ).toBe(true);
    }
  });

  it("renders each placed exercise as a placeholder that names its section", () => {
    for (const lang of ["pl", "en"] as const) {
      const html = renderLessonHtml(lang);
      const found = [...html.matchAll(/data-exercise="([a-z-]+)" data-section="([a-z-]+)"/g)].map((m) => [
        m[1],
        m[2],
      ]);
      expect(found).toEqual(SECTIONS.flatMap((s) => s.exercises.map((kind) => [kind, s.id])));
    }
  });

  it("places only exercise kinds that exist, each once", () => {
    const placed = SECTIONS.flatMap((s) => s.exercises);
    // Compile-time too: the layout's ids must be kinds.
    const typed: readonly KindId[] = placed.filter((id): id is KindId =>
      (KIND_IDS as readonly string[]).includes(id),
    );
    expect(typed).toEqual(placed);
    expect(new Set(placed).size).toBe(placed.length);
    for (const id of KIND_IDS) expect(sectionOfExercise(id), id).toBeDefined();
  });
});
