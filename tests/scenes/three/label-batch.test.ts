// @vitest-environment happy-dom
import { type Camera, Group, type InstancedBufferAttribute, PerspectiveCamera, Scene, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { LabelBatch } from "../../../src/scenes/three/label-batch";
import { Label } from "../../../src/scenes/three/labels";

function setUp() {
  const scene = new Scene();
  const batch = new LabelBatch();
  scene.add(batch);
  const camera = new PerspectiveCamera(35, 4 / 3, 0.05, 100);
  camera.position.set(0, 0, 10);
  camera.lookAt(0, 0, 0);
  /** What WebGLRenderer.render does before it calls scene.onBeforeRender. */
  const update = (from: Camera = camera, viewportHeight?: number): void => {
    scene.updateMatrixWorld();
    from.updateMatrixWorld();
    batch.update(scene, from, viewportHeight);
  };
  const label = (text: string, at: [number, number, number], opacity?: number): Label => {
    const made = new Label(text, { colour: "#e69f00", opacity });
    made.position.set(...at);
    made.setPixelScale(0.01);
    return made;
  };
  return { scene, batch, camera, update, label };
}

function attribute(batch: LabelBatch, name: string): InstancedBufferAttribute {
  return batch.geometry.attributes[name] as InstancedBufferAttribute;
}

/** Instance n of an attribute, as numbers. */
function instance(batch: LabelBatch, name: string, n: number): number[] {
  const a = attribute(batch, name);
  return Array.from(a.array.slice(n * a.itemSize, (n + 1) * a.itemSize));
}

describe("LabelBatch", () => {
  it("draws nothing while the scene has no visible label", () => {
    const { scene, batch, update, label } = setUp();
    update();
    expect(batch.visible).toBe(false);
    const hidden = label("p", [0, 0, 0]);
    hidden.visible = false;
    scene.add(hidden);
    update();
    expect(batch.labelsDrawn).toBe(0);
  });

  it("draws each visible label at its world position and world size, one instance each", () => {
    const { scene, batch, update, label } = setUp();
    const parent = new Group();
    parent.position.set(1, 2, 0);
    parent.scale.setScalar(2);
    const inner = label("q p q⁻¹", [0.5, 0, 0], 0.4);
    parent.add(inner);
    const hiddenParent = new Group();
    hiddenParent.visible = false;
    hiddenParent.add(label("hidden", [0, 0, 0]));
    scene.add(parent, hiddenParent);
    update();
    expect(batch.labelsDrawn).toBe(1);
    const world = inner.getWorldPosition(new Vector3());
    expect(world.toArray()).toEqual([2, 2, 0]);
    const centre = instance(batch, "labelCentre", 0);
    for (const k of [0, 1, 2]) expect(centre[k]).toBeCloseTo(world.getComponent(k), 6);
    // Scaled by the parent too, as a Sprite's size would be.
    const [width, height] = instance(batch, "labelSize", 0);
    expect(width).toBeCloseTo(2 * inner.scale.x, 6);
    expect(height).toBeCloseTo(2 * inner.scale.y, 6);
    expect(width).toBeGreaterThan(height); // a wide pill
    expect(instance(batch, "labelOpacity", 0)[0]).toBeCloseTo(0.4, 6);
  });

  it("orders labels far to near from the camera that renders", () => {
    const { scene, batch, camera, update, label } = setUp();
    const near = label("near", [0, 0, 3]);
    const far = label("far", [0, 0, -3]);
    scene.add(near, far);
    update();
    expect(instance(batch, "labelCentre", 0)[2]).toBeCloseTo(-3, 6);
    expect(instance(batch, "labelCentre", 1)[2]).toBeCloseTo(3, 6);
    // From the other side, the other way round.
    const behind = camera.clone();
    behind.position.set(0, 0, -10);
    behind.lookAt(0, 0, 0);
    update(behind);
    expect(instance(batch, "labelCentre", 0)[2]).toBeCloseTo(3, 6);
  });

  it("gives every label its own part of the atlas, in the shape of its picture", () => {
    const { scene, batch, update, label } = setUp();
    const labels = ["x", "y", "z", "q₂q₁", "p″ = p₁", "a much longer label than the rest"].map((text, n) =>
      label(text, [n, 0, 0]),
    );
    scene.add(...labels);
    update();
    const atlas = batch.material.uniforms.atlas.value.image as HTMLCanvasElement;
    const boxes = labels.map((_, n) => {
      const [u0, v0, u1, v1] = instance(batch, "labelUv", n);
      return { u0, v0, u1, v1 };
    });
    // Sorted by depth: all at z = 0 here, so compare as sets of shapes.
    const shapes = boxes.map((b) => ((b.u1 - b.u0) * atlas.width) / ((b.v1 - b.v0) * atlas.height)).sort();
    const expected = labels.map((l) => l.canvas.width / l.canvas.height).sort();
    for (const [n, shape] of shapes.entries()) expect(shape).toBeCloseTo(expected[n], 3);
    for (const [n, a] of boxes.entries()) {
      expect(a.u0).toBeGreaterThanOrEqual(0);
      expect(a.v0).toBeGreaterThanOrEqual(0);
      expect(a.u1).toBeLessThanOrEqual(1);
      expect(a.v1).toBeLessThanOrEqual(1);
      for (const b of boxes.slice(n + 1)) {
        const apart = a.u1 <= b.u0 || b.u1 <= a.u0 || a.v1 <= b.v0 || b.v1 <= a.v0;
        expect(apart).toBe(true);
      }
    }
  });

  it("uploads the atlas again only when a label's picture changes, and the instances only when they move", () => {
    const { scene, batch, update, label } = setUp();
    const p = label("p", [1, 0, 0]);
    scene.add(p, label("q", [0, 1, 0]));
    update();
    const texture = batch.material.uniforms.atlas.value;
    const textureVersion = texture.version;
    const centres = attribute(batch, "labelCentre");
    const centresVersion = centres.version;
    update(); // a split figure's second view: the same labels, the same camera
    expect(texture.version).toBe(textureVersion);
    expect(centres.version).toBe(centresVersion);
    p.position.x = 2;
    update();
    expect(centres.version).toBeGreaterThan(centresVersion);
    expect(texture.version).toBe(textureVersion);
    p.setText("p′");
    update();
    expect(texture.version).toBeGreaterThan(textureVersion);
    p.setText("p′"); // the same text: no new picture
    const afterText = texture.version;
    update();
    expect(texture.version).toBe(afterText);
  });

  it("makes room for more labels than it first held", () => {
    const { scene, batch, update, label } = setUp();
    const many = Array.from({ length: 40 }, (_, n) => label(String(n), [n / 10, 0, 0]));
    scene.add(...many);
    update();
    expect(batch.labelsDrawn).toBe(40);
    expect(attribute(batch, "labelCentre").count).toBeGreaterThanOrEqual(40);
  });
});

/**
 * Where each drawn label ends up on screen, in CSS pixels of a viewport `height` tall, worked
 * out from the instance data as the vertex shader does it (shift added in view space), with
 * three.js's own projection.
 */
function screenBoxes(batch: LabelBatch, camera: PerspectiveCamera, height: number) {
  return Array.from({ length: batch.labelsDrawn }, (_, n) => {
    const [x, y, z] = instance(batch, "labelCentre", n);
    const [w, h] = instance(batch, "labelSize", n);
    const [shift] = instance(batch, "labelShift", n);
    const view = new Vector3(x, y, z).applyMatrix4(camera.matrixWorldInverse);
    view.y += shift;
    const corner = (dx: number, dy: number) =>
      new Vector3(view.x + dx, view.y + dy, view.z).applyMatrix4(camera.projectionMatrix);
    const low = corner(-w / 2, -h / 2);
    const high = corner(w / 2, h / 2);
    const px = (ndc: number, size: number) => (ndc * size) / 2;
    const width = height * camera.aspect;
    return {
      left: px(low.x, width),
      right: px(high.x, width),
      bottom: px(low.y, height),
      top: px(high.y, height),
      z,
    };
  });
}

describe("LabelBatch keeps labels apart on screen", () => {
  const overlap = (a: ReturnType<typeof screenBoxes>[number], b: typeof a) =>
    a.left < b.right && b.left < a.right && a.bottom < b.top && b.bottom < a.top;

  it("moves the later of two labels at one place off the first, by the first's height and a gap", () => {
    const { scene, batch, camera, update, label } = setUp();
    const first = label("x", [0, 0, 0]);
    const second = label("q p q⁻¹", [0, 0, 0]);
    scene.add(first, second);
    update(camera);
    // Without a viewport size nothing moves: both sit on top of each other.
    expect(instance(batch, "labelShift", 0)[0]).toBe(0);
    expect(instance(batch, "labelShift", 1)[0]).toBe(0);
    update(camera, 300);
    const boxes = screenBoxes(batch, camera, 300);
    expect(overlap(boxes[0], boxes[1])).toBe(false);
    // Both at the same depth, so the drawing order is the scene's: the first stays put.
    const [stays, moved] = boxes;
    expect((stays.top + stays.bottom) / 2).toBeCloseTo(0, 6);
    expect(moved.bottom - stays.top).toBeCloseTo(3, 3);
  });

  it("leaves labels alone that do not touch", () => {
    const { scene, batch, camera, update, label } = setUp();
    scene.add(label("x", [-2, 0, 0]), label("y", [2, 0, 0]), label("z", [0, 2, 0]));
    update(camera, 300);
    for (let n = 0; n < 3; n++) expect(instance(batch, "labelShift", n)[0]).toBe(0);
  });

  it("pushes a label drifting up against another along, without a jump, until their centres pass", () => {
    const { scene, batch, camera, update, label } = setUp();
    const fixed = label("y", [0, 0, 0]);
    const drifting = label("p", [0, -1, 0]);
    scene.add(fixed, drifting);
    let previous: number | undefined;
    let hops = 0;
    for (let y = -1; y <= 1; y += 0.01) {
      drifting.position.y = y;
      update(camera, 300);
      const boxes = screenBoxes(batch, camera, 300);
      expect(overlap(boxes[0], boxes[1])).toBe(false);
      const centre = (boxes[1].top + boxes[1].bottom) / 2;
      if (previous !== undefined && Math.abs(centre - previous) > 5) hops += 1;
      previous = centre;
    }
    // One hop, from just below the fixed label to just above it, where the centres pass.
    expect(hops).toBe(1);
  });

  it("keeps a label that would be cut by the top of the viewport inside it, below its neighbour", () => {
    const { scene, batch, camera, update, label } = setUp();
    // 35° of view at 10 units: the top edge of a 300-pixel viewport is 3.15 units up.
    const atTop = label("z", [0, 3.1, 0]);
    const pushedUp = label("q₁", [0, 3.1, 0]);
    scene.add(atTop, pushedUp);
    update(camera, 300);
    const boxes = screenBoxes(batch, camera, 300);
    for (const box of boxes) expect(box.top).toBeLessThanOrEqual(150 - 3 + 1e-6);
    expect(overlap(boxes[0], boxes[1])).toBe(false);
    // The second went below the first rather than off the top.
    expect(boxes[1].top).toBeLessThan(boxes[0].bottom);
  });
});
