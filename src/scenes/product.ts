// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const productScene: SceneDefinition<Record<string, never>> = {
  id: "product",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "product";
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
