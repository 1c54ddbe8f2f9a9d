/**
 * The lesson page. The text and formulas are already in index.html, rendered at build time
 * into one <template> per language; this picks the reader's language, shows it, and mounts
 * the figures as they come near the viewport. It is kept small on purpose: KaTeX and three.js
 * arrive with the figures, not before the first text.
 */
import "katex/dist/katex.min.css";
import "./styles/base.css";
import "./styles/lesson.css";
import "./scenes/controls.css";
import { detectLang, isLang, type Lang } from "./i18n/lang";
import { type MountedScenes, mountScenes } from "./scenes/mount";
import type { SceneId } from "./scenes/registry";

const root = document.getElementById("lesson") as HTMLElement;
let mounted: MountedScenes | undefined;

function template(lang: Lang): HTMLTemplateElement {
  return document.querySelector(`template[data-lang="${lang}"]`) as HTMLTemplateElement;
}

function show(lang: Lang, states: Map<SceneId, object>): void {
  const source = template(lang);
  mounted?.dispose();
  root.replaceChildren(source.content.cloneNode(true));
  document.documentElement.lang = lang;
  document.title = source.dataset.title ?? document.title;
  document
    .querySelector('meta[name="description"]')
    ?.setAttribute("content", source.dataset.description ?? "");
  mounted = mountScenes(root, { lang, initialState: (id) => states.get(id) });
}

/** Switches language in place, keeping every figure's state and the reader's place. */
function switchTo(lang: Lang): void {
  const states = new Map<SceneId, object>();
  for (const element of root.querySelectorAll<HTMLElement>("[data-scene]")) {
    const id = element.dataset.scene as SceneId;
    const state = mounted?.instance(id)?.getState();
    if (state) states.set(id, state);
  }
  const url = new URL(location.href);
  url.searchParams.set("lang", lang);
  history.replaceState(null, "", url);
  show(lang, states);
}

root.addEventListener("click", (event) => {
  const link = (event.target as Element).closest<HTMLAnchorElement>("a[hreflang]");
  const lang = link?.hreflang;
  if (!link || !isLang(lang) || event.ctrlKey || event.metaKey || event.shiftKey) return;
  event.preventDefault();
  if (lang !== document.documentElement.lang) switchTo(lang);
});

show(detectLang(location.search, navigator.languages), new Map());
// The browser looked for the #fragment before the lesson existed: look again.
if (location.hash.length > 1)
  document.getElementById(decodeURIComponent(location.hash.slice(1)))?.scrollIntoView();
