/**
 * The rendered page: it follows the lecture's outline, mounts every figure once, is well
 * structured for assistive technology, and speaks the lecture's Polish terms.
 * Runs in the Node environment: renderLessonHtml must not need a DOM.
 */
import { Window } from "happy-dom";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { FIRST_SEED, generateProblem, KIND_IDS } from "../../src/exercises/kinds";
import { TEXT as EXERCISE_TEXT } from "../../src/exercises/text";
import type { Lang } from "../../src/i18n/lang";
import {
  figureNeedsWebGLText,
  LANGUAGE_PAGE,
  LESSON_MAIN_ID,
  LESSON_TEXT,
  lessonDescription,
  lessonTitle,
  ROOT_COPY,
  renderLessonHead,
  renderLessonHtml,
} from "../../src/lesson/render";
import { SECTION_IDS, SECTIONS, sectionOfScene } from "../../src/lesson/sections";
import { SCENE_IDS } from "../../src/scenes/registry";
import { readOutline } from "./outline";

const window = new Window();
afterAll(() => window.happyDOM.close());

const html: Record<Lang, string> = { pl: renderLessonHtml("pl"), en: renderLessonHtml("en") };
// The root's copy, for readers without JavaScript (rendered here, outside any test's timeout).
const rootCopy = renderLessonHtml("pl", ROOT_COPY);

// Parsing the page (KaTeX makes it large) is the slow part, so each language is parsed once.
const parsed = new Map<Lang, HTMLElement>();
function parse(lang: Lang): HTMLElement {
  let root = parsed.get(lang);
  if (!root) {
    root = window.document.createElement("div") as unknown as HTMLElement;
    root.innerHTML = html[lang];
    parsed.set(lang, root);
  }
  return root;
}

/** The page's text with every formula read as its TeX, and spaces normalised. */
function readableText(lang: Lang): string {
  const read = (node: Node): string => {
    if (node.nodeType === 3) return node.textContent ?? "";
    if (node.nodeType !== 1) return "";
    const element = node as Element;
    if (element.classList.contains("katex"))
      return ` ${element.querySelector("annotation")?.textContent ?? ""} `;
    return [...element.childNodes].map(read).join("");
  };
  return read(parse(lang)).replace(/[\s\u00a0]+/g, " ");
}

