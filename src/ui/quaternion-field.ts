/**
 * The one field for a quaternion, read as every field of the site reads one (fractions, roots,
 * [s, v], s + xi + yj + zk and [s, x, y, z]). The reader is the largest piece of the input
 * code, so the field loads it when it is first focused (../input/load-reader.ts): a figure
 * nobody types into never downloads it. Text typed before it arrives is read once it does.
 */
import { loadedReader, loadReader, type ReadQuaternion } from "../input/load-reader";
import { Quaternion, QuaternionError } from "../math/quaternion";
import { type Field, type FieldOptions, fieldMessage, textInput, validatedInput } from "./controls";
import { el, uniqueId } from "./dom";

/** A text field for a quaternion in the lecture's notation; `nonZero` refuses the zero quaternion (a rotation). */
export function quaternionField(
  options: FieldOptions<Quaternion> & {
    nonZero?: boolean;
    /** The reader, from a figure that loads it anyway (the calculators): then it reads at once. */
    reader?: ReadQuaternion;
  },
): Field<Quaternion> {
  const id = uniqueId("q");
  const input = textInput(id, { class: "quaternion-input" });
  input.value = options.value.toString();
  const message = fieldMessage(id);
  const readWith = (readText: ReadQuaternion, text: string): Quaternion => {
    const q = new Quaternion(...readText(text));
    if (options.nonZero && q.norm() === 0) {
      throw new QuaternionError("zero-quaternion", "rotation", "The zero quaternion is no rotation");
    }
    return q;
  };
  const read = (): Quaternion | Promise<Quaternion> => {
    const text = input.value;
    const readText = options.reader ?? loadedReader();
    return readText ? readWith(readText, text) : loadReader().then((loaded) => readWith(loaded, text));
  };
  // A failed early load is not the reader's problem yet: typing asks again and says so.
  if (!options.reader)
    input.addEventListener("focus", () => loadReader().catch(() => undefined), { once: true });
  const clear = validatedInput(input, message, read, options);
  const element = el("div", { class: "field" }, el("label", { for: id }, options.label), input, message);
  return {
    element,
    set(value) {
      input.value = value.toString();
      clear();
    },
  };
}
