/**
 * Reads what a reader types, in the lecture's notation: the answers to the exercises, the
 * calculators' fields and the quaternions written in addresses, all alike:
 *
 * - quaternions `[s, xi + yj + zk]` (the slides' form) or `s + xi + yj + zk` (Hamilton's), terms
 *   in any order, missing terms meaning 0, `[s, 0]` for a zero vector part, and a scalar in
 *   front of either, `1/33 [2, 2i - 3j + 4k]`, as the lesson writes inverses; also the four
 *   components as a list, `[s, x, y, z]`, where a quaternion is asked for;
 * - vectors `(x, y, z)` (also `[x, y, z]`, and a pure quaternion `[0, p]` or `2i - j`, since
 *   the lecture carries a vector p as the pure quaternion [0, p]);
 * - plain numbers.
 *
 * Every component is a small expression: decimals (`0.5`, `.5`, `1e-3`), fractions (`3/4`),
 * roots (`√2`, `sqrt(2)`, `√(3)`), products (`2√3`, `2*√3`, `√2/2 i`), powers of numbers
 * (`2^2`, `3²`), parentheses and signs, with the Unicode minus and `·`/`×` for times. Products
 * are read left to right, so `1/2√3` is ½·√3, and the page shows the student how it read the
 * answer. A product of two quaternions (`ij`, `(2i)(3j)`) is refused rather than worked out:
 * the exercise asks the student to do that.
 *
 * This is a recursive-descent reader over the text: no eval, no Function (the page has a
 * strict Content-Security-Policy). It never throws for any input; it returns a value or a
 * problem whose `fragment` names the part of the text it could not read.
 */
import { WordedError } from "../i18n/describe";
import type { Bilingual, Lang } from "../i18n/lang";
import { proseNumber } from "../i18n/numbers";

export type Components = [s: number, x: number, y: number, z: number];

/** What an answer text stands for. */
export type AnswerValue =
  | { readonly type: "real"; readonly value: number }
  | { readonly type: "quaternion"; readonly q: Components }
  | { readonly type: "list"; readonly values: readonly number[] };

export type ReadProblemCode =
  | "empty"
  | "too-long"
  | "too-deep"
  | "unexpected"
  | "unknown-word"
  | "unclosed"
  | "unmatched"
  | "missing-term"
  | "division-by-zero"
  | "negative-root"
  | "too-large"
  | "bad-exponent"
  | "quaternion-product"
  | "quaternion-divisor"
  | "quaternion-root"
  | "quaternion-power"
  | "list-entry"
  | "list-arithmetic"
  | "bracket-form"
  | "unbracketed-list"
  | "scalar-part"
  | "vector-part"
  // Answers that read but have the wrong shape for the question:
  | "decimal-comma"
  | "expected-number"
  | "expected-vector"
  | "expected-quaternion"
  | "expected-row"
  | "wrong-count";

export interface ReadProblem {
  readonly code: ReadProblemCode;
  /** The part of the text the problem is about (may be empty: "at the end"). */
  readonly fragment: string;
  /** 0-based position in the text, or -1 when the problem is about the answer as a whole. */
  readonly position: number;
}

export type ReadResult =
  | { readonly ok: true; readonly value: AnswerValue }
  | { readonly ok: false; readonly problem: ReadProblem };

/** Longer than any sensible answer; longer texts are refused before reading. */
export const MAX_ANSWER_LENGTH = 300;
/** Nesting of brackets, roots and signs; deeper texts are refused, not read recursively. */
const MAX_DEPTH = 40;
/** No exercise has an answer anywhere near this; beyond it numbers stop being exact. */
const MAX_MAGNITUDE = 1e9;

