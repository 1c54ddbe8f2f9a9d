/**
 * The student's work on each exercise of the lesson, kept across reloads: the problem shown
 * (its seed), what is typed or chosen in each answer field, and whether it was checked. It
 * is forgotten for a kind when "New problem" picks another problem, and for all when the
 * progress is reset.
 *
 * In localStorage under one key, as the progress is; untrusted when read back (anything of
 * the wrong shape is dropped), and kept in memory for the page when storage is not available
 * (private mode, a sandboxed frame), for as long as the page is open.
 */
import { availableStorage } from "./progress";
import { isSeed } from "./random";

export const WORK_KEY = "kwaterniony:work";
/** Longer text than any answer needs is not kept. */
const MAX_ANSWER = 400;

export interface SavedWork {
  readonly seed: number;
  /** By part id: the text typed, or "yes" / "no" for a choice. */
  readonly answers: Readonly<Record<string, string>>;
  /** The answers shown were checked (and so are checked again on return). */
  readonly checked: boolean;
}

export interface WorkStore {
  get(kind: string): SavedWork | undefined;
  set(kind: string, work: SavedWork): void;
  forget(kind: string): void;
  clear(): void;
}

let memory: Record<string, SavedWork> = {};

function isWork(value: unknown): value is SavedWork {
  if (typeof value !== "object" || value === null) return false;
  const { seed, answers, checked } = value as Record<string, unknown>;
  if (!isSeed(seed)) return false;
  if (typeof checked !== "boolean" || typeof answers !== "object" || answers === null) return false;
  return Object.entries(answers).every(
    ([part, text]) => /^[a-z0-9-]{1,30}$/.test(part) && typeof text === "string" && text.length <= MAX_ANSWER,
  );
}

export function openWork(storage: Storage | null = availableStorage()): WorkStore {
  let store = storage;
  const read = (): Record<string, SavedWork> => {
    if (!store) return memory;
    try {
      const data: unknown = JSON.parse(store.getItem(WORK_KEY) ?? "{}");
      if (typeof data !== "object" || data === null || Array.isArray(data)) return {};
      return Object.fromEntries(
        Object.entries(data).filter(([kind, work]) => /^[a-z-]{1,40}$/.test(kind) && isWork(work)),
      );
    } catch {
      return {};
    }
  };
  const write = (all: Record<string, SavedWork>): void => {
    memory = all;
    try {
      store?.setItem(WORK_KEY, JSON.stringify(all));
    } catch {
      store = null; // full or refused: keep it for this page
    }
  };
  return {
    get: (kind) => read()[kind],
    set(kind, work) {
      if (!isWork(work)) return;
      write({ ...read(), [kind]: work });
    },
    forget(kind) {
      const all = read();
      delete all[kind];
      write(all);
    },
    clear: () => write({}),
  };
}
