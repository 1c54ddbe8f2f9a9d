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
 * Reading never rejects: each parameter that cannot be read becomes a message in the page's
 * language and is left out of the patch, so the scene keeps its default (or last valid) value.
 *
 * Typed by each scene's state: a `Param<S, K>` names a key K of the state S, reads text into
 * an S[K] within the input domain (src/input/domain.ts) and writes an S[K] back. So a patch
 * read from a URL is a `Partial<S>`, and a key the state does not have is a compile error.
 */
import { describeErrorSoon } from "../i18n/describe";
import type { Bilingual, Lang } from "../i18n/lang";
import type { AxisAngle } from "../input/domain";
import { ANGLE_DIGITS, MAX_ANGLE_DEG, MAX_COMPONENT, refuseZeroVector } from "../input/domain";
import { loadReader, type ReadQuaternion } from "../input/load-reader";
import { QuaternionError } from "../math/errors";
import { EULER_ORDERS, type EulerOrder } from "../math/euler";
import { type Components, formatComponents, roundedNumber } from "../math/notation";
import type { Vec3 } from "../math/vec3";
import type { BetweenState } from "../scenes/between";
import type { CompositionState } from "../scenes/composition";
import type { ConvertState } from "../scenes/convert";
import type { EulerState } from "../scenes/euler";
import type { InterpolationState } from "../scenes/interpolation";
import type { MatrixState } from "../scenes/matrix";
import type { NoncommutativeState } from "../scenes/noncommutative";
import type { ProductState } from "../scenes/product";
import type { PropertiesState } from "../scenes/properties";
import type { SceneId } from "../scenes/registry";
import type { RotationState } from "../scenes/rotation-state";
import type { SlerpState } from "../scenes/slerp";
import type { Unit, UnitsState } from "../scenes/units";

/** Each scene's state type, by id (a scene missing here is a compile error below). */
export interface SceneStates {
  units: UnitsState;
  product: ProductState;
  properties: PropertiesState;
  rotation: RotationState;
  matrix: MatrixState;
  noncommutative: NoncommutativeState;
  composition: CompositionState;
  slerp: SlerpState;
  euler: EulerState;
  interpolation: InterpolationState;
  convert: ConvertState;
  between: BetweenState;
}

export interface ParamsResult<S> {
  readonly patch: Partial<S>;
  /** One sentence per unreadable parameter, in the page's language. */
  readonly errors: string[];
}

/**
 * A reader may answer later: a quaternion's loads the reader first (see readerFor), so
 * whoever calls `read` awaits it, as readSceneParams does.
 */
type Reader<T> = (text: string, lang: Lang) => T | Promise<T>;
type Writer<T> = (value: T) => string;

/** One URL parameter of a scene whose state is S: `name` in the URL, `key` in the state. */
export interface Param<S, K extends keyof S = keyof S> {
  readonly name: string;
  readonly key: K;
  readonly read: Reader<S[K]>;
  readonly write: Writer<S[K]>;
}

/** Any one parameter of S, each typed by its own key. */
type AnyParam<S> = { [K in keyof S]: Param<S, K> }[keyof S];

class ParamError extends Error {}

function message(lang: Lang, pl: string, en: string): never {
  throw new ParamError(lang === "pl" ? pl : en);
}

/** `count` numbers, each at most `max` in absolute value (a reader with a range of its own says it). */
function readNumberList(text: string, count: number, lang: Lang, max = MAX_COMPONENT): number[] {
  const parts = text
    .replace(/^\s*[([]\s*|\s*[)\]]\s*$/g, "")
    .split(",")
    .map((part) => part.trim().replace(/[\u2212\u2013]/g, "-"));
  const values = parts.map((part) =>
    /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(part) ? Number(part) : Number.NaN,
  );
  // NaN is never within max; ±Infinity (1e400) only when there is no limit here.
  if (parts.length !== count || !values.every((v) => Math.abs(v) <= max)) {
    const finite = Number.isFinite(max);
    message(
      lang,
      `oczekiwano ${count} liczb rozdzielonych przecinkami${finite ? ` (każda co najwyżej ${max} co do wartości bezwzględnej)` : ""}`,
      `expected ${count} numbers separated by commas${finite ? ` (each at most ${max} in absolute value)` : ""}`,
    );
  }
  return values;
}

