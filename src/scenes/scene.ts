/**
 * The one small lifecycle every figure follows:
 *   create(container, initial state, context) → setState → render on demand → dispose.
 *
 * A scene owns everything inside its container (controls, canvas, readouts) and nothing
 * outside it. It never knows which page it is on: the lesson, an embed or a test mounts it
 * the same way, through `mountScene` in ./mount.ts.
 */
import type { Lang } from "../i18n/lang";

export interface SceneContext<S> {
  readonly lang: Lang;
  /** Called after every change the reader makes, with the whole new state. */
  readonly onStateChange?: (state: S) => void;
}

export interface SceneInstance<S> {
  /** Merges a partial state (for example from a URL) and redraws. */
  setState(patch: Partial<S>): void;
  getState(): S;
  /** A plain-text sentence of the current state and result, in the scene's language. */
  describe(): string;
  /** Draws if anything changed since the last frame; does nothing otherwise. */
  render(): void;
  /** Frees every resource (GPU buffers, listeners, observers, timers) and empties the container. */
  dispose(): void;
}

export interface SceneDefinition<S> {
  readonly id: string;
  /** three.js figures: without WebGL they show an explanation in place of the canvas. */
  readonly usesWebGL: boolean;
  defaultState(): S;
  create(container: HTMLElement, initial: S, context: SceneContext<S>): SceneInstance<S>;
}

// biome-ignore lint/suspicious/noExplicitAny: the registry holds scenes of every state type
export type AnySceneDefinition = SceneDefinition<any>;
