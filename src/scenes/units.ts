// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const unitsScene: SceneDefinition<Record<string, never>> = {
  id: "units",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "units";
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
