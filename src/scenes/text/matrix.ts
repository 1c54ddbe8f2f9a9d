/** The words of the matrix figure (src/scenes/matrix.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";

export interface Text {
  sentence(angle: string, axis: string, columns: [string, string, string], p: string, rp: string): string;
  disagree(sandwich: string): string;
  axis: string;
  angle: string;
  vector: string;
  dragHint: string;
  canvasLabel: string;
  legendColumn(n: number, basis: string): string;
  legendBefore: string;
  legendAxis: string;
  legendP: string;
  legendRp: string;
  numbersHeading: string;
  columnsHeading: string;
  columnNote(basis: string, v: string): string;
  agree(difference: string): string;
  agreeExactly: string;
  differ(difference: string): string;
}

export const BASIS = ["i", "j", "k"] as const;

export const TEXT: Bilingual<Text> = {
  en: {
    sentence: (angle, axis, [ri, rj, rk], p, rp) =>
      `R for ${angle}° about ${axis} has the columns R·i = ${ri}, R·j = ${rj}, R·k = ${rk}; R·p = ${rp} for p = ${p}, the same as q p q⁻¹`,
    disagree: (sandwich) => `, but q p q⁻¹ gives ${sandwich}`,
    axis: "Rotation axis v̂",
    angle: "Angle θ",
    vector: "Vector p",
    dragHint: "Drag the tip of p to move it; drag anywhere else to turn the view.",
    canvasLabel:
      "3D view: the basis vectors i, j, k faint, their images R·i, R·j, R·k (the columns of R), the rotation axis v̂, and the vectors p and R·p. The same numbers are written out below the picture.",
    legendColumn: (n, basis) => `${basis} → R·${basis}, column ${n} of R`,
    legendBefore: "faint: i, j, k before the rotation",
    legendAxis: "v̂, the rotation axis",
    legendP: "p",
    legendRp: "R·p = q p q⁻¹",
    numbersHeading: "The numbers of the matrix",
    columnsHeading: "The columns of R are where i, j and k go:",
    columnNote: (basis, v) => `R·${basis} = ${v}`,
    agree: (difference) =>
      `✓ R·p and q p q⁻¹ are the same vector: they differ by at most ${difference}, which is rounding.`,
    agreeExactly: "✓ R·p and q p q⁻¹ are exactly the same vector.",
    differ: (difference) => `✗ R·p and q p q⁻¹ differ by ${difference}.`,
  },
  pl: {
    sentence: (angle, axis, [ri, rj, rk], p, rp) =>
      `Macierz obrotu R dla obrotu o ${angle}° wokół osi ${axis} ma kolumny R·i = ${ri}, R·j = ${rj}, R·k = ${rk}; R·p = ${rp} dla p = ${p}, tak samo jak q p q⁻¹`,
    disagree: (sandwich) => `, ale q p q⁻¹ daje ${sandwich}`,
    axis: "Oś obrotu v̂",
    angle: "Kąt θ",
    vector: "Wektor p",
    dragHint: "Przeciągnij grot wektora p, aby go przesunąć; przeciągnij w innym miejscu, aby obrócić widok.",
    canvasLabel:
      "Widok 3D: blade wektory bazy i, j, k, ich obrazy R·i, R·j, R·k (kolumny macierzy R), oś obrotu v̂ oraz wektory p i R·p. Te same liczby są wypisane pod ilustracją.",
    legendColumn: (n, basis) => `${basis} → R·${basis}, kolumna ${n} macierzy R`,
    legendBefore: "blade: i, j, k przed obrotem",
    legendAxis: "v̂, oś obrotu",
    legendP: "p",
    legendRp: "R·p = q p q⁻¹",
    numbersHeading: "Liczby macierzy obrotu",
    columnsHeading: "Kolumny macierzy R to obrazy wektorów i, j oraz k:",
    columnNote: (basis, v) => `R·${basis} = ${v}`,
    agree: (difference) =>
      `✓ R·p i q p q⁻¹ to ten sam wektor: różnią się co najwyżej o ${difference}, czyli tylko zaokrągleniem.`,
    agreeExactly: "✓ R·p i q p q⁻¹ to dokładnie ten sam wektor.",
    differ: (difference) => `✗ R·p i q p q⁻¹ różnią się o ${difference}.`,
  },
};
