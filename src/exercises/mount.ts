/**
 * Puts self-study exercises into the page: every `[data-exercise="KIND"]` under a root becomes
 * a problem the student answers in the page and checks at once, with feedback per component,
 * a worked solution laid out like the slides, and progress counts that survive a reload.
 * Every `[data-exercise-progress]` becomes a summary of the progress with a reset button, and
 * every `[data-worksheet-builder]` the instructors' worksheet builder (./worksheet-builder.ts).
 *
 * `?exercise=KIND&seed=N` opens problem N of that kind in its first placeholder, scrolled into
 * view with the answer field focused. "New problem" picks a new seed and writes it into the
 * address (history.replaceState, keeping `lang`), so the address always names the problem.
 *
 * The module is meant to be loaded lazily, through ./lazy.ts (it brings KaTeX and its own
 * CSS, never three.js). Text from the
 * student is only ever read from `.value` and shown with textContent; innerHTML is used only
 * for KaTeX output of TeX built by the kinds from numbers.
 */
import "./exercises.css";
import type { Lang } from "../i18n/lang";
import { describeReadProblem } from "../input/reader";
import { fieldMessage } from "../ui/controls";
import { el, markScrollable, uniqueId } from "../ui/dom";
import type { SolutionRule } from "../url/exercise-params";
import { type CheckCounter, openCheckCounter } from "./attempts";
import { type CheckOutcome, checkAnswers, type PartAnswer, type PartVerdict } from "./check";
import { exerciseHeading, generateProblem, isKindId, KIND_IDS, type KindId, type Problem } from "./kinds";
import { textList, textQuat, writerLike } from "./notation";
import { availableStorage, openProgress, type Progress } from "./progress";
import { freshSeed, isSeed, parseSeed } from "./random";
import { inlineMath, renderBlocks } from "./render";
import { type ExerciseText, TEXT } from "./text";
import type { PartSpec } from "./types";
import { openWork, type WorkStore } from "./work";
import { mountWorksheetBuilder } from "./worksheet-builder";

export interface MountExercisesOptions {
  /** Seeds to start each kind with (e.g. kept across a language switch); otherwise fresh ones. */
  readonly seeds?: ReadonlyMap<string, number>;
  /** Where new seeds come from (tests pass a fixed sequence). */
  readonly newSeed?: () => number;
  /** The storage for progress; default localStorage when it works; null for memory only. */
  readonly storage?: Storage | null;
  /** How the exercises behave in an instructor's embed; the lesson's rules without it. */
  readonly rules?: ExerciseRules;
  /** Extra controls under each exercise (the lesson's "Embed code"), given its kind, seed and title. */
  readonly tools?: (kind: KindId, seed: () => number, title: string) => HTMLElement;
}

/**
 * An instructor's rules for an embedded exercise (embed.html?exercise=…). Without them an
 * exercise behaves as in the lesson: "New problem", unlimited checks, the solution after any
 * check, and the progress line.
 */
export interface ExerciseRules {
  /** Whether "New problem" is offered. */
  readonly newProblem: boolean;
  /** When the worked solution may be opened. */
  readonly solution: SolutionRule;
  /** The checks allowed for each problem, or undefined for no limit. */
  readonly attempts: number | undefined;
  /** Called after every check of a readable answer (unreadable ones get a message instead). */
  readonly onCheck?: (report: CheckReport) => void;
  /** Where the checks made are counted (tests pass their own); default localStorage. */
  readonly counter?: CheckCounter;
}

/** One check, as a course page learns of it. */
export interface CheckReport {
  readonly kind: KindId;
  readonly seed: number;
  /** Checks made of this problem so far, this one included. */
  readonly attempts: number;
  /** This answer was right. */
  readonly solved: boolean;
  /** The text as typed (yes/no for a choice); the parts' answers joined by " | " when there are several. */
  readonly answer: string;
  /** Each part's answer as typed, by part id. */
  readonly answers: Readonly<Record<string, string>>;
}

