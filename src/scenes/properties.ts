// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const propertiesScene: SceneDefinition<Record<string, never>> = {
  id: "properties",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "properties";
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
