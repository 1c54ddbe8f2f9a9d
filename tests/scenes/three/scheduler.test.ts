import { describe, expect, it } from "vitest";
import { type FrameSource, RenderScheduler } from "../../../src/scenes/three/scheduler";

/** Animation frames run by hand: `tick(ms)` advances the clock and runs what is queued. */
class ManualFrames implements FrameSource {
  private next = 1;
  private readonly queue = new Map<number, (now: number) => void>();
  now = 1000;
  request(callback: (now: number) => void): number {
    const handle = this.next++;
    this.queue.set(handle, callback);
    return handle;
  }
  cancel(handle: number): void {
    this.queue.delete(handle);
  }
  get queued(): number {
    return this.queue.size;
  }
  tick(ms = 16): void {
    this.now += ms;
    const callbacks = [...this.queue.values()];
    this.queue.clear();
    for (const callback of callbacks) callback(this.now);
  }
}

function setup() {
  const frames = new ManualFrames();
  let draws = 0;
  const scheduler = new RenderScheduler(() => {
    draws += 1;
  }, frames);
  return { frames, scheduler, draws: () => draws };
}

describe("RenderScheduler", () => {
  it("coalesces many requests into one frame and one draw", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.setAwake(true);
    for (let n = 0; n < 50; n++) scheduler.request();
    expect(frames.queued).toBe(1);
    frames.tick();
    expect(draws()).toBe(1);
    expect(frames.queued).toBe(0);
  });

  it("draws nothing while nothing changes", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.setAwake(true);
    scheduler.request();
    frames.tick();
    for (let n = 0; n < 10; n++) frames.tick();
    expect(draws()).toBe(1);
    expect(frames.queued).toBe(0);
  });

  it("asleep, it queues no frame; waking draws what changed meanwhile, once", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.request();
    scheduler.request();
    expect(frames.queued).toBe(0);
    scheduler.setAwake(true);
    expect(frames.queued).toBe(1);
    frames.tick();
    expect(draws()).toBe(1);
    scheduler.setAwake(false);
    scheduler.setAwake(true);
    expect(frames.queued).toBe(0);
  });

  it("going to sleep cancels a queued frame", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.setAwake(true);
    scheduler.request();
    scheduler.setAwake(false);
    frames.tick();
    expect(draws()).toBe(0);
  });

  it("runs an animation every frame until it ends, then stops by itself", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.setAwake(true);
    const seen: number[] = [];
    let ended = 0;
    scheduler.animate(
      (elapsed) => {
        seen.push(elapsed);
        return elapsed < 100;
      },
      () => {
        ended += 1;
      },
    );
    for (let n = 0; n < 20; n++) frames.tick(25);
    // Elapsed time starts at 0 on the first frame and grows by the frame gap.
    expect(seen).toEqual([0, 25, 50, 75, 100]);
    expect(ended).toBe(1);
    expect(draws()).toBe(5);
    expect(frames.queued).toBe(0);
    expect(scheduler.animating).toBe(false);
  });

  it("a request made by an animation step does not cost a second draw", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.setAwake(true);
    scheduler.animate((elapsed) => {
      scheduler.request();
      return elapsed < 32;
    });
    for (let n = 0; n < 10; n++) frames.tick(16);
    expect(draws()).toBe(3);
  });

  it("pauses animations while asleep: their clock does not run off screen", () => {
    const { frames, scheduler } = setup();
    scheduler.setAwake(true);
    const seen: number[] = [];
    scheduler.animate((elapsed) => {
      seen.push(elapsed);
      return elapsed < 1000;
    });
    frames.tick(20);
    frames.tick(20);
    scheduler.setAwake(false);
    frames.now += 60_000;
    scheduler.setAwake(true);
    frames.tick(20);
    frames.tick(20);
    expect(seen).toEqual([0, 20, 20, 40]);
  });

  it("finishAll ends every animation with an infinite elapsed time and draws once", () => {
    const { frames, scheduler, draws } = setup();
    scheduler.setAwake(true);
    const seen: number[] = [];
    scheduler.animate((elapsed) => {
      seen.push(elapsed);
      return true;
    });
    scheduler.finishAll();
    expect(seen).toEqual([Number.POSITIVE_INFINITY]);
    frames.tick();
    frames.tick();
    expect(draws()).toBe(1);
  });

  it("a cancelled animation is not called again", () => {
    const { frames, scheduler } = setup();
    scheduler.setAwake(true);
    let calls = 0;
    const handle = scheduler.animate(() => {
      calls += 1;
      return true;
    });
    frames.tick();
    handle.cancel();
    expect(handle.running).toBe(false);
    frames.tick();
    frames.tick();
    expect(calls).toBe(1);
  });
});
