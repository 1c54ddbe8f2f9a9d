/**
 * embed.html: one figure or one exercise for an instructor's iframe, with minimal chrome and
 * a link to the full lesson.
 *
 *   ?scene=ID&…      a figure, its state from the query (src/url/scene-params.ts)
 *   ?exercise=KIND&seed=N&…   one problem, with the instructor's rules (./exercise.ts)
 *   &theme=light|dark   the course page's theme; without it, the reader's system setting
 *
 * It tells the parent window what happens (./protocol.ts): its content's height, a figure's
 * state on every change, and every checked answer.
 */
import "katex/dist/katex.min.css";
import "../styles/base.css";
import "../ui/controls.css";
import "./embed.css";
import { type Bilingual, detectLang } from "../i18n/lang";
import { mountScenes } from "../scenes/mount";
import { isSceneId, SCENE_IDS } from "../scenes/registry";
import { SCENE_TITLES } from "../scenes/titles";
import { isTheme, THEMES } from "../ui/theme";
import { lessonPageUrl, lessonUrl, unknownLangMessage } from "../url/links";
import { readSceneParams } from "../url/scene-params";
import { MESSAGE, postHeightChanges, postToParent } from "./protocol";

const params = new URLSearchParams(location.search);
const lang = detectLang(location.search, navigator.languages);
document.documentElement.lang = lang;

const container = document.getElementById("embed-scene") as HTMLElement;
const messages = document.getElementById("embed-messages") as HTMLElement;
const title = document.getElementById("embed-title") as HTMLElement;
const lessonLink = document.getElementById("embed-lesson-link") as HTMLAnchorElement;

const TEXT: Bilingual<{
  lesson: string;
  show: string;
  hide: string;
  noExercise: string;
  noFigure: string;
  nothing: (scenes: string) => string;
  badTheme: (text: string, themes: string) => string;
}> = {
  pl: {
    noExercise: "Nie udało się wczytać zadania. Sprawdź połączenie i odśwież stronę.",
    noFigure: "Nie udało się wczytać ilustracji. Sprawdź połączenie i odśwież stronę.",
    lesson: "Otwórz całą lekcję o kwaternionach ↗",
    show: "Pokaż wzory",
    hide: "Ukryj wzory",
    nothing: (scenes) =>
      `Adres nie wskazuje ani ilustracji (parametr „scene”), ani zadania (parametry „exercise” i „seed”). Dostępne ilustracje: ${scenes}.`,
    badTheme: (text, themes) =>
      `Parametr „theme” może mieć wartość ${themes}; „${text}” do nich nie należy, więc kolory idą za ustawieniem systemu.`,
  },
  en: {
    noExercise: "The exercise could not be loaded. Check the connection and reload the page.",
    noFigure: "The figure could not be loaded. Check the connection and reload the page.",
    lesson: "Open the full quaternion lesson ↗",
    show: "Show formulas",
    hide: "Hide formulas",
    nothing: (scenes) =>
      `The address names neither a figure (the “scene” parameter) nor an exercise (the “exercise” and “seed” parameters). Available figures: ${scenes}.`,
    badTheme: (text, themes) =>
      `The “theme” parameter can be ${themes}; “${text}” is neither, so the colours follow the system setting.`,
  },
};
lessonLink.textContent = TEXT[lang].lesson;
lessonLink.href = lessonPageUrl(location.href, lang);

/** A message above the figure or exercise: plain text, never HTML. */
function showMessage(text: string): void {
  const line = document.createElement("p");
  line.className = "scene-error";
  line.textContent = text;
  messages.append(line);
}

const langProblem = unknownLangMessage(location.search, lang);
if (langProblem) showMessage(langProblem);

const themeText = params.get("theme");
// A valid theme= is shown by public/theme.js, before the first style; a bad one is said.
if (themeText !== null && !isTheme(themeText))
  showMessage(TEXT[lang].badTheme(themeText.slice(0, 24), THEMES.join(lang === "pl" ? " lub " : " or ")));

/**
 * "Show formulas": in a short frame (embed.css) a 3D figure's formulas fold away so that the
 * view and its controls fit; this button brings them back. Hidden in a tall frame, where
 * they always show.
 */
function addFormulasToggle(): void {
  const main = container.parentElement as HTMLElement;
  const toggle = document.createElement("button");
  toggle.type = "button";
  toggle.className = "embed-formulas fig-button";
  toggle.setAttribute("aria-expanded", "false");
  toggle.textContent = TEXT[lang].show;
  toggle.addEventListener("click", () => {
    const shown = main.dataset.formulas !== "shown";
    main.dataset.formulas = shown ? "shown" : "";
    toggle.setAttribute("aria-expanded", String(shown));
    toggle.textContent = shown ? TEXT[lang].hide : TEXT[lang].show;
  });
  container.after(toggle);
}

const scene = params.get("scene") ?? "";
/** Settles once the figure or the exercise is in place: the embed's height is posted from then. */
let inPlace: Promise<unknown> = Promise.resolve();
if (params.has("exercise")) {
  container.classList.remove("figure");
  inPlace = import("./exercise")
    .then(({ mountExerciseEmbed }) => mountExerciseEmbed({ container, title, lang, params, showMessage }))
    .catch(() => showMessage(TEXT[lang].noExercise));
} else if (isSceneId(scene)) {
  container.dataset.scene = scene;
  const announceState = (state: object): void => {
    lessonLink.href = lessonUrl(location.href, scene, state, lang);
    postToParent({ type: MESSAGE.state, scene, state });
  };
  const sceneTitle = SCENE_TITLES[lang][scene];
  document.title = `${sceneTitle} — Kwaterniony`;
  title.textContent = sceneTitle;
  const { patch, errors } = await readSceneParams(scene, params, lang);
  for (const error of errors) showMessage(error);
  const mounted = mountScenes(document, {
    lang,
    eager: true,
    initialState: () => patch,
    onStateChange: (_id, state) => announceState(state),
  });
  inPlace = mounted.ready
    .then(() => {
      const state = mounted.instance(scene)?.getState();
      if (state) announceState(state);
      if (container.querySelector(".fig-numbers")) addFormulasToggle();
    })
    .catch(() => showMessage(TEXT[lang].noFigure));
} else if (scene !== "") {
  // A mistyped id: the registry's own message names it and lists the figures.
  container.dataset.scene = scene;
  inPlace = mountScenes(document, { lang, eager: true }).ready;
} else {
  showMessage(TEXT[lang].nothing(SCENE_IDS.join(", ")));
}
postHeightChanges(document.body, inPlace);
