/** QuaternionError (src/math/errors.ts): what the UI translates from. */
import { describe, expect, it } from "vitest";
import { QuaternionError } from "../../src/math/errors";
import { QuaternionError as ReExported } from "../../src/math/quaternion";

describe("QuaternionError", () => {
  it("is an Error with a name, a code, a detail and the message", () => {
    const error = new QuaternionError("zero-axis", "axis", "The rotation axis must not be the zero vector");
    expect(error).toBeInstanceOf(Error);
    expect(error).toBeInstanceOf(QuaternionError);
    expect(error.name).toBe("QuaternionError");
    expect(error.code).toBe("zero-axis");
    expect(error.detail).toBe("axis");
    expect(error.message).toBe("The rotation axis must not be the zero vector");
    expect(error.position).toBeUndefined();
    expect(String(error)).toBe("QuaternionError: The rotation axis must not be the zero vector");
    expect(error.stack).toContain("QuaternionError");
  });

  it("carries the position of a parse error", () => {
    const error = new QuaternionError("parse", "x", 'Cannot read "1 + 2x"', 5);
    expect(error.position).toBe(5);
  });

  it("is the same class that quaternion.ts re-exports, so instanceof works across imports", () => {
    expect(ReExported).toBe(QuaternionError);
  });
});
