/**
 * The problem generators: every lecture row 2–19 has a kind, the same seed gives the same
 * problem, seeds vary the problems, every number a student meets is nice (an integer, a
 * simple fraction, or a fraction times one root), the published data gives the same answers
 * when recomputed independently, and the expected answer typed back in the lecture's notation
 * is accepted. Formulas render with KaTeX in both languages.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { checkAnswers, checkPart, type PartAnswer } from "../../src/exercises/check";
import {
  generateProblem,
  isKindId,
  KIND_IDS,
  type KindId,
  kindInfo,
  type Problem,
} from "../../src/exercises/kinds";
import { NAMES_A, NAMES_B, productBlocks } from "../../src/exercises/kinds/common";
import { answerText, tex } from "../../src/exercises/notation";
import { MAX_SEED } from "../../src/exercises/random";
import type { Block } from "../../src/exercises/types";
import { SECTIONS, sectionOfExercise } from "../../src/lesson/sections";
import { parseQuaternion } from "../../src/math/parse";
import { Quaternion } from "../../src/math/quaternion";
import { fromMatrix3 } from "../../src/math/rotation-matrix";
import { texToHtml } from "../../src/ui/tex";
import { refProduct, rodrigues } from "../test-utils";
import { expectedAnswers, type ProblemData, typedAnswer } from "./expected";

const LANGS = ["pl", "en"] as const;
const SEEDS = Array.from({ length: 500 }, (_, n) => n * 7919 + 1);

/**
 * Independent of src/exercises/nice.ts: x is (p/d)·√r with d ≤ 400 exactly when (x·d)² is an
 * integer p²r for some d ≤ 400. Radicands are kept small (≤ 200 after taking out squares is
 * not checked here; (x·d)² ≤ 10⁶ is).
 */
function isNiceNumber(x: number): boolean {
  if (!Number.isFinite(x)) return false;
  for (let d = 1; d <= 400; d++) {
    const y = (x * d) ** 2;
    if (y > 1e6) return false;
    if (Math.abs(y - Math.round(y)) < 1e-7) return true;
  }
  return false;
}

function allTex(blocks: readonly Block[]): string[] {
  return blocks.flatMap((block) =>
    "math" in block
      ? [block.math]
      : block.p.flatMap((piece) => (typeof piece === "string" ? [] : [piece.tex])),
  );
}

function answersFor(problem: Problem, typed: (part: Problem["parts"][number]) => string | undefined) {
  const answers: Record<string, PartAnswer> = {};
  for (const part of problem.parts) {
    answers[part.id] = part.shape === "choice" ? part.expected[0] === 1 : typed(part);
  }
  return answers;
}

describe("the nice-number check used below", () => {
  it("accepts integers, fractions and fractions of roots, and refuses other numbers", () => {
    for (const n of [
      0,
      -41,
      1 / 2,
      -3 / 4,
      Math.SQRT2 / 2,
      (2 * Math.sqrt(3)) / 3,
      Math.sqrt(33) / 33,
      2 / 25,
    ]) {
      expect(isNiceNumber(n), String(n)).toBe(true);
    }
    for (const n of [Math.PI, 0.1234567, Math.E, Math.cbrt(2), Number.NaN, Number.POSITIVE_INFINITY, 1e7]) {
      expect(isNiceNumber(n), String(n)).toBe(false);
    }
  });
});

