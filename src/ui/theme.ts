/**
 * Light or dark. A page follows the reader's system setting (prefers-color-scheme) unless a
 * theme is chosen: the lesson's switch, stored for the next visit, or an embed's `theme=`.
 * The choice is `data-theme` on <html>, which base.css reads (each colour is a light-dark()
 * pair) and so do the figures' palettes (src/scenes/palette.ts), whose colours live in
 * WebGL and cannot follow CSS on their own.
 *
 * A chosen theme is set before the page's first style, by public/theme.js, a classic script
 * in the <head> of the embed, the worksheet and the language pages (the address's theme= on
 * embeds, the stored choice elsewhere); this module only changes it, by the lesson's switch. Set later, by a module, it is a change of theme on a page already styled,
 * and Chromium can leave elements styled in the old theme for a while: a dark embed on a
 * light system drew some loads' figures in the light theme's ink on the dark page for up to
 * a second and a half (docs/PERFORMANCE.md, eighth session). That script cannot import, so
 * it spells out the key and the values; tests/styles/theme.test.ts keeps them equal.
 */
export type Theme = "light" | "dark";

export const THEMES: readonly Theme[] = ["light", "dark"];

/** Where the lesson keeps the reader's choice. */
export const CHOSEN_THEME_KEY = "kwaterniony:theme";

const DARK_QUERY = "(prefers-color-scheme: dark)";

export function isTheme(value: unknown): value is Theme {
  return value === "light" || value === "dark";
}

/** The theme the page shows now. */
export function currentTheme(): Theme {
  if (typeof document === "undefined") return "light";
  const chosen = document.documentElement.dataset.theme;
  if (isTheme(chosen)) return chosen;
  return typeof matchMedia === "function" && matchMedia(DARK_QUERY).matches ? "dark" : "light";
}

/** Shows `theme`, or the system's with undefined. */
export function showTheme(theme: Theme | undefined): void {
  if (theme) document.documentElement.dataset.theme = theme;
  else delete document.documentElement.dataset.theme;
}

/** Calls `listener` whenever the theme shown changes (a choice, or the system's setting). */
export function onThemeChange(listener: (theme: Theme) => void): () => void {
  let shown = currentTheme();
  const check = (): void => {
    const now = currentTheme();
    if (now === shown) return;
    shown = now;
    listener(now);
  };
  const system = typeof matchMedia === "function" ? matchMedia(DARK_QUERY) : undefined;
  system?.addEventListener("change", check);
  const chosen = new MutationObserver(check);
  chosen.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme"] });
  return () => {
    system?.removeEventListener("change", check);
    chosen.disconnect();
  };
}
