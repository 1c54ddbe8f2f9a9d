/**
 * The lesson's light/dark switch, beside the language switch: a toggle button, pressed while
 * the page is dark. Until the reader presses it the page follows the system setting; the
 * choice is kept for the next visit (and the other language's page), when storage allows.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { rememberChoice } from "../ui/choice";
import { el } from "../ui/dom";
import { CHOSEN_THEME_KEY, currentTheme, onThemeChange, showTheme, type Theme } from "../ui/theme";

const LABEL: Bilingual<string> = { pl: "Ciemny motyw", en: "Dark theme" };

export function addThemeSwitch(header: HTMLElement, lang: Lang): HTMLButtonElement {
  // The name is the label's words, so it stays when phones show the mark alone (lesson.css).
  const toggle = el(
    "button",
    { type: "button", class: "lesson-theme", "aria-label": LABEL[lang] },
    el("span", { "aria-hidden": "true" }, "◐"),
    el("span", { class: "lesson-theme-label", "aria-hidden": "true" }, LABEL[lang]),
  );
  const show = (): void => toggle.setAttribute("aria-pressed", String(currentTheme() === "dark"));
  toggle.addEventListener("click", () => {
    const next: Theme = currentTheme() === "dark" ? "light" : "dark";
    showTheme(next);
    rememberChoice(CHOSEN_THEME_KEY, next);
  });
  onThemeChange(show);
  show();
  header.append(toggle);
  return toggle;
}
