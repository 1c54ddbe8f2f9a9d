// @vitest-environment happy-dom
/**
 * The lazy entry: nothing is loaded until an exercise comes near the viewport, except when the
 * address links one; disposing before the load leaves the placeholders untouched.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { mountExercisesWhenNear } from "../../src/exercises/lazy";

type Callback = (entries: { isIntersecting: boolean; target: Element }[]) => void;
let observers: { callback: Callback; observed: Element[]; disconnected: boolean }[] = [];

beforeEach(() => {
  observers = [];
  vi.stubGlobal(
    "IntersectionObserver",
    class {
      readonly record: { callback: Callback; observed: Element[]; disconnected: boolean };
      constructor(callback: Callback) {
        this.record = { callback, observed: [], disconnected: false };
        observers.push(this.record);
      }
      observe(element: Element) {
        this.record.observed.push(element);
      }
      disconnect() {
        this.record.disconnected = true;
      }
    },
  );
  localStorage.clear();
});

afterEach(() => {
  vi.unstubAllGlobals();
  document.body.replaceChildren();
});

function page(): HTMLElement {
  const root = document.createElement("main");
  root.innerHTML = '<p>text</p><div data-exercise="norm"></div><div data-exercise="product"></div>';
  document.body.append(root);
  return root;
}

describe("mountExercisesWhenNear", () => {
  it("waits until a placeholder comes near the viewport", async () => {
    const root = page();
    const lazy = mountExercisesWhenNear(root, "en", new URLSearchParams());
    expect(observers).toHaveLength(1);
    expect(observers[0].observed).toHaveLength(2);
    await new Promise((resolve) => setTimeout(resolve, 20));
    expect(root.querySelector('[data-exercise="norm"]')?.childElementCount).toBe(0);
    observers[0].callback([{ isIntersecting: true, target: observers[0].observed[1] }]);
    expect(observers[0].disconnected).toBe(true);
    await lazy.ready;
    expect(root.querySelector('[data-exercise="norm"] .exercise-check')).not.toBeNull();
    expect(lazy.seeds().get("norm")).toBe(
      Number(root.querySelector<HTMLElement>('[data-exercise="norm"]')?.dataset.seed),
    );
    lazy.dispose();
    expect(root.querySelector('[data-exercise="norm"]')?.childElementCount).toBe(0);
  });

  it("loads at once when the address links an exercise", async () => {
    const root = page();
    const lazy = mountExercisesWhenNear(root, "pl", new URLSearchParams("exercise=product&seed=7"));
    expect(observers).toHaveLength(0);
    await lazy.ready;
    expect(root.querySelector<HTMLElement>('[data-exercise="product"]')?.dataset.seed).toBe("7");
    expect(root.querySelector('[data-exercise="product"] .exercise-check')?.textContent).toBe("Sprawdź");
    lazy.dispose();
  });

  it("mounts nothing when disposed before the module arrives, and keeps the given seeds", async () => {
    const root = page();
    const seeds = new Map([["norm", 42]]);
    const lazy = mountExercisesWhenNear(root, "en", new URLSearchParams("exercise=norm"), { seeds });
    lazy.dispose();
    await lazy.ready;
    expect(root.querySelector('[data-exercise="norm"]')?.childElementCount).toBe(0);
    expect(lazy.seeds()).toBe(seeds);
  });

  it("does nothing on a page without exercises", async () => {
    const root = document.createElement("main");
    const lazy = mountExercisesWhenNear(root, "en", new URLSearchParams());
    await lazy.ready;
    expect(observers).toHaveLength(0);
    expect(lazy.seeds().size).toBe(0);
  });
});
