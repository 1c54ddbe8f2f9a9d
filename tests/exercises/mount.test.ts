// @vitest-environment happy-dom
/**
 * The exercises in a page: placeholders filled in both languages, `?exercise=KIND&seed=N`,
 * Enter and the Check button, feedback per component, unreadable answers (role=alert, not an
 * attempt), −q for rotations, progress in localStorage (versioned, validated, surviving a
 * re-mount, reset in two clicks), storage that throws, "new problem" and the address.
 * Answers are computed from the page's data-problem with the Quaternion module (./expected.ts).
 */

import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { generateProblem, KIND_IDS, type KindId, kindInfo } from "../../src/exercises/kinds";
import { type MountExercisesOptions, type MountedExercises, mountExercises } from "../../src/exercises/mount";
import { STORAGE_KEY } from "../../src/exercises/progress";
import type { Lang } from "../../src/i18n/lang";
import { sectionOfExercise } from "../../src/lesson/sections";
import { expectedAnswers, type ProblemData, typedAnswer } from "./expected";

let consoleErrors: ReturnType<typeof vi.spyOn>;
let mounted: MountedExercises[] = [];

beforeEach(() => {
  consoleErrors = vi.spyOn(console, "error").mockImplementation(() => {});
  localStorage.clear();
  history.replaceState(null, "", "/");
});

afterEach(() => {
  for (const m of mounted) m.dispose();
  mounted = [];
  document.body.replaceChildren();
  expect(consoleErrors).not.toHaveBeenCalled();
  vi.restoreAllMocks();
});

/** A page with one placeholder per kind, placed as the lesson places it, and optionally a progress panel. */
function page(kinds: readonly string[], panel = false): HTMLElement {
  const root = document.createElement("main");
  for (const kind of kinds) {
    const placeholder = document.createElement("div");
    placeholder.dataset.exercise = kind;
    const section = sectionOfExercise(kind);
    if (section) placeholder.dataset.section = section;
    root.append(placeholder);
  }
  if (panel) {
    const box = document.createElement("div");
    box.dataset.exerciseProgress = "";
    root.append(box);
  }
  document.body.append(root);
  return root;
}

/** Seeds 101, 102, … for "new problem", so tests know what comes next. */
function seeds(start = 100): () => number {
  let n = start;
  return () => {
    n += 1;
    return n;
  };
}

function mount(root: HTMLElement, lang: Lang = "en", search = "", options: MountExercisesOptions = {}) {
  const m = mountExercises(root, lang, new URLSearchParams(search), { newSeed: seeds(), ...options });
  mounted.push(m);
  return m;
}

function exercise(root: ParentNode, kind: string): HTMLElement {
  const element = root.querySelector<HTMLElement>(`[data-exercise="${kind}"]`);
  if (!element) throw new Error(`no exercise ${kind}`);
  return element;
}

function textInput(box: HTMLElement, part: string): HTMLInputElement {
  const input = box.querySelector<HTMLInputElement>(`input[type="text"][data-part="${part}"]`);
  if (!input) throw new Error(`no input ${part}`);
  return input;
}

function pressEnter(target: HTMLElement): void {
  target.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter", bubbles: true, cancelable: true }));
}

/** Types the right answer into every part, computed from the page's own data. */
function answerCorrectly(
  box: HTMLElement,
  transform: (values: number[], part: string) => number[] = (v) => v,
): void {
  const kind = box.dataset.exercise as string;
  const answers = expectedAnswers(kind, JSON.parse(box.dataset.problem as string) as ProblemData);
  for (const part of box.querySelectorAll<HTMLElement>(".exercise-part")) {
    const id = part.dataset.part as string;
    const shape = part.dataset.shape as "quaternion" | "vector" | "number" | "row" | "choice";
    const answer = answers[id];
    if (shape === "choice") {
      const value = answer ? "yes" : "no";
      const radio = part.querySelector<HTMLInputElement>(`input[value="${value}"]`);
      if (radio) radio.checked = true;
    } else {
      textInput(box, id).value = typedAnswer(transform(answer as number[], id), shape);
    }
  }
}

function firstField(box: HTMLElement): HTMLInputElement {
  return box.querySelector("input") as HTMLInputElement;
}

function verdict(box: HTMLElement): string | undefined {
  return box.querySelector<HTMLElement>(".exercise-feedback")?.dataset.verdict;
}