export interface MountedExercises {
  /** The seed each kind shows now (the first placeholder of each kind). */
  seeds(): ReadonlyMap<KindId, number>;
  /** Removes every listener and timer and empties the placeholders. */
  dispose(): void;
}

export function mountExercises(
  root: ParentNode,
  lang: Lang,
  params: URLSearchParams,
  options: MountExercisesOptions = {},
): MountedExercises {
  const text = TEXT[lang];
  const storage = options.storage === undefined ? availableStorage() : options.storage;
  const progress = openProgress(storage);
  // The lesson keeps each exercise's work across reloads; an embed's problem is the instructor's.
  const work = options.rules ? undefined : openWork(storage);
  const newSeed = options.newSeed ?? freshSeed;
  const cleanups: (() => void)[] = [];
  const widgets = new Map<KindId, Widget>();
  const counter = options.rules ? (options.rules.counter ?? openCheckCounter()) : undefined;

  const linkedKind = params.get("exercise");
  const linkedSeedText = params.get("seed");
  let linkedWidget: Widget | undefined;

  const placeholders = [...root.querySelectorAll<HTMLElement>("[data-exercise]")];
  // A section's progress line goes under its last exercise only: two kinds in one section
  // would otherwise show the same counts and reset button twice.
  const sectionOf = (element: HTMLElement | undefined) => element && sectionOfPlaceholder(element);
  for (const [n, container] of placeholders.entries()) {
    const kind = container.dataset.exercise;
    if (!isKindId(kind)) {
      const message = el(
        "p",
        { class: "exercise-error", role: "alert" },
        `${text.unknownKind(kind ?? "")} ${text.available(KIND_IDS.join(", "))}`,
      );
      container.replaceChildren(message);
      cleanups.push(() => container.replaceChildren());
      continue;
    }
    const linked = kind === linkedKind && !widgets.has(kind);
    const linkedSeed = linked ? parseSeed(linkedSeedText) : undefined;
    const first = !widgets.has(kind);
    // The problem the page already shows as text (data-first-seed, src/lesson/render.ts) is
    // kept, unless the address, the other language's page or the kept work names another.
    const outside = options.seeds?.get(kind);
    const printed = first ? parseSeed(container.dataset.firstSeed) : undefined;
    const seed =
      linkedSeed ??
      (first ? ((isSeed(outside) ? outside : undefined) ?? work?.get(kind)?.seed) : undefined) ??
      printed ??
      newSeed();
    const showsProgress = !options.rules && sectionOf(placeholders[n + 1]) !== sectionOf(container);
    const widget = createWidget(
      container,
      kind,
      seed,
      {
        lang,
        text,
        progress,
        newSeed,
        rules: options.rules,
        counter,
        tools: options.tools,
        work: first ? work : undefined,
      },
      showsProgress,
    );
    if (linked && linkedSeedText !== null && linkedSeed === undefined)
      widget.note(text.badSeed(linkedSeedText));
    if (linked) linkedWidget = widget;
    if (!widgets.has(kind)) widgets.set(kind, widget);
    cleanups.push(() => widget.dispose());
  }

  for (const panel of root.querySelectorAll<HTMLElement>("[data-exercise-progress]")) {
    const sections = [...new Set(placeholders.map(sectionOfPlaceholder))];
    const dispose = createProgressPanel(panel, text, progress, sections, () => work?.clear());
    cleanups.push(dispose);
  }

  for (const panel of root.querySelectorAll<HTMLElement>("[data-worksheet-builder]"))
    cleanups.push(mountWorksheetBuilder(panel, lang));

  if (linkedKind !== null && !isKindId(linkedKind) && placeholders.length > 0) {
    // A mistyped link: say so once, above the first exercise on the page.
    const message = el(
      "p",
      { class: "exercise-error", role: "alert" },
      `${text.unknownLinked(linkedKind)} ${text.available(KIND_IDS.join(", "))}`,
    );
    placeholders[0].before(message);
    cleanups.push(() => message.remove());
  }

  if (linkedWidget) linkedWidget.reveal();

  return {
    seeds: () => new Map([...widgets].map(([kind, widget]) => [kind, widget.seed()])),
    dispose() {
      for (const cleanup of cleanups.splice(0)) cleanup();
    },
  };
}

