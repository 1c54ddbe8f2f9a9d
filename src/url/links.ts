/**
 * Links between the lesson and the embeds, built from a scene's state. Relative to the site's
 * root (siteRoot), so they keep working when the site lives under a sub-path. The lesson is
 * one page per language, `pl/` and `en/`; the embeds and worksheets are at the root and take
 * `lang=`.
 */
import { type Bilingual, isLang, LANGS, type Lang, lessonFolder } from "../i18n/lang";
import type { SceneId } from "../scenes/registry";
import { type SceneStates, writeSceneParams } from "./scene-params";

/**
 * The site's root from the page the reader is on: a lesson page says where it is
 * (`<html data-site-root="../">`); the embeds and worksheets are at the root.
 */
export function siteRoot(): string {
  return new URL(document.documentElement.dataset.siteRoot ?? "./", location.href).toString();
}

/**
 * `scene=ID&…` (and `&lang=…` when given, for the embeds): a scene's state as a query. The
 * state arrives untyped from a mounted scene (the registry holds scenes of every state type);
 * the scene's id says which it is.
 */
export function sceneQuery(scene: SceneId, state: object | undefined, lang?: Lang): URLSearchParams {
  const params = new URLSearchParams({ scene });
  for (const [name, value] of writeSceneParams(scene, (state ?? {}) as Partial<SceneStates[SceneId]>)) {
    params.set(name, value);
  }
  if (lang) params.set("lang", lang);
  return params;
}

/** The lesson page in `lang`. */
export function lessonPageUrl(base: string, lang: Lang): string {
  return new URL(lessonFolder(lang), base).toString();
}

/** The embed page for one scene in this state. */
export function embedUrl(base: string, scene: SceneId, state: object | undefined, lang: Lang): string {
  const url = new URL("embed.html", base);
  url.search = sceneQuery(scene, state, lang).toString();
  return url.toString();
}

/** The full lesson, scrolled to the scene's figure, in the same state. */
export function lessonUrl(base: string, scene: SceneId, state: object | undefined, lang: Lang): string {
  const url = new URL(lessonPageUrl(base, lang));
  url.search = sceneQuery(scene, state).toString();
  url.hash = `scene-${scene}`;
  return url.toString();
}

/** The lesson in `lang`, opened at one exercise with this problem. */
export function exerciseLessonUrl(base: string, kind: string, seed: number, lang: Lang): string {
  const url = new URL(lessonPageUrl(base, lang));
  url.search = new URLSearchParams({ exercise: kind, seed: String(seed) }).toString();
  return url.toString();
}

/** The embed page for one exercise's problem, with the embed's default rules. */
export function exerciseEmbedUrl(base: string, kind: string, seed: number, lang: Lang): string {
  const url = new URL("embed.html", base);
  url.search = new URLSearchParams({ exercise: kind, seed: String(seed), lang }).toString();
  return url.toString();
}

/**
 * What to say of an address's `lang=` that names no language of the site (`lang=de`): the
 * page then speaks as the browser's languages choose (detectLang), and says so in the
 * language it chose. Undefined when there is nothing to say.
 */
export function unknownLangMessage(search: string, lang: Lang): string | undefined {
  const requested = new URLSearchParams(search).get("lang");
  if (requested === null || isLang(requested)) return undefined;
  return UNKNOWN_LANG[lang](requested.slice(0, 24));
}

const UNKNOWN_LANG: Bilingual<(shown: string) => string> = {
  pl: (shown) =>
    `Parametr „lang” może mieć wartość ${LANGS.join(" lub ")}; „${shown}” do nich nie należy, więc strona jest po polsku.`,
  en: (shown) =>
    `The “lang” parameter can be ${LANGS.join(" or ")}; “${shown}” is neither, so the page is in English.`,
};
