import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { KIND_IDS } from "../../src/exercises/kinds";
import { MAX_SEED } from "../../src/exercises/random";
import {
  MAX_ATTEMPTS,
  MAX_COUNT,
  MAX_WORKSHEET_PROBLEMS,
  readExerciseEmbed,
  readWorksheet,
  worksheetQuery,
} from "../../src/url/exercise-params";

const embed = (query: string, lang: "pl" | "en" = "en") =>
  readExerciseEmbed(new URLSearchParams(query), KIND_IDS, lang);
const sheet = (query: string, lang: "pl" | "en" = "en") =>
  readWorksheet(new URLSearchParams(query), KIND_IDS, lang);

describe("readExerciseEmbed", () => {
  it("reads the kind, the seed and the instructor's rules", () => {
    expect(embed("exercise=product&seed=5&new=0&solution=never&attempts=3")).toEqual({
      value: { kind: "product", seed: 5, newProblem: false, solution: "never", attempts: 3 },
      errors: [],
    });
  });

  it("defaults: New problem offered, the solution once solved, checks unlimited", () => {
    expect(embed("exercise=inverse&seed=0").value).toEqual({
      kind: "inverse",
      seed: 0,
      newProblem: true,
      solution: "after-solved",
      attempts: undefined,
    });
  });

  it.each([
    ["exercise=product", /“seed”/],
    ["exercise=product&seed=", /“seed”/],
    ["exercise=product&seed=abc", /“seed”.*“abc”/],
    [`exercise=product&seed=${MAX_SEED + 1}`, /“seed”/],
    ["exercise=product&seed=-1", /“seed”/],
    ["exercise=product&seed=1e3", /“seed”/],
    ["seed=5", /“exercise”/],
    ["exercise=&seed=5", /“exercise”/],
    ["exercise=nope&seed=5", /“exercise”.*“nope”/],
  ])("%s: no problem, and a message naming the parameter", (query, message) => {
    const { value, errors } = embed(query);
    expect(value).toBeUndefined();
    expect(errors.join(" ")).toMatch(message);
  });

  it("an unknown or missing kind lists every valid kind", () => {
    for (const query of ["exercise=nope&seed=5", "seed=5"]) {
      const text = embed(query).errors.join(" ");
      for (const kind of KIND_IDS) expect(text).toContain(kind);
    }
  });

  it("says so in Polish on a Polish page", () => {
    expect(embed("exercise=product&seed=x", "pl").errors[0]).toMatch(
      /^Parametr „seed” musi być liczbą całkowitą/,
    );
    expect(embed("exercise=nic&seed=1", "pl").errors[0]).toMatch(/Dostępne rodzaje zadań: /);
  });

  it.each([
    ["new=2", /“new”/, { newProblem: true }],
    ["solution=sometimes", /“solution”/, { solution: "after-solved" }],
    ["attempts=0", /“attempts”/, { attempts: undefined }],
    [`attempts=${MAX_ATTEMPTS + 1}`, /“attempts”/, { attempts: undefined }],
    ["attempts=two", /“attempts”/, { attempts: undefined }],
  ])("an unreadable option (%s) keeps its default, with a message", (option, message, kept) => {
    const { value, errors } = embed(`exercise=product&seed=5&${option}`);
    expect(value).toMatchObject({ kind: "product", seed: 5, ...kept });
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatch(message);
  });

  it("quotes what the address holds cut short, as text", () => {
    const long = `<script>${"x".repeat(200)}</script>`;
    const [error] = embed(`exercise=${encodeURIComponent(long)}&seed=1`).errors;
    expect(error).toContain("“<script>xxxx");
    expect(error).not.toContain("</script>");
  });

  it("never throws, whatever the query", () => {
    fc.assert(
      fc.property(
        fc.dictionary(fc.constantFrom("exercise", "seed", "new", "solution", "attempts"), fc.string()),
        (entries) => {
          const { value, errors } = readExerciseEmbed(new URLSearchParams(entries), KIND_IDS, "en");
          expect(value === undefined ? errors.length > 0 : KIND_IDS.includes(value.kind)).toBe(true);
        },
      ),
    );
  });
});

describe("readWorksheet", () => {
  it("reads the kinds in order (each once), the count, the seed and key", () => {
    expect(sheet("kinds=product,inverse,rotate-vector,product&count=2&seed=40&key=1")).toEqual({
      value: { kinds: ["product", "inverse", "rotate-vector"], count: 2, seed: 40, key: true },
      errors: [],
    });
    expect(sheet("kinds=norm&seed=1").value).toEqual({ kinds: ["norm"], count: 1, seed: 1, key: false });
  });

  it.each([
    ["kinds=product&count=-1&seed=1", /“count”/],
    ["kinds=product&count=0&seed=1", /“count”/],
    ["kinds=product&count=10000&seed=1", /“count”/],
    [`kinds=product&count=${MAX_COUNT + 1}&seed=1`, /“count”/],
    ["kinds=product&count=2", /“seed”/],
    ["kinds=product&count=2&seed=99999999999999", /“seed”/],
    ["count=2&seed=1", /“kinds”/],
    ["kinds=,,&seed=1", /“kinds”/],
    ["kinds=%3Cscript%3Ealert(1)%3C%2Fscript%3E&seed=1", /“kinds”.*“<script>alert\(1\)<\/script>”/],
  ])("%s: no sheet, and a message naming the parameter", (query, message) => {
    const { value, errors } = sheet(query);
    expect(value).toBeUndefined();
    expect(errors.join(" ")).toMatch(message);
  });

  it("keeps the known kinds of a list with a typo, and names the typo", () => {
    const { value, errors } = sheet("kinds=product,prodcut&seed=3");
    expect(value?.kinds).toEqual(["product"]);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toContain("“prodcut”");
  });

  it(`holds at most ${MAX_WORKSHEET_PROBLEMS} problems in all`, () => {
    const kinds = KIND_IDS.slice(0, 5).join(",");
    expect(sheet(`kinds=${kinds}&count=8&seed=1`).value?.count).toBe(8);
    const { value, errors } = sheet(`kinds=${KIND_IDS.slice(0, 9).join(",")}&count=5&seed=1`);
    expect(value).toBeUndefined();
    expect(errors[0]).toMatch(/at most 40 problems; this address asks for 45/);
  });

  it("worksheetQuery writes what readWorksheet reads", () => {
    fc.assert(
      fc.property(
        fc.uniqueArray(fc.constantFrom(...KIND_IDS), { minLength: 1, maxLength: 4 }),
        fc.integer({ min: 1, max: MAX_COUNT }),
        fc.integer({ min: 0, max: MAX_SEED }),
        fc.boolean(),
        (kinds, count, seed, key) => {
          const query = worksheetQuery({ kinds, count, seed, key }, "pl");
          expect(query.get("lang")).toBe("pl");
          expect(readWorksheet(query, KIND_IDS, "pl")).toEqual({
            value: { kinds, count, seed, key },
            errors: [],
          });
        },
      ),
    );
  });
});
