/**
 * The lesson page as an HTML string: pure (no DOM, no globals), so it runs in the browser and
 * in Node alike and the page can be prerendered. All text is escaped; the only markup that
 * passes through is KaTeX's output for TeX written in this repository.
 *
 * The figures are placeholders, `<div class="figure" data-scene="ID" id="scene-ID">`, which
 * the page's own code mounts later; the text around each one stands without it. Each exercise
 * shows a first problem as text, which the page's code replaces with the working exercise.
 *
 * Each language is its own page, `pl/` and `en/`, one folder below the site's root (which
 * holds the embeds, the worksheets, and a copy of the default language for readers without
 * JavaScript: src/choose-language.ts).
 */

import { exerciseHeading, FIRST_SEED, generateProblem, isKindId } from "../exercises/kinds";
import { blocksHtml } from "../exercises/render";
import { TEXT as EXERCISE_TEXT } from "../exercises/text";
import type { Bilingual, Lang } from "../i18n/lang";
import { LANGS, lessonFolder } from "../i18n/lang";
import type { SceneId } from "../scenes/registry";
import { texToHtml, texToMathml } from "../ui/tex";
import { escapeHtml, inlineToHtml, typeset } from "./inline";
import { type Block, FORMULAS, type LessonSection, SECTIONS, WIDE_FORMULAS } from "./sections";
import { en, type LessonText } from "./text/en";
import { pl } from "./text/pl";

export const LESSON_TEXT: Bilingual<LessonText> = { pl, en };

/** For <title>. Plain text: escape it if you build HTML from it. */
export function lessonTitle(lang: Lang): string {
  return LESSON_TEXT[lang].chrome.pageTitle;
}

/** For <meta name="description">. Plain text. */
export function lessonDescription(lang: Lang): string {
  return LESSON_TEXT[lang].chrome.description;
}

/** A generic plain-text note for a 3D figure without WebGL, for code that mounts figures. */
export function figureNeedsWebGLText(lang: Lang): string {
  return LESSON_TEXT[lang].chrome.figureNeedsWebGL;
}

/** The id of the element that wraps the lesson (the skip link's target). */
export const LESSON_MAIN_ID = "lesson-main";

/** Where a copy of the lesson is, which decides its links and what it may contain. */
export interface LessonPlace {
  /** From this page to the site's root: "../" for the language pages, "" for the root. */
  readonly root: string;
  /**
   * The root's copy lies inside a <noscript> of its own (readers with JavaScript are sent on
   * to their language's page): it cannot hold <noscript> elements, so its notes are plain.
   */
  readonly insideNoscript: boolean;
}

/** A language's own page, `pl/` or `en/`. */
export const LANGUAGE_PAGE: LessonPlace = { root: "../", insideNoscript: false };
/** The copy at the site's root, for readers without JavaScript. */
export const ROOT_COPY: LessonPlace = { root: "", insideNoscript: true };

/**
 * The tags of the page's <head> that depend on the language: title, description, the
 * canonical address and the alternates in each language (x-default: the site's root, which
 * picks one). Relative addresses: the site may live under any path.
 */
export function renderLessonHead(lang: Lang, place: LessonPlace = LANGUAGE_PAGE): string {
  const href = (path: string): string => escapeHtml(place.root + path || "./");
  const alternates = LANGS.map(
    (other) => `<link rel="alternate" hreflang="${other}" href="${href(lessonFolder(other))}" vite-ignore />`,
  );
  return [
    `<title>${escapeHtml(lessonTitle(lang))}</title>`,
    `<meta name="description" content="${escapeHtml(lessonDescription(lang))}" />`,
    `<link rel="canonical" href="${href(lessonFolder(lang))}" vite-ignore />`,
    ...alternates,
    `<link rel="alternate" hreflang="x-default" href="${href("")}" vite-ignore />`,
  ].join("\n");
}

/**
 * The whole page body: skip link, header, main (heading, contents, sections), footer. Its
 * blocks follow one another without the newlines a reader of the source would like: they
 * are bytes of the lesson's first view, and between blocks they show nothing.
 */
export function renderLessonHtml(lang: Lang, place: LessonPlace = LANGUAGE_PAGE): string {
  const page = new PageWriter(lang, place);
  const { chrome } = page.text;
  return [
    // The name main.ts gives any formula that turns out wider than its box (a phone).
    `<div class="lesson" data-wide-formula="${escapeHtml(chrome.wideFormula)}">`,
    `<a class="lesson-skip" href="#${LESSON_MAIN_ID}">${page.plain(chrome.skipLink)}</a>`,
    page.header(),
    `<main id="${LESSON_MAIN_ID}" class="lesson-main" tabindex="-1">`,
    `<h1 class="lesson-title">${page.plain(chrome.heading)}</h1>`,
    `<p class="lesson-lead">${page.inline(chrome.lead)}</p>`,
    page.noscript(`<p class="lesson-without-script">${page.plain(chrome.withoutScript)}</p>`),
    page.contents(),
    ...SECTIONS.map((section) => page.section(section)),
    // The exercises fill these in the browser (src/exercises/lazy.ts); the panel brings its own heading.
    `<div class="lesson-progress" data-exercise-progress></div>`,
    `<div class="lesson-worksheet" id="worksheet-builder" data-worksheet-builder></div>`,
    `</main>`,
    `<footer class="lesson-footer"><p>${page.inline(chrome.credit)}</p></footer>`,
    `</div>`,
  ].join("");
}

/** The pieces of the page in one language. */
class PageWriter {
  readonly text: LessonText;

