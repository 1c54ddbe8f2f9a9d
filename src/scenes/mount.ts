/**
 * Finds every `[data-scene="id"]` under a root and mounts that figure into it, loading the
 * figure's module (and three.js with it) only when the placeholder comes near the viewport,
 * the way distill's d-figure wakes figures, or when the keyboard reaches it: until then each
 * placeholder is a tab stop of its own, so Tab cannot pass a figure that has no controls yet
 * (focus moves into the figure once it is there). The lesson page and the embed page both
 * mount through here; the scenes themselves never learn which page they are on.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { onThemeChange } from "../ui/theme";
import { isSceneId, loadScene, SCENE_IDS, type SceneId } from "./registry";
import type { SceneInstance } from "./scene";

/** How far outside the viewport a figure starts loading, so it is ready when scrolled to. */
const WAKE_MARGIN = "600px 0px";

export interface MountOptions {
  lang: Lang;
  /** State for a scene id from outside (a URL, a language switch), applied over its defaults. */
  initialState?: (id: SceneId) => object | undefined;
  /** Every change a reader makes in a scene. */
  onStateChange?: (id: SceneId, state: object) => void;
  /** Mount at once instead of when near the viewport (embeds, tests). */
  eager?: boolean;
}

export interface MountedScenes {
  /** Resolves when every placeholder that is mounting now has finished. */
  readonly ready: Promise<void>;
  /** Mounts every figure not mounted yet, wherever it is (printing them all); resolves when all have. */
  mountAll(): Promise<void>;
  instance(id: SceneId): SceneInstance<object> | undefined;
  dispose(): void;
}

export function mountScenes(root: ParentNode, options: MountOptions): MountedScenes {
  const mounted = new Map<SceneId, { instance: SceneInstance<object>; element: HTMLElement }>();
  const pending: Promise<void>[] = [];
  let disposed = false;

  const started = new WeakSet<HTMLElement>();
  /** The state of a figure being made again, which it takes over its defaults. */
  const remade = new Map<SceneId, object>();
  /** Figures being made again that had the focus: it goes back into them, not to <body>. */
  const refocus = new Set<SceneId>();
  const mountOne = (element: HTMLElement): void => {
    if (started.has(element)) return;
    started.add(element);
    const id = element.dataset.scene;
    if (!isSceneId(id)) {
      showUnknownScene(element, id ?? "", options.lang);
      return;
    }
    const job = loadScene(id).then((definition) => {
      if (disposed) return;
      // The text that stood in for the figure (the lesson prints one) makes way for it.
      element.replaceChildren();
      const instance = definition.create(element, definition.defaultState(), {
        lang: options.lang,
        onStateChange: (state: object) => options.onStateChange?.(id, state),
      });
      // Outside state (a URL, the other language's page) goes through setState, where each
      // scene checks it and keeps its defaults for anything invalid.
      const outside = remade.get(id) ?? options.initialState?.(id);
      remade.delete(id);
      if (outside && Object.keys(outside).length > 0) instance.setState(outside);
      mounted.set(id, { instance, element });
      element.dataset.mounted = "true";
      const waitedWithFocus = document.activeElement === element || refocus.delete(id);
      stopWaiting(element);
      if (waitedWithFocus) element.querySelector<HTMLElement>(FOCUSABLE)?.focus();
    });
    pending.push(job);
  };
  const onFocus = (event: FocusEvent): void => {
    const element = event.currentTarget as HTMLElement;
    observer?.unobserve(element);
    mountOne(element);
  };
  const stopWaiting = (element: HTMLElement): void => {
    element.removeEventListener("focus", onFocus);
    if (element.dataset.waiting === undefined) return;
    delete element.dataset.waiting;
    element.removeAttribute("tabindex");
    element.removeAttribute("role");
    element.removeAttribute("aria-label");
  };

  const placeholders = [...root.querySelectorAll<HTMLElement>("[data-scene]")];
  let observer: IntersectionObserver | undefined;
  if (options.eager || typeof IntersectionObserver === "undefined") {
    for (const element of placeholders) mountOne(element);
  } else {
    observer = new IntersectionObserver(
      (entries) => {
        for (const entry of entries) {
          if (!entry.isIntersecting) continue;
          observer?.unobserve(entry.target);
          mountOne(entry.target as HTMLElement);
        }
      },
      { rootMargin: WAKE_MARGIN },
    );
    for (const element of placeholders) {
      observer.observe(element);
      element.dataset.waiting = "";
      element.tabIndex = 0;
      element.setAttribute("role", "group");
      element.setAttribute("aria-label", WAITING[options.lang]);
      element.addEventListener("focus", onFocus);
    }
  }

  // A figure's colours are in WebGL as well as in CSS: on a change of theme each mounted figure
  // is made again, in the state it was in (the view's camera starts afresh). Two frames on,
  // once for changes that close together: Chromium can style elements made before it has
  // drawn a frame in the new theme with the old theme's colours, and leave them so for up to
  // a second (a figure's text in light ink on the dark page).
  let remakeFrame = 0;
  const stopWatchingTheme = onThemeChange(() => {
    cancelAnimationFrame(remakeFrame);
    remakeFrame = requestAnimationFrame(() => {
      remakeFrame = requestAnimationFrame(remakeAll);
    });
  });
  function remakeAll(): void {
    for (const [id, { instance, element }] of [...mounted]) {
      remade.set(id, instance.getState());
      if (element.contains(document.activeElement)) refocus.add(id);
      instance.dispose();
      mounted.delete(id);
      started.delete(element);
      mountOne(element);
    }
  }

  return {
    get ready() {
      return Promise.all(pending).then(() => undefined);
    },
    instance: (id) => mounted.get(id)?.instance,
    mountAll() {
      for (const element of placeholders) {
        observer?.unobserve(element);
        mountOne(element);
      }
      return Promise.allSettled(pending).then(() => undefined);
    },
    dispose() {
      disposed = true;
      stopWatchingTheme();
      cancelAnimationFrame(remakeFrame);
      observer?.disconnect();
      for (const element of placeholders) stopWaiting(element);
      for (const { instance } of mounted.values()) instance.dispose();
      mounted.clear();
    },
  };
}

/** What can take the focus inside a mounted figure (its view is first). */
const FOCUSABLE = 'button, input, select, textarea, a[href], [tabindex]:not([tabindex="-1"])';

/** A placeholder's name while its figure loads (the keyboard can reach it before it is there). */
const WAITING: Bilingual<string> = {
  pl: "Ilustracja: wczytywanie…",
  en: "Figure: loading…",
};

/** An unknown id is a typo in someone's course page: say so, and list the ids that exist. */
const UNKNOWN_SCENE: Bilingual<(id: string, ids: string) => string> = {
  pl: (id, ids) => `Nie ma sceny o nazwie „${id}”. Dostępne sceny: ${ids}.`,
  en: (id, ids) => `There is no scene called “${id}”. Available scenes: ${ids}.`,
};

function showUnknownScene(element: HTMLElement, id: string, lang: Lang): void {
  const text = UNKNOWN_SCENE[lang](id, SCENE_IDS.join(", "));
  const message = document.createElement("p");
  message.className = "scene-error";
  message.setAttribute("role", "alert");
  message.textContent = text;
  element.replaceChildren(message);
}