// ---------------------------------------------------------------- one exercise

/**
 * The section a placeholder's exercise counts towards: the page says, in `data-section` (the
 * lesson's LAYOUT places each kind); an exercise placed without one counts on its own.
 */
function sectionOfPlaceholder(container: HTMLElement): string {
  return container.dataset.section || UNPLACED;
}

const UNPLACED = "exercises";

interface Context {
  readonly lang: Lang;
  readonly text: ExerciseText;
  readonly progress: Progress;
  readonly newSeed: () => number;
  readonly rules: ExerciseRules | undefined;
  readonly counter: CheckCounter | undefined;
  readonly tools: MountExercisesOptions["tools"];
  /** Where this exercise keeps the student's work (the first placeholder of each kind only). */
  readonly work: WorkStore | undefined;
}

interface Widget {
  seed(): number;
  /** A message above the problem (e.g. about the address). */
  note(message: string): void;
  /** Scrolls the exercise into view and focuses its first answer field. */
  reveal(): void;
  dispose(): void;
}

interface PartView {
  readonly spec: PartSpec;
  readonly element: HTMLElement;
  /** The text input, or the radio buttons of a yes/no part. */
  readonly inputs: readonly HTMLInputElement[];
  readonly error: HTMLElement;
  readonly verdict: HTMLElement;
  read(): PartAnswer;
}

