/**
 * URL parameters of the pages an instructor hands out: one exercise in an embed, and a
 * worksheet of several.
 *
 *   embed.html?exercise=product&seed=5&new=0&solution=after-solved&attempts=3&lang=pl
 *   worksheet.html?kinds=product,inverse,rotate-vector&count=2&seed=40&lang=pl   (&key=1: answers)
 *
 * Reading never throws, and a parameter that cannot be read is never guessed at: an embed or
 * worksheet without a readable kind or seed shows a message naming the parameter (and the
 * valid kinds) instead of a problem the instructor did not choose. Optional parameters that
 * cannot be read keep their defaults, with a message. Messages are plain text in the page's
 * language; what the address holds is quoted, cut short, never parsed as HTML.
 *
 * The valid kinds come in as an argument, so this layer does not carry the exercises' code.
 */

import { MAX_SEED, parseSeed } from "../exercises/random";
import type { Bilingual, Lang } from "../i18n/lang";

/** When the worked solution may be opened: the lesson's rule is "after any check". */
export type SolutionRule = "never" | "after-solved" | "always";
export const SOLUTION_RULES: readonly SolutionRule[] = ["never", "after-solved", "always"];

/** The most checks `attempts=` can allow (more is the same as no limit). */
export const MAX_ATTEMPTS = 99;
/** The most problems of each kind on a worksheet, and of all kinds together. */
export const MAX_COUNT = 10;
export const MAX_WORKSHEET_PROBLEMS = 40;

export interface ExerciseEmbedParams<K extends string> {
  readonly kind: K;
  readonly seed: number;
  /** False with `new=0`: no "New problem" button. */
  readonly newProblem: boolean;
  readonly solution: SolutionRule;
  /** The checks allowed, or undefined for no limit. */
  readonly attempts: number | undefined;
}

export interface WorksheetParams<K extends string> {
  readonly kinds: readonly K[];
  readonly count: number;
  readonly seed: number;
  /** The answer key (`key=1`) instead of the problems. */
  readonly key: boolean;
}

/** What was read, or nothing when a required parameter is missing or wrong; messages either way. */
export interface Read<T> {
  readonly value: T | undefined;
  readonly errors: string[];
}

interface Words {
  missing(param: string): string;
  unknownKind(param: string, kind: string): string;
  noKinds: string;
  kinds(valid: string): string;
  badSeed(text: string): string;
  badNew(text: string): string;
  badSolution(text: string, valid: string): string;
  badAttempts(text: string): string;
  badCount(text: string): string;
  tooMany(total: number): string;
  badKey(text: string): string;
}

const WORDS: Bilingual<Words> = {
  en: {
    missing: (param) => `The address has no “${param}” parameter.`,
    unknownKind: (param, kind) => `The “${param}” parameter names “${kind}”, which is not an exercise.`,
    noKinds: "The “kinds” parameter names no exercise.",
    kinds: (valid) => `Valid kinds: ${valid}.`,
    badSeed: (text) =>
      `The “seed” parameter must be a whole number from 0 to ${MAX_SEED} (it chooses the problem); “${text}” is not.`,
    badNew: (text) =>
      `The “new” parameter is 0 (no “New problem” button) or 1; “${text}” is neither, so the button stays.`,
    badSolution: (text, valid) =>
      `The “solution” parameter is one of ${valid}; “${text}” is not, so the solution opens once the problem is solved.`,
    badAttempts: (text) =>
      `The “attempts” parameter must be a whole number from 1 to ${MAX_ATTEMPTS}; “${text}” is not, so checks are not limited.`,
    badCount: (text) =>
      `The “count” parameter must be a whole number from 1 to ${MAX_COUNT} (problems of each kind); “${text}” is not.`,
    tooMany: (total) =>
      `A worksheet holds at most ${MAX_WORKSHEET_PROBLEMS} problems; this address asks for ${total}.`,
    badKey: (text) => `The “key” parameter is 1 (the answer key) or 0; “${text}” is neither.`,
  },
  pl: {
    missing: (param) => `W adresie brakuje parametru „${param}”.`,
    unknownKind: (param, kind) => `Parametr „${param}” wskazuje „${kind}”, a takiego zadania nie ma.`,
    noKinds: "Parametr „kinds” nie wskazuje żadnego zadania.",
    kinds: (valid) => `Dostępne rodzaje zadań: ${valid}.`,
    badSeed: (text) =>
      `Parametr „seed” musi być liczbą całkowitą od 0 do ${MAX_SEED} (wybiera zadanie); „${text}” nią nie jest.`,
    badNew: (text) =>
      `Parametr „new” to 0 (bez przycisku „Nowe zadanie”) albo 1; „${text}” nie jest żadną z tych wartości, więc przycisk zostaje.`,
    badSolution: (text, valid) =>
      `Parametr „solution” to jedno z: ${valid}; „${text}” nie jest żadną z tych wartości, więc rozwiązanie krok po kroku będzie dostępne po poprawnej odpowiedzi.`,
    badAttempts: (text) =>
      `Parametr „attempts” musi być liczbą całkowitą od 1 do ${MAX_ATTEMPTS}; „${text}” nią nie jest, więc liczba sprawdzeń nie jest ograniczona.`,
    badCount: (text) =>
      `Parametr „count” musi być liczbą całkowitą od 1 do ${MAX_COUNT} (zadań każdego rodzaju); „${text}” nią nie jest.`,
    tooMany: (total) =>
      `Karta pracy mieści najwyżej ${MAX_WORKSHEET_PROBLEMS} zadań; w adresie podano ${total}.`,
    badKey: (text) => `Parametr „key” to 1 (odpowiedzi) albo 0; „${text}” nie jest żadną z tych wartości.`,
  },
};