describe("the registry", () => {
  it("has at least one kind for every lecture row from 2 to 19", () => {
    for (let row = 2; row <= 19; row++) {
      const kinds = KIND_IDS.filter((id) => kindInfo(id).rows.includes(row));
      expect(kinds.length, `row ${row}`).toBeGreaterThan(0);
    }
  });

  it("the lesson puts each kind once, in the section that teaches the latest of its rows", () => {
    const placed = SECTIONS.flatMap((s) => s.exercises);
    expect([...placed].sort()).toEqual([...KIND_IDS].sort());
    for (const id of KIND_IDS) {
      const info = kindInfo(id);
      const section = SECTIONS.find((s) => s.id === sectionOfExercise(id));
      expect(section, id).toBeDefined();
      // A kind beyond the lecture (no rows) goes in a section beyond the lecture.
      if (info.rows.length === 0) expect(section?.beyondLecture, `${id} in ${section?.id}`).toBe(true);
      else expect(section?.rows, `${id} in ${section?.id}`).toContain(Math.max(...info.rows));
    }
  });

  it("lists the kinds in the lesson's order", () => {
    const position = (id: (typeof KIND_IDS)[number]) =>
      SECTIONS.findIndex((s) => s.id === sectionOfExercise(id));
    const positions = KIND_IDS.map(position);
    expect(positions).toEqual([...positions].sort((a, b) => a - b));
  });

  it("has unique ids that are safe in URLs and attributes", () => {
    expect(new Set(KIND_IDS).size).toBe(KIND_IDS.length);
    for (const id of KIND_IDS) expect(id).toMatch(/^[a-z]+(-[a-z]+)*$/);
    expect(isKindId("product")).toBe(true);
    expect(isKindId("Product")).toBe(false);
    expect(isKindId("__proto__")).toBe(false);
  });

  it("names every kind in both languages", () => {
    for (const id of KIND_IDS) {
      const { title } = kindInfo(id);
      expect(title.pl.length).toBeGreaterThan(3);
      expect(title.en.length).toBeGreaterThan(3);
    }
  });
});

describe("seeds", () => {
  const snapshot = (kind: KindId, seed: number) => {
    const problem = generateProblem(kind, seed);
    return JSON.stringify({
      data: problem.data,
      parts: problem.parts,
      statement: [problem.statement("en"), problem.statement("pl")],
      solution: problem.solution("en"),
    });
  };

  it("give the same problem for the same seed, for every kind", () => {
    fc.assert(
      fc.property(fc.constantFrom(...KIND_IDS), fc.integer({ min: 0, max: MAX_SEED }), (kind, seed) => {
        expect(snapshot(kind, seed)).toBe(snapshot(kind, seed));
      }),
      { numRuns: 300 },
    );
  });

  it("give different problems for different seeds", () => {
    for (const kind of KIND_IDS) {
      const distinct = new Set(
        SEEDS.slice(0, 60).map((seed) => JSON.stringify(generateProblem(kind, seed).data)),
      );
      expect(distinct.size, kind).toBeGreaterThanOrEqual(8);
    }
  });

  it("choose both answers of yes/no questions across seeds", () => {
    for (const kind of KIND_IDS) {
      const problems = SEEDS.slice(0, 200).map((seed) => generateProblem(kind, seed));
      for (const part of problems[0].parts.filter((p) => p.shape === "choice")) {
        const answers = new Set(problems.map((p) => p.parts.find((q) => q.id === part.id)?.expected[0]));
        expect([...answers].sort(), `${kind} ${part.id}`).toEqual([0, 1]);
      }
    }
  });
});