function createWidget(
  container: HTMLElement,
  kind: KindId,
  initialSeed: number,
  context: Context,
  showsProgress: boolean,
): Widget {
  const { lang, text, progress, rules, counter } = context;
  const section = sectionOfPlaceholder(container);
  const titleId = uniqueId("exercise-title");
  const title = el("h3", { class: "exercise-title", id: titleId }, exerciseHeading(kind, lang));
  const notes = el("div", { class: "exercise-notes" });
  const statement = el("div", { class: "exercise-statement" });
  const partsBox = el("div", { class: "exercise-parts" });
  const checkButton = el("button", { type: "submit", class: "exercise-button exercise-check" }, text.check);
  const newButton = el("button", { type: "button", class: "exercise-button exercise-new" }, text.newProblem);
  newButton.hidden = rules?.newProblem === false;
  const tolerance = el("p", { class: "exercise-tolerance" }, text.tolerance);
  const checksLine = el("p", { class: "exercise-checks", tabindex: "-1" });
  checksLine.hidden = true;
  const actions = el("div", { class: "exercise-actions" }, checkButton, newButton);
  const form = el(
    "form",
    { class: "exercise-form", novalidate: "", "aria-labelledby": titleId },
    partsBox,
    tolerance,
    checksLine,
    actions,
  );
  const feedback = el("div", { class: "exercise-feedback", role: "status" });
  const solutionBody = el("div", { class: "exercise-solution-body" });
  const solutionSummary = el("summary", {}, text.showSolution);
  const solution = el("details", { class: "exercise-solution" }, solutionSummary, solutionBody);
  solution.hidden = true;
  // "Show the worked solution" while it is closed; its title while it is open.
  const nameSolution = (): void => {
    solutionSummary.textContent = solution.open ? text.solution : text.showSolution;
  };
  solution.addEventListener("toggle", nameSolution);
  const footer = showsProgress
    ? createProgressLine(text, progress, section, () => context.work?.clear())
    : undefined;

  container.classList.add("exercise");
  container.replaceChildren(title, notes, statement, form, feedback, solution);
  if (context.tools) container.append(context.tools(kind, () => problem.seed, title.textContent ?? ""));
  if (footer) container.append(footer.element);

  let problem: Problem;
  let parts: PartView[] = [];
  let solutionShown = false;

  const show = (seed: number): void => {
    problem = generateProblem(kind, seed);
    container.dataset.seed = String(seed);
    container.dataset.problem = JSON.stringify(problem.data);
    delete container.dataset.state;
    statement.replaceChildren(...renderBlocks(problem.statement(lang)));
    parts = problem.parts.map((spec) => createPart(spec, context));
    shareHints(parts);
    partsBox.replaceChildren(...parts.map((part) => part.element));
    // Decimals only matter where something is typed.
    tolerance.hidden = problem.parts.every((part) => part.shape === "choice");
    feedback.replaceChildren();
    delete feedback.dataset.verdict;
    solution.hidden = true;
    solution.open = false;
    solutionBody.replaceChildren();
    solutionShown = false;
    nameSolution();
    // An embed's solution stays open to whoever has solved the problem, after a reload too.
    const earned = rules?.solution === "after-solved" && counter?.solved(`${kind}:${seed}`) === true;
    if (rules?.solution === "always" || earned) revealSolution(false);
    showChecksLeft();
  };

  /** The checks made of the problem shown, in an embed that limits them. */
  const checksMade = (): number => counter?.count(`${kind}:${problem.seed}`) ?? 0;
  const outOfChecks = (): boolean => rules?.attempts !== undefined && checksMade() >= rules.attempts;
  const showChecksLeft = (): void => {
    if (rules?.attempts === undefined) return;
    const left = Math.max(0, rules.attempts - checksMade());
    checksLine.hidden = false;
    checksLine.textContent = left > 0 ? text.checksLeft(left, rules.attempts) : text.noChecksLeft;
    const hadFocus = form.contains(document.activeElement);
    checkButton.disabled = left === 0;
    for (const part of parts) {
      for (const input of part.inputs) {
        input.readOnly = left === 0;
        if (input.type === "radio") input.disabled = left === 0;
      }
      for (const root of part.element.querySelectorAll<HTMLButtonElement>(".exercise-root"))
        root.disabled = left === 0;
    }
    // Disabling the focused button would drop the keyboard's place to the top of the page.
    if (left === 0 && hadFocus) checksLine.focus();
  };

  /** Puts the worked solution under the problem (open when `open`). */
  const revealSolution = (open: boolean): void => {
    if (!solutionShown) {
      solutionBody.replaceChildren(...renderBlocks(problem.solution(lang)));
      solutionShown = true;
    }
    solution.hidden = false;
    if (open) solution.open = true;
  };

  const check = (): void => {
    if (outOfChecks()) return;
    const answers: Record<string, PartAnswer> = {};
    for (const part of parts) answers[part.spec.id] = part.read();
    const outcome = checkAnswers(problem.parts, answers);
    for (const part of parts) clearError(part);
    if (!outcome.readable) {
      // Unreadable: say what could not be read, next to its field; not an attempt.
      let first: PartView | undefined;
      for (const part of parts) {
        const reason = outcome.problems.get(part.spec.id);
        if (reason === undefined) continue;
        first ??= part;
        part.error.textContent = reason === "choose" ? text.chooseOne : describeReadProblem(reason, lang);
        part.error.hidden = false;
        for (const input of part.inputs) input.setAttribute("aria-invalid", "true");
        part.verdict.replaceChildren();
      }
      feedback.replaceChildren();
      delete feedback.dataset.verdict;
      first?.inputs[0]?.focus();
      return;
    }
    progress.record(`${kind}:${problem.seed}`, section, outcome.verdict.correct);
    showVerdict(outcome);
    saveWork(true);
    if (rules && counter) {
      const attempts = counter.add(`${kind}:${problem.seed}`, outcome.verdict.correct);
      showChecksLeft();
      const typed = Object.fromEntries(parts.map((part) => [part.spec.id, typedText(part)]));
      rules.onCheck?.({
        kind,
        seed: problem.seed,
        attempts,
        solved: outcome.verdict.correct,
        answer: Object.values(typed).join(" | "),
        answers: typed,
      });
    }
  };

  /** What is typed in every part, kept for a reload (the lesson's exercises only). */
  function saveWork(checked: boolean): void {
    context.work?.set(kind, {
      seed: problem.seed,
      answers: Object.fromEntries(parts.map((part) => [part.spec.id, typedText(part)])),
      checked,
    });
  }

  /** The work kept for this problem, typed back in, and checked again if it was checked. */
  function restoreWork(): void {
    const saved = context.work?.get(kind);
    if (!saved || saved.seed !== problem.seed) return;
    for (const part of parts) {
      const answer = saved.answers[part.spec.id];
      if (answer === undefined) continue;
      if (part.spec.shape === "choice") {
        for (const input of part.inputs) input.checked = input.value === answer;
      } else if (part.inputs[0]) {
        part.inputs[0].value = answer;
      }
    }
    if (saved.checked) check();
  }

  /** After a wrong answer: whether another check and the solution are still on offer. */
  const nextStep = (): "retry-or-solution" | "retry" | "none" => {
    // This check is not counted yet when the verdict is shown.
    const left = rules?.attempts === undefined ? Infinity : rules.attempts - checksMade() - 1;
    const solutionNow = !rules || rules.solution === "always";
    if (left <= 0) return "none";
    return solutionNow ? "retry-or-solution" : "retry";
  };

  const showVerdict = (outcome: Extract<CheckOutcome, { readable: true }>): void => {
    const { verdict, values } = outcome;
    parts.forEach((part, n) => {
      renderPartVerdict(part, verdict.parts[n], values[n], text);
    });
    const right = verdict.parts.filter((p) => p.correct).length;
    const lines: HTMLElement[] = [
      el(
        "p",
        { class: `exercise-verdict ${verdict.correct ? "is-correct" : "is-incorrect"}` },
        verdict.correct
          ? `✓ ${text.correct}`
          : `✗ ${text.incorrect(right, verdict.parts.length, nextStep())}`,
      ),
    ];
    if (verdict.parts.some((p) => p.negated))
      lines.push(el("p", { class: "exercise-remark" }, text.doubleCover));
    feedback.replaceChildren(...lines);
    feedback.dataset.verdict = verdict.correct ? "correct" : "incorrect";
    container.dataset.state = verdict.correct ? "correct" : "incorrect";
    const rule = rules?.solution;
    if (rule === "never" || (rule === "after-solved" && !verdict.correct)) return;
    revealSolution(verdict.correct);
    nameSolution();
  };

  const onSubmit = (event: Event): void => {
    event.preventDefault();
    check();
  };
  const onKeydown = (event: KeyboardEvent): void => {
    if (event.key !== "Enter" || event.isComposing) return;
    const target = event.target;
    if (!(target instanceof HTMLInputElement)) return;
    // Handled here rather than by implicit submission, so that Enter on a radio button checks
    // too, and each Enter checks exactly once.
    event.preventDefault();
    check();
  };
  const onNew = (): void => {
    let seed = context.newSeed();
    if (seed === problem.seed) seed = context.newSeed();
    notes.replaceChildren();
    show(seed);
    saveWork(false);
    rememberInAddress(kind, seed, rules !== undefined);
    parts[0]?.inputs[0]?.focus();
  };
  const onInput = (): void => saveWork(false);
  form.addEventListener("submit", onSubmit);
  form.addEventListener("keydown", onKeydown);
  form.addEventListener("input", onInput);
  newButton.addEventListener("click", onNew);

  show(initialSeed);
  restoreWork();

  // Formulas wider than a phone scroll sideways in their box; those that do get a tab stop
  // and a name, so keyboard users can scroll them too. Checked whenever the box changes size
  // (a rotated phone, the solution opening).
  const markWide = (): void => {
    for (const box of container.querySelectorAll<HTMLElement>(".exercise-math"))
      markScrollable(box, text.wideFormula);
  };
  const resize = typeof ResizeObserver === "undefined" ? undefined : new ResizeObserver(markWide);
  resize?.observe(container);
  solution.addEventListener("toggle", markWide);

  return {
    seed: () => problem.seed,
    note(message) {
      notes.replaceChildren(el("p", { class: "exercise-error", role: "alert" }, message));
    },
    reveal() {
      if (typeof container.scrollIntoView === "function")
        container.scrollIntoView({ block: "start", behavior: "instant" });
      parts[0]?.inputs[0]?.focus({ preventScroll: true });
    },
    dispose() {
      resize?.disconnect();
      solution.removeEventListener("toggle", markWide);
      form.removeEventListener("submit", onSubmit);
      form.removeEventListener("keydown", onKeydown);
      form.removeEventListener("input", onInput);
      newButton.removeEventListener("click", onNew);
      footer?.dispose();
      container.replaceChildren();
      container.classList.remove("exercise");
      for (const name of ["seed", "problem", "state"]) delete container.dataset[name];
    },
  };
}

