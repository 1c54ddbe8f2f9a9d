/**
 * The page's entry to the exercises, small enough for the first bundle: it watches the
 * placeholders and loads ./mount.ts (and with it KaTeX and the exercises' CSS) only when the
 * first `[data-exercise]` or `[data-exercise-progress]` comes near the viewport, or at once
 * when the address links an exercise (`?exercise=KIND&seed=N`), which must then be scrolled to.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import type { MountExercisesOptions, MountedExercises } from "./mount";

/** How far outside the viewport the exercises start loading (as for the figures). */
const WAKE_MARGIN = "600px 0px";

const LOAD_FAILED: Bilingual<string> = {
  en: "The exercises could not be loaded. Check the connection and reload the page.",
  pl: "Nie udało się wczytać zadań. Sprawdź połączenie i odśwież stronę.",
};

export interface LazyExercises {
  /** Resolves once the exercises are mounted (at once if there is nothing to mount). */
  readonly ready: Promise<void>;
  /** The seeds shown now; before loading, the seeds this was given. */
  seeds(): ReadonlyMap<string, number>;
  dispose(): void;
}

/** MountExercisesOptions, with the tools under each exercise loaded along with the exercises. */
export interface LazyExerciseOptions extends Omit<MountExercisesOptions, "tools"> {
  readonly tools?: () => Promise<MountExercisesOptions["tools"]>;
}

export function mountExercisesWhenNear(
  root: ParentNode,
  lang: Lang,
  params: URLSearchParams,
  { tools, ...options }: LazyExerciseOptions = {},
): LazyExercises {
  const placeholders = [
    ...root.querySelectorAll<HTMLElement>(
      "[data-exercise], [data-exercise-progress], [data-worksheet-builder]",
    ),
  ];
  let mounted: MountedExercises | undefined;
  let disposed = false;
  let observer: IntersectionObserver | undefined;
  let resolveReady: () => void = () => {};
  const ready = new Promise<void>((resolve) => {
    resolveReady = resolve;
  });

  const load = (): void => {
    observer?.disconnect();
    observer = undefined;
    Promise.all([import("./mount"), tools?.()])
      .then(([{ mountExercises }, withTools]) => {
        if (!disposed) mounted = mountExercises(root, lang, params, { ...options, tools: withTools });
      })
      .catch(() => {
        // A chunk that did not arrive (offline, a deploy in between): say so where the
        // exercises would be, instead of leaving empty boxes.
        if (disposed) return;
        for (const element of placeholders) {
          const message = document.createElement("p");
          message.className = "exercise-error";
          message.setAttribute("role", "alert");
          message.textContent = LOAD_FAILED[lang];
          element.replaceChildren(message);
        }
      })
      .finally(resolveReady);
  };

  if (placeholders.length === 0) {
    resolveReady();
  } else if (params.has("exercise") || typeof IntersectionObserver === "undefined") {
    load();
  } else {
    observer = new IntersectionObserver(
      (entries) => {
        if (entries.some((entry) => entry.isIntersecting)) load();
      },
      { rootMargin: WAKE_MARGIN },
    );
    for (const element of placeholders) observer.observe(element);
  }

  return {
    ready,
    seeds: () => mounted?.seeds() ?? options.seeds ?? new Map(),
    dispose() {
      disposed = true;
      observer?.disconnect();
      observer = undefined;
      mounted?.dispose();
      mounted = undefined;
    },
  };
}