function sectionCounts(box: HTMLElement): string {
  return box.querySelector(".exercise-progress-section")?.textContent ?? "";
}

function stored(): unknown {
  const text = localStorage.getItem(STORAGE_KEY);
  return text === null ? null : JSON.parse(text);
}

describe("placeholders", () => {
  for (const lang of ["pl", "en"] as const) {
    it(`fill with a problem of their kind, in ${lang}`, () => {
      const root = page(KIND_IDS);
      mount(root, lang);
      for (const kind of KIND_IDS) {
        const box = exercise(root, kind);
        const title = box.querySelector("h3")?.textContent ?? "";
        expect(title).toBe(`${lang === "pl" ? "Zadanie" : "Exercise"}: ${kindInfo(kind).title[lang]}`);
        expect(box.querySelector(".exercise-check")?.textContent).toBe(lang === "pl" ? "Sprawdź" : "Check");
        const seed = Number(box.dataset.seed);
        expect(JSON.parse(box.dataset.problem as string)).toEqual(
          JSON.parse(JSON.stringify(generateProblem(kind, seed).data)),
        );
        expect(box.querySelectorAll(".katex").length).toBeGreaterThan(0);
        // Every text field has a name for screen readers and a hint it points at.
        for (const input of box.querySelectorAll<HTMLInputElement>('input[type="text"]')) {
          expect(input.getAttribute("aria-label")).toMatch(lang === "pl" ? /^Odpowiedź: / : /^Answer: /);
          const hint = input.getAttribute("aria-describedby")?.split(" ")[0] ?? "";
          expect(document.getElementById(hint)?.textContent).toMatch(
            lang === "pl" ? /Na przykład|Cztery/ : /For example|Four/,
          );
        }
      }
    });
  }

  it("with an unknown kind, say so and list the valid kinds", () => {
    const root = page(["produkt"]);
    mount(root, "en");
    const alert = exercise(root, "produkt").querySelector('[role="alert"]');
    expect(alert?.textContent).toContain("“produkt”");
    for (const kind of KIND_IDS) expect(alert?.textContent).toContain(kind);
  });

  it("keep their seeds across a language switch when given them", () => {
    const root = page(["norm", "product"]);
    const first = mount(root, "en");
    const kept = first.seeds();
    first.dispose();
    mount(root, "pl", "", { seeds: kept });
    expect(Number(exercise(root, "norm").dataset.seed)).toBe(kept.get("norm"));
    expect(Number(exercise(root, "product").dataset.seed)).toBe(kept.get("product"));
  });

  it("keep the problem the page printed (data-first-seed) when nothing else names one", () => {
    const root = page(["norm", "product"]);
    exercise(root, "norm").dataset.firstSeed = "1";
    exercise(root, "product").dataset.firstSeed = "1x";
    mount(root, "en");
    expect(exercise(root, "norm").dataset.seed).toBe("1");
    expect(JSON.parse(exercise(root, "norm").dataset.problem as string)).toEqual(
      JSON.parse(JSON.stringify(generateProblem("norm", 1).data)),
    );
    // An unreadable printed seed is no seed: a fresh problem, from newSeed (100, 101, …).
    expect(Number(exercise(root, "product").dataset.seed)).toBeGreaterThanOrEqual(100);
  });

  it("refuse seeds from outside that no generator takes, and start those afresh", () => {
    const root = page(["norm", "product", "inverse"]);
    mount(root, "en", "", {
      seeds: new Map([
        ["norm", -5],
        ["product", 1.5],
        ["inverse", 42],
      ]),
    });
    expect(Number(exercise(root, "norm").dataset.seed)).toBeGreaterThanOrEqual(100);
    expect(Number(exercise(root, "product").dataset.seed)).toBeGreaterThanOrEqual(100);
    expect(exercise(root, "inverse").dataset.seed).toBe("42");
  });
});

