/**
 * URL parameters ⇄ scene state: the thin layer that lets a link or an iframe carry what a
 * reader sees. Parameters speak degrees and the lecture's notation:
 *
 *   rotation, matrix:          axis=0,0,1&angle=90&p=1,0,0        (rotation also inverse=1)
 *   product, properties:       a=[2,-2i+3j-4k]&b=[1,-2i+5j-6k]    (product also lambda=2)
 *   units:                     a=i&b=j
 *   noncommutative, slerp:     q1=AXIS_X,AXIS_Y,AXIS_Z,ANGLE&q2=…  (slerp also t=0.5, negate=1)
 *   composition:               q1=…&q2=…&p=1,0,0
 *
 * Reading never throws: each parameter that cannot be read becomes a message in the page's
 * language and is left out of the patch, so the scene keeps its default (or last valid) value.
 */
import { describeError } from "../i18n/errors";
import type { Lang } from "../i18n/lang";
import { ANGLE_DIGITS, MAX_ANGLE_DEG, MAX_COMPONENT, showsAsZeroVector } from "../input/domain";
import { roundedNumber } from "../math/notation";
import { Quaternion, QuaternionError, type Vec3 } from "../math/quaternion";
import type { SceneId } from "../scenes/registry";

export interface ParamsResult {
  readonly patch: Record<string, unknown>;
  /** One sentence per unreadable parameter, in the page's language. */
  readonly errors: string[];
}

type Reader = (text: string, lang: Lang) => unknown;
type Writer = (value: unknown) => string;

interface Param {
  /** Name in the URL. */
  readonly name: string;
  /** Key in the scene's state. */
  readonly key: string;
  readonly read: Reader;
  readonly write: Writer;
}

class ParamError extends Error {}

function message(lang: Lang, pl: string, en: string): never {
  throw new ParamError(lang === "pl" ? pl : en);
}

function readNumberList(text: string, count: number, lang: Lang): number[] {
  const parts = text
    .replace(/^\s*[([]\s*|\s*[)\]]\s*$/g, "")
    .split(",")
    .map((part) => part.trim().replace(/[\u2212\u2013]/g, "-"));
  const values = parts.map((part) =>
    /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(part) ? Number(part) : Number.NaN,
  );
  if (parts.length !== count || !values.every((v) => Number.isFinite(v) && Math.abs(v) <= MAX_COMPONENT)) {
    message(
      lang,
      `oczekiwano ${count} liczb rozdzielonych przecinkami (każda co najwyżej ${MAX_COMPONENT} co do wartości bezwzględnej)`,
      `expected ${count} numbers separated by commas (each at most ${MAX_COMPONENT} in absolute value)`,
    );
  }
  return values;
}

const vector: Reader = (text, lang) => readNumberList(text, 3, lang) as unknown as Vec3;

/** As the figures' axis fields, in their words: not zero, nor so short that it prints as (0, 0, 0). */
function refuseZeroAxis(v: readonly number[], lang: Lang): void {
  if (showsAsZeroVector(v))
    throw new ParamError(describeError(new QuaternionError("zero-axis", "axis", "zero axis"), lang));
}

const axis: Reader = (text, lang) => {
  const v = readNumberList(text, 3, lang);
  refuseZeroAxis(v, lang);
  return v;
};

/**
 * One number that `within` accepts. Unreadable text gets the same message as a number out of
 * range, the one that says what the parameter takes.
 */
function readNumber(
  text: string,
  lang: Lang,
  within: (n: number) => boolean,
  pl: string,
  en: string,
): number {
  let n = Number.NaN;
  try {
    [n] = readNumberList(text, 1, lang);
  } catch {
    // Said below, with the range.
  }
  if (!within(n)) message(lang, pl, en);
  return n;
}

/**
 * `n` to `digits` decimals: a parameter holds no more digits than the figure prints, so that
 * what it computes with is what a reader sees (angles to 0.1°, as the readouts; t to the
 * slider's 0.01).
 */
const toDigits = (n: number, digits: number): number => Number(n.toFixed(digits));

function degrees(maxDeg: number): Reader {
  return (text, lang) =>
    toDigits(
      readNumber(
        text,
        lang,
        (angle) => Math.abs(angle) <= maxDeg,
        `kąt w stopniach od −${maxDeg} do ${maxDeg}`,
        `an angle in degrees from −${maxDeg} to ${maxDeg}`,
      ),
      ANGLE_DIGITS,
    );
}

function rotation(maxDeg: number): Reader {
  return (text, lang) => {
    const values = readNumberList(text, 4, lang);
    const [x, y, z, angle] = values;
    refuseZeroAxis([x, y, z], lang);
    if (Math.abs(angle) > maxDeg) {
      message(
        lang,
        `czwarta liczba to kąt w stopniach od −${maxDeg} do ${maxDeg}`,
        `the fourth number is an angle in degrees from −${maxDeg} to ${maxDeg}`,
      );
    }
    return { axis: [x, y, z], angleDeg: toDigits(angle, ANGLE_DIGITS) };
  };
}

