/**
 * How many exercises the student has attempted and solved, per lesson section, kept in
 * localStorage under one key as versioned JSON so that a reload loses nothing.
 *
 * A problem (kind + seed) counts once: as attempted the first time a readable answer is
 * checked, as solved the first time it is right. Answers that cannot be read never count.
 *
 * Storage is untrusted: a value that does not parse or does not have the expected shape is
 * ignored (progress starts from zero), never thrown. When storage is unavailable (private
 * mode, a sandboxed iframe, a full quota: any access or setItem that throws) the counts live
 * in memory for this page only, and `persistent` says so, so the page can tell the student.
 */

export const STORAGE_KEY = "kwaterniony:exercises";
export const STORAGE_VERSION = 1;
/** Enough to remember every problem a student plausibly does; older ones are forgotten first. */
const MAX_REMEMBERED = 500;

export interface Counts {
  readonly attempted: number;
  readonly solved: number;
}

/** A section's id as pages name them (the lesson's are its anchors, `rotation-matrix`). */
const SECTION_PATTERN = /^[a-z0-9-]{1,40}$/;

/** 1: attempted, 2: solved. */
type ProblemState = 1 | 2;

interface Saved {
  version: typeof STORAGE_VERSION;
  sections: Record<string, Counts>;
  /** "kind:seed" → state, oldest first. */
  problems: Partial<Record<string, ProblemState>>;
}

export interface Progress {
  /** False when nothing is saved across reloads (storage unavailable or failing). */
  readonly persistent: boolean;
  section(id: string): Counts;
  /** The sections with stored counts, in the order first recorded. */
  sectionIds(): string[];
  total(): Counts;
  /** 0 not yet attempted, 1 attempted, 2 solved. */
  state(problem: string): 0 | ProblemState;
  /** A readable answer to `problem` was checked; `solved` when it was right. */
  record(problem: string, section: string, solved: boolean): void;
  reset(): void;
  /** Called after every change (and when storage stops working). Returns an unsubscribe. */
  subscribe(listener: () => void): () => void;
}

const ZERO: Counts = { attempted: 0, solved: 0 };

function empty(): Saved {
  return { version: STORAGE_VERSION, sections: {}, problems: {} };
}

function isCount(n: unknown): n is number {
  return typeof n === "number" && Number.isInteger(n) && n >= 0 && n <= 1e7;
}

/** Parses a stored value; anything unexpected gives undefined (and the page starts afresh). */
export function parseSaved(text: string | null): Saved | undefined {
  if (typeof text !== "string") return undefined;
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return undefined;
  }
  if (typeof data !== "object" || data === null) return undefined;
  const record = data as Record<string, unknown>;
  if (record.version !== STORAGE_VERSION) return undefined;
  const { sections, problems } = record;
  if (typeof sections !== "object" || sections === null || Array.isArray(sections)) return undefined;
  if (typeof problems !== "object" || problems === null || Array.isArray(problems)) return undefined;
  const saved = empty();
  for (const [id, counts] of Object.entries(sections as Record<string, unknown>)) {
    if (!SECTION_PATTERN.test(id)) continue;
    if (typeof counts !== "object" || counts === null) return undefined;
    const { attempted, solved } = counts as Record<string, unknown>;
    if (!isCount(attempted) || !isCount(solved) || solved > attempted) return undefined;
    saved.sections[id] = { attempted, solved };
  }
  for (const [key, state] of Object.entries(problems as Record<string, unknown>)) {
    if (!/^[a-z-]{1,40}:\d{1,10}$/.test(key) || (state !== 1 && state !== 2)) return undefined;
    saved.problems[key] = state;
  }
  return saved;
}

/** localStorage if it can be read and written now, otherwise null. */
export function availableStorage(): Storage | null {
  try {
    const storage = globalThis.localStorage;
    if (!storage) return null;
    const probe = `${STORAGE_KEY}:probe`;
    storage.setItem(probe, "1");
    storage.removeItem(probe);
    return storage;
  } catch {
    return null;
  }
}

/**
 * Where the counts live when storage is not available: one copy per page, for as long as the
 * page is open (the other language is another page, which starts afresh).
 */
let memory: Saved = empty();

/**
 * Opens the progress record. `storage` defaults to localStorage when it works; pass null to
 * keep progress in memory only.
 */
export function openProgress(storage: Storage | null = availableStorage()): Progress {
  let store = storage;
  let saved: Saved = memory;
  if (store) {
    let text: string | null = null;
    try {
      text = store.getItem(STORAGE_KEY);
    } catch {
      store = null;
    }
    if (store) saved = parseSaved(text) ?? empty();
  }
  const listeners = new Set<() => void>();
  const notify = (): void => {
    for (const listener of [...listeners]) listener();
  };
  const save = (): void => {
    if (!store) {
      memory = saved;
      return;
    }
    try {
      store.setItem(STORAGE_KEY, JSON.stringify(saved));
    } catch {
      // Quota or a revoked permission: keep going in memory, and let the page say so.
      store = null;
      memory = saved;
    }
  };

  return {
    get persistent() {
      return store !== null;
    },
    section: (id) => saved.sections[id] ?? ZERO,
    sectionIds: () => Object.keys(saved.sections),
    total() {
      let attempted = 0;
      let solved = 0;
      for (const counts of Object.values(saved.sections)) {
        attempted += counts?.attempted ?? 0;
        solved += counts?.solved ?? 0;
      }
      return { attempted, solved };
    },
    state: (problem) => saved.problems[problem] ?? 0,
    record(problem, section, solved) {
      const before = saved.problems[problem] ?? 0;
      const after: ProblemState = solved || before === 2 ? 2 : 1;
      if (after === before) return;
      const counts = saved.sections[section] ?? ZERO;
      saved.sections[section] = {
        attempted: counts.attempted + (before === 0 ? 1 : 0),
        solved: counts.solved + (after === 2 ? 1 : 0),
      };
      // Re-inserted at the end: the oldest problems are the first to be forgotten.
      delete saved.problems[problem];
      saved.problems[problem] = after;
      const keys = Object.keys(saved.problems);
      for (const key of keys.slice(0, Math.max(0, keys.length - MAX_REMEMBERED))) delete saved.problems[key];
      save();
      notify();
    },
    reset() {
      saved = empty();
      if (store) {
        try {
          store.removeItem(STORAGE_KEY);
        } catch {
          store = null;
        }
      }
      memory = saved;
      notify();
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