describe("?exercise=KIND&seed=N", () => {
  it("opens that problem, scrolled into view, with the answer field focused", () => {
    const scrolled = vi.spyOn(HTMLElement.prototype, "scrollIntoView").mockImplementation(() => {});
    const root = page(["norm", "product"]);
    mount(root, "en", "exercise=product&seed=7");
    const box = exercise(root, "product");
    expect(box.dataset.seed).toBe("7");
    expect(JSON.parse(box.dataset.problem as string)).toEqual(
      JSON.parse(JSON.stringify(generateProblem("product", 7).data)),
    );
    expect(scrolled).toHaveBeenCalledTimes(1);
    expect(scrolled.mock.contexts[0]).toBe(box);
    expect(document.activeElement).toBe(textInput(box, "ab"));
    // The other exercise gets a fresh seed, not 7.
    expect(exercise(root, "norm").dataset.seed).toBe("101");
  });

  it("with an unreadable seed, gives a new problem and says why", () => {
    const root = page(["norm"]);
    mount(root, "pl", "exercise=norm&seed=7e3");
    const box = exercise(root, "norm");
    expect(box.dataset.seed).toBe("101");
    expect(box.querySelector(".exercise-notes [role='alert']")?.textContent).toContain("„7e3”");
  });

  it("with an unknown kind, says so above the first exercise", () => {
    const root = page(["norm"]);
    mount(root, "en", "exercise=nrom&seed=3");
    const alert = root.querySelector(':scope > [role="alert"]');
    expect(alert?.textContent).toContain("“nrom”");
    expect(alert?.textContent).toContain("norm");
  });
});

describe("checking", () => {
  it.each(KIND_IDS)("%s: Enter checks, and the right answer is right in every part", (kind) => {
    const root = page([kind]);
    mount(root, "en", `exercise=${kind}&seed=7`);
    const box = exercise(root, kind);
    answerCorrectly(box);
    pressEnter(firstField(box));
    expect(verdict(box)).toBe("correct");
    for (const part of box.querySelectorAll<HTMLElement>(".exercise-part"))
      expect(part.dataset.verdict).toBe("correct");
    expect(box.querySelector(".exercise-verdict")?.textContent).toBe("✓ Correct!");
    const solution = box.querySelector("details.exercise-solution") as HTMLDetailsElement;
    expect(solution.hidden).toBe(false);
    expect(solution.open).toBe(true);
    expect(solution.querySelectorAll(".katex").length).toBeGreaterThan(0);
    expect(sectionCounts(box)).toBe("This section: 1 solved of 1 attempted.");
  });

  it("the Check button checks too", () => {
    const root = page(["norm"]);
    mount(root, "en", "exercise=norm&seed=3");
    const box = exercise(root, "norm");
    answerCorrectly(box);
    (box.querySelector(".exercise-check") as HTMLButtonElement).click();
    expect(verdict(box)).toBe("correct");
  });

  it("a wrong answer says in words which components are right and which wrong", () => {
    const root = page(["product"]);
    mount(root, "en", "exercise=product&seed=7");
    const box = exercise(root, "product");
    answerCorrectly(box, (values) => values.map((c, n) => (n === 2 ? c + 1 : c)));
    pressEnter(textInput(box, "ab"));
    expect(verdict(box)).toBe("incorrect");
    const line = box.querySelector('[data-part="ab"] .exercise-part-verdict')?.textContent ?? "";
    expect(line).toContain("s ✓ right");
    expect(line).toContain("i ✓ right");
    expect(line).toContain("j ✗ wrong");
    expect(line).toContain("k ✓ right");
    expect(line).toContain("Read as: [");
    expect(box.querySelector(".exercise-verdict")?.textContent).toMatch(/^✗ Not yet: 0 of 1 answer is right/);
    // The solution is offered, closed, so the student can try again first.
    const solution = box.querySelector("details.exercise-solution") as HTMLDetailsElement;
    expect(solution.hidden).toBe(false);
    expect(solution.open).toBe(false);
    expect(sectionCounts(box)).toBe("This section: 0 solved of 1 attempted.");
    // Trying again on the same problem: solved now, still one attempted problem.
    answerCorrectly(box);
    pressEnter(textInput(box, "ab"));
    expect(sectionCounts(box)).toBe("This section: 1 solved of 1 attempted.");
  });

  it("in Polish, says it in Polish", () => {
    const root = page(["norm"]);
    mount(root, "pl", "exercise=norm&seed=3");
    const box = exercise(root, "norm");
    textInput(box, "norm").value = "1000";
    pressEnter(textInput(box, "norm"));
    expect(box.querySelector(".exercise-verdict")?.textContent).toMatch(
      /^✗ Jeszcze nie\. Dobre odpowiedzi: 0 z 1\./,
    );
    expect(box.querySelector(".exercise-part-verdict")?.textContent).toContain("✗ źle");
    const summary = box.querySelector("summary");
    expect(summary?.textContent).toBe("Pokaż rozwiązanie krok po kroku");
    // Open, it is the solution's title, not an offer to show it.
    summary?.closest("details")?.toggleAttribute("open", true);
    summary?.closest("details")?.dispatchEvent(new Event("toggle"));
    expect(summary?.textContent).toBe("Rozwiązanie krok po kroku");
    expect(sectionCounts(box)).toBe("Ta sekcja: rozwiązane 0 z 1 rozpoczętego.");
  });

  it("accepts −q for a rotation quaternion and explains the double cover", () => {
    const root = page(["rotation-q"]);
    mount(root, "en", "exercise=rotation-q&seed=7");
    const box = exercise(root, "rotation-q");
    answerCorrectly(box, (values) => values.map((c) => -c));
    pressEnter(textInput(box, "q"));
    expect(verdict(box)).toBe("correct");
    expect(box.querySelector(".exercise-remark")?.textContent).toContain("(−q)p(−q)⁻¹ = qpq⁻¹");
  });

  it("does not accept −q where the answer is not a rotation", () => {
    const root = page(["product"]);
    mount(root, "en", "exercise=product&seed=7");
    const box = exercise(root, "product");
    answerCorrectly(box, (values) => values.map((c) => -c));
    pressEnter(textInput(box, "ab"));
    expect(verdict(box)).toBe("incorrect");
  });
});

