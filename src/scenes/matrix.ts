// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const matrixScene: SceneDefinition<Record<string, never>> = {
  id: "matrix",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "matrix";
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
