/**
 * A language's lesson page (`pl/` or `en/`). The text, the formulas and each exercise's first
 * problem are already in the page, rendered at build time; this mounts the figures as they
 * come near the viewport, and the exercises. It is kept small on purpose: KaTeX and three.js
 * arrive with the figures, not before the first text.
 *
 * URL: `scene=ID` with that figure's parameters (see src/url/scene-params.ts) for the figure
 * the reader changed last, so a copied address restores the view; `exercise=KIND&seed=N` for
 * a problem. The address is replaced, not pushed: changing a slider does not flood the
 * history. An old `?lang=` naming the other language sends the reader to that page.
 *
 * The language switch is a link to the other page; with JavaScript it takes along every
 * figure's state, the problems shown and the reader's place (see src/page/switch.ts).
 */
import "katex/dist/katex.min.css?lesson";
import "./styles/base.css";
import "./styles/lesson.css";
import { mountExercisesWhenNear } from "./exercises/lazy";
import { isLang, type Lang, languagePageUrl, lessonFolder } from "./i18n/lang";
import { keepPlace } from "./page/keep-place";
import { followSwitch, restorePlace, takeCarried } from "./page/switch";
import { addThemeSwitch } from "./page/theme-switch";
import { mountScenes } from "./scenes/mount";
import { isSceneId, type SceneId } from "./scenes/registry";
import { markScrollable } from "./ui/dom";

const root = document.getElementById("lesson") as HTMLElement;
const pageLang = document.documentElement.lang;
const lang: Lang = isLang(pageLang) ? pageLang : "en";

/** Resolves when the browser is idle (at most a second on), or after 200 ms where it has no idle callback. */
function whenIdle(): Promise<void> {
  return new Promise((resolve) => {
    if (typeof requestIdleCallback === "function") requestIdleCallback(() => resolve(), { timeout: 1000 });
    else setTimeout(resolve, 200);
  });
}

/** The element the address's #fragment names; none for a fragment that is not a valid id. */
function fragmentTarget(): HTMLElement | null {
  if (location.hash.length <= 1) return null;
  try {
    return document.getElementById(decodeURIComponent(location.hash.slice(1)));
  } catch {
    return null; // "#%": not an id of this page
  }
}

/**
 * The address for "this figure in this state", replacing the current history entry. The URL
 * layer is loaded with the first change, not with the first view (changes resolve in order).
 */
function rememberState(scene: SceneId, state: object): void {
  void import("./url/links").then(({ sceneQuery }) => {
    const url = new URL(location.href);
    url.search = sceneQuery(scene, state).toString();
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

/**
 * A formula wider than its box scrolls inside it, with a scroll shadow (CSS); this gives it a
 * tab stop and a name too, so the keyboard can scroll it, whenever the page's width makes it
 * scroll, and takes them away when it fits again.
 */
function watchWideFormulas(): void {
  if (typeof ResizeObserver === "undefined") return;
  const label = root.querySelector<HTMLElement>(".lesson")?.dataset.wideFormula ?? "";
  const boxes = [...root.querySelectorAll<HTMLElement>(".lesson-formula")];
  // Only a change of width can make a formula scroll or fit; the page grows in height all the
  // time as figures and exercises mount, and that must not walk a hundred boxes each time.
  let width = -1;
  new ResizeObserver(([entry]) => {
    if (entry.contentRect.width === width) return;
    width = entry.contentRect.width;
    for (const box of boxes) markScrollable(box, label);
  }).observe(root);
}

/**
 * On paper nothing can be opened: the explanations folded in <details> ("Why the
 * difference?") print open, and fold again afterwards. The exercises' worked solutions stay
 * off the paper (print styles), so the printout keeps the problems to solve.
 */
function openDetailsForPrint(): void {
  let opened: HTMLDetailsElement[] = [];
  window.addEventListener("beforeprint", () => {
    // Not an exercise's solution: opening it counts as the student having looked. Added to,
    // not replaced: a second beforeprint before the afterprint must not forget the first's.
    const closed = root.querySelectorAll<HTMLDetailsElement>("details:not([open]):not(.exercise-solution)");
    for (const details of closed) {
      details.open = true;
      opened.push(details);
    }
  });
  window.addEventListener("afterprint", () => {
    for (const details of opened) details.open = false;
    opened = [];
  });
}

async function start(): Promise<void> {
  const params = new URLSearchParams(location.search);
  const asked = params.get("lang");
  if (isLang(asked) && asked !== lang) {
    location.replace(languagePageUrl(location.href, `../${lessonFolder(asked)}`));
    return;
  }
  if (asked !== null) history.replaceState(null, "", languagePageUrl(location.href, "./"));

  const header = root.querySelector<HTMLElement>(".lesson-header");
  if (header) addThemeSwitch(header, lang);
  const carried = takeCarried(lang);
  // A #fragment, from the address or from a link in the page, stays in place while the
  // figures and exercises above it grow into their mounted height; from the start, so that
  // the reader's own scrolling (while a linked figure's parameters load) stops it.
  const holdFragment = (first: boolean): void => {
    const target = fragmentTarget();
    if (!target) return;
    const align = (): void => {
      if (!(first && carried && restorePlace(target, carried)))
        target.scrollIntoView({ behavior: "instant" });
    };
    keepPlace(root, align, first);
  };
  holdFragment(true);
  window.addEventListener("hashchange", () => holdFragment(false));

  const states = new Map<SceneId, object>(carried?.states);
  const linked = params.get("scene");
  let errors: string[] = [];
  if (isSceneId(linked)) {
    // Only a linked figure needs its parameters read before the lesson is shown.
    const { readSceneParams } = await import("./url/scene-params");
    const result = await readSceneParams(linked, params, lang);
    states.set(linked, { ...states.get(linked), ...result.patch });
    errors = result.errors;
  }

  watchWideFormulas();
  openDetailsForPrint();
  const mounted = mountScenes(root, {
    lang,
    initialState: (id) => states.get(id),
    onStateChange: (id, state) => rememberState(id, state),
  });
  // The share buttons are not needed to read: they load once the first formulas' fonts have
  // and the page is idle, so that on a slow connection they do not take the fonts' bandwidth.
  const shareTools = document.fonts.ready.then(whenIdle).then(() => import("./page/share-tools"));
  const exercises = mountExercisesWhenNear(root, lang, params, {
    ...(carried ? { seeds: carried.seeds } : {}),
    tools: () => shareTools.then(({ exerciseTools }) => exerciseTools(lang)),
  });
  // A figure's state now: its own once mounted, else what it will start from.
  const stateOf = (id: SceneId): object | undefined => mounted.instance(id)?.getState() ?? states.get(id);
  const figures = [...root.querySelectorAll<HTMLElement>("[data-scene]")].flatMap((element) => {
    const id = element.dataset.scene;
    return isSceneId(id) ? [{ element, id }] : [];
  });
  void shareTools.then(({ addFigureTools, addPrintButton }) => {
    for (const { element, id } of figures) addFigureTools(element, id, lang, () => stateOf(id));
    const contents = root.querySelector<HTMLElement>(".lesson-toc");
    if (contents) addPrintButton(contents, lang, () => mounted.mountAll());
  });
  if (isSceneId(linked)) showParamErrors(linked, errors);
  followSwitch(root, lang, {
    states: () => {
      const now = new Map<SceneId, object>();
      for (const { id } of figures) {
        const state = stateOf(id);
        if (state) now.set(id, state);
      }
      return now;
    },
    seeds: () => exercises.seeds(),
  });
}

void start();