/**
 * How to type an answer is said once per shape in an exercise: a second quaternion field
 * points at the first one's hint (aria-describedby) instead of repeating it.
 */
function shareHints(parts: readonly PartView[]): void {
  const firstHint = new Map<string, string>();
  for (const part of parts) {
    const hint = part.element.querySelector<HTMLElement>(".exercise-hint");
    if (!hint) continue;
    const shown = firstHint.get(part.spec.shape);
    if (shown === undefined) {
      firstHint.set(part.spec.shape, hint.id);
      continue;
    }
    hint.remove();
    for (const input of part.inputs) input.setAttribute("aria-describedby", `${shown} ${input.id}-error`);
  }
}

/** What the student typed into a part, or chose ("yes", "no", "" for nothing). */
function typedText(part: PartView): string {
  if (part.spec.shape !== "choice") return part.inputs[0]?.value ?? "";
  return part.inputs.find((input) => input.checked)?.value ?? "";
}

function clearError(part: PartView): void {
  part.error.textContent = "";
  part.error.hidden = true;
  for (const input of part.inputs) input.removeAttribute("aria-invalid");
}

/**
 * Writes `?exercise=KIND&seed=N` into the address without a new history entry. The lesson's
 * address keeps nothing besides (a figure's parameters would name another place; its path
 * names the language); an embed's keeps the instructor's rules and `lang`.
 */
