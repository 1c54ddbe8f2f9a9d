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
 * A table of strings in both languages with the same keys, checked by the compiler: a key
 * missing from either language is a type error. `T` is the shape of one language.
 */
export type Bilingual<T> = Readonly<Record<Lang, T>>;

/** The locale whose conventions a page's numbers follow (1 000 000 and 0,5 in Polish). */
export const LOCALES: Bilingual<string> = { pl: "pl-PL", en: "en-GB" };
