/**
 * embed.html?scene=ID&…: one figure for an instructor's iframe, with minimal chrome, its
 * state from the query, a link to the full lesson at that figure, and a message to the
 * parent window on every change so a course page can react.
 */
import "katex/dist/katex.min.css";
import "../styles/base.css";
import "../ui/controls.css";
import "./embed.css";
import { type Bilingual, detectLang } from "../i18n/lang";
import { mountScenes } from "../scenes/mount";
import { isSceneId } from "../scenes/registry";
import { SCENE_TITLES } from "../scenes/titles";
import { lessonUrl } from "../url/links";
import { readSceneParams } from "../url/scene-params";

const params = new URLSearchParams(location.search);
const lang = detectLang(location.search, navigator.languages);
document.documentElement.lang = lang;

const container = document.getElementById("embed-scene") as HTMLElement;
const messages = document.getElementById("embed-messages") as HTMLElement;
const lessonLink = document.getElementById("embed-lesson-link") as HTMLAnchorElement;
const scene = params.get("scene") ?? "";
container.dataset.scene = scene;

const LESSON_LINK: Bilingual<string> = {
  pl: "Otwórz całą lekcję o kwaternionach ↗",
  en: "Open the full quaternion lesson ↗",
};
lessonLink.textContent = LESSON_LINK[lang];

function announceState(state: object): void {
  if (!isSceneId(scene)) return;
  lessonLink.href = lessonUrl(location.href, scene, state, lang);
  if (window.parent !== window) {
    window.parent.postMessage({ type: "quaternion-explainer:state", scene, state }, "*");
  }
}

if (isSceneId(scene)) {
  const title = SCENE_TITLES[lang][scene];
  document.title = `${title} — Kwaterniony`;
  (document.getElementById("embed-title") as HTMLElement).textContent = title;
  const { patch, errors } = readSceneParams(scene, params, lang);
  for (const error of errors) {
    const line = document.createElement("p");
    line.className = "scene-error";
    line.textContent = error;
    messages.append(line);
  }
  const mounted = mountScenes(document, {
    lang,
    eager: true,
    initialState: () => patch,
    onStateChange: (_id, state) => announceState(state),
  });
  mounted.ready.then(() => {
    const state = mounted.instance(scene)?.getState();
    if (state) announceState(state);
  });
} else {
  lessonLink.href = new URL("index.html", location.href).toString();
  mountScenes(document, { lang, eager: true });
}