/**
 * A quaternion in the lecture's notation. Typed by hand into an address, `a=[2,-2i+3j-4k]`
 * arrives as `[2,-2i 3j-4k]`, because a bare "+" in a query means a space: so when the text
 * does not read as it is, a space in front of a term is read as the "+" it was.
 */
const quaternionText: Reader = (text, lang) => {
  try {
    return Quaternion.parse(text).toString();
  } catch (error) {
    try {
      return Quaternion.parse(text.replace(/(?<=[\dijk.])\s+(?=[\d.ijk])/gi, "+")).toString();
    } catch {
      throw new ParamError(describeError(error, lang));
    }
  }
};

function numberIn(min: number, max: number, digits?: number): Reader {
  return (text, lang) => {
    const n = readNumber(
      text,
      lang,
      (v) => v >= min && v <= max,
      `liczba od ${min} do ${max}`,
      `a number from ${min} to ${max}`,
    );
    return digits === undefined ? n : toDigits(n, digits);
  };
}

const flag: Reader = (text, lang) => {
  if (text === "1" || text === "true") return true;
  if (text === "0" || text === "false") return false;
  return message(lang, "oczekiwano 1 (tak) lub 0 (nie)", "expected 1 (yes) or 0 (no)");
};

const unit: Reader = (text, lang) => {
  const u = text.trim().toLowerCase();
  if (u === "1" || u === "i" || u === "j" || u === "k") return u;
  return message(lang, "oczekiwano jednej z jednostek 1, i, j, k", "expected one of the units 1, i, j, k");
};

const list: Writer = (value) => (value as number[]).map((n) => roundedNumber(n, 6)).join(",");
const plain: Writer = (value) => (typeof value === "boolean" ? (value ? "1" : "0") : String(value));
const writeRotation: Writer = (value) => {
  const r = value as { axis: number[]; angleDeg: number };
  return list([...r.axis, r.angleDeg]);
};

const p = (name: string, key: string, read: Reader, write: Writer = plain): Param => ({
  name,
  key,
  read,
  write,
});

const AXIS_ANGLE_P = [
  p("axis", "axis", axis, list),
  p("angle", "angleDeg", degrees(MAX_ANGLE_DEG)),
  p("p", "p", vector, list),
];

export const SCENE_PARAMS: Record<SceneId, readonly Param[]> = {
  units: [p("a", "a", unit), p("b", "b", unit)],
  product: [
    p("a", "a", quaternionText),
    p("b", "b", quaternionText),
    p("lambda", "lambda", numberIn(-MAX_COMPONENT, MAX_COMPONENT)),
  ],
  properties: [p("a", "a", quaternionText), p("b", "b", quaternionText)],
  rotation: [...AXIS_ANGLE_P, p("inverse", "inverse", flag)],
  matrix: AXIS_ANGLE_P,
  noncommutative: [
    p("q1", "q1", rotation(MAX_ANGLE_DEG), writeRotation),
    p("q2", "q2", rotation(MAX_ANGLE_DEG), writeRotation),
  ],
  composition: [
    p("q1", "q1", rotation(MAX_ANGLE_DEG), writeRotation),
    p("q2", "q2", rotation(MAX_ANGLE_DEG), writeRotation),
    p("p", "p", vector, list),
  ],
  slerp: [
    p("q1", "qa", rotation(MAX_ANGLE_DEG), writeRotation),
    p("q2", "qb", rotation(MAX_ANGLE_DEG), writeRotation),
    p("t", "t", numberIn(0, 1, 2)),
    p("negate", "negateB", flag),
  ],
};

/** The names a scene reads from a URL, for documentation and the embed snippet. */
export function paramNames(scene: SceneId): string[] {
  return SCENE_PARAMS[scene].map((param) => param.name);
}

/** Reads a scene's parameters; never throws. Parameters that are absent are simply not in the patch. */
export function readSceneParams(scene: SceneId, params: URLSearchParams, lang: Lang): ParamsResult {
  const patch: Record<string, unknown> = {};
  const errors: string[] = [];
  for (const param of SCENE_PARAMS[scene]) {
    const text = params.get(param.name);
    if (text === null) continue;
    try {
      patch[param.key] = param.read(text, lang);
    } catch (error) {
      const reason = (error instanceof ParamError ? error.message : describeError(error, lang)).replace(
        /\.$/,
        "",
      );
      const shown = text.length > 40 ? `${text.slice(0, 40)}…` : text;
      errors.push(
        lang === "pl"
          ? `Parametr „${param.name}=${shown}” pominięto: ${reason}.`
          : `Ignored the parameter “${param.name}=${shown}”: ${reason}.`,
      );
    }
  }
  return { patch, errors };
}

/** A scene's state as URL parameters, in the same form `readSceneParams` reads. */
export function writeSceneParams(scene: SceneId, state: Record<string, unknown>): [string, string][] {
  const out: [string, string][] = [];
  for (const param of SCENE_PARAMS[scene]) {
    if (state[param.key] === undefined) continue;
    out.push([param.name, param.write(state[param.key])]);
  }
  return out;
}
