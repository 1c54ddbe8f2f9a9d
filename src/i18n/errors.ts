/**
 * QuaternionError → a sentence in the page's language. The module's own messages are
 * English for developers; readers see these, built from the error's code and detail.
 * The figures load this file on their first error (./describe.ts); the calculators import it.
 */

import { MAX_ANGLE_DEG, MAX_COMPONENT, MIN_AXIS_COMPONENT } from "../input/domain";
import { ORTHONORMAL_TOLERANCE, QuaternionError } from "../math/errors";
// From their own modules, not quaternion.ts, so that the sentences' chunk does not bring the class along.
import { EULER_ORDERS } from "../math/euler";
import { WordedError } from "./describe";
import type { Bilingual, Lang } from "./lang";
import { proseNumber } from "./numbers";

/** A limit as the page's language writes it: 1 000 000 and 0,002 in Polish. */
const local = (n: number, lang: Lang): string => proseNumber(n, lang, { significant: 6 });

/** What has the wrong length: a matrix, packed points, their output, or else a vector. */
const WRONG_LENGTH: Bilingual<Record<"matrix" | "points" | "out" | "vector", string>> = {
  pl: {
    matrix: "Macierz obrotu 3×3 ma dziewięć liczb, po trzy w wierszu.",
    points: "Punkty podaje się trójkami współrzędnych x, y, z.",
    out: "Tablica wyników musi mieć tyle liczb co tablica punktów.",
    vector: "Wektor ma trzy współrzędne: x, y i z.",
  },
  en: {
    matrix: "A 3×3 rotation matrix has nine numbers, three in each row.",
    points: "Points are given as triples of coordinates x, y, z.",
    out: "The output array must hold as many numbers as the points.",
    vector: "A vector has three coordinates: x, y and z.",
  },
};

function wrongLength(detail: string, lang: Lang): string {
  const words = WRONG_LENGTH[lang];
  return detail === "matrix" || detail === "points" || detail === "out" ? words[detail] : words.vector;
}

/** What is wrong with a number, by the error's detail (src/input/domain.ts readEntry); else not finite. */
type NumberProblem = "empty" | "not-a-number" | "too-large" | "angle-too-large" | "other";

const NUMBER_PROBLEM: Bilingual<Record<NumberProblem, (lang: Lang) => string>> = {
  pl: {
    empty: () => "Wpisz liczbę w każde pole.",
    "not-a-number": () => "W każdym polu ma być liczba, np. 2; -0,5 albo 1e3.",
    "too-large": (lang) =>
      `Każda liczba może mieć co najwyżej ${local(MAX_COMPONENT, lang)} co do wartości bezwzględnej.`,
    "angle-too-large": (lang) =>
      `Kąt może mieć co najwyżej ${local(MAX_ANGLE_DEG, lang)}° co do wartości bezwzględnej.`,
    other: () => "Liczby muszą być skończone (bez NaN i nieskończoności) i nie za duże.",
  },
  en: {
    empty: () => "Enter a number in every field.",
    "not-a-number": () => "Each field takes a number, e.g. 2, -0.5 or 1e3.",
    "too-large": (lang) => `Each number can be at most ${local(MAX_COMPONENT, lang)} in absolute value.`,
    "angle-too-large": (lang) => `An angle can be at most ${local(MAX_ANGLE_DEG, lang)}° in absolute value.`,
    other: () => "Numbers must be finite (no NaN or infinity) and not too large.",
  },
};

function notANumber(detail: string, lang: Lang): string {
  const words = NUMBER_PROBLEM[lang];
  const problem = (Object.hasOwn(words, detail) ? detail : "other") as NumberProblem;
  return words[problem](lang);
}

export function describeError(error: unknown, lang: Lang): string {
  if (error instanceof WordedError) return error.describe(lang);
  if (!(error instanceof QuaternionError)) {
    return lang === "pl" ? "Nie udało się obliczyć wyniku." : "The result could not be computed.";
  }
  const d = error.detail;
  if (lang === "pl") {
    switch (error.code) {
      case "parse":
        return d === ""
          ? "Nie można odczytać kwaternionu: tekst jest pusty lub urywa się. Oczekiwano np. [2, -2i + 3j - 4k]."
          : `Nie można odczytać kwaternionu przy „${d}”. Oczekiwano np. [2, -2i + 3j - 4k] lub 2 - 2i + 3j - 4k.`;
      case "zero-quaternion":
        return "Kwaternion zerowy nie ma odwrotności ani kierunku: podaj kwaternion niezerowy.";
      case "zero-axis":
        return `Oś obrotu nie może być wektorem zerowym: podaj choć jedną składową równą co najmniej ${local(MIN_AXIS_COMPONENT, lang)} co do wartości bezwzględnej.`;
      case "non-finite":
        return notANumber(d, lang);
      case "zero-vector":
        return d === "direction"
          ? `Kierunek nie może być wektorem zerowym: podaj choć jedną składową równą co najmniej ${local(MIN_AXIS_COMPONENT, lang)} co do wartości bezwzględnej.`
          : "Wektor zerowy nie wyznacza żadnego kierunku: podaj wektor niezerowy.";
      case "wrong-length":
        return wrongLength(d, lang);
      case "not-orthonormal":
        return `To nie jest macierz obrotu: jej kolumny nie są wektorami jednostkowymi prostopadłymi do siebie (z dokładnością do ${local(ORTHONORMAL_TOLERANCE, lang)}).`;
      case "reflection":
        return "To jest odbicie lustrzane (wyznacznik −1), a nie obrót: żaden kwaternion go nie daje.";
      case "unknown-order":
        return `Nieznana kolejność kątów Eulera: wybierz jedną z ${EULER_ORDERS.join(", ")}.`;
    }
  }
  switch (error.code) {
    case "parse":
      return d === ""
        ? "Cannot read a quaternion: the text is empty or ends too early. Expected e.g. [2, -2i + 3j - 4k]."
        : `Cannot read a quaternion at “${d}”. Expected e.g. [2, -2i + 3j - 4k] or 2 - 2i + 3j - 4k.`;
    case "zero-quaternion":
      return "The zero quaternion has no inverse and no direction: enter a non-zero quaternion.";
    case "zero-axis":
      return `The rotation axis cannot be the zero vector: give at least one component of ${local(MIN_AXIS_COMPONENT, lang)} or more in absolute value.`;
    case "non-finite":
      return notANumber(d, lang);
    case "zero-vector":
      return d === "direction"
        ? `A direction cannot be the zero vector: give at least one component of ${local(MIN_AXIS_COMPONENT, lang)} or more in absolute value.`
        : "The zero vector has no direction: enter a non-zero vector.";
    case "wrong-length":
      return wrongLength(d, lang);
    case "not-orthonormal":
      return `This is not a rotation matrix: its columns are not perpendicular unit vectors (to within ${local(ORTHONORMAL_TOLERANCE, lang)}).`;
    case "reflection":
      return "This is a mirror image (determinant −1), not a rotation: no quaternion gives it.";
    case "unknown-order":
      return `Unknown order of Euler angles: choose one of ${EULER_ORDERS.join(", ")}.`;
  }
}
