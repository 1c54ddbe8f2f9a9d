/**
 * Under each figure of the lesson: "copy embed code" and "copy link", both with the figure's
 * current state. The lesson page adds these, not the scenes: a scene never knows it sits in a
 * lesson. Where the clipboard is refused (no permission, an insecure origin) the text is shown
 * selected in a read-only box instead, so it can be copied by hand.
 */

import type { Bilingual, Lang } from "../i18n/lang";
import type { SceneId } from "../scenes/registry";
import { button, el } from "../ui/dom";
import "./figure-tools.css";

const TEXT: Bilingual<{ embed: string; link: string; copied: string; copyByHand: string; label: string }> = {
  pl: {
    embed: "Kod do osadzenia (iframe)",
    link: "Link do tego widoku",
    copied: "Skopiowano do schowka.",
    copyByHand: "Skopiuj ręcznie (zaznaczono):",
    label: "Udostępnij ilustrację",
  },
  en: {
    embed: "Embed code (iframe)",
    link: "Link to this view",
    copied: "Copied to the clipboard.",
    copyByHand: "Copy it by hand (selected):",
    label: "Share this figure",
  },
};

/**
 * The URL layer and the figures' titles, loaded on the first press: the lesson's first view
 * carries no code for writing addresses (the clipboard accepts a write for a few seconds after
 * the press, long enough for a chunk that is usually already cached by then).
 */
function loadLinks() {
  return Promise.all([import("../url/links"), import("../scenes/titles")]).then(([links, titles]) => ({
    links,
    titles,
  }));
}

export function addFigureTools(
  figure: HTMLElement,
  scene: SceneId,
  lang: Lang,
  currentState: () => object | undefined,
): HTMLElement {
  const t = TEXT[lang];
  const status = el("p", { class: "figure-tools-status", role: "status" });
  const manual = el("textarea", {
    class: "figure-tools-manual",
    readonly: "",
    rows: "3",
    "aria-label": t.copyByHand,
  });
  manual.hidden = true;

  const copy = (text: string): void => {
    const fallback = (): void => {
      status.textContent = t.copyByHand;
      manual.value = text;
      manual.hidden = false;
      manual.focus();
      manual.select();
    };
    manual.hidden = true;
    if (!navigator.clipboard?.writeText) {
      fallback();
      return;
    }
    navigator.clipboard.writeText(text).then(() => {
      status.textContent = t.copied;
    }, fallback);
  };

  const tools = el(
    "div",
    { class: "figure-tools", role: "group", "aria-label": t.label },
    button(
      t.embed,
      () =>
        void loadLinks().then(({ links, titles }) =>
          copy(
            links.iframeSnippet(
              links.embedUrl(location.href, scene, currentState(), lang),
              titles.SCENE_TITLES[lang][scene],
            ),
          ),
        ),
    ),
    button(
      t.link,
      () =>
        void loadLinks().then(({ links }) =>
          copy(links.lessonUrl(location.href, scene, currentState(), lang)),
        ),
    ),
    status,
    manual,
  );
  // At the foot of the lesson's <figure>, under the caption; beside the figure elsewhere.
  const frame = figure.closest("figure");
  if (frame) frame.append(tools);
  else figure.after(tools);
  return tools;
}
