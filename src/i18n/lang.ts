/** The two languages of the site: Polish (the lecture's) and English. */
export type Lang = "pl" | "en";
export const LANGS: readonly Lang[] = ["pl", "en"];

export function isLang(value: unknown): value is Lang {
  return value === "pl" || value === "en";
}

/**
 * `?lang=pl|en` wins; otherwise the browser's first preference: Polish for pl and pl-*,
 * English for everything else. An unknown `lang` value is ignored, not an error.
 */
export function detectLang(search: string, languages: readonly string[]): Lang {
  const requested = new URLSearchParams(search).get("lang");
  if (isLang(requested)) return requested;
  const first = (languages[0] ?? "").toLowerCase();
  return first === "pl" || first.startsWith("pl-") ? "pl" : "en";
}

/**
 * The folder of a language's lesson page below the site's root (`pl/`, `en/`). The pages,
 * the links to them and the root's choice all name it through this.
 */
export function lessonFolder(lang: Lang): string {
  return `${lang}/`;
}

/** Where the language switch remembers the reader's choice, for the site's root address. */
export const CHOSEN_LANG_KEY = "kwaterniony:lang";

/**
 * The language the site's root sends a reader to: `?lang=` (an old address), else the choice
 * made with the switch (`stored`), else the browser's first preference as in detectLang.
 */
export function chooseLang(search: string, stored: string | null, languages: readonly string[]): Lang {
  const requested = new URLSearchParams(search).get("lang");
  if (isLang(requested)) return requested;
  if (isLang(stored)) return stored;
  return detectLang("", languages);
}

/**
 * The address of `lang`'s page for an address of the site's root (or of the other language's
 * page: `folder` is the way from there to the language's folder), keeping every parameter but
 * `lang` and the fragment: old links (`index.html?lang=en&scene=rotation#scene-rotation`) land
 * on the same figure in the same state.
 */
export function languagePageUrl(current: string, folder: string): string {
  const url = new URL(folder, current);
  const from = new URL(current);
  from.searchParams.delete("lang");
  url.search = from.search;
  url.hash = from.hash;
  return url.toString();
}

/**
 * A table of strings in both languages with the same keys, checked by the compiler: a key
 * missing from either language is a type error. `T` is the shape of one language.
 */
export type Bilingual<T> = Readonly<Record<Lang, T>>;

/** The locale whose conventions a page's numbers follow (1 000 000 and 0,5 in Polish). */
export const LOCALES: Bilingual<string> = { pl: "pl-PL", en: "en-GB" };