function rememberInAddress(kind: KindId, seed: number, keepOthers: boolean): void {
  try {
    const url = new URL(location.href);
    if (!keepOthers) url.search = "";
    url.searchParams.set("exercise", kind);
    url.searchParams.set("seed", String(seed));
    url.hash = "";
    history.replaceState(history.state, "", url);
  } catch {
    // A sandboxed frame may refuse: the exercise works without the address.
  }
}

// ---------------------------------------------------------------- answer fields

function createPart(spec: PartSpec, context: Context): PartView {
  const { lang, text } = context;
  const id = uniqueId("exercise-answer");
  const error = fieldMessage(id);
  const verdict = el("p", { class: "exercise-part-verdict" });
  const label = spec.labelText
    ? el("span", {}, spec.labelText[lang])
    : inlineMath(spec.labelTex, { "aria-hidden": "true" });

  if (spec.shape === "choice") {
    const legendId = `${id}-legend`;
    const inputs = (["yes", "no"] as const).map((value) =>
      el("input", { type: "radio", name: id, value, id: `${id}-${value}`, "data-part": spec.id }),
    );
    const options = inputs.map((input, n) =>
      el("label", { for: input.id, class: "exercise-choice-option" }, input, n === 0 ? text.yes : text.no),
    );
    const element = el(
      "fieldset",
      {
        class: "exercise-part exercise-choice",
        "data-part": spec.id,
        "data-shape": spec.shape,
        "aria-describedby": `${id}-error`,
      },
      el("legend", { id: legendId }, label),
      el("div", { class: "exercise-choice-options" }, ...options),
      error,
      verdict,
    );
    return {
      spec,
      element,
      inputs,
      error,
      verdict,
      read: () => {
        const chosen = inputs.find((input) => input.checked);
        return chosen ? chosen.value === "yes" : undefined;
      },
    };
  }

  const hintId = `${id}-hint`;
  const input = el("input", {
    id,
    type: "text",
    class: "exercise-input",
    "data-part": spec.id,
    autocomplete: "off",
    autocapitalize: "off",
    spellcheck: "false",
    enterkeyhint: "done",
    "aria-label": text.answerFor(spec.name[lang]),
    "aria-describedby": `${hintId} ${id}-error`,
  });
  const root = el(
    "button",
    { type: "button", class: "exercise-root", "aria-label": text.insertRoot, title: text.insertRoot },
    "√",
  );
  root.addEventListener("click", () => insertAtCursor(input, "√"));
  const element = el(
    "div",
    { class: "exercise-part", "data-part": spec.id, "data-shape": spec.shape },
    el("label", { for: id, class: "exercise-label" }, label),
    el("div", { class: "exercise-input-row" }, input, root),
    error,
    el("p", { id: hintId, class: "exercise-hint" }, text.hints[spec.shape]),
    verdict,
  );
  return { spec, element, inputs: [input], error, verdict, read: () => input.value };
}