  constructor(
    readonly lang: Lang,
    readonly place: LessonPlace,
  ) {
    this.text = LESSON_TEXT[lang];
  }

  /**
   * What stands in a figure's place until it mounts (which replaces it): that it is on its
   * way, or with JavaScript off that it needs it.
   */
  standIn(): string {
    const { chrome } = this.text;
    const needs = `<p class="lesson-figure-note">${this.plain(chrome.figureNeedsScript)}</p>`;
    if (this.place.insideNoscript) return needs;
    return `<p class="lesson-figure-note lesson-figure-waiting">${this.plain(chrome.figureLoading)}</p>${this.noscript(needs)}`;
  }

  /** A note for readers without JavaScript: in <noscript>, unless the copy is inside one. */
  noscript(html: string): string {
    return this.place.insideNoscript ? html : `<noscript>${html}</noscript>`;
  }

  /** Plain text for element content. */
  plain(text: string): string {
    return escapeHtml(typeset(text, this.lang));
  }

  /** Text with inline markup ($tex$, **bold**, *italic*). */
  inline(text: string): string {
    return inlineToHtml(text, this.lang);
  }

  header(): string {
    const links = LANGS.map((target) => {
      const name = LESSON_TEXT[target].chrome.languageName;
      const current = target === this.lang ? ` aria-current="page"` : "";
      const href = escapeHtml(this.place.root + lessonFolder(target));
      return `<li><a href="${href}" hreflang="${target}" lang="${target}"${current}>${escapeHtml(name)}</a></li>`;
    });
    const { chrome } = this.text;
    return [
      `<header class="lesson-header">`,
      `<p class="lesson-site">${this.plain(chrome.siteName)}</p>`,
      `<nav class="lesson-lang" aria-label="${escapeHtml(chrome.languageNav)}"><ul>${links.join("")}</ul></nav>`,
      `</header>`,
    ].join("");
  }

  contents(): string {
    const items = SECTIONS.map(
      (section) =>
        `<li><a href="#${section.id}">${this.plain(this.text.sections[section.id].title)}</a></li>`,
    );
    return [
      `<nav class="lesson-toc" aria-labelledby="lesson-toc-heading">`,
      `<h2 id="lesson-toc-heading">${this.plain(this.text.chrome.tocHeading)}</h2>`,
      `<ol>${items.join("")}</ol>`,
      `</nav>`,
    ].join("");
  }

  section(section: LessonSection): string {
    const words = this.text.sections[section.id];
    const headingId = `${section.id}-title`;
    const linkLabel = escapeHtml(`${this.text.chrome.sectionLink} ${words.title}`);
    const lines = [
      `<section id="${section.id}" class="lesson-section" aria-labelledby="${headingId}">`,
      `<div class="lesson-heading"><h2 id="${headingId}">${this.plain(words.title)}</h2>` +
        `<a class="lesson-anchor" href="#${section.id}" aria-label="${linkLabel}">#</a></div>`,
    ];
    if (section.beyondLecture) {
      lines.push(`<p class="lesson-badge"><span>${this.plain(this.text.chrome.beyondLecture)}</span></p>`);
    }
    const paragraphs = words.paragraphs as Readonly<Record<string, string>>;
    for (const block of section.body) lines.push(this.block(block, paragraphs));
    lines.push(this.exercises(section));
    lines.push(`</section>`);
    return lines.join("");
  }

  block(block: Block, paragraphs: Readonly<Record<string, string>>): string {
    switch (block.kind) {
      case "p":
        return `<p>${this.inline(paragraphs[block.key])}</p>`;
      case "formula": {
        const math = texToHtml(FORMULAS[block.id], true);
        if (!WIDE_FORMULAS.has(block.id)) return `<div class="lesson-formula">${math}</div>`;
        const label = escapeHtml(this.text.chrome.wideFormula);
        return `<div class="lesson-formula" tabindex="0" role="group" aria-label="${label}">${math}</div>`;
      }
      case "figure":
        return this.figure(block.scene);
    }
  }

  figure(scene: SceneId): string {
    const { title, caption } = this.text.figures[scene];
    return [
      `<figure class="lesson-figure">`,
      `<div class="figure" data-scene="${scene}" id="scene-${scene}">${this.standIn()}</div>`,
      `<figcaption><span class="lesson-figure-title">${this.inline(title)}</span> ${this.inline(caption)}</figcaption>`,
      `</figure>`,
    ].join("");
  }

  /**
   * Where a section's exercises go: one placeholder per kind the layout places there, each
   * showing its first problem as text until the exercise replaces it.
   */
  exercises(section: LessonSection): string {
    if (section.exercises.length === 0) return "";
    const slots = section.exercises.map((kind) => {
      if (!isKindId(kind)) throw new Error(`The lesson places an unknown exercise kind: ${kind}`);
      const statement = generateProblem(kind, FIRST_SEED).statement(this.lang);
      return [
        `<div class="lesson-exercise" data-exercise="${kind}" data-section="${section.id}" id="exercise-${kind}" data-first-seed="${FIRST_SEED}">`,
        `<h3 class="exercise-title">${this.plain(exerciseHeading(kind, this.lang))}</h3>`,
        `<div class="exercise-statement">${blocksHtml(statement, texToMathml, escapeHtml)}</div>`,
        this.noscript(
          `<p class="lesson-figure-note">${this.plain(EXERCISE_TEXT[this.lang].needsScript)}</p>`,
        ),
        `</div>`,
      ].join("");
    });
    return `<div class="lesson-exercises">${slots.join("")}</div>`;
  }
}
