/**
 * The lecture's notation read back: `parseQuaternion("[2, -2i + 3j - 4k]")`.
 *
 * Read forms:
 * - `[s, xi + yj + zk]`, the slides' form; terms in any order, any of them left out,
 *   `[s, 0]` for a zero vector part;
 * - `s + xi + yj + zk`, Hamilton's form; any order, any term left out;
 * - a bare coefficient means 1: `i`, `-j`; a `*` between number and unit is allowed: `2*i`;
 * - the Unicode minus `−` and the en dash `–` read as `-`; spaces are free everywhere
 *   except inside a number;
 * - numbers: `3`, `-2.5`, `.5`, `1e-7`, `1.5E+21`.
 *
 * Each part may appear once. Anything else is refused with a QuaternionError whose `detail`
 * is the part of the text that could not be read.
 *
 * A function of its own, not a method of the class, so that code which never reads text (the
 * site's figures; the site reads what people type with the more forgiving src/input/reader.ts)
 * does not carry it.
 */
import { QuaternionError } from "./errors";
import type { Components } from "./notation";
import { Quaternion } from "./quaternion";

const UNIT_INDEX = { i: 1, j: 2, k: 3 } as const;
const PART_NAMES = ["scalar", "i", "j", "k"] as const;
const NUMBER = /^(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/;

/**
 * The quaternion the text writes, in either form. `parseQuaternion(q.toString())` equals q
 * exactly. Throws QuaternionError("parse") whose `detail` is the part of the text it could
 * not read.
 */
export function parseQuaternion(text: string): Quaternion {
  const [s, x, y, z] = parseComponents(text);
  return new Quaternion(s, x, y, z);
}

/** Reads either form; throws QuaternionError("parse") naming the unreadable part. */
export function parseComponents(text: string): Components {
  if (typeof text !== "string") {
    throw parseError(String(text), 0, "expected text");
  }
  const source = text.replace(/[\u2212\u2013]/g, "-");
  if (source.trim() === "") {
    throw new QuaternionError("parse", "", "Cannot read an empty text as a quaternion", 0);
  }
  const reader = new Reader(source, text);
  reader.skipSpace();
  let result: Components;
  if (reader.peek() === "[") {
    reader.pos++;
    result = readBracketed(reader);
  } else {
    result = readSum(reader, false, ["", "", "", ""]);
  }
  reader.skipSpace();
  if (!reader.atEnd()) {
    throw reader.fail("unexpected text after the quaternion");
  }
  return result;
}

function readBracketed(reader: Reader): Components {
  reader.skipSpace();
  const s = reader.readSignedNumber();
  if (s === undefined) throw reader.fail("expected the scalar part, a number");
  reader.skipSpace();
  if (reader.peek() !== ",") {
    throw reader.fail("expected a comma between the scalar and the vector part");
  }
  reader.pos++;
  const result = readSum(reader, true, ["scalar", "", "", ""]);
  result[0] = s;
  reader.skipSpace();
  if (reader.peek() !== "]") {
    throw reader.fail(reader.atEnd() ? "missing the closing ]" : "expected ] after the vector part");
  }
  reader.pos++;
  return result;
}

/**
 * A signed sum of terms, each a number, a unit (i, j, k) or a number times a unit.
 * Inside brackets only unit terms are allowed: the scalar has its own place before the comma.
 */
function readSum(reader: Reader, vectorOnly: boolean, seen: string[]): Components {
  const result: Components = [0, 0, 0, 0];
  let first = true;
  for (;;) {
    reader.skipSpace();
    let sign = 1;
    const c = reader.peek();
    if (c === "+" || c === "-") {
      sign = c === "-" ? -1 : 1;
      reader.pos++;
      reader.skipSpace();
    } else if (!first) {
      break;
    }
    const partStart = reader.pos;
    const magnitude = reader.readNumber();
    reader.skipSpace();
    let times = false;
    if (magnitude !== undefined && reader.peek() === "*") {
      reader.pos++;
      reader.skipSpace();
      times = true;
    }
    // A run of letters is one word: `Infinity` is refused as a whole, not read as i + "nfinity".
    const word = /^\p{L}*/u.exec(reader.rest())?.[0] ?? "";
    const unit = word.toLowerCase();
    let index: number;
    if (unit === "i" || unit === "j" || unit === "k") {
      reader.pos++;
      index = UNIT_INDEX[unit];
    } else if (word !== "") {
      throw reader.fail(`unknown unit "${word}": the units are i, j and k`, reader.pos + word.length);
    } else if (times) {
      throw reader.fail("expected i, j or k after *");
    } else if (magnitude === undefined) {
      throw reader.fail(vectorOnly ? "expected a term such as 3j" : "expected a number or i, j, k");
    } else if (vectorOnly && first && magnitude === 0 && reader.peek() === "]") {
      // `[s, 0]`: the slides' [s, v] with v the zero vector, written as a bare zero.
      break;
    } else if (vectorOnly) {
      const end = reader.pos;
      reader.pos = partStart;
      throw reader.fail("the vector part takes terms with i, j or k only", end);
    } else {
      index = 0;
    }
    if (seen[index] !== "") {
      const end = reader.pos;
      reader.pos = partStart;
      throw reader.fail(`the ${PART_NAMES[index]} part is given twice`, end);
    }
    seen[index] = PART_NAMES[index];
    result[index] = sign * (magnitude ?? 1);
    first = false;
  }
  return result;
}

class Reader {
  pos = 0;
  constructor(
    private readonly source: string,
    private readonly original: string,
  ) {}

  atEnd(): boolean {
    return this.pos >= this.source.length;
  }
  peek(): string {
    return this.source.charAt(this.pos);
  }
  rest(): string {
    return this.source.slice(this.pos);
  }
  skipSpace(): void {
    while (!this.atEnd() && /\s/.test(this.peek())) this.pos++;
  }
  readNumber(): number | undefined {
    const match = NUMBER.exec(this.rest());
    if (!match) return undefined;
    this.pos += match[0].length;
    const value = Number(match[0]);
    if (!Number.isFinite(value)) {
      this.pos -= match[0].length;
      throw this.fail("the number is too large", this.pos + match[0].length);
    }
    return value;
  }
  readSignedNumber(): number | undefined {
    const start = this.pos;
    let sign = 1;
    if (this.peek() === "+" || this.peek() === "-") {
      sign = this.peek() === "-" ? -1 : 1;
      this.pos++;
      this.skipSpace();
    }
    const n = this.readNumber();
    if (n === undefined) {
      this.pos = start;
      return undefined;
    }
    return sign * n;
  }
  /** An error at the current position; `end`, when known, ends the unreadable part. */
  fail(reason: string, end?: number): QuaternionError {
    return parseError(this.original, this.pos, reason, end);
  }
}

/** The longest fragment a message quotes: a 5000-digit number would otherwise fill the page. */
const MAX_FRAGMENT = 24;

/**
 * The fragment named in the message: the unreadable part when the reader knows where it ends
 * (a number, a word, a term), otherwise the next word-ish run from where reading stopped; cut
 * to MAX_FRAGMENT characters.
 */
function parseError(text: string, position: number, reason: string, end?: number): QuaternionError {
  const tail = text.slice(position);
  const whole =
    end !== undefined
      ? text.slice(position, end).trim()
      : tail === ""
        ? ""
        : (/^\S{1,12}/.exec(tail.trimStart())?.[0] ?? tail.slice(0, 12));
  const fragment = whole.length > MAX_FRAGMENT ? `${whole.slice(0, MAX_FRAGMENT)}…` : whole;
  const where = fragment === "" ? "at the end" : `at "${fragment}" (position ${position + 1})`;
  const shown = text.length > 40 ? `${text.slice(0, 40)}…` : text;
  return new QuaternionError(
    "parse",
    fragment,
    `Cannot read "${shown}" as a quaternion ${where}: ${reason}`,
    position,
  );
}
