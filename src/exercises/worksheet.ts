/**
 * A worksheet's problems from its parameters: for each kind in the order given, `count`
 * problems, each with its own seed drawn from the sheet's seed. The same parameters always
 * give the same sheet, and each problem's seed is the one the lesson and the embeds use, so
 * `?exercise=KIND&seed=N` opens the very problem printed on the sheet.
 */
import type { WorksheetParams } from "../url/exercise-params";
import { generateProblem, type KindId, type Problem } from "./kinds";
import { Random } from "./random";

export interface SheetProblem {
  /** 1, 2, …: as printed. */
  readonly number: number;
  readonly problem: Problem;
}

/** The largest seed a sheet gives a problem: short enough to read off paper. */
const MAX_PROBLEM_SEED = 999_999;

export function worksheetProblems(sheet: WorksheetParams<KindId>): SheetProblem[] {
  const problems: SheetProblem[] = [];
  for (const kind of sheet.kinds) {
    const random = new Random(sheet.seed, `worksheet:${kind}`);
    const seeds = new Set<number>();
    while (seeds.size < sheet.count) seeds.add(random.int(1, MAX_PROBLEM_SEED));
    for (const seed of seeds)
      problems.push({ number: problems.length + 1, problem: generateProblem(kind, seed) });
  }
  return problems;
}