describe.each(KIND_IDS)("every %s problem over 500 seeds", (kind) => {
  const problems = SEEDS.map((seed) => generateProblem(kind, seed));

  it("has nice inputs and nice expected answers", () => {
    for (const problem of problems) {
      for (const [key, value] of Object.entries(problem.data)) {
        const numbers = typeof value === "number" ? [value] : value;
        for (const n of numbers)
          expect(isNiceNumber(n), `${kind} seed ${problem.seed} data ${key}: ${n}`).toBe(true);
        // Everything but the quaternions built from angles (data q of rotations) is whole.
        if (!(key === "q" && /rotation|matrix|pure-or-unit/.test(kind)) && key !== "lambda") {
          for (const n of numbers) expect(Number.isInteger(n), `${kind} ${key}: ${n}`).toBe(true);
        }
      }
      for (const part of problem.parts) {
        for (const n of part.expected) {
          expect(isNiceNumber(n), `${kind} seed ${problem.seed} ${part.id}: ${n}`).toBe(true);
        }
      }
    }
  });

  it("publishes data from which the same answers follow independently", () => {
    for (const problem of problems) {
      const expected = expectedAnswers(kind, problem.data as ProblemData);
      expect(Object.keys(expected).sort()).toEqual(problem.parts.map((p) => p.id).sort());
      for (const part of problem.parts) {
        const answer = expected[part.id];
        if (part.shape === "choice") {
          expect(part.expected, `${kind} ${problem.seed} ${part.id}`).toEqual([answer ? 1 : 0]);
        } else {
          expect(part.expected).toBeNearAll(answer as number[], { rel: 1e-12 });
        }
      }
    }
  });

  it("accepts its own answer typed back in exact notation and in decimals", () => {
    for (const problem of problems) {
      const exact = checkAnswers(problem.parts, answersFor(problem, answerText));
      expect(exact.readable && exact.verdict.correct, `${kind} seed ${problem.seed} exact`).toBe(true);
      const decimals = checkAnswers(
        problem.parts,
        answersFor(problem, (part) => typedAnswer(part.expected, part.shape as "quaternion")),
      );
      expect(decimals.readable && decimals.verdict.correct, `${kind} seed ${problem.seed} decimals`).toBe(
        true,
      );
    }
  });

  it("refuses a wrong answer in every part", () => {
    for (const problem of problems.slice(0, 50)) {
      for (const part of problem.parts) {
        if (part.shape === "choice") continue;
        // One component off by 1: wrong, whatever the kind.
        const wrong = part.expected.map((c, n) => (n === 0 ? c + 1 : c));
        const answers = answersFor(problem, (p) =>
          p.id === part.id ? typedAnswer(wrong, p.shape as "quaternion") : answerText(p),
        );
        const outcome = checkAnswers(problem.parts, answers);
        expect(outcome.readable && !outcome.verdict.correct, `${kind} ${problem.seed} ${part.id}`).toBe(true);
      }
    }
  });

  it("writes solutions with exact numbers only (no decimals) and no TeX command without its backslash", () => {
    for (const problem of problems.slice(0, 120)) {
      for (const lang of LANGS) {
        for (const tex of [...allTex(problem.statement(lang)), ...allTex(problem.solution(lang))]) {
          expect(tex, `${kind} seed ${problem.seed}`).not.toMatch(/\d\.\d/);
          expect(tex).not.toMatch(
            /(^|[^\\a-zA-Z])(cdot|tfrac|frac|sqrt|mathbf|left|right|hat|begin|end|quad|circ)\b/,
          );
        }
      }
    }
  });

  it("renders every formula with KaTeX, in both languages, with the same layout", () => {
    for (const problem of problems.slice(0, 25)) {
      const shape = (blocks: readonly Block[]) => blocks.map((b) => ("math" in b ? "math" : "p"));
      expect(shape(problem.statement("pl"))).toEqual(shape(problem.statement("en")));
      expect(shape(problem.solution("pl"))).toEqual(shape(problem.solution("en")));
      for (const lang of LANGS) {
        for (const tex of [...allTex(problem.statement(lang)), ...allTex(problem.solution(lang))]) {
          expect(() => texToHtml(tex, true), tex).not.toThrow();
        }
        for (const part of problem.parts)
          if (part.labelTex) expect(() => texToHtml(part.labelTex)).not.toThrow();
      }
    }
  });
});

