/**
 * The exercises' words around the problems, in both languages (the problems' own words live
 * with their kinds). Polish uses the lecture's terms.
 */
import type { Bilingual } from "../i18n/lang";
import type { AnswerShape } from "../input/reader";

export interface ExerciseText {
  /** Before the kind's title: "Exercise: The norm". */
  exercise: string;
  check: string;
  newProblem: string;
  yes: string;
  no: string;
  /** aria-label of the button that types √ into the field (phones have no √ key). */
  insertRoot: string;
  /** How to type an answer of each shape. */
  hints: Record<AnswerShape, string>;
  tolerance: string;
  answerFor: (name: string) => string;
  chooseOne: string;
  correct: string;
  /** `next`: what the student can do now (try again and open the solution, only try again, or nothing). */
  incorrect: (right: number, total: number, next: "retry-or-solution" | "retry" | "none") => string;
  right: string;
  wrong: string;
  componentNames: { quaternion: readonly string[]; vector: readonly string[]; row: readonly string[] };
  readAs: string;
  doubleCover: string;
  solution: string;
  showSolution: string;
  /** "2 solved of 3 attempted" */
  counts: (solved: number, attempted: number) => string;
  sectionLabel: string;
  totalLabel: string;
  wideFormula: string;
  notRemembered: string;
  reset: string;
  resetConfirm: string;
  resetDone: string;
  progressHeading: string;
  unknownKind: (kind: string) => string;
  available: (valid: string) => string;
  badSeed: (seed: string) => string;
  unknownLinked: (kind: string) => string;
  couldNotShow: string;
  /** Under an embedded exercise that limits checks. */
  checksLeft: (left: number, total: number) => string;
  noChecksLeft: string;
  /** Under the first problem, printed into the page for readers without JavaScript. */
  needsScript: string;
}