function vector(text: string, lang: Lang): Vec3 {
  const [x, y, z] = readNumberList(text, 3, lang);
  return [x, y, z];
}

/** An axis, refused as the figures' axis fields refuse it: not zero, nor printing as (0, 0, 0). */
const axis: Reader<Vec3> = (text, lang) => {
  const v = vector(text, lang);
  refuseZeroVector(v, "axis");
  return v;
};

/** A direction (between's target b), refused as the figure's field refuses it: b is no axis. */
const direction: Reader<Vec3> = (text, lang) => {
  const v = vector(text, lang);
  refuseZeroVector(v, "direction");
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

function degrees(maxDeg: number): Reader<number> {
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

/**
 * A rotation as its axis and angle, `x,y,z,angle`. A quaternion there, in the lecture's
 * notation (`[0.966, 0.259k]`) or as four components of length 1 in square brackets
 * (`[0.966,0,0,0.259]`), would be read silently as a different rotation: refused, saying
 * which form is meant. `[0,0,1,90]` is an axis and angle in brackets, and reads.
 */
function rotation(maxDeg: number): Reader<AxisAngle> {
  return (text, lang) => {
    const notation = /[ijk]/i.test(text);
    const values = notation ? [] : readNumberList(text, 4, lang);
    const unitInBrackets = text.trim().startsWith("[") && Math.abs(Math.hypot(...values) - 1) < 1e-3;
    if (notation || unitInBrackets) {
      message(
        lang,
        "oczekiwano osi i kąta obrotu w stopniach, x,y,z,kąt (np. 0,0,1,90), a nie kwaternionu",
        "expected the rotation's axis and angle in degrees, x,y,z,angle (e.g. 0,0,1,90), not a quaternion",
      );
    }
    const [x, y, z, angle] = values;
    refuseZeroVector([x, y, z], "axis");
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
 * A space between two terms, as a "+" typed by hand into an address arrives: a bare "+" in a
 * query means a space, so `a=[2,-2i+3j-4k]` arrives as `[2,-2i 3j-4k]`, and `q=√2/2+√2/2k` as
 * `√2/2 √2/2k`, which the reader would take for the product ½k. The site's own links write
 * no such space (formatComponents puts spaces only beside signs and commas).
 */
const TYPED_PLUS = /(?<=[\dijk.)²])\s+(?=[\d.ijk√(]|sqrt)/gi;

/**
 * A quaternion typed in the lecture's notation. A space between terms is read first as the
 * "+" it was typed as (TYPED_PLUS); if the text does not read so, as it is.
 */
async function quaternionComponents(text: string, lang: Lang): Promise<Components> {
  const read = await readerFor(lang);
  const plus = text.replace(TYPED_PLUS, "+");
  try {
    return read(plus);
  } catch (error) {
    if (plus === text) throw error;
    try {
      return read(text);
    } catch {
      // The reading with "+" is the likelier one: its problem is the one to name.
      throw error;
    }
  }
}

/** The same, kept as text in the lecture's notation as `Quaternion.toString()` writes it. */
const quaternionText = async (text: string, lang: Lang): Promise<string> =>
  formatComponents(...(await quaternionComponents(text, lang)));

/**
 * The reader of the site's fields (../input/load-reader.ts), loaded only when an address
 * carries a quaternion. A failed load says so, rather than blaming the parameter.
 */
async function readerFor(lang: Lang): Promise<ReadQuaternion> {
  try {
    return await loadReader();
  } catch {
    return message(
      lang,
      "nie udało się wczytać kodu, który go odczytuje: sprawdź połączenie i odśwież stronę",
      "the code that reads it could not be loaded: check the connection and reload the page",
    );
  }
}

function numberIn(min: number, max: number, digits?: number): Reader<number> {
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

/**
 * A rotation as a quaternion in the lecture's notation, of any non-zero length (the figure
 * normalises it): `q=[0.5,0.5i+0.5j+0.5k]`.
 */
const rotationQuaternion = async (text: string, lang: Lang): Promise<Components> => {
  const [s, x, y, z] = await quaternionComponents(text, lang);
  if (s === 0 && x === 0 && y === 0 && z === 0) {
    throw new QuaternionError("zero-quaternion", "rotation", "zero");
  }
  return [s, x, y, z];
};

const eulerOrder: Reader<EulerOrder> = (text, lang) => {
  const order = text.trim().toUpperCase();
  if ((EULER_ORDERS as readonly string[]).includes(order)) return order as EulerOrder;
  return message(
    lang,
    `oczekiwano jednej z kolejności ${EULER_ORDERS.join(", ")}`,
    `expected one of the orders ${EULER_ORDERS.join(", ")}`,
  );
};

/** α, β, γ in degrees: the outer two within ±180°, the middle one within ±90°. */
const eulerAngles: Reader<Vec3> = (text, lang) => {
  const [a, b, c] = readNumberList(text, 3, lang, Number.POSITIVE_INFINITY);
  if (Math.abs(a) > 180 || Math.abs(b) > 90 || Math.abs(c) > 180) {
    message(
      lang,
      "trzy kąty w stopniach: pierwszy i trzeci od −180 do 180, środkowy od −90 do 90",
      "three angles in degrees: the first and third from −180 to 180, the middle one from −90 to 90",
    );
  }
  return [toDigits(a, ANGLE_DIGITS), toDigits(b, ANGLE_DIGITS), toDigits(c, ANGLE_DIGITS)];
};

const flag: Reader<boolean> = (text, lang) => {
  if (text === "1" || text === "true") return true;
  if (text === "0" || text === "false") return false;
  return message(lang, "oczekiwano 1 (tak) lub 0 (nie)", "expected 1 (yes) or 0 (no)");
};

const unit: Reader<Unit> = (text, lang) => {
  const u = text.trim().toLowerCase();
  if (u === "1" || u === "i" || u === "j" || u === "k") return u;
  return message(lang, "oczekiwano jednej z jednostek 1, i, j, k", "expected one of the units 1, i, j, k");
};

const list: Writer<readonly number[]> = (value) => value.map((n) => roundedNumber(n, 6)).join(",");
const plain: Writer<string | number | boolean> = (value) =>
  typeof value === "boolean" ? (value ? "1" : "0") : String(value);
const writeComponents: Writer<Components> = ([s, x, y, z]) =>
  formatComponents(...([s, x, y, z].map((n) => Number(roundedNumber(n, 6))) as Components));
const writeRotation: Writer<AxisAngle> = (r) => list([...r.axis, r.angleDeg]);

/** The parameter builder for a scene whose state is S: `param(name, key, read, write)`. */
export function paramsOf<S>() {
  return <K extends keyof S>(name: string, key: K, read: Reader<S[K]>, write: Writer<S[K]>): Param<S, K> => ({
    name,
    key,
    read,
    write,
  });
}

const units = paramsOf<UnitsState>();
const product = paramsOf<ProductState>();
const properties = paramsOf<PropertiesState>();
const rotationParam = paramsOf<RotationState>();
const matrix = paramsOf<MatrixState>();
const noncommutative = paramsOf<NoncommutativeState>();
const composition = paramsOf<CompositionState>();
const slerp = paramsOf<SlerpState>();
const convert = paramsOf<ConvertState>();
const between = paramsOf<BetweenState>();
const euler = paramsOf<EulerState>();
const interpolation = paramsOf<InterpolationState>();

export const SCENE_PARAMS: { readonly [Id in SceneId]: readonly AnyParam<SceneStates[Id]>[] } = {
  units: [units("a", "a", unit, plain), units("b", "b", unit, plain)],
  product: [
    product("a", "a", quaternionText, plain),
    product("b", "b", quaternionText, plain),
    product("lambda", "lambda", numberIn(-MAX_COMPONENT, MAX_COMPONENT), plain),
  ],
  properties: [properties("a", "a", quaternionText, plain), properties("b", "b", quaternionText, plain)],
  // The rotation and matrix figures share axis, angle and p (src/scenes/rotation-state.ts).
  rotation: [
    rotationParam("axis", "axis", axis, list),
    rotationParam("angle", "angleDeg", degrees(MAX_ANGLE_DEG), plain),
    rotationParam("p", "p", vector, list),
    rotationParam("inverse", "inverse", flag, plain),
  ],
  matrix: [
    matrix("axis", "axis", axis, list),
    matrix("angle", "angleDeg", degrees(MAX_ANGLE_DEG), plain),
    matrix("p", "p", vector, list),
  ],
  noncommutative: [
    noncommutative("q1", "q1", rotation(MAX_ANGLE_DEG), writeRotation),
    noncommutative("q2", "q2", rotation(MAX_ANGLE_DEG), writeRotation),
  ],
  composition: [
    composition("q1", "q1", rotation(MAX_ANGLE_DEG), writeRotation),
    composition("q2", "q2", rotation(MAX_ANGLE_DEG), writeRotation),
    composition("p", "p", vector, list),
  ],
  slerp: [
    slerp("q1", "qa", rotation(MAX_ANGLE_DEG), writeRotation),
    slerp("q2", "qb", rotation(MAX_ANGLE_DEG), writeRotation),
    slerp("t", "t", numberIn(0, 1, 2), plain),
    slerp("negate", "negateB", flag, plain),
  ],
  euler: [euler("angles", "angles", eulerAngles, list), euler("order", "order", eulerOrder, plain)],
  interpolation: [
    interpolation("from", "from", eulerAngles, list),
    interpolation("to", "to", eulerAngles, list),
    interpolation("t", "t", numberIn(0, 1, 2), plain),
  ],
  convert: [
    convert("q", "q", rotationQuaternion, writeComponents),
    convert("order", "order", eulerOrder, plain),
  ],
  between: [between("to", "to", direction, list)],
};

/** The parameters of one scene, each seen through the state's keys as a whole. */
function paramsFor<Id extends SceneId>(scene: Id): readonly Param<SceneStates[Id]>[] {
  return SCENE_PARAMS[scene] as readonly Param<SceneStates[Id]>[];
}

const IGNORED: Bilingual<(param: string, reason: string) => string> = {
  pl: (param, reason) => `Parametr „${param}” pominięto: ${reason}.`,
  en: (param, reason) => `Ignored the parameter “${param}”: ${reason}.`,
};

/**
 * Reads a scene's parameters; never rejects. Parameters that are absent are simply not in the
 * patch. Asynchronous because a quaternion parameter loads its reader first.
 */
export async function readSceneParams<Id extends SceneId>(
  scene: Id,
  params: URLSearchParams,
  lang: Lang,
): Promise<ParamsResult<SceneStates[Id]>> {
  const patch: Partial<SceneStates[Id]> = {};
  const errors: string[] = [];
  for (const param of paramsFor(scene)) {
    const text = params.get(param.name);
    if (text === null) continue;
    try {
      patch[param.key] = await param.read(text, lang);
    } catch (error) {
      const reason = (
        error instanceof ParamError ? error.message : await describeErrorSoon(error, lang)
      ).replace(/\.$/, "");
      const shown = text.length > 40 ? `${text.slice(0, 40)}…` : text;
      errors.push(IGNORED[lang](`${param.name}=${shown}`, reason));
    }
  }
  return { patch, errors };
}

/** A scene's state as URL parameters, in the same form `readSceneParams` reads. */
export function writeSceneParams<Id extends SceneId>(
  scene: Id,
  state: Partial<SceneStates[Id]>,
): [string, string][] {
  const out: [string, string][] = [];
  for (const param of paramsFor(scene)) {
    const value = state[param.key];
    if (value === undefined) continue;
    out.push([param.name, param.write(value)]);
  }
  return out;
}
