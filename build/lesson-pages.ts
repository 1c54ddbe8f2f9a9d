/**
 * Renders the lesson text and its formulas when the site is built (and on every dev-server
 * request), so a reader sees text and formulas without downloading KaTeX or three.js.
 *
 * Both languages go into index.html as <template data-lang="…"> elements: inert until
 * src/main.ts clones the reader's language into the page, so the copies share ids
 * (section anchors, figure ids) without clashing, and switching language needs no request.
 */
import type { Plugin } from "vite";
import { LANGS } from "../src/i18n/lang";
import { lessonDescription, lessonTitle, renderLessonHtml } from "../src/lesson/render";

const MARKER = "<!--lesson-->";

function escapeAttribute(text: string): string {
  return text.replace(/&/g, "&amp;").replace(/"/g, "&quot;").replace(/</g, "&lt;");
}

export function lessonTemplates(): string {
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
      handler(html) {
        if (!html.includes(MARKER)) return html;
        return html.replace(MARKER, lessonTemplates());
      },
    },
  };
}