export const TEXT: Bilingual<ExerciseText> = {
  en: {
    exercise: "Exercise",
    check: "Check",
    newProblem: "New problem",
    yes: "yes",
    no: "no",
    insertRoot: "Type a square root sign √",
    hints: {
      quaternion:
        "For example [1, 2i - 3j + 4k] or 1 + 2i - 3j + 4k; fractions (1/2) and roots (√2, sqrt(2)) are fine.",
      vector: "For example (1, -2, √3/2).",
      number: "For example 3, -1/2 or 2√3.",
      row: "Four numbers, for example (2, 2, -3, 4).",
    },
    tolerance:
      "Decimals are fine too: an answer is right when it is within one thousandth of the exact value (for numbers larger than 1, within one thousandth of the value), so 0.707 is right for √2/2.",
    answerFor: (name) => `Answer: ${name}`,
    chooseOne: "Choose yes or no.",
    correct: "Correct!",
    incorrect: (right, total, next) =>
      `Not yet: ${right} of ${total} ${total === 1 ? "answer is" : "answers are"} right.${
        next === "retry-or-solution"
          ? " Try again, or open the worked solution."
          : next === "retry"
            ? " Try again."
            : ""
      }`,
    right: "right",
    wrong: "wrong",
    componentNames: {
      quaternion: ["s", "i", "j", "k"],
      vector: ["x", "y", "z"],
      row: ["1st", "2nd", "3rd", "4th"],
    },
    readAs: "Read as",
    doubleCover:
      "Your quaternion is −1 times the one expected. Both are right: (−q)p(−q)⁻¹ = qpq⁻¹, so q and −q rotate every vector alike (every rotation has two quaternions, the double cover).",
    solution: "Worked solution",
    showSolution: "Show the worked solution",
    counts: (solved, attempted) => `${solved} solved of ${attempted} attempted`,
    sectionLabel: "This section",
    totalLabel: "All exercises",
    wideFormula: "Wide formula: scroll sideways to see all of it",
    notRemembered: "This browser does not let the page store data, so progress is not kept after a reload.",
    reset: "Reset progress",
    resetConfirm: "Click again to erase all progress",
    resetDone: "Progress erased.",
    progressHeading: "Your progress",
    unknownKind: (kind) => `There is no exercise called “${kind}”.`,
    available: (valid) => `Available exercises: ${valid}.`,
    badSeed: (seed) =>
      `The problem number “${seed}” in the address could not be read, so here is a new problem.`,
    unknownLinked: (kind) => `The address asks for an exercise called “${kind}”, which does not exist.`,
    couldNotShow: "This exercise could not be shown.",
    checksLeft: (left, total) => `Checks left: ${left} of ${total}.`,
    noChecksLeft: "You have used all your checks for this problem.",
    needsScript: "Work it out on paper: checking needs JavaScript.",
  },
  pl: {
    exercise: "Zadanie",
    check: "Sprawdź",
    newProblem: "Nowe zadanie",
    yes: "tak",
    no: "nie",
    insertRoot: "Wpisz znak pierwiastka √",
    hints: {
      quaternion:
        "Na przykład [1, 2i - 3j + 4k] lub 1 + 2i - 3j + 4k; można też wpisać ułamki (1/2) i pierwiastki (√2, sqrt(2)).",
      vector: "Na przykład (1, -2, √3/2).",
      number: "Na przykład 3, -1/2 lub 2√3.",
      row: "Cztery liczby, na przykład (2, 2, -3, 4).",
    },
    tolerance:
      "Ułamki dziesiętne pisz z kropką (0.707), bo przecinek oddziela s od v w [s, v]. Odpowiedź jest dobra, gdy różni się od dokładnej najwyżej o jedną tysięczną (dla liczb większych od 1: o jedną tysięczną ich wartości), więc 0.707 jest dobrą odpowiedzią dla √2/2.",
    answerFor: (name) => `Odpowiedź: ${name}`,
    chooseOne: "Wybierz „tak” lub „nie”.",
    correct: "Dobrze!",
    incorrect: (right, total, next) =>
      `Jeszcze nie. Dobre odpowiedzi: ${right} z ${total}.${
        next === "retry-or-solution"
          ? " Spróbuj jeszcze raz albo otwórz rozwiązanie krok po kroku."
          : next === "retry"
            ? " Spróbuj jeszcze raz."
            : ""
      }`,
    right: "dobrze",
    wrong: "źle",
    componentNames: {
      quaternion: ["s", "i", "j", "k"],
      vector: ["x", "y", "z"],
      row: ["1.", "2.", "3.", "4."],
    },
    readAs: "Odczytano jako",
    doubleCover:
      "Podany kwaternion to −1 razy oczekiwany. Obie odpowiedzi są dobre: (−q)p(−q)⁻¹ = qpq⁻¹, więc q i −q obracają każdy wektor tak samo (każdy obrót ma dwa kwaterniony).",
    solution: "Rozwiązanie krok po kroku",
    showSolution: "Pokaż rozwiązanie krok po kroku",
    counts: (solved, attempted) =>
      attempted === 0
        ? "jeszcze nic nie rozpoczęto"
        : `rozwiązane ${solved} z ${attempted} ${attempted === 1 ? "rozpoczętego" : "rozpoczętych"}`,
    sectionLabel: "Ta sekcja",
    totalLabel: "Wszystkie zadania",
    wideFormula: "Szeroki wzór: przewiń w bok, aby zobaczyć całość",
    notRemembered:
      "Ta przeglądarka nie pozwala stronie zapisywać danych, więc postęp nie zostanie zachowany po odświeżeniu.",
    reset: "Wyzeruj postęp",
    resetConfirm: "Kliknij ponownie, aby usunąć cały postęp",
    resetDone: "Postęp usunięty.",
    progressHeading: "Twój postęp",
    unknownKind: (kind) => `Nie ma zadania o nazwie „${kind}”.`,
    available: (valid) => `Dostępne zadania: ${valid}.`,
    badSeed: (seed) => `Nie można odczytać numeru zadania „${seed}” z adresu, więc oto nowe zadanie.`,
    unknownLinked: (kind) => `Adres wskazuje zadanie o nazwie „${kind}”, które nie istnieje.`,
    couldNotShow: "Nie udało się wyświetlić tego zadania.",
    checksLeft: (left, total) => `Pozostało sprawdzeń: ${left} z ${total}.`,
    noChecksLeft: "Nie masz już prób sprawdzenia tego zadania.",
    needsScript: "Rozwiąż je na kartce: sprawdzanie wymaga JavaScriptu.",
  },
};
