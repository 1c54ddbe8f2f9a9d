// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const compositionScene: SceneDefinition<Record<string, never>> = {
  id: "composition",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "composition";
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
