/** The words of the interpolation figure (src/scenes/interpolation.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";

export interface Text {
  canvasLabel: string;
  captions: [string, string];
  legendPath: string;
  legendTicks: string;
  from: string;
  to: string;
  eulerAngle(n: number, axis: string): string;
  t: string;
  play: string;
  numbersHeading: string;
  /** How far each turns in all (degrees), and the angles' fastest eighth over their slowest. */
  comparison(anglesTurn: string, slerpTurn: string, anglesSpeed: string | undefined): string;
  same: string;
  /** One angle alone changes by more than 180°: one fixed axis, but the long way round. */
  longWay(anglesTurn: string, slerpTurn: string): string;
  /** When the angles' way is slerp's (one angle changes, or two about a fixed axis). */
  coincide(turn: string): string;
  sentence(from: string, to: string, t: string, anglesLength: string, slerpLength: string): string;
}

export const TEXT: Bilingual<Text> = {
  en: {
    canvasLabel:
      "3D view, two halves: on the left the airplane turned by interpolating its three Euler angles (ZYX), on the right by slerp between the same two orientations. Each half draws the path of the nose, with a dot every eighth of the way.",
    captions: ["Euler angles interpolated", "slerp"],
    legendPath: "the path of the nose",
    legendTicks: "dots: the nose every eighth of t",
    from: "Orientation A (ZYX)",
    to: "Orientation B (ZYX)",
    eulerAngle: (n, axis) => `${["α", "β", "γ"][n]} about ${axis} (°)`,
    t: "t",
    play: "▶ Play from A to B",
    numbersHeading: "The two paths of the nose",
    comparison: (anglesTurn, slerpTurn, anglesSpeed) =>
      `Interpolating the angles, the airplane turns through ${anglesTurn}° in all, about an axis that keeps changing${anglesSpeed ? `, and its fastest eighth turns ${anglesSpeed} times as far as its slowest` : ""}. Slerp turns through ${slerpTurn}°, the least any path from A to B can, about one axis at a constant speed: its path is a great-circle arc on the sphere of unit quaternions.`,
    same: "The two orientations are the same: there is nothing to interpolate.",
    longWay: (anglesTurn, slerpTurn) =>
      `Only one angle changes, so the airplane turns about one fixed axis at a constant speed, but the long way round: ${anglesTurn}° in all. Slerp turns it the other way about the same axis, through ${slerpTurn}°, the least any path from A to B can.`,
    coincide: (turn) =>
      `Here the two ways are the same: the angles turn the airplane about one fixed axis, by ${turn}°, at a constant speed, exactly as slerp does. Change a second angle to see them part.`,
    sentence: (from, to, t, anglesTurn, slerpTurn) =>
      `From ${from} to ${to}, shown at t = ${t}: interpolating the angles turns the airplane through ${anglesTurn}° in all, slerp through ${slerpTurn}°.`,
  },
  pl: {
    canvasLabel:
      "Widok 3D w dwóch połowach: po lewej samolot obracany przez interpolację trzech kątów Eulera (ZYX), po prawej przez slerp między tymi samymi dwiema orientacjami. Każda połowa rysuje drogę dziobu, z kropką co ósmą część drogi.",
    captions: ["interpolacja kątów Eulera", "slerp"],
    legendPath: "droga dziobu",
    legendTicks: "kropki: położenie dziobu co 1/8 zakresu t",
    from: "Orientacja A (ZYX)",
    to: "Orientacja B (ZYX)",
    eulerAngle: (n, axis) => `${["α", "β", "γ"][n]} wokół ${axis} (°)`,
    t: "t",
    play: "▶ Odtwórz od A do B",
    numbersHeading: "Dwie drogi dziobu",
    comparison: (anglesTurn, slerpTurn, anglesSpeed) =>
      `Przy interpolacji kątów samolot obraca się łącznie o ${anglesTurn}°, wokół osi, która ciągle się zmienia${anglesSpeed ? `, a w najszybszej ósmej części drogi obraca się ${anglesSpeed} ${/^(\d+|∞)$/.test(anglesSpeed) ? "razy" : "raza"} dalej niż w najwolniejszej` : ""}. Slerp obraca go o ${slerpTurn}°, najmniej, jak się da na drodze od A do B, wokół jednej osi ze stałą prędkością: jego droga to łuk koła wielkiego na sferze kwaternionów jednostkowych.`,
    same: "Obie orientacje są takie same: nie ma czego interpolować.",
    longWay: (anglesTurn, slerpTurn) =>
      `Zmienia się tylko jeden kąt, więc samolot obraca się wokół jednej nieruchomej osi ze stałą prędkością, ale dłuższą drogą: łącznie o ${anglesTurn}°. Slerp obraca go w drugą stronę wokół tej samej osi, o ${slerpTurn}°, najmniej, jak się da na drodze od A do B.`,
    coincide: (turn) =>
      `Tutaj obie drogi są takie same: kąty obracają samolot wokół jednej nieruchomej osi, o ${turn}°, ze stałą prędkością, dokładnie jak slerp. Zmień drugi kąt, aby zobaczyć, jak się rozchodzą.`,
    sentence: (from, to, t, anglesTurn, slerpTurn) =>
      `Od ${from} do ${to}, pokazane dla t = ${t}: przy interpolacji kątów samolot obraca się łącznie o ${anglesTurn}°, przy slerpie o ${slerpTurn}°.`,
  },
};
