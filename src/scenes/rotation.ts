// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const rotationScene: SceneDefinition<Record<string, never>> = {
  id: "rotation",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "rotation";
    return {
      setState() {},
      getState: () => ({}),
      describe: () => "",
      render() {},
      dispose() {
        container.textContent = "";
      },
    };
  },
};
