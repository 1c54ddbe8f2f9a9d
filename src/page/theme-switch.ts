/**
 * The lesson's light/dark switch, beside the language switch: a toggle button, pressed while
 * the page is dark. Until the reader presses it the page follows the system setting; the
 * choice is kept for the next visit (and the other language's page), when storage allows.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { CHOSEN_THEME_KEY, currentTheme, isTheme, onThemeChange, showTheme, type Theme } from "../ui/theme";

const LABEL: Bilingual<string> = { pl: "Ciemny motyw", en: "Dark theme" };

/** The theme the reader chose on an earlier visit, if any. */
export function chosenTheme(): Theme | undefined {
  try {
    const stored = localStorage.getItem(CHOSEN_THEME_KEY);
    return isTheme(stored) ? stored : undefined;
  } catch {
    return undefined;
  }
}

export function addThemeSwitch(header: HTMLElement, lang: Lang): HTMLButtonElement {
  const toggle = document.createElement("button");
  toggle.type = "button";
  toggle.className = "lesson-theme";
  const mark = document.createElement("span");
  mark.setAttribute("aria-hidden", "true");
  mark.textContent = "◐";
  const label = document.createElement("span");
  label.className = "lesson-theme-label";
  label.textContent = LABEL[lang];
  toggle.append(mark, label);
  const show = (): void => toggle.setAttribute("aria-pressed", String(currentTheme() === "dark"));
  toggle.addEventListener("click", () => {
    const next: Theme = currentTheme() === "dark" ? "light" : "dark";
    showTheme(next);
    try {
      localStorage.setItem(CHOSEN_THEME_KEY, next);
    } catch {
      // Private mode without storage: the choice holds for this page only.
    }
  });
  onThemeChange(show);
  show();
  header.append(toggle);
  return toggle;
}
