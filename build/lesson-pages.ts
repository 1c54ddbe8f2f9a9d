/**
 * Renders the lesson, text and formulas, into its pages when the site is built (and on every
 * dev-server request), so a reader sees text and formulas without downloading KaTeX or
 * three.js, and reads them with JavaScript off.
 *
 * `pl/index.html` and `en/index.html` are the lesson in one language each. The root
 * `index.html` holds the default language (Polish, the lecture's) inside <noscript>, for
 * readers without JavaScript; with it, src/choose-language.ts sends the reader on to a
 * language's page. Each source page names its language in `<html lang>` and marks where the
 * head's tags and the lesson go.
 *
 * The renderer is loaded through Vite's module runner (build/lesson-markup.ts) rather than
 * imported by the config: the dev server then shows edits to the lesson text on reload,
 * without a restart.
 */
import type { Plugin } from "vite";
import { lessonMarkup } from "./lesson-markup.ts";

const HEAD = "<!--lesson-head-->";
const BODY = "<!--lesson-->";

// The same policy as embed.html and worksheet.html, and the one the README promises.
const CSP =
  "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; font-src 'self'; connect-src 'self'; object-src 'none'; base-uri 'self'; form-action 'self'";

export function lessonPages(): Plugin {
  return {
    name: "kwaterniony:lesson-pages",
    transformIndexHtml: {
      order: "pre",
      async handler(html, context) {
        if (!html.includes(BODY)) return html;
        const markup = await lessonMarkup({ compact: context.server === undefined });
        const { render } = markup;
        const { isLang, LANGS, lessonFolder } = markup.langs;
        const lang = /<html lang="([a-z]+)"/.exec(html)?.[1];
        if (!isLang(lang)) throw new Error(`${context.path}: <html lang> names no language of the lesson`);
        const atRoot = !LANGS.some((page) =>
          [`/${lessonFolder(page)}`, `/${lessonFolder(page)}index.html`].some((end) =>
            context.path.endsWith(end),
          ),
        );
        const place = atRoot ? render.ROOT_COPY : render.LANGUAGE_PAGE;
        const head = [
          `<meta charset="utf-8" />`,
          `<meta name="viewport" content="width=device-width, initial-scale=1" />`,
          `<meta http-equiv="Content-Security-Policy" content="${CSP}" />`,
          render.renderLessonHead(lang, place),
          `<link rel="icon" href="/favicon.svg" type="image/svg+xml" />`,
          // The root sends a reader with JavaScript on at once: no theme to set there.
          ...(atRoot ? [] : [`<script src="/theme.js" data-from="choice"></script>`]),
        ].join("\n");
        return html.replace(HEAD, head).replace(BODY, markup.page(lang, place));
      },
    },
  };
}
