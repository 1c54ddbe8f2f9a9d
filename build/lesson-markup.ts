/**
 * The lesson's markup as its pages carry it, and what their stylesheet needs to know of it.
 *
 * KaTeX positions every piece of a formula with an inline style (a strut's height, a space's
 * width, a superscript's shift): 5,800 style attributes on a lesson page, a sixth of its
 * compressed bytes, because the pieces of a formula recur across the page farther apart than
 * gzip can look back. Each declaration list used more than once becomes a class whose rule
 * says the same with `!important`, so that it still outranks KaTeX's own rules as the inline
 * style did (KaTeX's stylesheet marks no declaration important that a style sets).
 */
import { resolve } from "node:path";
import { loadModule } from "./load-module.ts";

export type Renderer = typeof import("../src/lesson/render");
export type Langs = typeof import("../src/i18n/lang");
type Tex = typeof import("../src/ui/tex");
type Lang = import("../src/i18n/lang").Lang;
type Place = import("../src/lesson/render").LessonPlace;

const SOURCE = resolve(import.meta.dirname, "../src");
const STYLED_SPAN = /<span([^>]*?) style="([^"]*)"([^>]*)>/g;
const CLASS_ATTRIBUTE = / class="([^"]*)"/;
// Declarations that read the same in a stylesheet as in an attribute: no entity, no quote.
const PLAIN_DECLARATIONS = /^([-a-z]+:[^;&"<>{}]+;?)+$/;

export interface LessonMarkup {
  /** A page's lesson: one language, as its own page or as the root's copy. */
  page(lang: Lang, place: Place): string;
  /** Every class the pages name, the style classes included. */
  classes: ReadonlySet<string>;
  /** The style classes' rules. */
  styleRules: string;
  /** The site's modules it was rendered with, for the pages' heads (loaded once, not again). */
  render: Renderer;
  langs: Langs;
}

let built: Promise<LessonMarkup> | undefined;

/**
 * The markup of a build, made once for all its pages and their stylesheet. The dev server
 * (`compact: false`) renders afresh on every request and keeps KaTeX's inline styles, so that
 * an edit shows on reload without a stylesheet to match.
 */
export function lessonMarkup({ compact }: { compact: boolean }): Promise<LessonMarkup> {
  if (!compact) return renderMarkup(false);
  built ??= renderMarkup(true);
  return built;
}

async function renderMarkup(compact: boolean): Promise<LessonMarkup> {
  const [render, langs, { compactMath }] = await Promise.all([
    loadModule<Renderer>(resolve(SOURCE, "lesson/render.ts")),
    loadModule<Langs>(resolve(SOURCE, "i18n/lang.ts")),
    loadModule<Tex>(resolve(SOURCE, "ui/tex.ts")),
  ]);
  const places = [render.LANGUAGE_PAGE, render.ROOT_COPY];
  const rendered = new Map(
    langs.LANGS.flatMap((lang) =>
      places.map((place) => [key(lang, place), compactMath(render.renderLessonHtml(lang, place))] as const),
    ),
  );
  const styles = compact ? styleClasses([...rendered.values()]) : new Map<string, string>();
  const pages = new Map([...rendered].map(([name, html]) => [name, withStyleClasses(html, styles)]));
  return {
    page(lang, place) {
      const html = pages.get(key(lang, place));
      if (html === undefined) throw new Error(`No lesson page for ${lang} at "${place.root}"`);
      return html;
    },
    classes: classesIn([...pages.values()].join("\n")),
    styleRules: styleClassRules(styles),
    render,
    langs,
  };
}

const key = (lang: Lang, place: Place) => `${lang}|${place.root}|${place.insideNoscript}`;

/**
 * A class for each inline style used at least `minUses` times in `pages`, the most used
 * first, so that the most frequent get the shortest names. No name is a class `pages` use.
 */
export function styleClasses(pages: readonly string[], minUses = 25): ReadonlyMap<string, string> {
  const uses = new Map<string, number>();
  for (const html of pages) {
    for (const [, , style] of html.matchAll(STYLED_SPAN)) uses.set(style, (uses.get(style) ?? 0) + 1);
  }
  const taken = classesIn(pages.join("\n"));
  const names = new Map<string, string>();
  let next = 0;
  const worth = [...uses].filter(([style, n]) => n >= minUses && PLAIN_DECLARATIONS.test(style));
  for (const [style] of worth.sort((a, b) => b[1] - a[1])) {
    let name = `k${(next++).toString(36)}`;
    while (taken.has(name)) name = `k${(next++).toString(36)}`;
    names.set(style, name);
  }
  return names;
}

/** `html` with each mapped inline style replaced by its class. */
export function withStyleClasses(html: string, classes: ReadonlyMap<string, string>): string {
  return html.replace(STYLED_SPAN, (span, before: string, style: string, after: string) => {
    const name = classes.get(style);
    if (name === undefined) return span;
    const attributes = before + after;
    const list = CLASS_ATTRIBUTE.exec(attributes);
    if (list === null) return `<span class="${name}"${attributes}>`;
    return `<span${attributes.replace(CLASS_ATTRIBUTE, ` class="${list[1]} ${name}"`)}>`;
  });
}

/** One rule a class, its declarations important: `.katex .k0{margin-right:0.2778em!important}`. */
export function styleClassRules(classes: ReadonlyMap<string, string>): string {
  return [...classes]
    .map(([style, name]) => {
      const declarations = style
        .split(";")
        .map((declaration) => declaration.trim())
        .filter(Boolean)
        .map((declaration) => `${declaration}!important`);
      return `.katex .${name}{${declarations.join(";")}}`;
    })
    .join("\n");
}

export function classesIn(html: string): Set<string> {
  const classes = new Set<string>();
  for (const [, list] of html.matchAll(/\bclass="([^"]*)"/g)) {
    for (const name of list.split(/\s+/)) if (name) classes.add(name);
  }
  return classes;
}