describe("unreadable answers", () => {
  it("show what could not be read next to the field, and are not an attempt", () => {
    const root = page(["product"]);
    mount(root, "en", "exercise=product&seed=7");
    const box = exercise(root, "product");
    const input = textInput(box, "ab");
    input.value = "[1, 2i + 3q]";
    pressEnter(input);
    const alert = box.querySelector<HTMLElement>('[data-part="ab"] [role="alert"]') as HTMLElement;
    expect(alert.hidden).toBe(false);
    expect(alert.textContent).toBe("“q” is not a number or one of the units i, j, k.");
    expect(input.getAttribute("aria-invalid")).toBe("true");
    expect(input.getAttribute("aria-describedby")).toContain(alert.id);
    expect(verdict(box)).toBeUndefined();
    expect(sectionCounts(box)).toBe("This section: 0 solved of 0 attempted.");
    expect(stored()).toBeNull();
    // Corrected: the message goes, and now it counts.
    answerCorrectly(box);
    pressEnter(input);
    expect(alert.hidden).toBe(true);
    expect(input.hasAttribute("aria-invalid")).toBe(false);
    expect(verdict(box)).toBe("correct");
  });

  it("are described in Polish on the Polish page", () => {
    const root = page(["vector-part"]);
    mount(root, "pl", "exercise=vector-part&seed=7");
    const box = exercise(root, "vector-part");
    textInput(box, "s").value = "2,5";
    textInput(box, "v").value = "(1, 2";
    pressEnter(textInput(box, "s"));
    const alerts = [...box.querySelectorAll<HTMLElement>('[role="alert"]')].filter((a) => !a.hidden);
    expect(alerts.map((a) => a.textContent)).toEqual([
      "Użyj kropki dziesiętnej zamiast przecinka: 2.5 zamiast 2,5.",
      "Nawias „(” nie został zamknięty.",
    ]);
    expect(document.activeElement).toBe(textInput(box, "s"));
  });

  it("a yes/no question with nothing chosen asks for a choice and does not count", () => {
    const root = page(["pure-or-unit"]);
    mount(root, "en", "exercise=pure-or-unit&seed=7");
    const box = exercise(root, "pure-or-unit");
    const yes = box.querySelector<HTMLInputElement>(
      '[data-part="pure"] input[value="yes"]',
    ) as HTMLInputElement;
    yes.checked = true;
    pressEnter(yes);
    const alert = box.querySelector<HTMLElement>('[data-part="unit"] [role="alert"]') as HTMLElement;
    expect(alert.hidden).toBe(false);
    expect(alert.textContent).toBe("Choose yes or no.");
    expect(sectionCounts(box)).toBe("This section: 0 solved of 0 attempted.");
  });

  it("are never inserted as HTML", () => {
    const root = page(["norm"]);
    mount(root, "en");
    const box = exercise(root, "norm");
    const input = textInput(box, "norm");
    input.value = '<img src="x" onerror="alert(1)">';
    pressEnter(input);
    expect(document.querySelector("img")).toBeNull();
    expect(box.querySelector('[role="alert"]:not([hidden])')?.textContent).toContain("<img");
  });
});

