/**
 * The lesson page. The text and formulas are already in index.html, rendered at build time
 * into one <template> per language; this picks the reader's language, shows it, and mounts
 * the figures as they come near the viewport. It is kept small on purpose: KaTeX and three.js
 * arrive with the figures, not before the first text.
 *
 * URL: `?lang=pl|en`, and `scene=ID` with that figure's parameters (see src/url/scene-params.ts)
 * for the figure the reader changed last, so a copied address restores the view. The address
 * is replaced, not pushed: changing a slider does not flood the history.
 */
import "katex/dist/katex.min.css";
import "./styles/base.css";
import "./styles/lesson.css";
import "./ui/controls.css";
import { type LazyExercises, mountExercisesWhenNear } from "./exercises/lazy";
import { detectLang, isLang, type Lang } from "./i18n/lang";
import { addFigureTools, exerciseTools } from "./page/share-tools";
import { type MountedScenes, mountScenes } from "./scenes/mount";
import { isSceneId, type SceneId } from "./scenes/registry";
import { markScrollable } from "./ui/dom";

const root = document.getElementById("lesson") as HTMLElement;
let mounted: MountedScenes | undefined;
let exercises: LazyExercises | undefined;

function template(lang: Lang): HTMLTemplateElement {
  return document.querySelector(`template[data-lang="${lang}"]`) as HTMLTemplateElement;
}

/**
 * The address for "this figure in this state", replacing the current history entry. The URL
 * layer is loaded with the first change, not with the first view (changes resolve in order).
 */
function rememberState(scene: SceneId, state: object, lang: Lang): void {
  void import("./url/links").then(({ sceneQuery }) => {
    const url = new URL(location.href);
    url.search = sceneQuery(scene, state, lang).toString();
    url.hash = `scene-${scene}`;
    history.replaceState(null, "", url);
  });
}

/** A URL parameter that could not be read: say so beside the figure it was meant for. */
function showParamErrors(scene: SceneId, errors: string[]): void {
  const figure = root.querySelector<HTMLElement>(`[data-scene="${scene}"]`);
  if (!figure || errors.length === 0) return;
  const box = document.createElement("div");
  box.setAttribute("role", "alert");
  for (const error of errors) {
    const line = document.createElement("p");
    line.className = "scene-error";
    line.textContent = error;
    box.append(line);
  }
  figure.before(box);
}

function show(
  lang: Lang,
  states: Map<SceneId, object>,
  exerciseParams: URLSearchParams,
  seeds?: ReadonlyMap<string, number>,
): void {
  const source = template(lang);
  mounted?.dispose();
  exercises?.dispose();
  root.replaceChildren(source.content.cloneNode(true));
  watchWideFormulas();
  document.documentElement.lang = lang;
  document.title = source.dataset.title ?? document.title;
  document
    .querySelector('meta[name="description"]')
    ?.setAttribute("content", source.dataset.description ?? "");
  const current = mountScenes(root, {
    lang,
    initialState: (id) => states.get(id),
    onStateChange: (id, state) => rememberState(id, state, lang),
  });
  mounted = current;
  exercises = mountExercisesWhenNear(root, lang, exerciseParams, {
    ...(seeds ? { seeds } : {}),
    tools: exerciseTools(lang),
  });
  for (const figure of root.querySelectorAll<HTMLElement>("[data-scene]")) {
    const id = figure.dataset.scene;
    if (isSceneId(id))
      addFigureTools(figure, id, lang, () => current.instance(id)?.getState() ?? states.get(id));
  }
}

let formulaSizes: ResizeObserver | undefined;

/**
 * A formula wider than its box scrolls inside it, with a scroll shadow (CSS); this gives it a
 * tab stop and a name too, so the keyboard can scroll it, whenever the page's width makes it
 * scroll, and takes them away when it fits again.
 */
function watchWideFormulas(): void {
  formulaSizes?.disconnect();
  if (typeof ResizeObserver === "undefined") return;
  const label = root.querySelector<HTMLElement>(".lesson")?.dataset.wideFormula ?? "";
  const boxes = [...root.querySelectorAll<HTMLElement>(".lesson-formula")];
  // Only a change of width can make a formula scroll or fit; the page grows in height all the
  // time as figures and exercises mount, and that must not walk a hundred boxes each time.
  let width = -1;
  formulaSizes = new ResizeObserver(([entry]) => {
    if (entry.contentRect.width === width) return;
    width = entry.contentRect.width;
    for (const box of boxes) markScrollable(box, label);
  });
  formulaSizes.observe(root);
}

/** Switches language in place, keeping every figure's state and the reader's place. */
function switchTo(lang: Lang): void {
  const states = new Map<SceneId, object>();
  for (const element of root.querySelectorAll<HTMLElement>("[data-scene]")) {
    const id = element.dataset.scene;
    const state = isSceneId(id) ? mounted?.instance(id)?.getState() : undefined;
    if (isSceneId(id) && state) states.set(id, state);
  }
  const url = new URL(location.href);
  url.searchParams.set("lang", lang);
  history.replaceState(null, "", url);
  // The same problems in the other language, without jumping to a linked exercise again.
  show(lang, states, new URLSearchParams(), exercises?.seeds());
}

root.addEventListener("click", (event) => {
  const link = (event.target as Element).closest<HTMLAnchorElement>("a[hreflang]");
  const lang = link?.hreflang;
  if (!link || !isLang(lang) || event.ctrlKey || event.metaKey || event.shiftKey) return;
  event.preventDefault();
  if (lang !== document.documentElement.lang) switchTo(lang);
});

const params = new URLSearchParams(location.search);
const lang = detectLang(location.search, navigator.languages);
const linked = params.get("scene");
const initial = new Map<SceneId, object>();
let errors: string[] = [];
if (isSceneId(linked)) {
  // Only a linked figure needs its parameters read before the lesson is shown.
  const { readSceneParams } = await import("./url/scene-params");
  const result = readSceneParams(linked, params, lang);
  initial.set(linked, result.patch);
  errors = result.errors;
}
show(lang, initial, params);
if (isSceneId(linked)) showParamErrors(linked, errors);
// The browser looked for the #fragment before the lesson existed: look again.
// Instantly, not smoothly: a smooth scroll aims at where the target was, while figures above it
// are still growing into their mounted height; after an instant jump, the browser's scroll
// anchoring keeps the target in place as they do.
if (location.hash.length > 1) {
  document
    .getElementById(decodeURIComponent(location.hash.slice(1)))
    ?.scrollIntoView({ behavior: "instant" });
}
