/** The lecture's OUTLINE.md table, read for the tests (the lesson must follow it). */
import { readFileSync } from "node:fs";

export interface OutlineRow {
  readonly number: number;
  readonly idea: string;
  readonly formula: string;
  /** The Polish terms of the row, split at ";" (empty when the row names none). */
  readonly terms: readonly string[];
}

const OUTLINE_URL = new URL("../../../shared/lecture/OUTLINE.md", import.meta.url);

export function readOutline(): OutlineRow[] {
  const rows: OutlineRow[] = [];
  for (const line of readFileSync(OUTLINE_URL, "utf8").split("\n")) {
    const match = /^\|\s*(\d+)\s*\|/.exec(line);
    if (!match) continue;
    // Formulas contain "|" (norms), so only the first and the last two cells are reliable.
    const cells = line.trim().slice(1, -1).split("|");
    const term = cells[cells.length - 1].trim();
    rows.push({
      number: Number(match[1]),
      idea: cells[1].trim(),
      formula: cells.slice(2, -1).join("|").trim(),
      terms: term === "" ? [] : term.split(";").map((t) => t.trim()),
    });
  }
  return rows;
}
