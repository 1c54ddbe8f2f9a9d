/** The words of the between figure (src/scenes/between.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";

export interface Text {
  canvasLabel: string;
  legendFrom: string;
  legendTo: string;
  legendAxis: string;
  legendArc: string;
  target: string;
  dragHint: string;
  opposite: string;
  numbersHeading: string;
  /** The turn from a to b: its angle and axis. */
  turn(angle: string, axis: string): string;
  same: string;
  oppositeNote(axis: string): string;
  sentence(target: string, angle: string, axis: string, q: string): string;
}

export const TEXT: Bilingual<Text> = {
  en: {
    canvasLabel:
      "3D view: the airplane's nose at rest along a = (1, 0, 0), the target direction b, and the airplane turned by the shortest rotation from a to b, with its axis a × b and the arc the nose travels. The same numbers are written out below.",
    legendFrom: "a: the nose at rest",
    legendTo: "b: the target (drag its tip)",
    legendAxis: "the rotation axis: a\u00a0×\u00a0b, or one chosen when a\u00a0×\u00a0b\u00a0=\u00a00",
    legendArc: "the arc from a to b",
    target: "Target direction b",
    dragHint: "Drag the tip of b to move the target; drag anywhere else to turn the view.",
    opposite: "Point b straight back (−a)",
    numbersHeading: "The shortest rotation from a to b",
    turn: (angle, axis) => `The nose turns by ${angle}° about ${axis}, in the plane of a and b.`,
    same: "b points the same way as a: there is no rotation, q = 1.",
    oppositeNote: (axis) =>
      `b points straight back: a × b = 0, and every axis perpendicular to a gives a half turn onto b. No one of them is the shortest, so a choice is made: the module takes a × e for the coordinate axis e least aligned with a, here ${axis}.`,
    sentence: (target, angle, axis, q) =>
      `From a = (1, 0, 0) to b = ${target}: a turn by ${angle}° about ${axis}, q = ${q}.`,
  },
  pl: {
    canvasLabel:
      "Widok 3D: dziób samolotu w spoczynku wzdłuż a = (1, 0, 0), kierunek docelowy b i samolot obrócony najkrótszym obrotem od a do b, z jego osią a × b i łukiem, po którym idzie dziób. Te same liczby są wypisane poniżej.",
    legendFrom: "a: dziób w spoczynku",
    legendTo: "b: cel (przeciągnij jego grot)",
    legendAxis: "oś obrotu: a\u00a0×\u00a0b albo oś wybrana, gdy a\u00a0×\u00a0b\u00a0=\u00a00",
    legendArc: "łuk od a do b",
    target: "Kierunek docelowy b",
    dragHint:
      "Przeciągnij grot wektora b, aby przesunąć cel; przeciągnij w innym miejscu, aby obrócić widok.",
    opposite: "Skieruj b dokładnie do tyłu (−a)",
    numbersHeading: "Najkrótszy obrót od a do b",
    turn: (angle, axis) => `Dziób obraca się o ${angle}° wokół osi ${axis}, w płaszczyźnie a i b.`,
    same: "b wskazuje ten sam kierunek co a: obrotu nie ma, q = 1.",
    oppositeNote: (axis) =>
      `b wskazuje dokładnie do tyłu: a × b = 0, a każda oś prostopadła do a daje obrót o 180° na b. Żaden z tych obrotów nie jest krótszy od pozostałych, więc trzeba któryś wybrać: program bierze a × e dla osi układu e najmniej równoległej do a, tutaj ${axis}.`,
    sentence: (target, angle, axis, q) =>
      `Od a = (1, 0, 0) do b = ${target}: obrót o ${angle}° wokół osi ${axis}, q = ${q}.`,
  },
};
