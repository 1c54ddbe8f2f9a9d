/**
 * The reader of typed quaternions (./reader.ts), loaded on first need (../lazy.ts): it is the
 * largest piece of the input code, and most figures never read a typed quaternion. The URL
 * layer loads it for a quaternion parameter, a quaternion field when the reader first focuses
 * it (or types into it without focus).
 */
import { WordedError } from "../i18n/describe";
import type { Lang } from "../i18n/lang";
import { lazy } from "../lazy";
import type { Components } from "./reader";

export type ReadQuaternion = (text: string) => Components;

/** The reader could not be loaded (offline, or a deploy replaced the files). */
export class ReaderLoadError extends WordedError {
  constructor() {
    super("The quaternion reader could not be loaded");
  }

  describe(lang: Lang): string {
    return lang === "pl"
      ? "Nie udało się wczytać kodu, który odczytuje kwaterniony. Sprawdź połączenie i odśwież stronę."
      : "The code that reads quaternions could not be loaded. Check the connection and reload the page.";
  }
}

const reader = lazy(
  () => import("./reader").then((module): ReadQuaternion => module.readQuaternionText),
  () => new ReaderLoadError(),
);

/** The reader if it is already here, so a field reads synchronously after its first use. */
export function loadedReader(): ReadQuaternion | undefined {
  return reader.value;
}

/** The reader, loading it once; rejects with ReaderLoadError. */
export function loadReader(): Promise<ReadQuaternion> {
  return reader.load();
}
