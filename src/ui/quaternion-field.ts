/**
 * The one field for a quaternion, read as every field of the site reads one (fractions, roots,
 * [s, v], s + xi + yj + zk and [s, x, y, z]). On its own, apart from the other controls: the
 * reader is the largest piece of the input code, and only the figures that take a quaternion
 * (the calculators, convert) load it.
 */
import { readQuaternionText } from "../input/reader";
import { Quaternion, QuaternionError } from "../math/quaternion";
import { type Field, type FieldOptions, fieldMessage, textInput, validatedInput } from "./controls";
import { el, uniqueId } from "./dom";

/** A text field for a quaternion in the lecture's notation; `nonZero` refuses the zero quaternion (a rotation). */
export function quaternionField(
  options: FieldOptions<Quaternion> & { nonZero?: boolean },
): Field<Quaternion> {
  const id = uniqueId("q");
  const input = textInput(id, { class: "quaternion-input" });
  input.value = options.value.toString();
  const message = fieldMessage(id);
  const read = (): Quaternion => {
    const q = new Quaternion(...readQuaternionText(input.value));
    if (options.nonZero && q.norm() === 0) {
      throw new QuaternionError("zero-quaternion", "rotation", "The zero quaternion is no rotation");
    }
    return q;
  };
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
