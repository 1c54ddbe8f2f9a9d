/**
 * How an error reaches the reader in words, without every figure carrying every sentence.
 *
 * The sentences for the module's errors (./errors.ts, both languages) are needed only once
 * something is wrong, so the figures' fields and the URL layer load them on the first error
 * (../lazy.ts).
 * An error that says itself (a `WordedError`, such as the quaternion reader's) needs nothing
 * loaded and is shown at once.
 */
import { lazy } from "../lazy";
import type { Bilingual, Lang } from "./lang";

/** An error that says itself in each language, as the reader's errors do (src/input/reader.ts). */
export abstract class WordedError extends Error {
  abstract describe(lang: Lang): string;
}

type Describe = (error: unknown, lang: Lang) => string;

/** Said when the sentences themselves could not be loaded (offline, or a deploy replaced the files). */
const UNLOADED: Bilingual<string> = {
  pl: "Tej wartości nie można użyć, a opisu błędu nie udało się wczytać: sprawdź połączenie i odśwież stronę.",
  en: "This value cannot be used, and the description of the error could not be loaded: check the connection and reload the page.",
};

const sentences = lazy(
  () => import("./errors").then((module): Describe => module.describeError),
  () => new Error("the error sentences could not be loaded"),
);

/**
 * The error's sentence in `lang`: a string when it can be said at once (a WordedError, or
 * once the sentences are here), else a promise of it, which never rejects.
 */
export function describeErrorSoon(error: unknown, lang: Lang): string | Promise<string> {
  if (error instanceof WordedError) return error.describe(lang);
  if (sentences.value) return sentences.value(error, lang);
  return sentences.load().then(
    (sentence) => sentence(error, lang),
    () => UNLOADED[lang],
  );
}
