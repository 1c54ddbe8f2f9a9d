// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const slerpScene: SceneDefinition<Record<string, never>> = {
  id: "slerp",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "slerp";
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
