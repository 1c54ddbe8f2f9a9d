/**
 * Colours shared by every figure, from the Okabe–Ito palette, which stays distinguishable
 * with the common kinds of colour blindness. Colour is never the only cue: axes also carry
 * x/y/z labels and the legend names each colour.
 *
 * Each colour has a light and a dark page's value (src/ui/theme.ts). The hues keep their
 * meaning in both; what changes is the ink-like colours (the rotation axis, ticks, guides),
 * which would vanish on a dark page. (Text colours are CSS variables, in base.css.) A figure
 * reads the palette when it is made; the page makes its figures again when the theme changes
 * (src/scenes/mount.ts).
 */
import { currentTheme, type Theme } from "../ui/theme";

const COLOURS = {
  axisX: ["#d55e00", "#d55e00"], // vermillion
  axisY: ["#009e73", "#009e73"], // bluish green
  axisZ: ["#0072b2", "#3b98d8"], // blue (lighter on dark, for 4:1 against the page)
  vector: ["#e69f00", "#e69f00"], // orange: the vector p; the path of the airplane's (orange) nose
  result: ["#cc79a7", "#cc79a7"], // reddish purple: the rotated vector (and the right wing)
  rotationAxis: ["#333333", "#d3d7dc"], // the axis v̂
  first: ["#56b4e9", "#56b4e9"], // sky blue: the rotation applied first
  second: ["#f0e442", "#f0e442"], // yellow: the rotation applied second
  ink: ["#1b1f24", "#e4e7eb"], // marks drawn like text: ticks, the target b, a locked ring
  guide: ["#6b6b6b", "#9aa3ad"], // a guide line: p's circle about the axis
  muted: ["#5f6870", "#a3acb7"], // what a figure starts from: a, slerp's ends
  faint: ["#7b848d", "#8f99a4"], // a wrong result, shown for comparison
  before: ["#555555", "#b5bcc5"], // the matrix figure's shape before the matrix
  lost: ["#b00020", "#ff6b6b"], // red: the turn a gimbal has lost (the text calls it red)
} as const satisfies Record<string, readonly [string, string]>;

export type Colour = keyof typeof COLOURS;

const THEME_INDEX: Record<Theme, 0 | 1> = { light: 0, dark: 1 };

/** The palette of the theme shown now: each read gives the current theme's colour. */
export const PALETTE = Object.defineProperties(
  {},
  Object.fromEntries(
    Object.entries(COLOURS).map(([name, pair]) => [
      name,
      { enumerable: true, get: () => pair[THEME_INDEX[currentTheme()]] },
    ]),
  ),
) as { readonly [name in Colour]: string };

/**
 * A palette colour as CSS that follows the theme, `light-dark(light, dark)`, for what sits
 * beside a figure in the page (legend swatches): printed, or after a change of theme, it
 * matches the page. Any other colour is returned as it is.
 */
export function cssColour(colour: string): string {
  const pair = Object.values(COLOURS).find((values) => (values as readonly string[]).includes(colour));
  return pair ? `light-dark(${pair[0]}, ${pair[1]})` : colour;
}

/** Both themes' values of a colour (tests, and text that must hold in either). */
export function colourIn(name: Colour, theme: Theme): string {
  return COLOURS[name][THEME_INDEX[theme]];
}

/** The same colours as numbers, for three.js materials. */
export function hex(colour: string): number {
  return Number.parseInt(colour.slice(1), 16);
}
