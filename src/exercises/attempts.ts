/**
 * How many times each problem has been checked in an embed that limits checks
 * (`attempts=K`), kept in localStorage so that a reload does not give the student a fresh
 * allowance. Storage is untrusted and may be missing (a sandboxed frame): anything unreadable
 * counts from zero, and without storage the counts live as long as the page.
 */
import { availableStorage } from "./progress";

export const ATTEMPTS_KEY = "kwaterniony:checks";
/** Older problems are forgotten first. */
const MAX_REMEMBERED = 200;

export interface CheckCounter {
  /** Checks made so far of `problem` ("kind:seed"). */
  count(problem: string): number;
  /** One more check of `problem`; returns the new count. */
  add(problem: string): number;
}

function read(storage: Storage | null): Map<string, number> {
  const counts = new Map<string, number>();
  if (!storage) return counts;
  try {
    const data: unknown = JSON.parse(storage.getItem(ATTEMPTS_KEY) ?? "{}");
    if (typeof data !== "object" || data === null || Array.isArray(data)) return counts;
    for (const [problem, n] of Object.entries(data)) {
      if (/^[a-z-]{1,40}:\d{1,10}$/.test(problem) && Number.isInteger(n) && n > 0 && n < 1e6)
        counts.set(problem, n);
    }
  } catch {
    // Unreadable: start from zero.
  }
  return counts;
}

export function openCheckCounter(storage: Storage | null = availableStorage()): CheckCounter {
  const counts = read(storage);
  return {
    count: (problem) => counts.get(problem) ?? 0,
    add(problem) {
      const n = (counts.get(problem) ?? 0) + 1;
      counts.delete(problem);
      counts.set(problem, n);
      while (counts.size > MAX_REMEMBERED) counts.delete(counts.keys().next().value as string);
      try {
        storage?.setItem(ATTEMPTS_KEY, JSON.stringify(Object.fromEntries(counts)));
      } catch {
        // A full or refused storage: the count still holds for this page.
      }
      return n;
    },
  };
}