describe("progress", () => {
  function solve(root: HTMLElement, kind: KindId): void {
    const box = exercise(root, kind);
    answerCorrectly(box);
    pressEnter(firstField(box));
  }

  it("shows a section's progress line once, under its last exercise", () => {
    // sum-difference and scalar-multiple are both in "addition"; norm is a section of its own.
    const root = page(["sum-difference", "scalar-multiple", "norm"]);
    mount(root);
    const lines = (kind: string) => exercise(root, kind).querySelectorAll(".exercise-progress").length;
    expect([lines("sum-difference"), lines("scalar-multiple"), lines("norm")]).toEqual([0, 1, 1]);
    expect(root.querySelectorAll(".exercise-progress button").length).toBe(2);
    solve(root, "sum-difference");
    expect(sectionCounts(exercise(root, "scalar-multiple"))).toBe("This section: 1 solved of 1 attempted.");
  });

  it("is stored under one versioned key and survives a re-mount", () => {
    const root = page(["norm", "product", "rotation-q"], true);
    const first = mount(root, "en", "exercise=norm&seed=5");
    solve(root, "norm");
    const box = exercise(root, "product");
    textInput(box, "ab").value = "0";
    pressEnter(textInput(box, "ab"));
    expect(stored()).toEqual({
      version: 1,
      sections: { norm: { attempted: 1, solved: 1 }, product: { attempted: 1, solved: 0 } },
      problems: { "norm:5": 2, [`product:${box.dataset.seed}`]: 1 },
    });
    first.dispose();
    expect(exercise(root, "norm").childElementCount).toBe(0);
    mount(root, "en", "exercise=norm&seed=5");
    expect(sectionCounts(exercise(root, "norm"))).toBe("This section: 1 solved of 1 attempted.");
    expect(exercise(root, "rotation-q").querySelector(".exercise-progress-total")?.textContent).toBe(
      "All exercises: 1 solved of 2 attempted.",
    );
    // The same problem solved again after the reload counts once.
    solve(root, "norm");
    expect(sectionCounts(exercise(root, "norm"))).toBe("This section: 1 solved of 1 attempted.");
    const panel = root.querySelector("[data-exercise-progress]") as HTMLElement;
    expect(panel.querySelector(".exercise-summary-total")?.textContent).toBe(
      "All exercises: 1 solved of 2 attempted.",
    );
    expect(panel.querySelector('li[data-section="norm"]')?.textContent).toContain("1 solved of 1 attempted");
  });

  it("counts an exercise placed without a section on its own", () => {
    const root = page(["norm"]);
    delete exercise(root, "norm").dataset.section;
    mount(root, "en", "exercise=norm&seed=5");
    solve(root, "norm");
    expect(stored()).toMatchObject({ sections: { exercises: { attempted: 1, solved: 1 } } });
    expect(sectionCounts(exercise(root, "norm"))).toBe("This section: 1 solved of 1 attempted.");
  });

  it("lists in the summary every section with stored counts, so its lines add up to the total", () => {
    localStorage.setItem(
      STORAGE_KEY,
      JSON.stringify({
        version: 1,
        sections: { norm: { attempted: 1, solved: 1 }, product: { attempted: 2, solved: 1 } },
        problems: {},
      }),
    );
    const root = page(["norm"], true);
    mount(root, "en");
    const panel = root.querySelector("[data-exercise-progress]") as HTMLElement;
    const listed = [...panel.querySelectorAll("li")].map((li) => li.getAttribute("data-section"));
    expect(listed).toEqual(["norm", "product"]);
    expect(panel.querySelector(".exercise-summary-total")?.textContent).toBe(
      "All exercises: 2 solved of 3 attempted.",
    );
  });

  it("updates every exercise's counts at once", () => {
    const root = page(["rotation-q", "rotate-vector"]);
    mount(root, "en");
    solve(root, "rotation-q");
    // Both kinds belong to the section "rotation".
    expect(sectionCounts(exercise(root, "rotate-vector"))).toBe("This section: 1 solved of 1 attempted.");
  });

  it.each([
    ["not JSON", "{not json"],
    ["another version", JSON.stringify({ version: 2, sections: {}, problems: {} })],
    [
      "negative counts",
      JSON.stringify({ version: 1, sections: { norm: { attempted: -1, solved: 0 } }, problems: {} }),
    ],
    [
      "more solved than attempted",
      JSON.stringify({ version: 1, sections: { norm: { attempted: 1, solved: 3 } }, problems: {} }),
    ],
    ["a bad problem key", JSON.stringify({ version: 1, sections: {}, problems: { "<x>": 2 } })],
    ["an array", "[]"],
    ["null", "null"],
  ])("ignores a stored value that is %s", (_, value) => {
    localStorage.setItem(STORAGE_KEY, value);
    const root = page(["norm"]);
    mount(root, "en", "exercise=norm&seed=5");
    expect(sectionCounts(exercise(root, "norm"))).toBe("This section: 0 solved of 0 attempted.");
    solve(root, "norm");
    expect(stored()).toMatchObject({ version: 1, sections: { norm: { attempted: 1, solved: 1 } } });
  });

  it("resets after a second click, not after one", () => {
    const root = page(["norm"], true);
    mount(root, "en", "exercise=norm&seed=5");
    solve(root, "norm");
    const box = exercise(root, "norm");
    const reset = box.querySelector(".exercise-reset") as HTMLButtonElement;
    reset.click();
    expect(reset.textContent).toBe("Click again to erase all progress");
    expect(sectionCounts(box)).toBe("This section: 1 solved of 1 attempted.");
    // Leaving the button disarms it: the next click only asks again.
    reset.dispatchEvent(new FocusEvent("blur"));
    expect(reset.textContent).toBe("Reset progress");
    reset.click();
    expect(sectionCounts(box)).toBe("This section: 1 solved of 1 attempted.");
    reset.click();
    expect(sectionCounts(box)).toBe("This section: 0 solved of 0 attempted.");
    expect(stored()).toBeNull();
    expect(box.querySelector(".exercise-reset-box [role='status']")?.textContent).toBe("Progress erased.");
    const panel = root.querySelector("[data-exercise-progress]") as HTMLElement;
    expect(panel.querySelector(".exercise-summary-total")?.textContent).toBe(
      "All exercises: 0 solved of 0 attempted.",
    );
  });

  it("disarms the reset button by itself after a few seconds", () => {
    vi.useFakeTimers();
    try {
      const root = page(["norm"]);
      mount(root, "en");
      const reset = exercise(root, "norm").querySelector(".exercise-reset") as HTMLButtonElement;
      reset.click();
      vi.advanceTimersByTime(6000);
      expect(reset.textContent).toBe("Reset progress");
    } finally {
      vi.useRealTimers();
    }
  });

  it("keeps working in memory when localStorage throws on access, and says it does not remember", () => {
    vi.spyOn(window, "localStorage", "get").mockImplementation(() => {
      throw new DOMException("The operation is insecure.", "SecurityError");
    });
    const root = page(["norm"], true);
    mount(root, "pl", "exercise=norm&seed=5");
    const box = exercise(root, "norm");
    expect(box.querySelector(".exercise-progress-note")?.textContent).toContain(
      "postęp nie zostanie zachowany",
    );
    solve(root, "norm");
    expect(verdict(box)).toBe("correct");
    expect(sectionCounts(box)).toBe("Ta sekcja: rozwiązane 1 z 1 rozpoczętego.");
    (box.querySelector(".exercise-reset") as HTMLButtonElement).click();
    (box.querySelector(".exercise-reset") as HTMLButtonElement).click();
    expect(sectionCounts(box)).toBe("Ta sekcja: jeszcze nic nie rozpoczęto.");
  });

  it("keeps working when setItem throws (a full quota), and then says it does not remember", () => {
    const failing: Storage = {
      length: 0,
      clear: () => {},
      getItem: () => null,
      key: () => null,
      removeItem: () => {},
      setItem: () => {
        throw new DOMException("Quota exceeded", "QuotaExceededError");
      },
    };
    const root = page(["norm"]);
    mount(root, "en", "exercise=norm&seed=5", { storage: failing });
    const box = exercise(root, "norm");
    expect(box.querySelector(".exercise-progress-note")?.textContent).toBe("");
    solve(root, "norm");
    expect(sectionCounts(box)).toBe("This section: 1 solved of 1 attempted.");
    expect(box.querySelector(".exercise-progress-note")?.textContent).toContain("not kept after a reload");
  });
});

