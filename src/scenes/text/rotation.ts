/** The words of the rotation figure (src/scenes/rotation.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";

export interface Text {
  sentence(p: string, angle: string, axis: string, result: string, inverse: boolean): string;
  axis: string;
  angle: string;
  vector: string;
  inverse: string;
  play: string;
  stepBack: string;
  stepForward: string;
  animation: string;
  shown(turned: string, total: string): string;
  dragHint: string;
  canvasLabel: string;
  legendAxis: string;
  legendP: string;
  legendResult(name: string): string;
  legendTrail: string;
  legendCircle: string;
  numbersHeading: string;
  /** Why the scalar of the left product matters, for each case. */
  notPure(first: string, scalar: string, closing: string): string;
  perpendicular(first: string, half: string, scalarFormula: string, closing: string): string;
  wholeTurn(angle: string, first: string, sandwich: string): string;
  zeroVector: string;
  tryP(p: string): string;
  result(name: string, v: string): string;
}

export const TEXT: Bilingual<Text> = {
  en: {
    sentence: (p, angle, axis, result, inverse) =>
      `${inverse ? "q⁻¹ p q: " : ""}p = ${p} rotated by ${angle}° about ${axis} gives ${result}`,
    axis: "Rotation axis v̂",
    angle: "Angle θ",
    vector: "Vector p",
    inverse: "Show the inverse rotation q⁻¹ p q (by −θ)",
    play: "▶ Play",
    stepBack: "◀ Step back",
    stepForward: "Step forward ▶",
    animation: "Animation",
    shown: (turned, total) => `Shown: ${turned}° of ${total}°`,
    dragHint: "Drag the tip of p to move it; drag anywhere else to turn the view.",
    canvasLabel:
      "3D view: the vector p, its rotation about the axis v̂ through the origin, and the arc it travels. The same numbers are written out below the picture.",
    legendAxis: "v̂, the rotation axis",
    legendP: "p, the vector being rotated",
    legendResult: (name) => `${name}, the rotated vector`,
    legendTrail: "the arc p travels",
    legendCircle: "the circle of p about the axis",
    numbersHeading: "The numbers of the rotation",
    notPure: (first, scalar, closing) =>
      `The scalar part of ${first} is ${scalar}, not 0: ${first} is not a pure quaternion, so it is not a vector. Multiplying by ${closing} on the right brings the scalar back to 0 and leaves the pure quaternion of the rotated vector.`,
    perpendicular: (first, half, scalarFormula, closing) =>
      `Here p is perpendicular to the axis, so ${first} happens to be pure, but it is p turned by only ${half}°. As soon as p has a part along the axis, ${first} gets the scalar part ${scalarFormula} ≠ 0 and is no vector at all; multiplying by ${closing} on the right cancels it and completes the turn.`,
    wholeTurn: (angle, first, sandwich) =>
      `For θ = ${angle}° the quaternion q is ±1, so ${first} = ±p is already pure and ${sandwich} = p. At any other angle ${first} has a scalar part unless p is perpendicular to the axis.`,
    zeroVector: "p is the zero vector, so every product here is 0.",
    tryP: (p) => `Try p = ${p}`,
    result: (name, v) => `${name} holds the rotated vector ${v}.`,
  },
  pl: {
    sentence: (p, angle, axis, result, inverse) =>
      `${inverse ? "q⁻¹ p q: " : ""}p = ${p} obrócony o ${angle}° wokół osi ${axis} daje ${result}`,
    axis: "Oś obrotu v̂",
    angle: "Kąt θ",
    vector: "Wektor p",
    inverse: "Pokaż obrót odwrotny q⁻¹ p q (o −θ)",
    play: "▶ Odtwórz",
    stepBack: "◀ Krok wstecz",
    stepForward: "Krok naprzód ▶",
    animation: "Animacja",
    shown: (turned, total) => `Pokazano: ${turned}° z ${total}°`,
    dragHint: "Przeciągnij grot wektora p, aby go przesunąć; przeciągnij w innym miejscu, aby obrócić widok.",
    canvasLabel:
      "Widok 3D: wektor p, jego obrót wokół osi v̂ przechodzącej przez początek układu i łuk, który zakreśla. Te same liczby są wypisane pod ilustracją.",
    legendAxis: "v̂, oś obrotu",
    legendP: "p, obracany wektor",
    legendResult: (name) => `${name}, wektor po obrocie`,
    legendTrail: "łuk zakreślany przez p",
    legendCircle: "okrąg, po którym p obiega oś",
    numbersHeading: "Liczby obrotu",
    notPure: (first, scalar, closing) =>
      `Część skalarna ${first} wynosi ${scalar}, a nie 0: ${first} nie jest czystym kwaternionem, więc nie jest wektorem. Pomnożenie z prawej strony przez ${closing} sprowadza część skalarną z powrotem do 0 i zostawia czysty kwaternion obróconego wektora.`,
    perpendicular: (first, half, scalarFormula, closing) =>
      `Tutaj p jest prostopadły do osi, więc ${first} przypadkiem jest czystym kwaternionem, ale to p obrócony tylko o ${half}°. Gdy tylko p ma składową wzdłuż osi, ${first} ma część skalarną ${scalarFormula} ≠ 0 i wcale nie jest wektorem; pomnożenie z prawej strony przez ${closing} ją znosi i dopełnia obrót.`,
    wholeTurn: (angle, first, sandwich) =>
      `Dla θ = ${angle}° kwaternion q jest równy ±1, więc ${first} = ±p jest już czysty, a ${sandwich} = p. Przy każdym innym kącie ${first} ma część skalarną, chyba że p jest prostopadły do osi.`,
    zeroVector: "p jest wektorem zerowym, więc każdy iloczyn jest tu równy 0.",
    tryP: (p) => `Wypróbuj p = ${p}`,
    result: (name, v) => `${name} przechowuje obrócony wektor ${v}.`,
  },
};