/** What the address holds, quoted in a message: cut short, one line. */
function quoted(text: string): string {
  const line = text.replace(/\s+/g, " ");
  return line.length > 40 ? `${line.slice(0, 40)}…` : line;
}

function readKind<K extends string>(
  name: string,
  text: string | null,
  valid: readonly K[],
  words: Words,
  errors: string[],
): K | undefined {
  if (text === null || text === "") {
    errors.push(`${words.missing(name)} ${words.kinds(valid.join(", "))}`);
    return undefined;
  }
  if ((valid as readonly string[]).includes(text)) return text as K;
  errors.push(`${words.unknownKind(name, quoted(text))} ${words.kinds(valid.join(", "))}`);
  return undefined;
}

/** A required seed; its messages list the valid kinds too, so one message says all there is to fix. */
function readSeed(
  text: string | null,
  valid: readonly string[],
  words: Words,
  errors: string[],
): number | undefined {
  const kinds = words.kinds(valid.join(", "));
  if (text === null || text === "") {
    errors.push(`${words.missing("seed")} ${kinds}`);
    return undefined;
  }
  const seed = parseSeed(text);
  if (seed === undefined) errors.push(`${words.badSeed(quoted(text))} ${kinds}`);
  return seed;
}

/** 0 or 1 (also false/true), else undefined. */
function readFlag(text: string): boolean | undefined {
  if (text === "0" || text === "false") return false;
  if (text === "1" || text === "true") return true;
  return undefined;
}

/** A whole number in [1, max] written plainly, else undefined. */
export function readCount(text: string, max: number): number | undefined {
  if (!/^\d{1,3}$/.test(text)) return undefined;
  const n = Number(text);
  return n >= 1 && n <= max ? n : undefined;
}

/** `embed.html?exercise=KIND&seed=N` and its options. */
export function readExerciseEmbed<K extends string>(
  params: URLSearchParams,
  validKinds: readonly K[],
  lang: Lang,
): Read<ExerciseEmbedParams<K>> {
  const words = WORDS[lang];
  const errors: string[] = [];
  const kind = readKind("exercise", params.get("exercise"), validKinds, words, errors);
  const seed = readSeed(params.get("seed"), validKinds, words, errors);

  let newProblem = true;
  const newText = params.get("new");
  if (newText !== null) {
    const flag = readFlag(newText);
    if (flag === undefined) errors.push(words.badNew(quoted(newText)));
    else newProblem = flag;
  }

  let solution: SolutionRule = "after-solved";
  const solutionText = params.get("solution");
  if (solutionText !== null) {
    if ((SOLUTION_RULES as readonly string[]).includes(solutionText)) solution = solutionText as SolutionRule;
    else errors.push(words.badSolution(quoted(solutionText), SOLUTION_RULES.join(", ")));
  }

  let attempts: number | undefined;
  const attemptsText = params.get("attempts");
  if (attemptsText !== null) {
    attempts = readCount(attemptsText, MAX_ATTEMPTS);
    if (attempts === undefined) errors.push(words.badAttempts(quoted(attemptsText)));
  }

  const value =
    kind !== undefined && seed !== undefined ? { kind, seed, newProblem, solution, attempts } : undefined;
  return { value, errors };
}

/** `worksheet.html?kinds=A,B&count=N&seed=S` (and `key=1`). */
export function readWorksheet<K extends string>(
  params: URLSearchParams,
  validKinds: readonly K[],
  lang: Lang,
): Read<WorksheetParams<K>> {
  const words = WORDS[lang];
  const errors: string[] = [];
  const list = params.get("kinds");
  let kinds: K[] | undefined;
  if (list === null || list.trim() === "") {
    errors.push(`${words.missing("kinds")} ${words.kinds(validKinds.join(", "))}`);
  } else {
    kinds = [];
    for (const item of list.split(",")) {
      const name = item.trim();
      if (name === "") continue;
      if ((validKinds as readonly string[]).includes(name)) {
        if (!kinds.includes(name as K)) kinds.push(name as K);
      } else {
        errors.push(`${words.unknownKind("kinds", quoted(name))} ${words.kinds(validKinds.join(", "))}`);
      }
    }
    if (kinds.length === 0) {
      if (errors.length === 0) errors.push(`${words.noKinds} ${words.kinds(validKinds.join(", "))}`);
      kinds = undefined;
    }
  }

  let count: number | undefined = 1;
  const countText = params.get("count");
  if (countText !== null) {
    count = readCount(countText, MAX_COUNT);
    if (count === undefined) errors.push(words.badCount(quoted(countText)));
  }
  if (kinds && count !== undefined && kinds.length * count > MAX_WORKSHEET_PROBLEMS) {
    errors.push(words.tooMany(kinds.length * count));
    count = undefined;
  }

  const seed = readSeed(params.get("seed"), validKinds, words, errors);

  let key = false;
  const keyText = params.get("key");
  if (keyText !== null) {
    const flag = readFlag(keyText);
    if (flag === undefined) errors.push(words.badKey(quoted(keyText)));
    else key = flag;
  }

  const value = kinds && count !== undefined && seed !== undefined ? { kinds, count, seed, key } : undefined;
  return { value, errors };
}

/** The query of a worksheet (or, with `key`, its answer key). */
export function worksheetQuery(sheet: WorksheetParams<string>, lang: Lang): URLSearchParams {
  const params = new URLSearchParams({
    kinds: sheet.kinds.join(","),
    count: String(sheet.count),
    seed: String(sheet.seed),
  });
  if (sheet.key) params.set("key", "1");
  params.set("lang", lang);
  return params;
}
