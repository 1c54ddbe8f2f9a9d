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
} satisfies Record<string, () => Promise<AnySceneDefinition>>;

export type SceneId = keyof typeof LOADERS;
export const SCENE_IDS = Object.keys(LOADERS) as SceneId[];

export function isSceneId(value: unknown): value is SceneId {
  return typeof value === "string" && Object.hasOwn(LOADERS, value);
}

export function loadScene(id: SceneId): Promise<AnySceneDefinition> {
  return LOADERS[id]();
}
