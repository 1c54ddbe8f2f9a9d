/**
 * embed.html?exercise=KIND&seed=N: one problem for a course page, with the instructor's rules
 * (src/url/exercise-params.ts: `new=0`, `solution=never|after-solved|always`, `attempts=K`),
 * and a message to the parent window after every check so the course page can record it.
 *
 * Without a readable kind and seed there is no problem: an instructor's typo must show, not
 * hand the class a random problem.
 */

import { KIND_IDS, kindInfo } from "../exercises/kinds";
import { mountExercises } from "../exercises/mount";
import { TEXT } from "../exercises/text";
import type { Lang } from "../i18n/lang";
import { readExerciseEmbed } from "../url/exercise-params";
import { MESSAGE, postToParent } from "./protocol";

export interface ExerciseEmbedPage {
  container: HTMLElement;
  title: HTMLElement;
  lang: Lang;
  params: URLSearchParams;
  showMessage(text: string): void;
}

export function mountExerciseEmbed(page: ExerciseEmbedPage): void {
  const { container, lang, params } = page;
  const { value, errors } = readExerciseEmbed(params, KIND_IDS, lang);
  for (const error of errors) page.showMessage(error);
  if (!value) return;
  const name = `${TEXT[lang].exercise}: ${kindInfo(value.kind).title[lang]}`;
  document.title = `${name} — Kwaterniony`;
  page.title.textContent = name;
  container.dataset.exercise = value.kind;
  // The problem of the address's seed ("New problem" writes its new seed there); the lesson's
  // progress counts only the lesson's own exercises, so an embed keeps its progress in memory.
  mountExercises(container.parentElement ?? document, lang, new URLSearchParams(), {
    seeds: new Map([[value.kind, value.seed]]),
    storage: null,
    rules: {
      newProblem: value.newProblem,
      solution: value.solution,
      attempts: value.attempts,
      onCheck: (report) => postToParent({ type: MESSAGE.exercise, ...report }),
    },
  });
}
