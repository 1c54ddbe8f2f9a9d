// @vitest-environment happy-dom
import { Mesh, PerspectiveCamera, Scene, type WebGLRenderer } from "three";
import { describe, expect, it } from "vitest";
import { SplitViews } from "../../../src/scenes/three/split-views";
import type { ThreeView } from "../../../src/scenes/three/view";

type Box = [number, number, number, number];

/** What the draw hook asked of the renderer, in order. */
interface Call {
  name: "clear" | "render";
  scissorTest: boolean;
  autoClear: boolean;
  viewport: Box;
  scissor: Box;
  /** Which of the two view-only objects were visible at a render. */
  visible?: [boolean, boolean];
}

function recordingRenderer(only: [Mesh, Mesh]) {
  const calls: Call[] = [];
  const state = { scissorTest: false, viewport: [0, 0, 0, 0] as Box, scissor: [0, 0, 0, 0] as Box };
  const renderer = {
    autoClear: true,
    setScissorTest(on: boolean) {
      state.scissorTest = on;
    },
    setViewport(x: number, y: number, w: number, h: number) {
      state.viewport = [x, y, w, h];
    },
    setScissor(x: number, y: number, w: number, h: number) {
      state.scissor = [x, y, w, h];
    },
    clear() {
      calls.push({ name: "clear", ...state, autoClear: renderer.autoClear });
    },
    render() {
      calls.push({
        name: "render",
        ...state,
        autoClear: renderer.autoClear,
        visible: [only[0].visible, only[1].visible],
      });
    },
  };
  return { renderer, calls };
}

function setUp() {
  const scene = new Scene();
  const only: [Mesh, Mesh] = [new Mesh(), new Mesh()];
  scene.add(...only);
  const view = { camera: new PerspectiveCamera(), scene, worldPerPixel: 0.01 } as unknown as ThreeView;
  const split = new SplitViews(["first", "second"]);
  const figure = document.createElement("div");
  split.attach(view, figure, [[only[0]], [only[1]]]);
  const { renderer, calls } = recordingRenderer(only);
  const draw = (width: number, height: number): void =>
    split.draw(renderer as unknown as WebGLRenderer, width, height);
  return { only, figure, renderer, calls, draw };
}

describe("SplitViews.draw", () => {
  it("clears the whole canvas once, then draws both views without clearing again", () => {
    const { renderer, calls, draw } = setUp();
    draw(800, 400);
    expect(calls.map((call) => call.name)).toEqual(["clear", "render", "render"]);
    expect(calls[0]).toMatchObject({ scissorTest: false, viewport: [0, 0, 800, 400] });
    for (const call of calls.slice(1)) expect(call).toMatchObject({ scissorTest: true, autoClear: false });
    // The renderer is left as the view expects it for its next frame.
    expect(renderer.autoClear).toBe(true);
  });

  it("puts the views side by side on a wide stage and stacked on a tall one, never overlapping", () => {
    const wide = setUp();
    wide.draw(800, 400);
    expect(wide.calls.slice(1).map((call) => call.scissor)).toEqual([
      [0, 0, 400, 400],
      [400, 0, 400, 400],
    ]);
    const tall = setUp();
    tall.draw(300, 600);
    // Viewports count from the bottom: the first view is the upper one.
    expect(tall.calls.slice(1).map((call) => call.scissor)).toEqual([
      [0, 300, 300, 300],
      [0, 0, 300, 300],
    ]);
  });

  it("shows each view's own objects only in that view and restores their visibility after", () => {
    const { only, calls, draw } = setUp();
    draw(800, 400);
    expect(calls.slice(1).map((call) => call.visible)).toEqual([
      [true, false],
      [false, true],
    ]);
    expect(only.map((object) => object.visible)).toEqual([true, true]);
    // An object the figure has hidden stays hidden in both views.
    only[1].visible = false;
    draw(800, 400);
    expect(calls.slice(4).map((call) => call.visible)).toEqual([
      [true, false],
      [false, false],
    ]);
    expect(only[1].visible).toBe(false);
  });

  it("sizes the caption overlay to the stage and rewrites it only when the stage changes", async () => {
    const { figure, draw } = setUp();
    const overlay = figure.firstElementChild as HTMLElement;
    let writes = 0;
    new MutationObserver((records) => {
      writes += records.length;
    }).observe(overlay, { attributes: true, attributeFilter: ["style"] });
    draw(800, 400);
    draw(800, 400);
    expect(overlay.style.height).toBe("400px");
    draw(800, 300);
    expect(overlay.style.height).toBe("300px");
    await new Promise((resolve) => setTimeout(resolve));
    expect(writes).toBe(2);
  });

  it("writes the captions' stages, and leaves a caption alone when its text is unchanged", () => {
    const split = new SplitViews(["first", "second"]);
    const figure = document.createElement("div");
    const view = {
      camera: new PerspectiveCamera(),
      scene: new Scene(),
      worldPerPixel: 0.01,
    } as unknown as ThreeView;
    split.attach(view, figure, [[], []]);
    split.setStages("start", "start");
    const stages = [...figure.querySelectorAll(".split-caption-stage")];
    expect(stages.map((stage) => stage.textContent)).toEqual(["start", "start"]);
    const nodes = stages.map((stage) => stage.firstChild);
    split.setStages("start", "after q₂");
    expect(stages.map((stage) => stage.textContent)).toEqual(["start", "after q₂"]);
    // The first caption kept its very text node: nothing was rewritten there.
    expect(stages[0].firstChild).toBe(nodes[0]);
    expect(stages[1].firstChild).not.toBe(nodes[1]);
  });
});