function insertAtCursor(input: HTMLInputElement, insert: string): void {
  const start = input.selectionStart ?? input.value.length;
  const end = input.selectionEnd ?? start;
  input.value = input.value.slice(0, start) + insert + input.value.slice(end);
  input.focus();
  input.setSelectionRange(start + insert.length, start + insert.length);
}

/** "s ✓ right · i ✗ wrong …", and how the answer was read. Text, not only colour. */
function renderPartVerdict(
  part: PartView,
  verdict: PartVerdict,
  values: readonly number[],
  text: ExerciseText,
): void {
  const { shape } = part.spec;
  const items: HTMLElement[] = [];
  if (shape === "quaternion" || shape === "vector" || shape === "row") {
    const names = text.componentNames[shape];
    verdict.components.forEach((ok, n) => {
      items.push(
        el(
          "span",
          { class: `exercise-component ${ok ? "is-correct" : "is-incorrect"}` },
          `${names[n]} ${ok ? "✓" : "✗"} ${ok ? text.right : text.wrong}`,
        ),
      );
    });
  } else {
    const ok = verdict.correct;
    items.push(
      el(
        "span",
        { class: `exercise-component ${ok ? "is-correct" : "is-incorrect"}` },
        `${ok ? "✓" : "✗"} ${ok ? text.right : text.wrong}`,
      ),
    );
  }
  const children: (Node | string)[] = [];
  items.forEach((item, n) => {
    if (n > 0) children.push(" · ");
    children.push(item);
  });
  if (shape !== "choice") {
    // Echoed in the form it was typed: decimals as decimals, fractions and roots as such.
    const writer = writerLike(part.inputs[0]?.value ?? "");
    const read = shape === "quaternion" ? textQuat(values, writer) : textList(values, writer);
    children.push(
      el(
        "span",
        { class: "exercise-read" },
        `${text.readAs}: ${shape === "number" ? read.slice(1, -1) : read}`,
      ),
    );
  }
  part.verdict.replaceChildren(...children);
  part.element.dataset.verdict = verdict.correct ? "correct" : "incorrect";
}

// ---------------------------------------------------------------- progress

function counts(progress: Progress, section: string | undefined) {
  return section ? progress.section(section) : progress.total();
}

