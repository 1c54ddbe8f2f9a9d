/**
 * The README is what instructors copy from: its lists of figures and exercise kinds, its
 * snippet's script and its parameter limits must be the site's own.
 */
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { RESIZE_SCRIPT } from "../src/embed/snippet";
import { KIND_IDS } from "../src/exercises/kinds";
import { MAX_SEED } from "../src/exercises/random";
import { SCENE_IDS } from "../src/scenes/registry";
import { MAX_ATTEMPTS, MAX_COUNT, MAX_WORKSHEET_PROBLEMS } from "../src/url/exercise-params";

const README = readFileSync(new URL("../README.md", import.meta.url), "utf8");

describe("README for instructors", () => {
  it("lists every exercise kind, in the site's order, and no other", () => {
    const line = /Kinds: ([\s\S]*?)\.\n/.exec(README)?.[1] ?? "";
    expect([...line.matchAll(/`([a-z-]+)`/g)].map((m) => m[1])).toEqual([...KIND_IDS]);
  });

  it("has a row for every figure", () => {
    for (const id of SCENE_IDS) expect(README).toContain(`| \`${id}\``);
  });

  it("gives the sizing script the Embed code button copies, word for word", () => {
    expect(README).toContain(RESIZE_SCRIPT);
  });

  it("states the limits the URL layer applies", () => {
    expect(README).toContain(`0 to ${MAX_SEED}`);
    expect(README).toContain(`1 to ${MAX_ATTEMPTS}`);
    expect(README).toContain(`\`count\` is 1 to ${MAX_COUNT} problems of each kind`);
    expect(README).toContain(`holds at most ${MAX_WORKSHEET_PROBLEMS}`);
  });
});