describe("renderLessonHtml", () => {
  // happy-dom takes seconds for a page this size; do it once, outside the per-test timeout.
  beforeAll(() => {
    parse("pl");
    parse("en");
  }, 60_000);

  it("runs without a DOM (so the page can be prerendered in Node)", () => {
    expect(typeof globalThis.document).toBe("undefined");
    expect(html.pl.length).toBeGreaterThan(10_000);
  });

  it("covers every row of the lecture's record, in the lecture's order", () => {
    const outlineRows = readOutline().map((row) => row.number);
    expect(outlineRows).toEqual(Array.from({ length: 20 }, (_, n) => n + 1));
    const covered = SECTIONS.flatMap((section) => section.rows);
    expect(new Set(covered)).toEqual(new Set(outlineRows));
    for (let n = 1; n < covered.length; n++) expect(covered[n]).toBeGreaterThanOrEqual(covered[n - 1]);
    // Material beyond the lecture comes after the lecture's last row.
    const firstExtra = SECTIONS.findIndex((section) => section.beyondLecture);
    expect(SECTIONS.slice(firstExtra).every((section) => section.beyondLecture)).toBe(true);
  });

  it.each(["pl", "en"] as const)("mounts each registered figure exactly once (%s)", (lang) => {
    const root = parse(lang);
    const placeholders = [...root.querySelectorAll("[data-scene]")];
    expect(placeholders.map((p) => p.getAttribute("data-scene")).sort()).toEqual([...SCENE_IDS].sort());
    for (const placeholder of placeholders) {
      const id = placeholder.getAttribute("data-scene");
      expect(placeholder.id).toBe(`scene-${id}`);
      expect(placeholder.className).toBe("figure");
      // Nothing but the notes that stand in for the figure until it mounts (tested below).
      expect([...placeholder.children].map((child) => child.tagName)).toEqual(["P", "NOSCRIPT"]);
      const figure = placeholder.closest("figure");
      expect(figure?.querySelector("figcaption")?.textContent?.trim().length).toBeGreaterThan(40);
      expect(placeholder.closest("section")?.id).toBe(sectionOfScene(id as (typeof SCENE_IDS)[number]));
    }
  });

  it.each(["pl", "en"] as const)("has one h1 and no skipped heading levels (%s)", (lang) => {
    const levels = [...parse(lang).querySelectorAll("h1, h2, h3, h4, h5, h6")].map((h) =>
      Number(h.tagName[1]),
    );
    expect(levels[0]).toBe(1);
    expect(levels.filter((level) => level === 1)).toHaveLength(1);
    for (let n = 1; n < levels.length; n++) expect(levels[n]).toBeLessThanOrEqual(levels[n - 1] + 1);
  });

  it.each(["pl", "en"] as const)(
    "gives every section a stable id and a heading that names it (%s)",
    (lang) => {
      const root = parse(lang);
      const sections = [...root.querySelectorAll("section")];
      expect(sections.map((s) => s.id)).toEqual([...SECTION_IDS]);
      for (const section of sections) {
        const heading = root.querySelector(`#${section.getAttribute("aria-labelledby")}`);
        expect(heading?.tagName).toBe("H2");
        expect(section.contains(heading)).toBe(true);
        expect(section.querySelector(`a[href="#${section.id}"]`)).not.toBeNull();
      }
      const contents = [...root.querySelectorAll(".lesson-toc a")].map((a) => a.getAttribute("href"));
      expect(contents).toEqual(SECTION_IDS.map((id) => `#${id}`));
    },
  );

  it.each(["pl", "en"] as const)("has the landmarks and a working skip link (%s)", (lang) => {
    const root = parse(lang);
    expect(root.querySelectorAll("header, main, footer").length).toBe(3);
    expect(root.querySelector(`main#${LESSON_MAIN_ID}`)).not.toBeNull();
    expect(root.querySelector(".lesson-skip")?.getAttribute("href")).toBe(`#${LESSON_MAIN_ID}`);
    const navNames = [...root.querySelectorAll("nav")].map(
      (nav) => nav.getAttribute("aria-label") ?? nav.getAttribute("aria-labelledby"),
    );
    expect(navNames.every((name) => name !== null && name !== "")).toBe(true);
    expect(new Set(navNames).size).toBe(navNames.length);
    const ids = [...root.querySelectorAll("[id]")].map((element) => element.id);
    expect(new Set(ids).size).toBe(ids.length);
  });

  it.each(["pl", "en"] as const)(
    "switches language with links marked by hreflang and aria-current (%s)",
    (lang) => {
      const links = [...parse(lang).querySelectorAll(".lesson-lang a")];
      // Each language is its own page, a folder below the site's root.
      expect(links.map((a) => a.getAttribute("href"))).toEqual(["../pl/", "../en/"]);
      expect(links.map((a) => a.getAttribute("hreflang"))).toEqual(["pl", "en"]);
      expect(links.map((a) => a.getAttribute("lang"))).toEqual(["pl", "en"]);
      expect(links.map((a) => a.getAttribute("aria-current"))).toEqual(
        ["pl", "en"].map((target) => (target === lang ? "page" : null)),
      );
    },
  );

  it("uses the lecture's Polish terms on the Polish page", () => {
    const text = readableText("pl").toLowerCase();
    const terms = readOutline().flatMap((row) => row.terms);
    expect(terms.length).toBeGreaterThan(15);
    for (const term of terms) {
      expect(text, term).toContain(term.toLowerCase().replace("ℍ", "\\mathbb{h}"));
    }
    // The standards' list, which includes the forms the outline only implies.
    for (const term of ["kwaternion znormalizowany", "złożenie obrotów", "czysty kwaternion jednostkowy"]) {
      expect(text, term).toContain(term);
    }
  });

  it.each(["pl", "en"] as const)("credits the lecture (%s)", (lang) => {
    const footer = parse(lang).querySelector("footer")?.textContent ?? "";
    for (const part of ["Krzysztof Gdawiec", "Grafika czasu rzeczywistego", "Uniwersytet Śląski"]) {
      expect(footer).toContain(part);
    }
  });

  it.each(["pl", "en"] as const)("creates no elements from text and leaks no placeholders (%s)", (lang) => {
    const root = parse(lang);
    expect(root.querySelectorAll("script, img, iframe, style, [onerror], [onclick]").length).toBe(0);
    expect(html[lang]).not.toMatch(/undefined|\[object Object\]|NaN/);
  });

  it("renders the head strings and the fallback note in each language", () => {
    expect(lessonTitle("pl")).not.toBe(lessonTitle("en"));
    expect(lessonDescription("pl").length).toBeGreaterThan(50);
    expect(lessonDescription("en").length).toBeGreaterThan(50);
    expect(figureNeedsWebGLText("pl")).toContain("WebGL");
    expect(figureNeedsWebGLText("en")).toContain("WebGL");
  });

  it.each(["pl", "en"] as const)(
    "shows each exercise's first problem as text, before any script (%s)",
    (lang) => {
      const root = parse(lang);
      const slots = [...root.querySelectorAll<HTMLElement>("[data-exercise]")];
      expect(slots.map((slot) => slot.dataset.exercise).sort()).toEqual([...KIND_IDS].sort());
      for (const slot of slots) {
        const problem = generateProblem(slot.dataset.exercise as (typeof KIND_IDS)[number], FIRST_SEED);
        expect(slot.querySelector("h3")?.textContent).toContain(EXERCISE_TEXT[lang].exercise);
        const statement = slot.querySelector(".exercise-statement") as HTMLElement;
        // The statement's words, and a formula for each formula of the problem's statement.
        const blocks = problem.statement(lang);
        const formulas = blocks.flatMap((block) =>
          "math" in block
            ? [block.math]
            : block.p.flatMap((piece) => (typeof piece === "string" ? [] : [piece.tex])),
        );
        expect(statement.querySelectorAll("math").length).toBe(formulas.length);
        const words = blocks.flatMap((block) =>
          "p" in block ? block.p.flatMap((piece) => (typeof piece === "string" ? [piece] : [])) : [],
        );
        const read = (node: Element | null): string => (node?.textContent ?? "").replace(/\u00a0/g, " ");
        for (const word of words) expect(read(statement)).toContain(word.trim());
        expect(read(slot.querySelector("noscript"))).toContain(EXERCISE_TEXT[lang].needsScript);
      }
    },
  );

  it.each(["pl", "en"] as const)(
    "names itself as canonical and the other language as its alternate (%s)",
    (lang) => {
      const page = new URL(`https://example.org/course/${lang}/`);
      const head = window.document.createElement("head") as unknown as HTMLElement;
      head.innerHTML = renderLessonHead(lang, LANGUAGE_PAGE);
      const resolve = (selector: string): string | undefined => {
        const href = head.querySelector(selector)?.getAttribute("href");
        return href === null || href === undefined ? undefined : new URL(href, page).toString();
      };
      expect(head.querySelector("title")?.textContent).toBe(lessonTitle(lang));
      expect(resolve('link[rel="canonical"]')).toBe(page.toString());
      expect(resolve('link[hreflang="pl"]')).toBe("https://example.org/course/pl/");
      expect(resolve('link[hreflang="en"]')).toBe("https://example.org/course/en/");
      expect(resolve('link[hreflang="x-default"]')).toBe("https://example.org/course/");
    },
  );

  it("the root's copy, for readers without JavaScript, points to the Polish page as canonical", () => {
    const root = new URL("https://example.org/course/");
    const head = window.document.createElement("head") as unknown as HTMLElement;
    head.innerHTML = renderLessonHead("pl", ROOT_COPY);
    const href = (selector: string) =>
      new URL(head.querySelector(selector)?.getAttribute("href") ?? "", root).toString();
    expect(href('link[rel="canonical"]')).toBe("https://example.org/course/pl/");
    expect(href('link[hreflang="en"]')).toBe("https://example.org/course/en/");
    expect(href('link[hreflang="x-default"]')).toBe(root.toString());
    // The copy itself lies inside <noscript>, which cannot hold another.
    expect(rootCopy).not.toContain("<noscript");
    expect(rootCopy.replace(/\u00a0/g, " ")).toContain(LESSON_TEXT.pl.chrome.figureNeedsScript);
    const header = rootCopy.slice(rootCopy.indexOf("<header"), rootCopy.indexOf("</header>"));
    const body = window.document.createElement("div") as unknown as HTMLElement;
    body.innerHTML = header;
    expect([...body.querySelectorAll(".lesson-lang a")].map((a) => a.getAttribute("href"))).toEqual([
      "pl/",
      "en/",
    ]);
  });

  it.each(["pl", "en"] as const)(
    "puts a note in each figure's place until it mounts, and one for readers without JavaScript (%s)",
    (lang) => {
      const { chrome } = LESSON_TEXT[lang];
      for (const figure of parse(lang).querySelectorAll<HTMLElement>("[data-scene]")) {
        const read = (selector: string) =>
          figure.querySelector(selector)?.textContent?.replace(/\u00a0/g, " ");
        expect(read(".lesson-figure-waiting"), figure.dataset.scene).toBe(chrome.figureLoading);
        expect(read("noscript"), figure.dataset.scene).toContain(chrome.figureNeedsScript);
      }
    },
  );
});