describe("new problem", () => {
  it("shows the next seed's problem and writes it into the address, keeping the page", () => {
    history.replaceState(null, "", "/pl/?scene=units&a=i#scene-units");
    const before = history.length;
    const root = page(["inverse"]);
    mount(root, "pl", location.search);
    const box = exercise(root, "inverse");
    expect(box.dataset.seed).toBe("101");
    textInput(box, "inverse").value = "0";
    pressEnter(textInput(box, "inverse"));
    (box.querySelector(".exercise-new") as HTMLButtonElement).click();
    expect(box.dataset.seed).toBe("102");
    expect(JSON.parse(box.dataset.problem as string)).toEqual(
      JSON.parse(JSON.stringify(generateProblem("inverse", 102).data)),
    );
    const params = new URLSearchParams(location.search);
    expect([...params.keys()].sort()).toEqual(["exercise", "seed"]);
    expect(location.pathname).toBe("/pl/");
    expect(params.get("exercise")).toBe("inverse");
    expect(params.get("seed")).toBe("102");
    expect(location.hash).toBe("");
    expect(history.length).toBe(before);
    // A fresh problem: no feedback, no solution, empty field, focused.
    expect(verdict(box)).toBeUndefined();
    expect((box.querySelector("details.exercise-solution") as HTMLElement).hidden).toBe(true);
    expect(textInput(box, "inverse").value).toBe("");
    expect(document.activeElement).toBe(textInput(box, "inverse"));
  });
});