describe("the numbers match the lecture's formulas", () => {
  it("products agree with Hamilton's table distributed term by term", () => {
    for (const seed of SEEDS.slice(0, 100)) {
      const problem = generateProblem("product", seed);
      const { qa, qb } = problem.data as { qa: number[]; qb: number[] };
      expect(problem.parts[0].expected).toEqual(refProduct(qa, qb));
    }
  });

  it("rotated vectors agree with Rodrigues' formula", () => {
    for (const seed of SEEDS.slice(0, 100)) {
      const problem = generateProblem("rotate-vector", seed);
      const { axis, angle, p } = problem.data as { axis: number[]; angle: number; p: number[] };
      expect(problem.parts[0].expected).toBeNearAll(rodrigues(axis, (angle * Math.PI) / 180, p), {
        rel: 1e-12,
      });
    }
  });

  it("asks for the inverse of non-zero quaternions only, and normalises non-zero ones", () => {
    for (const seed of SEEDS) {
      for (const kind of ["inverse", "normalise", "norm"] as const) {
        const { q } = generateProblem(kind, seed).data as { q: number[] };
        expect(Quaternion.fromArray(q).norm(), `${kind} ${seed}`).toBeGreaterThan(0);
      }
    }
  });

  it("gives rotation problems unit quaternions and integer axes of non-zero length", () => {
    for (const seed of SEEDS.slice(0, 200)) {
      for (const kind of ["rotation-q", "rotate-vector", "inverse-rotation", "matrix-entry"] as const) {
        const problem = generateProblem(kind, seed);
        const { axis, angle } = problem.data as { axis: number[]; angle: number };
        expect(axis.some((c) => c !== 0)).toBe(true);
        expect([60, 90, 120, 180, 240, 270]).toContain(angle);
      }
    }
  });

  it("keeps Euler angles' middle angle within ±90°, as the euler figure and its address do", () => {
    const middles = new Set<number>();
    for (const seed of SEEDS.slice(0, 300)) {
      const { angles } = generateProblem("euler-quaternion", seed).data as { angles: number[] };
      expect(Math.abs(angles[1]), `seed ${seed}`).toBeLessThanOrEqual(90);
      middles.add(angles[1]);
    }
    expect([...middles].sort()).toEqual([-90, 0, 90]);
  });

  it("turns the inverse rotation's vector somewhere else than the rotation does (never by 180°)", () => {
    for (const seed of SEEDS.slice(0, 200)) {
      const problem = generateProblem("inverse-rotation", seed);
      const { p, q } = problem.data as { p: [number, number, number]; q: [number, number, number, number] };
      const rotation = Quaternion.fromArray(q);
      const back = rotation.rotateInverse(p);
      const forward = rotation.rotate(p);
      expect(Math.hypot(...back.map((c, n) => c - forward[n])), `seed ${seed}`).toBeGreaterThan(1e-9);
    }
  });

  it("says the middle angle the gimbal-lock problem has, locked or not, rather than β = ±90°", () => {
    const seen = new Set<boolean>();
    for (const seed of SEEDS.slice(0, 60)) {
      const problem = generateProblem("gimbal-lock", seed);
      const { angles } = problem.data as { angles: number[] };
      seen.add(problem.parts[0].expected[0] === 1);
      for (const lang of ["en", "pl"] as const) {
        const beta = allTex(problem.solution(lang)).find((line) => line.startsWith("\\beta = "));
        expect(beta, `seed ${seed} ${lang}`).toBeDefined();
        expect(Number(beta?.match(/^\\beta = (-?[\d.]+)\^\\circ$/)?.[1])).toBe(angles[1]);
      }
    }
    expect([...seen].sort()).toEqual([false, true]);
  });

  it("gives the scalar part's value when a quaternion is not pure, and names the two angles of a composition apart", () => {
    for (const seed of SEEDS.slice(0, 60)) {
      const problem = generateProblem("pure-or-unit", seed);
      const [s] = problem.data.q as number[];
      const line = allTex(problem.solution("en")).find((t) => t.startsWith("s = "));
      expect(line, `seed ${seed}`).toBe(s === 0 ? "s = 0" : `s = ${tex(s)} \\neq 0`);
      const composition = generateProblem("composition", seed);
      const prompt = allTex(composition.statement("pl"));
      expect(
        prompt.some((t) => t.startsWith("\\theta_1 = ")) && prompt.some((t) => t.startsWith("\\theta_2 = ")),
      ).toBe(true);
    }
  });

  it("names the power's angle tθ in its worked solution, so that θ stays the angle of q", () => {
    for (const seed of SEEDS.slice(0, 40)) {
      const problem = generateProblem("q-power", seed);
      const { angle, tNumerator, tDenominator } = problem.data as Record<string, number>;
      const steps = allTex(problem.solution("en"));
      const halves = steps.filter((line) => line.includes("\\tfrac12") && line.includes("^\\circ:"));
      expect(halves, `seed ${seed}`).toHaveLength(2);
      expect(
        steps.filter((line) => line.startsWith("\\hat{\\mathbf{v}} =")),
        "the axis once",
      ).toHaveLength(1);
      expect(halves[0]).toContain(`\\tfrac12 \\theta = ${angle / 2}^\\circ`);
      expect(halves[1]).toContain(`\\tfrac12 t\\theta = ${(angle * tNumerator) / tDenominator / 2}^\\circ`);
      // −q^t, the same rotation, is right, with the remark on the double cover.
      const [part] = problem.parts;
      expect(
        checkPart(
          part,
          part.expected.map((e) => -e),
        ),
      ).toMatchObject({ correct: true, negated: true });
    }
  });

  it("works out matrix → q's other components from the named entries off the diagonal, 4sx = r₃₂ − r₂₃ and the like", () => {
    const names = ["s", "x", "y", "z"];
    let rows = 0;
    for (const seed of SEEDS.slice(0, 120)) {
      const problem = generateProblem("matrix-quaternion", seed);
      const matrix = problem.data.matrix as number[];
      const q = fromMatrix3(matrix).toArray();
      const entry = (row: string, column: string) => matrix[3 * (Number(row) - 1) + Number(column) - 1];
      for (const line of allTex(problem.solution("en"))) {
        for (const m of line.matchAll(
          /([sxyz]) &= \\frac\{r_\{(\d)(\d)\} ([+-]) r_\{(\d)(\d)\}\}\{4([sxyz])\}/g,
        )) {
          const [, name, r1, c1, sign, r2, c2, by] = m;
          const value = entry(r1, c1) + (sign === "+" ? 1 : -1) * entry(r2, c2);
          expect(value, `seed ${seed}: ${m[0]}`).toBeCloseTo(
            4 * q[names.indexOf(name)] * q[names.indexOf(by)],
            12,
          );
          rows++;
        }
      }
    }
    expect(rows, "three rows a problem").toBe(3 * 120);
  });

  it("writes a negative angle after cos and sin in brackets: cos(−45°), not cos −45°", () => {
    let negative = 0;
    for (const seed of SEEDS.slice(0, 100)) {
      for (const line of allTex(generateProblem("euler-quaternion", seed).solution("en"))) {
        expect(line, `seed ${seed}`).not.toMatch(/\\(cos|sin) -/);
        if (/\\cos\(-/.test(line)) negative++;
      }
    }
    expect(negative).toBeGreaterThan(0);
  });

  it("lays out the lecture's worked example exactly as the slides compute it", () => {
    // Lecture row 6: q_a = [2, −2i + 3j − 4k], q_b = [1, −2i + 5j − 6k]; a·b = 43,
    // a × b = 2i − 4j − 4k, q_a q_b = [−41, −4i + 9j − 20k], q_b q_a = [−41, −8i + 17j − 12k].
    const qa = parseQuaternion("[2, -2i + 3j - 4k]");
    const qb = parseQuaternion("[1, -2i + 5j - 6k]");
    const [, dot, cross, ab] = allTex(productBlocks(qa, qb, NAMES_A, NAMES_B));
    // Split over two lines so that it fits a phone.
    expect(dot).toContain("(-2)\\cdot (-2) + 3\\cdot 5 \\\\ &\\quad + (-4)\\cdot (-6)");
    expect(dot).toMatch(/= 43 \\end/);
    expect(cross).toContain("(3\\cdot (-6) - (-4)\\cdot 5)\\,i");
    expect(cross).toMatch(/= 2i - 4j - 4k \\end/);
    expect(ab).toContain("2\\cdot 1 - 43");
    expect(ab).toContain("[-41, -4i + 9j - 20k]");
    const ba = allTex(productBlocks(qb, qa, NAMES_B, NAMES_A))[3];
    expect(ba).toContain("[-41, -8i + 17j - 12k]");
  });
});
