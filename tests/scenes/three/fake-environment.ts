/**
 * A page environment for ThreeView tests under happy-dom: no WebGL, so the renderer is a
 * recording fake; frames, visibility and sizes are driven by hand. Scene tests use it too:
 * `fakeEnvironment({ webgl: false })` gives the no-WebGL fallback path.
 */
import type { WebGLRenderer } from "three";
import { ContextBudget } from "../../../src/scenes/three/budget";
import type { ViewEnvironment } from "../../../src/scenes/three/environment";
import type { FrameSource } from "../../../src/scenes/three/scheduler";
import type { ThreeView } from "../../../src/scenes/three/view";

export class ManualFrames implements FrameSource {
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
  /** Advances the clock by `ms` and runs the frames queued so far. */
  tick(ms = 16): void {
    this.now += ms;
    const callbacks = [...this.queue.values()];
    this.queue.clear();
    for (const callback of callbacks) callback(this.now);
  }
  /** Runs frames until none is queued (at most `limit`), `ms` apart. */
  runAll(ms = 16, limit = 1000): number {
    let count = 0;
    while (this.queued > 0 && count < limit) {
      this.tick(ms);
      count += 1;
    }
    return count;
  }
}

/** What a fake renderer was asked to do. */
export interface FakeRenderer {
  canvas: HTMLCanvasElement;
  renders: number;
  disposed: boolean;
  contextLost: boolean;
  size: [number, number] | undefined;
  pixelRatio: number | undefined;
}

export interface FakeEnvironmentOptions {
  /** false: every renderer creation returns null; "throw": it throws. Default: fake renderers. */
  webgl?: boolean | "throw";
  limit?: number;
  reducedMotion?: boolean;
  size?: [number, number];
}

export function fakeEnvironment(options: FakeEnvironmentOptions = {}) {
  const frames = new ManualFrames();
  const renderers: FakeRenderer[] = [];
  const visibility = new Map<Element, (visible: boolean) => void>();
  const resizers = new Map<Element, (width: number, height: number) => void>();
  let creations = 0;
  const state = { reducedMotion: options.reducedMotion ?? false };
  const [width, height] = options.size ?? [400, 300];

  const environment: ViewEnvironment = {
    createRenderer(canvas) {
      creations += 1;
      if (options.webgl === false) return null;
      if (options.webgl === "throw") throw new Error("Error creating WebGL context.");
      const record: FakeRenderer = {
        canvas,
        renders: 0,
        disposed: false,
        contextLost: false,
        size: undefined,
        pixelRatio: undefined,
      };
      renderers.push(record);
      const fake = {
        domElement: canvas,
        setClearColor() {},
        setPixelRatio(ratio: number) {
          record.pixelRatio = ratio;
        },
        setSize(w: number, h: number) {
          record.size = [w, h];
        },
        render() {
          record.renders += 1;
        },
        dispose() {
          record.disposed = true;
        },
        forceContextLoss() {
          record.contextLost = true;
        },
      };
      return fake as unknown as WebGLRenderer;
    },
    budget: new ContextBudget(options.limit ?? 6),
    webgl: { supported: undefined },
    frames,
    observeVisibility(element, onChange) {
      visibility.set(element, onChange);
      return () => visibility.delete(element);
    },
    observeSize(element, onResize) {
      resizers.set(element, onResize);
      onResize(width, height);
      return () => resizers.delete(element);
    },
    prefersReducedMotion: () => state.reducedMotion,
  };

  return {
    environment,
    frames,
    renderers,
    state,
    get creations() {
      return creations;
    },
    /** Scrolls `element` (a view's `element`) into or out of the wake margin. */
    setVisible(element: Element, visible: boolean) {
      visibility.get(element)?.(visible);
    },
    resize(element: Element, w: number, h: number) {
      resizers.get(element)?.(w, h);
    },
    /** How many observers are still attached (0 after dispose). */
    get observers() {
      return visibility.size + resizers.size;
    },
  };
}

/** A primary mouse press, move or release at (x, y) on the view's stage; `init` for a finger or a pen. */
export function pointer(
  view: ThreeView,
  type: string,
  x: number,
  y: number,
  init: PointerEventInit = {},
): PointerEvent {
  const event = new PointerEvent(type, {
    bubbles: true,
    cancelable: true,
    pointerId: 1,
    pointerType: "mouse",
    isPrimary: true,
    button: 0,
    clientX: x,
    clientY: y,
    ...init,
  });
  view.element.dispatchEvent(event);
  return event;
}
