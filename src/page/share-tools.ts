/**
 * What the lesson adds so that it can be handed out: under each figure and each exercise,
 * "Embed code" (an iframe with the figure's current state, or the exercise's current problem)
 * and, for figures, "Link to this view"; under the Contents, "Print with the figures". The
 * lesson page adds these, not the scenes or the exercises: neither knows it sits in a lesson.
 */

import type { KindId } from "../exercises/kinds";
import type { Bilingual, Lang } from "../i18n/lang";
import type { SceneId } from "../scenes/registry";
import { createCopier } from "../ui/copy";
import { button, el, setAvailable } from "../ui/dom";
import "./share-tools.css";

const TEXT: Bilingual<{
  embed: string;
  link: string;
  figure: string;
  exercise: string;
  print: string;
  printing: string;
  printHint: string;
}> = {
  pl: {
    embed: "Kod do osadzenia (iframe)",
    link: "Link do tego widoku",
    figure: "Udostępnij ilustrację",
    exercise: "Udostępnij zadanie",
    print: "Drukuj z ilustracjami",
    printing: "Wczytuję wszystkie ilustracje do druku…",
    printHint: "Zwykłe drukowanie obejmuje tylko ilustracje, do których już przewinięto.",
  },
  en: {
    embed: "Embed code (iframe)",
    link: "Link to this view",
    figure: "Share this figure",
    exercise: "Share this exercise",
    print: "Print with the figures",
    printing: "Loading every figure for printing…",
    printHint: "The browser's own Print includes only the figures already scrolled to.",
  },
};

/**
 * The URL layer, the figures' titles and the embed code, loaded on the first press: the lesson's first view
 * carries no code for writing addresses (the clipboard accepts a write for a few seconds after
 * the press, long enough for a chunk that is usually already cached by then).
 */
function loadLinks() {
  return Promise.all([import("../url/links"), import("../scenes/titles"), import("../embed/snippet")]).then(
    ([links, titles, snippet]) => ({ links, titles, snippet }),
  );
}

function shareRow(
  label: string,
  lang: Lang,
  buttons: (copy: (text: string) => void) => HTMLElement[],
): HTMLElement {
  const copier = createCopier(lang);
  return el(
    "div",
    { class: "share-tools", role: "group", "aria-label": label },
    ...buttons((text) => copier.copy(text)),
    ...copier.elements,
  );
}

export function addFigureTools(
  figure: HTMLElement,
  scene: SceneId,
  lang: Lang,
  currentState: () => object | undefined,
): HTMLElement {
  const t = TEXT[lang];
  const tools = shareRow(t.figure, lang, (copy) => [
    button(
      t.embed,
      () =>
        void loadLinks().then(({ links, titles, snippet }) =>
          copy(
            snippet.iframeSnippet(
              links.embedUrl(links.siteRoot(), scene, currentState(), lang),
              titles.SCENE_TITLES[lang][scene],
            ),
          ),
        ),
    ),
    button(
      t.link,
      () =>
        void loadLinks().then(({ links }) =>
          copy(links.lessonUrl(links.siteRoot(), scene, currentState(), lang)),
        ),
    ),
  ]);
  // At the foot of the lesson's <figure>, under the caption; beside the figure elsewhere.
  const frame = figure.closest("figure");
  if (frame) frame.append(tools);
  else figure.after(tools);
  return tools;
}

/** For the exercises' `tools` option: "Embed code" for the problem the exercise shows now. */
export function exerciseTools(lang: Lang): (kind: KindId, seed: () => number, title: string) => HTMLElement {
  const t = TEXT[lang];
  return (kind, seed, title) =>
    shareRow(t.exercise, lang, (copy) => [
      button(
        t.embed,
        () =>
          void loadLinks().then(({ links, snippet }) =>
            copy(snippet.iframeSnippet(links.exerciseEmbedUrl(links.siteRoot(), kind, seed(), lang), title)),
          ),
      ),
    ]);
}

/**
 * "Print with the figures", appended to `place`. The browser's own Print shows a picture only
 * of the figures already scrolled to: the others have not loaded, and a print cannot wait for
 * them. This loads every figure first (`mountAll`), then opens the print dialog, where each 3D
 * view prints as a picture of its state (ThreeView.printStill).
 */
export function addPrintButton(place: HTMLElement, lang: Lang, mountAll: () => Promise<void>): void {
  const t = TEXT[lang];
  const status = el("span", { class: "copy-status", role: "status" });
  const press = button(t.print, () => {
    setAvailable(press, false);
    status.textContent = t.printing;
    void mountAll()
      // Two frames: the figures just made are laid out and sized before their pictures are taken.
      .then(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))))
      .then(() => {
        setAvailable(press, true);
        status.textContent = "";
        window.print();
      });
  });
  place.append(
    el(
      "div",
      { class: "share-tools print-tools" },
      press,
      el("span", { class: "print-hint" }, t.printHint),
      status,
    ),
  );
}
