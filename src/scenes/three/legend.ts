/**
 * The HTML key under a 3D figure: a swatch and a visible name for each colour, so no one has
 * to tell vermillion from green to know which arrow is x. Swatches show the line style too
 * (solid, faint, dashed), the second cue besides colour.
 */
import type { Bilingual, Lang } from "../../i18n/lang";
import { el } from "../../ui/dom";
import { cssColour } from "../palette";
import { axisColours } from "./helpers";

export interface LegendItem {
  colour: string;
  /** Visible text, e.g. "x axis" or "p, the vector being rotated". */
  label: string;
  /** How the thing is drawn; "faint" for before-states, "dashed" for guides. */
  style?: "solid" | "faint" | "dashed";
}

export function createLegend(items: readonly LegendItem[]): HTMLUListElement {
  const list = el("ul", { class: "three-legend" });
  for (const item of items) {
    const swatch = el("span", { class: `three-legend-swatch three-legend-${item.style ?? "solid"}` });
    swatch.style.setProperty("--swatch", cssColour(item.colour));
    swatch.setAttribute("aria-hidden", "true");
    list.append(el("li", {}, swatch, item.label));
  }
  return list;
}

const AXIS_NAMES: Bilingual<readonly [string, string, string]> = {
  en: ["x axis", "y axis", "z axis"],
  pl: ["oś x", "oś y", "oś z"],
};

/** Legend items for the axes drawn by `Axes`. */
export function axisLegendItems(lang: Lang): LegendItem[] {
  return axisColours().map((colour, n) => ({ colour, label: AXIS_NAMES[lang][n] }));
}
