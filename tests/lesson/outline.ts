/**
 * The project's record of the lecture, `docs/lecture.md`, read for the tests: the lesson must
 * follow its rows, use its Polish terms and quote its numbers.
 */
import { readFileSync } from "node:fs";

export interface OutlineRow {
  readonly number: number;
  readonly idea: string;
  readonly formula: string;
  /** The Polish terms of the row, split at ";" (empty when the row names none). */
  readonly terms: readonly string[];
}

const LECTURE_RECORD = new URL("../../docs/lecture.md", import.meta.url);

/** Markdown table cells; a `\|` inside a cell (a norm) is a literal bar, not a border. */
function cells(line: string): string[] {
  return line
    .trim()
    .slice(1, -1)
    .split(/(?<!\\)\|/)
    .map((cell) => cell.replaceAll("\\|", "|").trim());
}

export function readOutline(): OutlineRow[] {
  const rows: OutlineRow[] = [];
  for (const line of readFileSync(LECTURE_RECORD, "utf8").split("\n")) {
    if (!/^\|\s*\d+\s*\|/.test(line)) continue;
    const row = cells(line);
    if (row.length !== 4) throw new Error(`docs/lecture.md: a row needs 4 cells, not ${row.length}: ${line}`);
    const [number, idea, formula, term] = row;
    rows.push({
      number: Number(number),
      idea,
      formula,
      terms: term === "" ? [] : term.split(";").map((t) => t.trim()),
    });
  }
  return rows;
}
