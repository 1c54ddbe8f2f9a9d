/**
 * Renders the lesson text and its formulas when the site is built (and on every dev-server
 * request), so a reader sees text and formulas without downloading KaTeX or three.js.
 *
 * Both languages go into index.html as <template data-lang="…"> elements: inert until
 * src/main.ts clones the reader's language into the page, so the copies share ids
 * (section anchors, figure ids) without clashing, and switching language needs no request.
 *
 * The renderer is loaded through Vite's module runner rather than imported by the config:
 * the dev server then shows edits to the lesson text on reload, without a restart.
 */
import { resolve } from "node:path";
import type { Plugin } from "vite";
import { loadModule } from "./load-module.ts";

type Renderer = typeof import("../src/lesson/render");
type Langs = typeof import("../src/i18n/lang");

const MARKER = "<!--lesson-->";
const SOURCE = resolve(import.meta.dirname, "../src");

function escapeAttribute(text: string): string {
  return text.replace(/&/g, "&amp;").replace(/"/g, "&quot;").replace(/</g, "&lt;");
}

const load = <T>(file: string): Promise<T> => loadModule<T>(resolve(SOURCE, file));

export async function lessonTemplates(): Promise<string> {
  const [{ lessonDescription, lessonTitle, renderLessonHtml }, { LANGS }] = await Promise.all([
    load<Renderer>("lesson/render.ts"),
    load<Langs>("i18n/lang.ts"),
  ]);
  return LANGS.map(
    (lang) =>
      `<template data-lang="${lang}" data-title="${escapeAttribute(lessonTitle(lang))}" data-description="${escapeAttribute(lessonDescription(lang))}">${renderLessonHtml(lang)}</template>`,
  ).join("\n");
}

export function lessonPages(): Plugin {
  return {
    name: "kwaterniony:lesson-pages",
    transformIndexHtml: {
      order: "pre",
      async handler(html) {
        if (!html.includes(MARKER)) return html;
        return html.replace(MARKER, await lessonTemplates());
      },
    },
  };
}
