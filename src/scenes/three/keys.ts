/**
 * Keyboard control of a figure's animation, wherever the focus is inside the figure (a
 * button, a slider, the picture) except in a field that takes typed text:
 *   K or P — play; while it plays, pause; while paused, go on;
 *   . and , — one step forward or back, where the figure has steps.
 * The scene marks its buttons with `data-action="play" | "step-forward" | "step-back"`;
 * the keys press those buttons, so a key does exactly what the button does.
 */
import type { Bilingual, Lang } from "../../i18n/lang";
import { el, isAvailable } from "../../ui/dom";
import type { ThreeView } from "./view";

const HINT: Bilingual<{ steps: string; play: string }> = {
  en: {
    play: "Keys: K plays, pauses and resumes.",
    steps: "Keys: K plays, pauses and resumes; full stop (.) steps forward, comma (,) steps back.",
  },
  pl: {
    play: "Klawisze: K odtwarza, wstrzymuje i wznawia.",
    steps:
      "Klawisze: K odtwarza, wstrzymuje i wznawia; kropka (.) to krok naprzód, przecinek (,) – krok wstecz.",
  },
};

const TYPING = new Set(["text", "number", "search", "email", "url", "tel", "password"]);

function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && TYPING.has(target.type);
}

export function bindAnimationKeys(container: HTMLElement, view: ThreeView, lang: Lang): () => void {
  const press = (action: string): boolean => {
    const button = container.querySelector<HTMLButtonElement>(`button[data-action="${action}"]`);
    if (!button || !isAvailable(button)) return false;
    button.click();
    return true;
  };
  const onKey = (event: KeyboardEvent): void => {
    if (event.ctrlKey || event.metaKey || event.altKey || isTyping(event.target)) return;
    const key = event.key.toLowerCase();
    let handled = false;
    if (key === "k" || key === "p") {
      if (view.animating) {
        view.togglePause();
        handled = true;
      } else {
        handled = press("play");
      }
    } else if (key === ".") {
      handled = press("step-forward");
    } else if (key === ",") {
      handled = press("step-back");
    }
    if (handled) event.preventDefault();
  };
  container.addEventListener("keydown", onKey);
  const play = container.querySelector<HTMLElement>('button[data-action="play"]');
  if (play) {
    play.setAttribute("aria-keyshortcuts", "K");
    // Said once, under the buttons, so the keys are found without a manual.
    const steps = container.querySelector('[data-action="step-forward"]') !== null;
    play.parentElement?.after(el("p", { class: "key-hint" }, steps ? HINT[lang].steps : HINT[lang].play));
  }
  return () => container.removeEventListener("keydown", onKey);
}