const NUMBER = /^(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/;
const SUPERSCRIPTS: Readonly<Record<string, string>> = {
  "⁰": "0",
  "¹": "1",
  "²": "2",
  "³": "3",
  "⁴": "4",
  "⁵": "5",
  "⁶": "6",
  "⁷": "7",
  "⁸": "8",
  "⁹": "9",
  "⁻": "-",
};

/**
 * Thrown inside the reader and caught in `readAnswer`, never outside. Not an Error on purpose:
 * most answers that fail are typos, and capturing a stack trace for each costs more than
 * reading the answer.
 */
class ReadFailure {
  constructor(readonly problem: ReadProblem) {}
}

/**
 * One-for-one character replacements (so positions in the text stay the same): dashes and
 * minus signs to `-`, multiplication dots and crosses to `*`, the division sign to `/`.
 */
function normalise(text: string): string {
  return text
    .replace(/[\u2212\u2013\u2014\uFE63\uFF0D]/g, "-")
    .replace(/[\u00B7\u00D7\u22C5\u2219\u2217]/g, "*")
    .replace(/\u00F7/g, "/");
}

/** Reads an answer text; never throws. */
export function readAnswer(text: string): ReadResult {
  if (typeof text !== "string" || text.trim() === "") {
    return { ok: false, problem: { code: "empty", fragment: "", position: -1 } };
  }
  if (text.length > MAX_ANSWER_LENGTH) {
    return { ok: false, problem: { code: "too-long", fragment: "", position: -1 } };
  }
  try {
    return { ok: true, value: new Parser(text, normalise(text)).readAll() };
  } catch (error) {
    if (error instanceof ReadFailure) return { ok: false, problem: error.problem };
    throw error;
  }
}

type Value = AnswerValue;

class Parser {
  private pos = 0;
  private depth = 0;

  constructor(
    private readonly original: string,
    private readonly source: string,
  ) {}

  readAll(): Value {
    const value = this.sum();
    this.space();
    if (!this.atEnd()) {
      const c = this.peek();
      if (c === ")" || c === "]") this.fail("unmatched", this.pos, c);
      this.fail("unexpected", this.pos);
    }
    return value;
  }

  // ------------------------------------------------------------------ grammar

  /** sum := product (('+' | '-') product)* */
  private sum(): Value {
    let value = this.product();
    for (;;) {
      this.space();
      const c = this.peek();
      if (c !== "+" && c !== "-") return value;
      const at = this.pos;
      this.pos++;
      this.expectTerm(at, c);
      const right = this.product();
      value = this.add(value, right, c === "-" ? -1 : 1, at);
    }
  }

  /** product := unary (('*' | '/' | nothing before √, (, [ or a letter) unary)* */
  private product(): Value {
    this.space();
    const start = this.pos;
    let value = this.unary();
    for (;;) {
      this.space();
      const c = this.peek();
      let divide = false;
      if (c === "*" || c === "/") {
        const at = this.pos;
        divide = c === "/";
        this.pos++;
        this.expectTerm(at, c);
      } else if (!(c === "√" || c === "(" || c === "[" || /\p{L}/u.test(c))) {
        // Two numbers side by side ("2 3") are a typo, not a product: they stop here.
        return value;
      }
      const right = this.unary();
      value = divide ? this.divide(value, right, start) : this.multiply(value, right, start);
    }
  }

  /** unary := ('+' | '-')* power. Every nesting passes through here, so depth is counted here. */
  private unary(): Value {
    // No try/finally: a failure abandons the whole reading, so the count need not be restored.
    this.depth++;
    if (this.depth > MAX_DEPTH) this.fail("too-deep", this.pos, "");
    let sign = 1;
    for (;;) {
      this.space();
      const c = this.peek();
      if (c === "-") sign = -sign;
      else if (c !== "+") break;
      this.pos++;
    }
    const value = this.power();
    this.depth--;
    return sign < 0 ? this.scale(value, -1, this.pos) : value;
  }

  /** power := atom ('^' integer | superscript digits)* — for numbers only. */
  private power(): Value {
    const start = this.pos;
    let base = this.atom();
    for (;;) {
      this.space();
      const c = this.peek();
      let exponentText: string;
      const at = this.pos;
      if (c === "^") {
        this.pos++;
        this.space();
        const match = /^[+-]?\d+/.exec(this.rest());
        if (!match) this.fail("bad-exponent", at, this.original.slice(at, at + 4).trim());
        exponentText = match[0];
        this.pos += match[0].length;
      } else if (c in SUPERSCRIPTS) {
        exponentText = "";
        while (this.peek() in SUPERSCRIPTS) {
          exponentText += SUPERSCRIPTS[this.peek()];
          this.pos++;
        }
      } else {
        return base;
      }
      const exponent = Number(exponentText);
      if (!/^[+-]?\d+$/.test(exponentText) || Math.abs(exponent) > 12) {
        this.fail("bad-exponent", at, this.original.slice(at, this.pos).trim());
      }
      if (base.type !== "real")
        this.fail("quaternion-power", start, this.original.slice(start, this.pos).trim());
      if (base.value === 0 && exponent < 0)
        this.fail("division-by-zero", start, this.original.slice(start, this.pos).trim());
      base = this.checked({ type: "real", value: base.value ** exponent }, start);
    }
  }

  /** atom := number | √ unary | sqrt unary | i | j | k | ( list ) | [ list ] */
  private atom(): Value {
    this.space();
    const start = this.pos;
    const c = this.peek();
    if (c === "(" || c === "[") return this.group(c === "(" ? ")" : "]");
    if (c === "√") {
      this.pos++;
      return this.root(start);
    }
    const number = NUMBER.exec(this.rest());
    if (number) {
      this.pos += number[0].length;
      const value = Number(number[0]);
      if (!Number.isFinite(value) || value > MAX_MAGNITUDE) this.fail("too-large", start, number[0]);
      return { type: "real", value };
    }
    const word = /^\p{L}+/u.exec(this.rest())?.[0];
    if (word) {
      if (/^sqrt$/i.test(word)) {
        this.pos += word.length;
        return this.root(start);
      }
      if (/^[ijk]$/i.test(word)) {
        this.pos++;
        const q: Components = [0, 0, 0, 0];
        q[" ijk".indexOf(word.toLowerCase())] = 1;
        return { type: "quaternion", q };
      }
      // "ij" is a product of two units: the student should work it out.
      this.fail(/^[ijk]+$/i.test(word) ? "quaternion-product" : "unknown-word", start, word);
    }
    if (this.atEnd() || c === ")" || c === "]" || c === ",") {
      const before = this.original.slice(0, start).trimEnd();
      this.fail("missing-term", start, before.slice(-1));
    }
    return this.fail("unexpected", start);
  }

  private root(start: number): Value {
    this.expectTerm(start, this.original.slice(start, this.pos).trim());
    const value = this.unary();
    const fragment = this.original.slice(start, this.pos).trim();
    if (value.type !== "real") this.fail("quaternion-root", start, fragment);
    if (value.value < 0) this.fail("negative-root", start, fragment);
    return { type: "real", value: Math.sqrt(value.value) };
  }

  /**
   * Brackets: one item in ( ) is grouping; [s, v] is a quaternion; any other comma-separated
   * items are a list of numbers, a vector (x, y, z) or a matrix row.
   */
  private group(close: ")" | "]"): Value {
    const start = this.pos;
    const open = this.peek();
    this.pos++;
    const items: { value: Value; start: number; end: number }[] = [];
    for (;;) {
      this.space();
      const itemStart = this.pos;
      const value = this.sum();
      items.push({ value, start: itemStart, end: this.pos });
      this.space();
      const c = this.peek();
      if (c === ",") {
        this.pos++;
        continue;
      }
      if (c === close) {
        this.pos++;
        break;
      }
      if (this.atEnd() || c === ")" || c === "]") this.fail("unclosed", start, open);
      this.fail("unexpected", this.pos);
    }
    const text = (item: { start: number; end: number }) => this.original.slice(item.start, item.end).trim();
    if (open === "[" && items.length === 2) {
      const [scalar, vector] = items;
      if (scalar.value.type !== "real") this.fail("scalar-part", scalar.start, text(scalar));
      const s = scalar.value.value;
      const v = vector.value;
      if (v.type === "real") {
        // [s, 0]: the slides' [s, v] with the zero vector.
        if (v.value !== 0) this.fail("vector-part", vector.start, text(vector));
        return { type: "quaternion", q: [s, 0, 0, 0] };
      }
      if (v.type === "list") {
        if (v.values.length !== 3) this.fail("vector-part", vector.start, text(vector));
        return { type: "quaternion", q: [s, v.values[0], v.values[1], v.values[2]] };
      }
      if (v.q[0] !== 0) this.fail("vector-part", vector.start, text(vector));
      return { type: "quaternion", q: [s, v.q[1], v.q[2], v.q[3]] };
    }
    if (items.length === 1) {
      if (open === "(") return items[0].value;
      this.fail("bracket-form", start, this.original.slice(start, this.pos).trim());
    }
    const values = items.map((item) => {
      if (item.value.type !== "real") this.fail("list-entry", item.start, text(item));
      return item.value.value;
    });
    return { type: "list", values };
  }

  // ------------------------------------------------------------------ arithmetic

  private add(a: Value, b: Value, sign: number, at: number): Value {
    if (a.type === "real" && b.type === "real")
      return this.checked({ type: "real", value: a.value + sign * b.value }, at);
    if (a.type === "list" || b.type === "list") {
      if (a.type === "list" && b.type === "list" && a.values.length === b.values.length) {
        return this.checked({ type: "list", values: a.values.map((x, n) => x + sign * b.values[n]) }, at);
      }
      this.fail("list-arithmetic", at, this.original.charAt(at));
    }
    const p = asComponents(a);
    const q = asComponents(b);
    return this.checked(
      { type: "quaternion", q: [0, 1, 2, 3].map((n) => p[n] + sign * q[n]) as Components },
      at,
    );
  }

  private multiply(a: Value, b: Value, start: number): Value {
    if (a.type === "real") return this.scale(b, a.value, start);
    if (b.type === "real") return this.scale(a, b.value, start);
    const fragment = this.original.slice(start, this.pos).trim();
    return this.fail(
      a.type === "list" || b.type === "list" ? "list-arithmetic" : "quaternion-product",
      start,
      fragment,
    );
  }

  private divide(a: Value, b: Value, start: number): Value {
    const fragment = this.original.slice(start, this.pos).trim();
    if (b.type === "list") this.fail("list-arithmetic", start, fragment);
    if (b.type === "quaternion") this.fail("quaternion-divisor", start, fragment);
    if (b.value === 0) this.fail("division-by-zero", start, fragment);
    const d = b.value;
    if (a.type === "real") return this.checked({ type: "real", value: a.value / d }, start);
    if (a.type === "list") return this.checked({ type: "list", values: a.values.map((x) => x / d) }, start);
    return this.checked({ type: "quaternion", q: a.q.map((x) => x / d) as Components }, start);
  }

  /** v·k; "+ 0" turns −0 into 0, so that -k is [0, 0, 0, −1] and not [−0, −0, −0, −1]. */
  private scale(v: Value, k: number, at: number): Value {
    if (v.type === "real") return this.checked({ type: "real", value: v.value * k + 0 }, at);
    if (v.type === "list") return this.checked({ type: "list", values: v.values.map((x) => x * k + 0) }, at);
    return this.checked({ type: "quaternion", q: v.q.map((x) => x * k + 0) as Components }, at);
  }

  /** Refuses results that are not finite or too large to be an answer. */
  private checked(v: Value, at: number): Value {
    const numbers = v.type === "real" ? [v.value] : v.type === "list" ? v.values : v.q;
    if (numbers.some((x) => !Number.isFinite(x) || Math.abs(x) > MAX_MAGNITUDE)) {
      this.fail("too-large", at, this.original.slice(at, this.pos).trim());
    }
    return v;
  }

  // ------------------------------------------------------------------ reading helpers

  /** After an operator there must be something to operate on. */
  private expectTerm(at: number, operator: string): void {
    this.space();
    const c = this.peek();
    if (this.atEnd() || c === ")" || c === "]" || c === ",") this.fail("missing-term", at, operator);
  }

  private atEnd(): boolean {
    return this.pos >= this.source.length;
  }
  private peek(): string {
    return this.source.charAt(this.pos);
  }
  private rest(): string {
    return this.source.slice(this.pos);
  }
  private space(): void {
    while (!this.atEnd() && /\s/.test(this.peek())) this.pos++;
  }

  /** Stops reading. Without a fragment, the next run of non-space text (at most 30 characters). */
  private fail(code: ReadProblemCode, position: number, fragment?: string): never {
    const shown = fragment ?? /^\S{1,30}/.exec(this.original.slice(position))?.[0] ?? "";
    throw new ReadFailure({ code, fragment: shown, position });
  }
}

function asComponents(v: Value): Components {
  if (v.type === "real") return [v.value, 0, 0, 0];
  if (v.type === "quaternion") return v.q;
  throw new Error("a list is not a quaternion");
}

// ---------------------------------------------------------------- shapes

/** What a question asks for. `row` is a row of the 4×4 product matrix: four numbers. */
export type AnswerShape = "quaternion" | "vector" | "number" | "row";

export type ShapedResult =
  | { readonly ok: true; readonly values: readonly number[]; readonly value: AnswerValue }
  | { readonly ok: false; readonly problem: ReadProblem };

const LENGTHS: Readonly<Record<AnswerShape, number>> = { quaternion: 4, vector: 3, number: 1, row: 4 };

/**
 * Reads an answer and turns it into the numbers the question asks for: [s, x, y, z] for a
 * quaternion (a plain number is a quaternion with zero vector part), [x, y, z] for a vector,
 * [v] for a number, four numbers for a matrix row.
 */
export function readAs(text: string, shape: AnswerShape): ShapedResult {
  // "2,5" where one number is asked for: a decimal comma (Polish habit), not a list.
  if (shape === "number" && typeof text === "string" && /^\s*[-\u2212]?\d+,\d+\s*$/.test(text)) {
    return { ok: false, problem: { code: "decimal-comma", fragment: text.trim(), position: -1 } };
  }
  const read = readAnswer(text);
  if (!read.ok) {
    // "[0,5, 0,5i]" does not read, and would with decimal points: a comma between digits was a
    // decimal comma, which the commas that separate a quaternion's parts hide. Say so, with the
    // first one; any other text that does not read keeps its own problem.
    const number = /(?<![\d.])[-\u2212]?\d+,\d+/;
    const comma = typeof text === "string" ? number.exec(text) : null;
    if (comma && readAnswer(text.replace(/(\d),(\d)/g, "$1.$2")).ok) {
      return { ok: false, problem: { code: "decimal-comma", fragment: comma[0], position: comma.index } };
    }
    // "1, 2, 3, 4" for a quaternion, a vector or a row: the list reads in brackets, and only
    // there (a comma between digits alone could be a decimal comma).
    if (shape !== "number" && typeof text === "string") {
      const bracketed = readAnswer(`[${text}]`);
      if (bracketed.ok && bracketed.value.type === "list") {
        return { ok: false, problem: { code: "unbracketed-list", fragment: text.trim(), position: -1 } };
      }
    }
    return read;
  }
  const value = read.value;
  const refuse = (code: ReadProblemCode, fragment = ""): ShapedResult => ({
    ok: false,
    problem: { code, fragment, position: -1 },
  });
  switch (shape) {
    case "number":
      if (value.type === "real") return { ok: true, values: [value.value], value };
      if (value.type === "quaternion" && value.q[1] === 0 && value.q[2] === 0 && value.q[3] === 0) {
        return { ok: true, values: [value.q[0]], value };
      }
      return refuse("expected-number");
    case "quaternion":
      if (value.type === "real") return { ok: true, values: [value.value, 0, 0, 0], value };
      if (value.type === "quaternion") return { ok: true, values: [...value.q], value };
      if (value.type === "list" && value.values.length === 4)
        return { ok: true, values: [...value.values], value };
      return refuse("expected-quaternion");
    case "vector":
    case "row": {
      const length = LENGTHS[shape];
      if (value.type === "list") {
        if (value.values.length !== length) return refuse("wrong-count", `${value.values.length}/${length}`);
        return { ok: true, values: [...value.values], value };
      }
      // The lecture carries a vector p as the pure quaternion [0, p]: accept that spelling.
      if (shape === "vector" && value.type === "quaternion" && Math.abs(value.q[0]) <= 1e-12) {
        return { ok: true, values: value.q.slice(1), value };
      }
      return refuse(shape === "vector" ? "expected-vector" : "expected-row");
    }
  }
}

// ---------------------------------------------------------------- messages

type Messages = Readonly<Record<ReadProblemCode, (fragment: string) => string>>;

const MESSAGES: Bilingual<Messages> = {
  en: {
    empty: () => "Type an answer first.",
    "too-long": () => `The answer is too long (more than ${MAX_ANSWER_LENGTH} characters).`,
    "too-deep": () => "The answer has too many nested brackets or roots.",
    unexpected: (f) => `Could not read the answer at “${f}”.`,
    "unknown-word": (f) => `“${f}” is not a number or one of the units i, j, k.`,
    unclosed: (f) => `The bracket “${f}” is never closed.`,
    unmatched: (f) => `The bracket “${f}” closes something that was never opened.`,
    "missing-term": (f) =>
      f === "" ? "Something is missing in the answer." : `Something is missing after “${f}”.`,
    "division-by-zero": (f) => `“${f}” divides by zero.`,
    "negative-root": (f) => `“${f}” is the square root of a negative number.`,
    "too-large": (f) => `“${f}” is far too large to be the answer.`,
    "bad-exponent": (f) => `Could not read the power at “${f}”: write a whole number, e.g. 2^2.`,
    "quaternion-product": (f) =>
      `“${f}” multiplies two quaternions: work the product out and type the result, e.g. k instead of ij.`,
    "quaternion-divisor": (f) => `“${f}” divides by a quaternion: divide by numbers only.`,
    "quaternion-root": (f) => `“${f}” takes the root of a quaternion: roots are for numbers only.`,
    "quaternion-power": (f) => `“${f}” raises a quaternion to a power: work it out and type the result.`,
    "list-entry": (f) => `Each entry of a list such as (x, y, z) must be a number, not “${f}”.`,
    "list-arithmetic": (f) => `Lists such as (x, y, z) cannot be combined like this at “${f}”.`,
    "bracket-form": (f) => `Could not read “${f}”: write a quaternion as [s, xi + yj + zk].`,
    "unbracketed-list": (f) => `A list of numbers goes in brackets: [${f}].`,
    "scalar-part": (f) => `In [s, xi + yj + zk] the scalar part comes first and is a number, not “${f}”.`,
    "vector-part": (f) => `In [s, xi + yj + zk] the vector part takes terms with i, j or k only, not “${f}”.`,
    "decimal-comma": (f) => `Use a decimal point, not a comma: ${f.replace(",", ".")} instead of ${f}.`,
    "expected-number": () => "Expected a single number here, e.g. 3, -1/2 or 2√3.",
    "expected-vector": () => "Expected a vector (x, y, z), e.g. (1, 0, -2).",
    "expected-quaternion": () => "Expected a quaternion, e.g. [1, 2i + 3j - 4k] or 1 + 2i + 3j - 4k.",
    "expected-row": () => "Expected a row of four numbers, e.g. (2, 2, -3, 4).",
    "wrong-count": (f) => {
      const [got, wanted] = f.split("/");
      return `This list has ${got} ${got === "1" ? "number" : "numbers"}; the answer needs ${wanted}.`;
    },
  },
  pl: {
    empty: () => "Najpierw wpisz odpowiedź.",
    "too-long": () => `Odpowiedź jest za długa (ponad ${MAX_ANSWER_LENGTH} znaków).`,
    "too-deep": () => "Odpowiedź ma zbyt wiele zagnieżdżonych nawiasów lub pierwiastków.",
    unexpected: (f) => `Nie można odczytać odpowiedzi przy „${f}”.`,
    "unknown-word": (f) => `„${f}” nie jest liczbą ani jedną z jednostek i, j, k.`,
    unclosed: (f) => `Nawias „${f}” nie został zamknięty.`,
    unmatched: (f) => `Nawias „${f}” zamyka coś, czego nie otwarto.`,
    "missing-term": (f) => (f === "" ? "W odpowiedzi czegoś brakuje." : `Po „${f}” czegoś brakuje.`),
    "division-by-zero": (f) => `„${f}” to dzielenie przez zero.`,
    "negative-root": (f) => `„${f}” to pierwiastek z liczby ujemnej.`,
    "too-large": (f) => `„${f}” to o wiele za duża liczba jak na odpowiedź.`,
    "bad-exponent": (f) =>
      `Nie można odczytać potęgi przy „${f}”: wykładnik ma być liczbą całkowitą, np. 2^2.`,
    "quaternion-product": (f) =>
      `„${f}” to iloczyn dwóch kwaternionów: wykonaj mnożenie i wpisz wynik, np. k zamiast ij.`,
    "quaternion-divisor": (f) => `„${f}” to dzielenie przez kwaternion: dzielić można tylko przez liczby.`,
    "quaternion-root": (f) => `„${f}” to pierwiastek z kwaternionu: pierwiastkować można tylko liczby.`,
    "quaternion-power": (f) => `„${f}” to potęga kwaternionu: oblicz ją i wpisz wynik.`,
    "list-entry": (f) => `Każdy element listy, np. (x, y, z), ma być liczbą, a nie „${f}”.`,
    "list-arithmetic": (f) => `List, np. (x, y, z), nie można tak łączyć przy „${f}”.`,
    "bracket-form": (f) => `Nie można odczytać „${f}”: kwaternion zapisujemy jako [s, xi + yj + zk].`,
    "unbracketed-list": (f) => `Listę liczb zapisujemy w nawiasach: [${f}].`,
    "scalar-part": (f) =>
      `W zapisie [s, xi + yj + zk] pierwsza jest część skalarna, czyli liczba, a nie „${f}”.`,
    "vector-part": (f) =>
      `W zapisie [s, xi + yj + zk] część wektorowa zawiera tylko wyrazy z i, j, k, a nie „${f}”.`,
    "decimal-comma": (f) => `Użyj kropki dziesiętnej zamiast przecinka: ${f.replace(",", ".")} zamiast ${f}.`,
    "expected-number": () => "Tu oczekiwana jest jedna liczba, np. 3, -1/2 lub 2√3.",
    "expected-vector": () => "Tu oczekiwany jest wektor (x, y, z), np. (1, 0, -2).",
    "expected-quaternion": () => "Tu oczekiwany jest kwaternion, np. [1, 2i + 3j - 4k] lub 1 + 2i + 3j - 4k.",
    "expected-row": () => "Tu oczekiwany jest wiersz czterech liczb, np. (2, 2, -3, 4).",
    "wrong-count": (f) => {
      const [got, wanted] = f.split("/");
      return `Ta lista ma ${got} ${polishNumbers(Number(got))}, a potrzeba ${wanted}.`;
    },
  },
};

/** "1 liczbę", "2 liczby", "5 liczb": the Polish accusative after a count ("ma … liczb"). */
function polishNumbers(n: number): string {
  if (n === 1) return "liczbę";
  const tens = n % 100;
  const units = n % 10;
  return units >= 2 && units <= 4 && (tens < 12 || tens > 14) ? "liczby" : "liczb";
}

/** The reader-facing sentence for a problem, in the page's language. */
export function describeReadProblem(problem: ReadProblem, lang: Lang): string {
  return MESSAGES[lang][problem.code](problem.fragment);
}

// ---------------------------------------------------------------- fields and addresses

/** What readQuaternionText throws: a WordedError, which says itself in the page's language. */
export class ReadError extends WordedError {
  constructor(readonly problem: ReadProblem) {
    super(`Cannot read the text: ${problem.code} at "${problem.fragment}"`);
    this.name = "ReadError";
  }

  describe(lang: Lang): string {
    return describeFieldProblem(this.problem, lang);
  }
}

/**
 * A quaternion typed into a calculator's field or written in an address, read exactly as an
 * exercise's answer is. Throws ReadError.
 */
export function readQuaternionText(text: string): Components {
  const read = readAs(text, "quaternion");
  if (!read.ok) throw new ReadError(read.problem);
  const [s, x, y, z] = read.values;
  return [s, x, y, z];
}

const limit = (lang: Lang): string => proseNumber(MAX_MAGNITUDE, lang);

/** The problems whose sentence speaks of "the answer": a field has no answer, only text. */
const FIELD_MESSAGES: Bilingual<Partial<Messages>> = {
  en: {
    empty: () => "Type a quaternion, e.g. [2, -2i + 3j - 4k].",
    "too-long": () => `The text is too long (more than ${MAX_ANSWER_LENGTH} characters).`,
    "too-deep": () => "The text has too many nested brackets or roots.",
    unexpected: (f) =>
      `Cannot read a quaternion at “${f}”. Expected e.g. [2, -2i + 3j - 4k] or 2 - 2i + 3j - 4k.`,
    "missing-term": (f) =>
      f === ""
        ? "Something is missing: expected e.g. [2, -2i + 3j - 4k]."
        : `Something is missing after “${f}”.`,
    "too-large": (f) => `“${f}” is too large: each number can be at most ${limit("en")} in size.`,
  },
  pl: {
    empty: () => "Wpisz kwaternion, np. [2, -2i + 3j - 4k].",
    "too-long": () => `Tekst jest za długi (ponad ${MAX_ANSWER_LENGTH} znaków).`,
    "too-deep": () => "Tekst ma zbyt wiele zagnieżdżonych nawiasów lub pierwiastków.",
    unexpected: (f) =>
      `Nie można odczytać kwaternionu przy „${f}”. Oczekiwano np. [2, -2i + 3j - 4k] lub 2 - 2i + 3j - 4k.`,
    "missing-term": (f) =>
      f === "" ? "Czegoś brakuje: oczekiwano np. [2, -2i + 3j - 4k]." : `Po „${f}” czegoś brakuje.`,
    "too-large": (f) => `„${f}” to za duża liczba: każda liczba może wynosić co najwyżej ${limit("pl")}.`,
  },
};

/** The sentence for a problem in a field or an address, in the page's language. */
export function describeFieldProblem(problem: ReadProblem, lang: Lang): string {
  return (FIELD_MESSAGES[lang][problem.code] ?? MESSAGES[lang][problem.code])(problem.fragment);
}
