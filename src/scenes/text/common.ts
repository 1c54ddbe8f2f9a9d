/**
 * Words every figure shares, so that each idea has one wording in each language. Polish calls
 * a figure "ilustracja" everywhere (tests/lesson/glossary.test.ts holds the site to it).
 */
import type { Bilingual } from "../../i18n/lang";

/** In place of a 3D view when the browser gives no WebGL. */
export const NEEDS_WEBGL: Bilingual<string> = {
  pl: "Ta trójwymiarowa ilustracja wymaga WebGL, którego ta przeglądarka nie udostępnia. Pola, liczby i opis poniżej nadal działają.",
  en: "This 3D figure needs WebGL, which this browser does not provide. The controls, the numbers and the description below still work.",
};

/** The name of a formula box that scrolls sideways, for screen readers (see mathBoxes). */
export const FORMULA_REGION: Bilingual<string> = {
  pl: "Wzór (przewijany w bok)",
  en: "Formula (scrolls sideways)",
};
