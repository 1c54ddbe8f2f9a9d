/**
 * How many times each problem has been checked in an embed that limits checks
 * (`attempts=K`), and whether it was solved, kept in localStorage so that a reload gives the
 * student neither a fresh allowance nor a hidden solution they had earned. Two exercise
 * frames of one course page share the storage, so every read and write goes to it, never to
 * a copy. Storage is untrusted and may be missing (a sandboxed or third-party frame):
 * anything unreadable counts from zero, and without storage the counts live as long as the
 * page.
 */
import { availableStorage } from "./progress";

export const ATTEMPTS_KEY = "kwaterniony:checks";
/** Older problems are forgotten first. */
const MAX_REMEMBERED = 200;

export interface CheckCounter {
  /** Checks made so far of `problem` ("kind:seed"). */
  count(problem: string): number;
  /** Whether one of them was right. */
  solved(problem: string): boolean;
  /** One more check of `problem`, right or not; returns the new count. */
  add(problem: string, right: boolean): number;
}

/** Per problem: [checks, 1 if solved else 0]. */
type Counts = Map<string, [number, 0 | 1]>;

function read(storage: Storage | null): Counts | undefined {
  if (!storage) return undefined;
  const counts: Counts = new Map();
  try {
    const data: unknown = JSON.parse(storage.getItem(ATTEMPTS_KEY) ?? "{}");
    if (typeof data !== "object" || data === null || Array.isArray(data)) return counts;
    for (const [problem, entry] of Object.entries(data)) {
      if (!/^[a-z-]{1,40}:\d{1,10}$/.test(problem) || !Array.isArray(entry)) continue;
      const [n, solved] = entry;
      if (Number.isInteger(n) && n > 0 && n < 1e6 && (solved === 0 || solved === 1))
        counts.set(problem, [n, solved]);
    }
  } catch {
    // Unreadable: start from zero.
  }
  return counts;
}

export function openCheckCounter(storage: Storage | null = availableStorage()): CheckCounter {
  let store = storage;
  const memory: Counts = new Map();
  const current = (): Counts => (store && read(store)) || memory;
  return {
    count: (problem) => current().get(problem)?.[0] ?? 0,
    solved: (problem) => current().get(problem)?.[1] === 1,
    add(problem, right) {
      const counts = current();
      const [n, solved] = counts.get(problem) ?? [0, 0];
      counts.delete(problem);
      counts.set(problem, [n + 1, right || solved === 1 ? 1 : 0]);
      while (counts.size > MAX_REMEMBERED) counts.delete(counts.keys().next().value as string);
      if (counts !== memory) {
        try {
          store?.setItem(ATTEMPTS_KEY, JSON.stringify(Object.fromEntries(counts)));
        } catch {
          // A full or refused storage: go on counting in memory, from what was read.
          store = null;
          for (const [key, value] of counts) memory.set(key, value);
        }
      }
      return n + 1;
    },
  };
}