describe("work kept across a reload", () => {
  it("keeps the problem, the typed answer and the verdict, and checks it again", () => {
    const root = page(["norm"]);
    const first = mount(root);
    const box = exercise(root, "norm");
    const seed = box.dataset.seed;
    textInput(box, "norm").value = "7";
    pressEnter(textInput(box, "norm"));
    expect(verdict(box)).toBe("incorrect");
    first.dispose();
    // A reload: a fresh mount, whose new seeds would be other problems.
    mount(root, "en", "", { newSeed: seeds(500) });
    const again = exercise(root, "norm");
    expect(again.dataset.seed).toBe(seed);
    expect(textInput(again, "norm").value).toBe("7");
    expect(verdict(again)).toBe("incorrect");
  });

  it("keeps what is typed but not yet checked, unchecked", () => {
    const root = page(["pure-or-unit", "inverse"]);
    const first = mount(root);
    const inverse = exercise(root, "inverse");
    textInput(inverse, "inverse").value = "[1/2, i]";
    textInput(inverse, "inverse").dispatchEvent(new Event("input", { bubbles: true }));
    const choice = exercise(root, "pure-or-unit").querySelector<HTMLInputElement>('input[value="yes"]');
    if (!choice) throw new Error("no yes/no part");
    choice.checked = true;
    choice.dispatchEvent(new Event("input", { bubbles: true }));
    first.dispose();
    mount(root, "en", "", { newSeed: seeds(500) });
    expect(textInput(exercise(root, "inverse"), "inverse").value).toBe("[1/2, i]");
    expect(verdict(exercise(root, "inverse"))).toBeUndefined();
    const part = exercise(root, "pure-or-unit").querySelector<HTMLElement>(".exercise-part");
    expect(part?.querySelector<HTMLInputElement>('input[value="yes"]')?.checked).toBe(true);
  });

  it("is forgotten by New problem and by resetting the progress", () => {
    const root = page(["norm"], true);
    const first = mount(root);
    const box = exercise(root, "norm");
    textInput(box, "norm").value = "7";
    pressEnter(textInput(box, "norm"));
    (box.querySelector(".exercise-new") as HTMLButtonElement).click();
    const newSeed = box.dataset.seed;
    first.dispose();
    mount(root, "en", "", { newSeed: seeds(500) });
    expect(exercise(root, "norm").dataset.seed).toBe(newSeed);
    expect(textInput(exercise(root, "norm"), "norm").value).toBe("");
    const reset = root.querySelector("[data-exercise-progress] .exercise-reset") as HTMLButtonElement;
    reset.click();
    reset.click();
    for (const m of mounted.splice(0)) m.dispose();
    mount(root, "en", "", { newSeed: seeds(500) });
    expect(exercise(root, "norm").dataset.seed).toBe("501");
  });

  it("lives in memory for the page when there is no storage", () => {
    const root = page(["norm"]);
    const first = mount(root, "en", "", { storage: null });
    textInput(exercise(root, "norm"), "norm").value = "3";
    textInput(exercise(root, "norm"), "norm").dispatchEvent(new Event("input", { bubbles: true }));
    const seed = exercise(root, "norm").dataset.seed;
    first.dispose();
    mount(root, "pl", "", { storage: null, newSeed: seeds(500) });
    expect(exercise(root, "norm").dataset.seed).toBe(seed);
    expect(textInput(exercise(root, "norm"), "norm").value).toBe("3");
    expect(localStorage.getItem("kwaterniony:work")).toBeNull();
  });

  it("ignores stored work it cannot trust", () => {
    for (const bad of [
      "{",
      '{"norm":{"seed":-1,"answers":{},"checked":false}}',
      '{"norm":{"seed":5,"answers":{"norm":7},"checked":false}}',
    ]) {
      localStorage.setItem("kwaterniony:work", bad);
      const root = page(["norm"]);
      const m = mount(root, "en", "", { newSeed: seeds(700) });
      expect(exercise(root, "norm").dataset.seed).toBe("701");
      m.dispose();
      document.body.replaceChildren();
    }
  });
});

