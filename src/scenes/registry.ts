/**
 * Scene id → the module that defines it, loaded on demand so that three.js and each figure
 * arrive only when a figure comes near the viewport. The ids are public: course pages embed
 * them (`data-scene="rotation"`, `embed.html?scene=rotation`).
 */
import type { AnySceneDefinition } from "./scene";

const LOADERS = {
  units: () => import("./units").then((m) => m.unitsScene),
  product: () => import("./product").then((m) => m.productScene),
  properties: () => import("./properties").then((m) => m.propertiesScene),
  rotation: () => import("./rotation").then((m) => m.rotationScene),
  matrix: () => import("./matrix").then((m) => m.matrixScene),
  noncommutative: () => import("./noncommutative").then((m) => m.noncommutativeScene),
  composition: () => import("./composition").then((m) => m.compositionScene),
  slerp: () => import("./slerp").then((m) => m.slerpScene),
  euler: () => import("./euler").then((m) => m.eulerScene),
  interpolation: () => import("./interpolation").then((m) => m.interpolationScene),
  convert: () => import("./convert").then((m) => m.convertScene),
  between: () => import("./between").then((m) => m.betweenScene),
} satisfies Record<string, () => Promise<AnySceneDefinition>>;

export type SceneId = keyof typeof LOADERS;

/**
 * The rows of the lecture's record (docs/lecture.md) each figure teaches, known without
 * loading it; none for the figures beyond the lecture. tests/lesson/placement.test.ts checks
 * that the lesson places each figure in a section that teaches one of its rows.
 */
export const SCENE_ROWS: Record<SceneId, readonly number[]> = {
  units: [2, 3],
  product: [5, 6, 7, 8, 9],
  properties: [12, 13, 14, 15],
  rotation: [16, 17],
  matrix: [18],
  noncommutative: [6, 19],
  composition: [19, 20],
  slerp: [],
  euler: [],
  interpolation: [],
  convert: [],
  between: [],
};
export const SCENE_IDS = Object.keys(LOADERS) as SceneId[];

export function isSceneId(value: unknown): value is SceneId {
  return typeof value === "string" && Object.hasOwn(LOADERS, value);
}

export function loadScene(id: SceneId): Promise<AnySceneDefinition> {
  return LOADERS[id]();
}