/** The line under each exercise: this section's counts, the total, and the reset button. */
function createProgressLine(
  text: ExerciseText,
  progress: Progress,
  section: string,
  afterReset: () => void,
): { element: HTMLElement; dispose(): void } {
  const sectionLine = el("span", { class: "exercise-progress-section" });
  const totalLine = el("span", { class: "exercise-progress-total" });
  const note = el("span", { class: "exercise-progress-note" });
  const reset = createResetButton(text, progress, afterReset);
  const element = el(
    "div",
    { class: "exercise-progress" },
    el("p", {}, sectionLine, " ", totalLine, " ", note),
    reset.element,
  );
  const update = (): void => {
    const mine = counts(progress, section);
    const all = counts(progress, undefined);
    sectionLine.textContent = `${text.sectionLabel}: ${text.counts(mine.solved, mine.attempted)}.`;
    totalLine.textContent = `${text.totalLabel}: ${text.counts(all.solved, all.attempted)}.`;
    note.textContent = progress.persistent ? "" : text.notRemembered;
  };
  update();
  const unsubscribe = progress.subscribe(update);
  return {
    element,
    dispose() {
      unsubscribe();
      reset.dispose();
    },
  };
}

/**
 * Reset asks twice without a dialog: the first click turns the button into "click again to
 * erase", which reverts after a few seconds or when focus leaves it; the second click erases.
 */
function createResetButton(
  text: ExerciseText,
  progress: Progress,
  /** Also forgets what the lesson kept beside the counts (the work on each exercise). */
  afterReset: () => void,
): { element: HTMLElement; dispose(): void } {
  const button = el("button", { type: "button", class: "exercise-button exercise-reset" }, text.reset);
  const announce = el("span", { class: "visually-hidden", role: "status" });
  let timer: ReturnType<typeof setTimeout> | undefined;
  const disarm = (): void => {
    if (timer !== undefined) clearTimeout(timer);
    timer = undefined;
    delete button.dataset.armed;
    button.textContent = text.reset;
  };
  const onClick = (): void => {
    if (button.dataset.armed === "true") {
      disarm();
      progress.reset();
      afterReset();
      announce.textContent = text.resetDone;
      return;
    }
    button.dataset.armed = "true";
    button.textContent = text.resetConfirm;
    announce.textContent = "";
    timer = setTimeout(disarm, 5000);
  };
  button.addEventListener("click", onClick);
  button.addEventListener("blur", disarm);
  return {
    element: el("span", { class: "exercise-reset-box" }, button, announce),
    dispose() {
      disarm();
      button.removeEventListener("click", onClick);
      button.removeEventListener("blur", disarm);
    },
  };
}

/**
 * A summary of the page's sections with exercises, and of any other section with stored
 * counts (from another page of the site), so that the lines add up to the total; with the
 * total and a reset button.
 */
function createProgressPanel(
  panel: HTMLElement,
  text: ExerciseText,
  progress: Progress,
  sections: readonly string[],
  afterReset: () => void,
): () => void {
  const list = el("ul", { class: "exercise-summary-list" });
  const total = el("p", { class: "exercise-summary-total" });
  const note = el("p", { class: "exercise-progress-note" });
  const reset = createResetButton(text, progress, afterReset);
  panel.classList.add("exercise-summary");
  panel.replaceChildren(el("h2", {}, text.progressHeading), total, list, note, reset.element);
  const update = (): void => {
    const all = progress.total();
    total.textContent = `${text.totalLabel}: ${text.counts(all.solved, all.attempted)}.`;
    list.replaceChildren(
      ...[...new Set([...sections, ...progress.sectionIds()])].map((section) => {
        const mine = progress.section(section);
        // The section's own heading from the lesson page, when it is there.
        const heading = document.getElementById(`${section}-title`)?.textContent?.trim() || section;
        return el(
          "li",
          { "data-section": section },
          `${heading}: ${text.counts(mine.solved, mine.attempted)}`,
        );
      }),
    );
    note.textContent = progress.persistent ? "" : text.notRemembered;
  };
  update();
  const unsubscribe = progress.subscribe(update);
  return () => {
    unsubscribe();
    reset.dispose();
    panel.replaceChildren();
    panel.classList.remove("exercise-summary");
  };
}