describe("dispose", () => {
  it("empties the placeholders and stops listening", () => {
    const root = page(["norm"], true);
    const m = mount(root, "en", "exercise=norm&seed=5");
    const box = exercise(root, "norm");
    const form = box.querySelector("form") as HTMLFormElement;
    const reset = box.querySelector(".exercise-reset") as HTMLButtonElement;
    m.dispose();
    expect(box.childElementCount).toBe(0);
    expect(box.dataset.problem).toBeUndefined();
    expect(box.classList.contains("exercise")).toBe(false);
    expect((root.querySelector("[data-exercise-progress]") as HTMLElement).childElementCount).toBe(0);
    // The old form, put back into the page with the right answer: Enter no longer checks.
    document.body.append(form);
    const input = form.querySelector("input") as HTMLInputElement;
    input.value = typedAnswer(
      expectedAnswers("norm", generateProblem("norm", 5).data as ProblemData).norm as number[],
      "number",
    );
    pressEnter(input);
    form.requestSubmit();
    expect(stored()).toBeNull();
    reset.click();
    expect(reset.textContent).toBe("Reset progress");
  });
});

describe("hints", () => {
  it("say how to type each shape of answer once per exercise, every field still pointing at it", () => {
    const root = page(["conjugate"]);
    mount(root);
    const box = exercise(root, "conjugate");
    const hints = box.querySelectorAll(".exercise-hint");
    const inputs = [...box.querySelectorAll<HTMLInputElement>('input[type="text"]')];
    expect(inputs.length).toBe(2);
    expect(hints.length).toBe(1);
    for (const input of inputs) expect(input.getAttribute("aria-describedby")).toContain(hints[0].id);
    for (const input of inputs) expect(input.getAttribute("aria-describedby")).toContain(`${input.id}-error`);
  });
});

describe("what was read, echoed", () => {
  function readLine(root: HTMLElement, kind: string, part: string, typed: string): string {
    const box = exercise(root, kind);
    textInput(box, part).value = typed;
    pressEnter(textInput(box, part));
    return box.querySelector(`[data-part="${part}"] .exercise-read`)?.textContent ?? "";
  }

  it("in the form it was typed: decimals as decimals, fractions and roots as such", () => {
    const root = page(["norm", "inverse"]);
    mount(root);
    expect(readLine(root, "norm", "norm", "6.72")).toBe("Read as: 6.72");
    expect(readLine(root, "norm", "norm", "-0.5")).toBe("Read as: -0.5");
    expect(readLine(root, "norm", "norm", "1/2")).toBe("Read as: 1/2");
    expect(readLine(root, "norm", "norm", "sqrt(45)")).toBe("Read as: 3√5");
    expect(readLine(root, "inverse", "inverse", "[0.25, 0.5i - j]")).toBe("Read as: [0.25, 0.5i - j + 0k]");
    expect(readLine(root, "inverse", "inverse", "[1/4, √2/2 i]")).toBe("Read as: [1/4, √2/2i + 0j + 0k]");
  });
});
