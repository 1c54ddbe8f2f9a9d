/**
 * The language switch. Each language is its own page, and the switch is a plain link to the
 * other one; with JavaScript it takes the reader's work along: every figure's state (the
 * address holds only the figure changed last), the problems shown, and the reader's place
 * (the section, and how far into it, since the other language's text is not as long). It
 * also remembers the choice, for the site's root address (src/choose-language.ts).
 *
 * What is taken along waits in sessionStorage for the next page, which takes it once. It is
 * read back as untrusted: the figures check states in setState, the exercises the seeds.
 */
import { CHOSEN_LANG_KEY, isLang, type Lang, languagePageUrl } from "../i18n/lang";
import { isSceneId, type SceneId } from "../scenes/registry";
import { rememberChoice } from "../ui/choice";

const CARRY_KEY = "kwaterniony:switch";

export interface Carried {
  /** The page it is meant for. */
  readonly lang: Lang;
  readonly states: ReadonlyMap<SceneId, object>;
  readonly seeds: ReadonlyMap<string, number>;
  /**
   * The section at the reading line, the block of it there (its child, by index: the
   * languages' pages have the same blocks) and how far into that block (0 to 1).
   */
  readonly section: string;
  readonly block: number;
  readonly depth: number;
}

export interface SwitchSources {
  /** The state of every figure that has one now. */
  states(): ReadonlyMap<SceneId, object>;
  /** The problem each exercise shows. */
  seeds(): ReadonlyMap<string, number>;
}

/** Where the reader reads from: the foot of the header, which stays at the top of the window. */
function readingLine(): number {
  return document.querySelector(".lesson-header")?.getBoundingClientRect().bottom ?? 0;
}

type Place = Pick<Carried, "section" | "block" | "depth">;

/**
 * The section and block at the reading line, and how far into it; none above the first section.
 * A section counts from its scroll margin above it: a link to it puts it there, below the line.
 */
function placeInLesson(root: ParentNode): Place {
  const line = readingLine();
  let place: Place = { section: "", block: 0, depth: 0 };
  for (const section of root.querySelectorAll<HTMLElement>("section[id]")) {
    const margin = Number.parseFloat(getComputedStyle(section).scrollMarginTop) || 0;
    if (section.getBoundingClientRect().top > line + margin + 1) break;
    place = { section: section.id, block: 0, depth: 0 };
    for (const [n, block] of [...section.children].entries()) {
      const box = block.getBoundingClientRect();
      if (box.height === 0) continue; // hidden: no place to be in
      if (box.top > line + 1) break;
      place = {
        section: section.id,
        block: n,
        depth: box.height > 0 ? Math.min(1, Math.max(0, (line - box.top) / box.height)) : 0,
      };
    }
  }
  return place;
}

export function followSwitch(root: HTMLElement, lang: Lang, sources: SwitchSources): void {
  root.addEventListener("click", (event) => {
    const link = (event.target as Element).closest<HTMLAnchorElement>("a[hreflang]");
    const target = link?.hreflang;
    if (!link || !isLang(target) || target === lang) return;
    if (event.ctrlKey || event.metaKey || event.shiftKey || event.altKey) return;
    event.preventDefault();
    const place = placeInLesson(root);
    const url = new URL(languagePageUrl(location.href, link.getAttribute("href") ?? ""));
    url.hash = place.section;
    // The problems go along below; a linked exercise in the address would be opened and
    // scrolled to instead of the reader's place.
    url.searchParams.delete("exercise");
    url.searchParams.delete("seed");
    // No storage (private mode, a sandboxed frame): the address still carries the figure
    // changed last and the section.
    rememberChoice(CHOSEN_LANG_KEY, target);
    try {
      const carried = { lang: target, states: [...sources.states()], seeds: [...sources.seeds()], ...place };
      sessionStorage.setItem(CARRY_KEY, JSON.stringify(carried));
    } catch {}
    location.assign(url);
  });
}

function isEntry(entry: unknown): entry is [unknown, unknown] {
  return Array.isArray(entry) && entry.length === 2;
}

/** What the other language's page left for this one, once; undefined if nothing or not for it. */
export function takeCarried(lang: Lang): Carried | undefined {
  let data: unknown;
  try {
    const text = sessionStorage.getItem(CARRY_KEY);
    sessionStorage.removeItem(CARRY_KEY);
    data = JSON.parse(text ?? "null");
  } catch {
    return undefined;
  }
  if (typeof data !== "object" || data === null) return undefined;
  const { lang: meant, states, seeds, section, block, depth } = data as Record<string, unknown>;
  if (meant !== lang || !Array.isArray(states) || !Array.isArray(seeds)) return undefined;
  const sceneStates = new Map<SceneId, object>();
  for (const entry of states) {
    if (isEntry(entry) && isSceneId(entry[0]) && typeof entry[1] === "object" && entry[1] !== null)
      sceneStates.set(entry[0], entry[1]);
  }
  const problemSeeds = new Map<string, number>();
  for (const entry of seeds) {
    if (isEntry(entry) && typeof entry[0] === "string" && typeof entry[1] === "number")
      problemSeeds.set(entry[0], entry[1]);
  }
  return {
    lang,
    states: sceneStates,
    seeds: problemSeeds,
    section: typeof section === "string" ? section : "",
    block: Number.isInteger(block) && (block as number) >= 0 ? (block as number) : 0,
    depth: typeof depth === "number" && depth >= 0 && depth <= 1 ? depth : 0,
  };
}

/**
 * Scrolls the carried place to the reading line; false if `section` is not the carried one,
 * or if the place is the section's very start, where the page's own link to it puts it.
 */
export function restorePlace(section: HTMLElement, carried: Carried): boolean {
  if (carried.section !== section.id || (carried.block === 0 && carried.depth === 0)) return false;
  const block = section.children[carried.block] ?? section;
  const box = block.getBoundingClientRect();
  window.scrollBy({ top: box.top + carried.depth * box.height - readingLine(), behavior: "instant" });
  return true;
}
