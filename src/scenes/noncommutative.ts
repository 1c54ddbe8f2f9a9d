// Placeholder until the figure is built: it only reserves the id in the registry.
import type { SceneDefinition } from "./scene";

export const noncommutativeScene: SceneDefinition<Record<string, never>> = {
  id: "noncommutative",
  usesWebGL: false,
  defaultState: () => ({}),
  create(container) {
    container.textContent = "noncommutative";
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
