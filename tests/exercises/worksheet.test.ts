import { describe, expect, it } from "vitest";
import { openCheckCounter } from "../../src/exercises/attempts";
import { generateProblem, KIND_IDS } from "../../src/exercises/kinds";
import { worksheetProblems } from "../../src/exercises/worksheet";

describe("worksheetProblems", () => {
  const sheet = { kinds: ["product", "inverse", "rotate-vector"] as const, count: 2, seed: 40, key: false };

  it("numbers count problems of each kind, in the order of the kinds", () => {
    const problems = worksheetProblems({ ...sheet, kinds: [...sheet.kinds] });
    expect(problems.map((p) => p.number)).toEqual([1, 2, 3, 4, 5, 6]);
    expect(problems.map((p) => p.problem.kind)).toEqual([
      "product",
      "product",
      "inverse",
      "inverse",
      "rotate-vector",
      "rotate-vector",
    ]);
  });

  it("is the same sheet for the same seed, another for another seed, and the key matches", () => {
    const data = (seed: number, key: boolean) =>
      worksheetProblems({ ...sheet, kinds: [...sheet.kinds], seed, key }).map((p) => [
        p.problem.seed,
        p.problem.data,
      ]);
    expect(data(40, false)).toEqual(data(40, false));
    expect(data(40, true)).toEqual(data(40, false));
    expect(data(41, false)).not.toEqual(data(40, false));
  });

  it("gives each problem the seed that opens it online, distinct within a kind", () => {
    for (const kind of KIND_IDS) {
      const problems = worksheetProblems({ kinds: [kind], count: 10, seed: 7, key: false });
      expect(new Set(problems.map((p) => p.problem.seed)).size).toBe(10);
      for (const { problem } of problems)
        expect(generateProblem(kind, problem.seed).data).toEqual(problem.data);
    }
  });
});

describe("openCheckCounter", () => {
  function memoryStorage(initial: Record<string, string> = {}): Storage {
    const items = new Map(Object.entries(initial));
    return {
      get length() {
        return items.size;
      },
      clear: () => items.clear(),
      getItem: (key) => items.get(key) ?? null,
      key: (n) => [...items.keys()][n] ?? null,
      removeItem: (key) => void items.delete(key),
      setItem: (key, value) => void items.set(key, String(value)),
    };
  }

  it("counts the checks of each problem and whether one was right, and a reload keeps both", () => {
    const storage = memoryStorage();
    const counter = openCheckCounter(storage);
    expect(counter.add("product:5", false)).toBe(1);
    expect(counter.solved("product:5")).toBe(false);
    expect(counter.add("product:5", true)).toBe(2);
    expect(counter.add("product:5", false)).toBe(3);
    expect(counter.add("inverse:5", false)).toBe(1);
    const again = openCheckCounter(storage);
    expect(again.count("product:5")).toBe(3);
    expect(again.solved("product:5")).toBe(true);
    expect(again.count("inverse:5")).toBe(1);
    expect(again.solved("inverse:5")).toBe(false);
    expect(again.count("norm:1")).toBe(0);
  });

  it("two frames of one course page count into the same storage without losing each other's checks", () => {
    const storage = memoryStorage();
    const [first, second] = [openCheckCounter(storage), openCheckCounter(storage)];
    first.add("product:5", false);
    second.add("norm:2", false);
    first.add("product:5", false);
    second.add("norm:2", true);
    const reloaded = openCheckCounter(storage);
    expect([reloaded.count("product:5"), reloaded.count("norm:2"), reloaded.solved("norm:2")]).toEqual([
      2,
      2,
      true,
    ]);
    expect(first.count("norm:2")).toBe(2);
  });

  it.each([
    "not json",
    "[]",
    '{"product:5":[-3,0]}',
    '{"<b>:1":[2,0]}',
    '{"product:5":["2",0]}',
    '{"product:5":[2,7]}',
    '{"product:5":2}',
    "null",
  ])("ignores what it cannot trust in storage (%s)", (stored) => {
    const counter = openCheckCounter(memoryStorage({ "kwaterniony:checks": stored }));
    expect(counter.count("product:5")).toBe(0);
    expect(counter.add("product:5", false)).toBe(1);
  });

  it("still counts without storage, or with a storage that refuses", () => {
    const refusing = memoryStorage();
    refusing.setItem = () => {
      throw new Error("quota");
    };
    for (const counter of [openCheckCounter(null), openCheckCounter(refusing)]) {
      expect(counter.add("norm:1", false)).toBe(1);
      expect(counter.add("norm:1", true)).toBe(2);
      expect(counter.solved("norm:1")).toBe(true);
    }
  });
});
