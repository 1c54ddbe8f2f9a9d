/**
 * worksheet.html?kinds=product,inverse&count=2&seed=40&lang=pl: numbered problems to print
 * and work on paper, with room to write; `&key=1` gives the answer key with the worked
 * solutions instead. Both come from the seed alone (src/exercises/worksheet.ts), so the
 * sheet and its key always match, and each problem gives the address that opens it in the
 * lesson.
 *
 * Bad parameters get their messages (src/url/exercise-params.ts) and no sheet.
 */
import "katex/dist/katex.min.css";
import "../styles/base.css";
import "../exercises/exercises.css";
import "./worksheet.css";
import { KIND_IDS, type KindId, kindInfo } from "../exercises/kinds";
import { renderBlocks } from "../exercises/render";
import { worksheetProblems } from "../exercises/worksheet";
import { type Bilingual, detectLang, lessonFolder } from "../i18n/lang";
import { el } from "../ui/dom";
import { texToHtml } from "../ui/tex";
import { readWorksheet, type WorksheetParams, worksheetQuery } from "../url/exercise-params";
import { exerciseLessonUrl, unknownLangMessage } from "../url/links";

interface Words {
  title: string;
  keyTitle: string;
  name: string;
  date: string;
  summary(problems: number, seed: number): string;
  /** Before the address that opens the problem in the lesson. */
  online: string;
  print: string;
  toKey: string;
  toSheet: string;
  builder: string;
  answer: string;
  solution: string;
  problem(n: number): string;
  actions: string;
}

const WORDS: Bilingual<Words> = {
  pl: {
    title: "Karta pracy: kwaterniony",
    keyTitle: "Odpowiedzi do karty pracy: kwaterniony",
    name: "Imię i nazwisko",
    date: "Data",
    summary: (n, seed) =>
      `${n} ${n === 1 ? "zadanie" : n % 10 >= 2 && n % 10 <= 4 && (n % 100 < 12 || n % 100 > 14) ? "zadania" : "zadań"} · karta nr ${seed}`,
    online: "To zadanie w lekcji: ",
    print: "Drukuj",
    toKey: "Odpowiedzi do tej karty",
    toSheet: "Karta pracy bez odpowiedzi",
    builder: "Ułóż inną kartę w lekcji",
    answer: "Odpowiedź",
    solution: "Rozwiązanie",
    problem: (n) => `Zadanie ${n}`,
    actions: "Drukowanie i odpowiedzi",
  },
  en: {
    title: "Worksheet: quaternions",
    keyTitle: "Answer key: quaternions",
    name: "Name",
    date: "Date",
    summary: (n, seed) => `${n} ${n === 1 ? "problem" : "problems"} · sheet ${seed}`,
    online: "This problem in the lesson: ",
    print: "Print",
    toKey: "The answer key to this sheet",
    toSheet: "The sheet without answers",
    builder: "Make another sheet in the lesson",
    answer: "Answer",
    solution: "Solution",
    problem: (n) => `Problem ${n}`,
    actions: "Printing and answers",
  },
};

const params = new URLSearchParams(location.search);
const lang = detectLang(location.search, navigator.languages);
document.documentElement.lang = lang;
const words = WORDS[lang];
const root = document.getElementById("worksheet") as HTMLElement;

const { value: sheet, errors } = readWorksheet(params, KIND_IDS, lang);
const langProblem = unknownLangMessage(location.search, lang);
const messages = [...(langProblem ? [langProblem] : []), ...errors].map((error) =>
  el("p", { class: "scene-error", role: "alert" }, error),
);
const lessonLink = el("a", { href: `${lessonFolder(lang)}#worksheet-builder` }, words.builder);
if (sheet) {
  render(sheet);
} else {
  document.title = `${words.title} — Kwaterniony`;
  root.replaceChildren(el("h1", {}, words.title), ...messages, el("p", {}, lessonLink));
}

function render(sheet: WorksheetParams<KindId>): void {
  const title = sheet.key ? words.keyTitle : words.title;
  document.title = `${title} — Kwaterniony`;
  const problems = worksheetProblems(sheet);
  const other = new URL(location.href);
  other.search = worksheetQuery({ ...sheet, key: !sheet.key }, lang).toString();
  const printButton = el("button", { type: "button", class: "exercise-button" }, words.print);
  printButton.addEventListener("click", () => window.print());
  const header = el(
    "header",
    { class: "sheet-header" },
    el("h1", {}, title),
    el("p", { class: "sheet-summary" }, words.summary(problems.length, sheet.seed)),
    sheet.key
      ? ""
      : el(
          "p",
          { class: "sheet-fields" },
          el("span", {}, `${words.name}: `, el("span", { class: "sheet-blank sheet-blank-long" })),
          el("span", {}, `${words.date}: `, el("span", { class: "sheet-blank" })),
        ),
  );
  const actions = el(
    "nav",
    { class: "sheet-actions", "aria-label": words.actions },
    printButton,
    el("a", { href: other.toString() }, sheet.key ? words.toSheet : words.toKey),
    lessonLink,
  );
  const list = el(
    "ol",
    { class: sheet.key ? "sheet-problems sheet-key" : "sheet-problems" },
    ...problems.map(({ number, problem }) => {
      const item = el(
        "li",
        { class: "sheet-problem", "data-kind": problem.kind, "data-seed": String(problem.seed) },
        el(
          "h2",
          { class: "sheet-problem-title" },
          `${words.problem(number)}. ${kindInfo(problem.kind).title[lang]}`,
        ),
        ...renderBlocks(problem.statement(lang)),
      );
      if (sheet.key) {
        item.append(
          el("h3", { class: "sheet-solution-title" }, words.solution),
          ...renderBlocks(problem.solution(lang)),
        );
      } else {
        for (const part of problem.parts)
          item.append(answerSpace(part.labelTex, part.labelText?.[lang], part.shape));
      }
      // Written out in full: on paper the address is what a student types in.
      const online = exerciseLessonUrl(location.href, problem.kind, problem.seed, lang);
      item.append(el("p", { class: "sheet-online" }, words.online, el("a", { href: online }, online)));
      return item;
    }),
  );
  root.replaceChildren(actions, ...messages, header, list);
}

/** Where the answer goes: its label (a formula, or words) and a framed space to write in. */
function answerSpace(labelTex: string, labelText: string | undefined, shape: string): HTMLElement {
  const label = el("span", { class: "sheet-answer-label" });
  if (labelText) label.textContent = labelText;
  else label.innerHTML = texToHtml(labelTex); // TeX from the kind, built from numbers.
  return el(
    "div",
    { class: `sheet-answer sheet-answer-${shape}` },
    label,
    el("span", { class: "visually-hidden" }, `${words.answer}:`),
    el("span", { class: "sheet-answer-space" }),
  );
}

// The problems are typeset: tell tests and print scripts the sheet is complete.
root.dataset.ready = "true";
