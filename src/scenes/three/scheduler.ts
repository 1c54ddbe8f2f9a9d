/**
 * Render on demand, as in the three.js manual ("Rendering on demand"): any number of
 * `request()` calls between two frames cost one animation frame and one draw, and nothing is
 * drawn while nothing changes. Animations keep a frame loop running only while one is in
 * progress and the view is awake; the loop stops by itself when the last one ends.
 *
 * No three.js and no DOM here: the frame source is injected, so tests drive it by hand.
 */

export interface FrameSource {
  request(callback: (now: number) => void): number;
  cancel(handle: number): void;
}

/** `requestAnimationFrame`, when the page has one. */
export const animationFrames: FrameSource = {
  request: (callback) => requestAnimationFrame(callback),
  cancel: (handle) => cancelAnimationFrame(handle),
};

/**
 * One step of an animation: gets the milliseconds of awake time since the animation began
 * (0 on its first frame) and returns true to be called again, false when it has finished.
 */
export type AnimationStep = (elapsed: number) => boolean;

export interface AnimationHandle {
  /** Stops without calling `onEnd`. */
  cancel(): void;
  /** True until the step returned false or the animation was cancelled. */
  readonly running: boolean;
}

interface Running {
  step: AnimationStep;
  elapsed: number;
  onEnd: (() => void) | undefined;
}

/**
 * Longest frame gap counted as animation time, so a stall does not skip an animation's middle;
 * long enough that a slow phone (4 frames a second) still finishes a 1 s tween in about 1 s.
 */
const MAX_FRAME_GAP = 250;

export class RenderScheduler {
  private handle = 0;
  private queued = false;
  private dirty = false;
  private awake = false;
  /** Inside `frame`: requests made by animation steps are part of the frame being drawn. */
  private inFrame = false;
  private last: number | undefined;
  /** The reader paused the animations: their clock stops, other redraws still happen. */
  private paused = false;
  private readonly animations = new Set<Running>();

  constructor(
    private readonly draw: () => void,
    private readonly frames: FrameSource = animationFrames,
  ) {}

  /** Something changed: draw once on the next frame (or on waking, if asleep). */
  request(): void {
    this.dirty = true;
    this.queue();
  }

  /** True while something is waiting to be drawn. */
  get pending(): boolean {
    return this.dirty || (this.animations.size > 0 && !this.paused);
  }

  get isPaused(): boolean {
    return this.paused;
  }

  /** Holds every running animation where it is (true) or lets it go on (false). */
  setPaused(paused: boolean): void {
    if (paused === this.paused) return;
    this.paused = paused;
    this.last = undefined;
    if (paused) {
      if (!this.dirty) this.unqueue();
    } else {
      this.queue();
    }
  }

  get animating(): boolean {
    return this.animations.size > 0;
  }

  /**
   * Awake: a renderer exists and the view is on screen. Asleep, no frame is queued and
   * animations pause (their clock does not run); waking draws whatever is pending.
   */
  setAwake(awake: boolean): void {
    if (awake === this.awake) return;
    this.awake = awake;
    if (awake) {
      this.queue();
    } else {
      this.unqueue();
      this.last = undefined;
    }
  }

  animate(step: AnimationStep, onEnd?: () => void): AnimationHandle {
    // Starting an animation is a request to see it move.
    this.paused = false;
    const running: Running = { step, elapsed: 0, onEnd };
    this.animations.add(running);
    this.queue();
    const animations = this.animations;
    return {
      cancel: () => {
        animations.delete(running);
      },
      get running() {
        return animations.has(running);
      },
    };
  }

  /** Ends every animation at once, each with a final step far past its end. */
  finishAll(): void {
    this.paused = false;
    for (const running of [...this.animations]) {
      this.animations.delete(running);
      running.step(Number.POSITIVE_INFINITY);
      running.onEnd?.();
    }
    this.dirty = true;
    this.queue();
  }

  /** Stops everything for good (dispose). */
  stop(): void {
    this.animations.clear();
    this.unqueue();
    this.awake = false;
  }

  private queue(): void {
    if (!this.awake || this.queued || this.inFrame || !this.pending) return;
    this.queued = true;
    this.handle = this.frames.request((now) => this.frame(now));
  }

  private unqueue(): void {
    if (!this.queued) return;
    this.frames.cancel(this.handle);
    this.queued = false;
  }

  private frame(now: number): void {
    this.queued = false;
    if (!this.awake) return;
    const gap = this.last === undefined ? 0 : Math.min(Math.max(now - this.last, 0), MAX_FRAME_GAP);
    this.inFrame = true;
    try {
      for (const running of this.paused ? [] : [...this.animations]) {
        running.elapsed += gap;
        if (!running.step(running.elapsed)) {
          this.animations.delete(running);
          running.onEnd?.();
        }
      }
      this.dirty = false;
      this.draw();
    } finally {
      this.inFrame = false;
    }
    this.last = this.animations.size > 0 && !this.paused ? now : undefined;
    this.queue();
  }
}
