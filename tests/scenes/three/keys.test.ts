// @vitest-environment happy-dom
/** Pausing animations (the scheduler) and the keys that play, pause and step a figure. */
import { describe, expect, it } from "vitest";
import { bindAnimationKeys } from "../../../src/scenes/three/keys";
import { RenderScheduler } from "../../../src/scenes/three/scheduler";
import type { ThreeView } from "../../../src/scenes/three/view";
import { ManualFrames } from "./fake-environment";

describe("pausing the scheduler", () => {
  function setup() {
    const frames = new ManualFrames();
    let draws = 0;
    const scheduler = new RenderScheduler(() => {
      draws += 1;
    }, frames);
    scheduler.setAwake(true);
    let elapsed = 0;
    scheduler.animate((ms) => {
      elapsed = ms;
      return ms < 1000;
    });
    return { frames, scheduler, draws: () => draws, elapsed: () => elapsed };
  }

  it("holds the animation's clock while paused and queues no frames", () => {
    const { frames, scheduler, draws, elapsed } = setup();
    frames.tick(16);
    frames.tick(100);
    expect(elapsed()).toBe(100);
    scheduler.setPaused(true);
    const drawn = draws();
    frames.tick(500);
    expect(frames.queued).toBe(0);
    expect(elapsed()).toBe(100);
    expect(draws()).toBeLessThanOrEqual(drawn + 1);
    scheduler.setPaused(false);
    frames.tick(5000); // the pause itself is not counted as animation time
    frames.tick(50);
    expect(elapsed()).toBe(150);
  });

  it("still draws a requested frame while paused", () => {
    const { frames, scheduler, draws } = setup();
    frames.tick(16);
    scheduler.setPaused(true);
    const before = draws();
    scheduler.request();
    frames.tick(16);
    expect(draws()).toBe(before + 1);
    expect(frames.queued).toBe(0);
  });

  it("a new animation unpauses", () => {
    const { frames, scheduler } = setup();
    frames.tick(16);
    scheduler.setPaused(true);
    scheduler.animate(() => false);
    expect(scheduler.isPaused).toBe(false);
    expect(frames.queued).toBe(1);
  });
});

describe("animation keys", () => {
  function figure(withSteps: boolean) {
    const container = document.createElement("div");
    const group = document.createElement("div");
    const clicks: string[] = [];
    for (const action of withSteps ? ["play", "step-back", "step-forward"] : ["play"]) {
      const button = document.createElement("button");
      button.dataset.action = action;
      button.addEventListener("click", () => clicks.push(action));
      group.append(button);
    }
    const slider = document.createElement("input");
    slider.type = "range";
    const text = document.createElement("input");
    text.type = "number";
    container.append(group, slider, text);
    document.body.append(container);
    const view = {
      animating: false,
      toggles: 0,
      togglePause() {
        this.toggles += 1;
        return true;
      },
    };
    return { container, clicks, view, slider, text };
  }
  const key = (target: HTMLElement, k: string) =>
    target.dispatchEvent(new KeyboardEvent("keydown", { key: k, bubbles: true, cancelable: true }));

  it("K plays when nothing moves, and pauses or resumes while an animation runs", () => {
    const { container, clicks, view, slider } = figure(false);
    bindAnimationKeys(container, view as unknown as ThreeView, "en");
    key(slider, "k");
    expect(clicks).toEqual(["play"]);
    view.animating = true;
    key(slider, "K");
    expect(view.toggles).toBe(1);
    expect(clicks).toEqual(["play"]);
  });

  it(". and , step where the figure has steps", () => {
    const { container, clicks, view, slider } = figure(true);
    bindAnimationKeys(container, view as unknown as ThreeView, "pl");
    key(slider, ".");
    key(slider, ",");
    expect(clicks).toEqual(["step-forward", "step-back"]);
    expect(container.querySelector(".key-hint")?.textContent).toMatch(/Klawisze: K/);
  });

  it("typing a number is left alone, and unbinding removes the keys", () => {
    const { container, clicks, view, text, slider } = figure(true);
    const unbind = bindAnimationKeys(container, view as unknown as ThreeView, "en");
    key(text, "k");
    key(text, ".");
    expect(clicks).toEqual([]);
    unbind();
    key(slider, "k");
    expect(clicks).toEqual([]);
  });

  it("the play button announces its shortcut", () => {
    const { container, view } = figure(false);
    bindAnimationKeys(container, view as unknown as ThreeView, "en");
    expect(container.querySelector('[data-action="play"]')?.getAttribute("aria-keyshortcuts")).toBe("K");
    expect(container.querySelector(".key-hint")?.textContent).toBe("Keys: K plays, pauses and resumes.");
  });
});
