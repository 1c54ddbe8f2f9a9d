/**
 * Colours shared by every figure, from the Okabe–Ito palette, which stays distinguishable
 * with the common kinds of colour blindness. Colour is never the only cue: axes also carry
 * x/y/z labels and the legend names each colour.
 */
export const PALETTE = {
  axisX: "#d55e00", // vermillion
  axisY: "#009e73", // bluish green
  axisZ: "#0072b2", // blue
  vector: "#e69f00", // orange: the vector p
  result: "#cc79a7", // reddish purple: the rotated vector
  rotationAxis: "#333333", // the axis v̂
  first: "#56b4e9", // sky blue: the rotation applied first
  second: "#f0e442", // yellow: the rotation applied second
} as const;

/** The same colours as numbers, for three.js materials. */
export function hex(colour: string): number {
  return Number.parseInt(colour.slice(1), 16);
}
