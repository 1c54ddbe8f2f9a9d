/**
 * The lesson's worksheet builder, for instructors: pick the kinds and how many problems of
 * each, and get the links to the worksheet and to its answer key (worksheet.html). The
 * sheet's seed is shown and can be typed, so a sheet can be made again, or varied.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { el, uniqueId } from "../ui/dom";
import {
  MAX_COUNT,
  MAX_WORKSHEET_PROBLEMS,
  readCount,
  readWorksheet,
  worksheetQuery,
} from "../url/exercise-params";
import { siteRoot } from "../url/links";
import { KIND_IDS, type KindId, kindInfo } from "./kinds";
import { freshSeed, MAX_SEED, parseSeed } from "./random";

interface Words {
  heading: string;
  intro: string;
  kinds: string;
  count: string;
  seed: string;
  newSeed: string;
  sheet: string;
  key: string;
  noKind: string;
  badCount: string;
  tooMany: (total: number) => string;
  badSeed: string;
}

const WORDS: Bilingual<Words> = {
  pl: {
    heading: "Karta pracy do wydruku",
    intro: `Dla prowadzących: wybierz rodzaje zadań i liczbę zadań każdego rodzaju (najwyżej ${MAX_COUNT}, razem ${MAX_WORKSHEET_PROBLEMS}). Ten sam numer karty daje zawsze te same zadania, a odpowiedzi pasują do karty.`,
    kinds: "Rodzaje zadań",
    count: "Liczba zadań każdego rodzaju",
    seed: "Numer karty",
    newSeed: "Inne zadania",
    sheet: "Karta pracy ↗",
    key: "Odpowiedzi z rozwiązaniami ↗",
    noKind: "Zaznacz co najmniej jeden rodzaj zadań.",
    badCount: `Liczba zadań każdego rodzaju to liczba całkowita od 1 do ${MAX_COUNT}.`,
    tooMany: (total) =>
      `Razem byłoby ${total} zadań, a karta mieści najwyżej ${MAX_WORKSHEET_PROBLEMS}: zaznacz mniej rodzajów albo zmniejsz liczbę zadań.`,
    badSeed: `Numer karty to liczba całkowita od 0 do ${MAX_SEED}.`,
  },
  en: {
    heading: "A worksheet to print",
    intro: `For instructors: choose the kinds of problem and how many of each (at most ${MAX_COUNT}, ${MAX_WORKSHEET_PROBLEMS} in all). The same sheet number always gives the same problems, and the answer key matches the sheet.`,
    kinds: "Kinds of problem",
    count: "Problems of each kind",
    seed: "Sheet number",
    newSeed: "Other problems",
    sheet: "The worksheet ↗",
    key: "The answer key with solutions ↗",
    noKind: "Choose at least one kind of problem.",
    badCount: `The number of problems of each kind is a whole number from 1 to ${MAX_COUNT}.`,
    tooMany: (total) =>
      `That would be ${total} problems, and a sheet holds at most ${MAX_WORKSHEET_PROBLEMS}: choose fewer kinds or fewer problems.`,
    badSeed: `The sheet number is a whole number from 0 to ${MAX_SEED}.`,
  },
};

const DEFAULT_KINDS: readonly KindId[] = ["product", "inverse", "rotate-vector"];

export function mountWorksheetBuilder(panel: HTMLElement, lang: Lang): () => void {
  const words = WORDS[lang];
  const boxes = KIND_IDS.map((kind) => {
    const id = uniqueId("sheet-kind");
    const input = el("input", { type: "checkbox", id, value: kind });
    input.checked = DEFAULT_KINDS.includes(kind);
    return {
      input,
      element: el("label", { for: id, class: "sheet-kind" }, input, ` ${kindInfo(kind).title[lang]}`),
    };
  });
  const countId = uniqueId("sheet-count");
  const count = el("input", {
    id: countId,
    type: "number",
    min: "1",
    max: String(MAX_COUNT),
    step: "1",
    value: "2",
  });
  const seedId = uniqueId("sheet-seed");
  const seed = el("input", { id: seedId, type: "text", inputmode: "numeric", value: String(freshSeed()) });
  const again = el("button", { type: "button", class: "exercise-button" }, words.newSeed);
  const errors = el("div", { class: "sheet-builder-errors", role: "status" });
  let shownErrors = "";
  const sheetLink = el("a", { target: "_blank", rel: "noopener", "data-sheet": "problems" }, words.sheet);
  const keyLink = el("a", { target: "_blank", rel: "noopener", "data-sheet": "key" }, words.key);
  const links = el("p", { class: "sheet-builder-links" }, sheetLink, keyLink);

  // The form's own messages, about its fields (the worksheet page's speak of its address).
  const problemsOf = (kinds: number, countText: string, seedText: string): string[] => {
    const problems: string[] = [];
    if (kinds === 0) problems.push(words.noKind);
    const perKind = readCount(countText, MAX_COUNT);
    if (perKind === undefined) problems.push(words.badCount);
    else if (kinds * perKind > MAX_WORKSHEET_PROBLEMS) problems.push(words.tooMany(kinds * perKind));
    if (parseSeed(seedText) === undefined) problems.push(words.badSeed);
    return problems;
  };
  const update = (): void => {
    const kinds = boxes.filter((box) => box.input.checked).map((box) => box.input.value);
    const query = new URLSearchParams({
      kinds: kinds.join(","),
      count: count.value.trim(),
      seed: seed.value.trim(),
    });
    const problems = problemsOf(kinds.length, count.value.trim(), seed.value.trim());
    const value = problems.length === 0 ? readWorksheet(query, KIND_IDS, lang).value : undefined;
    // Only when the messages change: a live region rebuilt on every keystroke is read out again.
    if (problems.join("\n") !== shownErrors) {
      shownErrors = problems.join("\n");
      errors.replaceChildren(...problems.map((problem) => el("p", { class: "exercise-error" }, problem)));
    }
    links.hidden = !value;
    if (!value) return;
    for (const [link, key] of [
      [sheetLink, false],
      [keyLink, true],
    ] as const) {
      const url = new URL("worksheet.html", siteRoot());
      url.search = worksheetQuery({ ...value, key }, lang).toString();
      link.href = url.toString();
    }
  };
  const onAgain = (): void => {
    seed.value = String(freshSeed());
    update();
  };
  panel.addEventListener("input", update);
  again.addEventListener("click", onAgain);
  panel.classList.add("sheet-builder");
  panel.setAttribute("role", "region");
  panel.setAttribute("aria-labelledby", "worksheet-builder-title");
  panel.replaceChildren(
    el("h2", { id: "worksheet-builder-title" }, words.heading),
    el("p", {}, words.intro),
    el(
      "fieldset",
      { class: "sheet-kinds" },
      el("legend", {}, words.kinds),
      ...boxes.map((box) => box.element),
    ),
    el(
      "div",
      { class: "sheet-builder-fields" },
      el("label", { for: countId }, words.count, " ", count),
      el("label", { for: seedId }, words.seed, " ", seed),
      again,
    ),
    errors,
    links,
  );
  update();
  return () => {
    panel.removeEventListener("input", update);
    again.removeEventListener("click", onAgain);
    panel.replaceChildren();
    panel.classList.remove("sheet-builder");
    panel.removeAttribute("role");
    panel.removeAttribute("aria-labelledby");
  };
}
