/**
 * The repository stands on its own: a fresh clone has nothing beside it, so no file may read
 * or name a path outside it (CI also runs the unit tests from such a clone, see .ci/run).
 */
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { describe, expect, it } from "vitest";

const ROOT = new URL("..", import.meta.url).pathname;
const SKIPPED = new Set([".git", "node_modules", "dist", "test-results", "playwright-report"]);
const TEXT = /\.(ts|mts|mjs|js|json|md|html|css|sh|yml|yaml|txt)$|^run$/;

function* textFiles(dir: string): Generator<string> {
  for (const name of readdirSync(dir)) {
    if (SKIPPED.has(name)) continue;
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* textFiles(path);
    else if (TEXT.test(name) && name !== "package-lock.json") yield path;
  }
}

// Written in pieces so that this file does not match itself.
const OUTSIDE = [
  new RegExp(["\\.\\.", "shared"].join("/")),
  new RegExp(["", "work", ""].join("/")),
  new RegExp(["shared", "lecture"].join("/")),
];

describe("the repository", () => {
  const files = [...textFiles(ROOT)];

  it("is read whole (the walk finds the sources, tests, docs and CI script)", () => {
    const names = files.map((file) => relative(ROOT, file));
    for (const expected of ["src/math/quaternion.ts", "docs/lecture.md", "README.md", ".ci/run"]) {
      expect(names).toContain(expected);
    }
  });

  it("names no path outside itself", () => {
    const offending = files.flatMap((file) => {
      const text = readFileSync(file, "utf8");
      return OUTSIDE.some((pattern) => pattern.test(text)) ? [relative(ROOT, file)] : [];
    });
    expect(offending).toEqual([]);
  });
});
