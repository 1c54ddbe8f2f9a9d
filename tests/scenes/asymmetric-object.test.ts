import {
  Box3,
  BoxGeometry,
  type BufferGeometry,
  Color,
  ConeGeometry,
  EdgesGeometry,
  Mesh,
  Object3D,
} from "three";
import { describe, expect, it } from "vitest";
import { AIRPLANE_COLOURS, Airplane } from "../../src/scenes/asymmetric-object";

/** Everything in `object` that makes a draw call. */
function drawn(object: Object3D): Object3D[] {
  const found: Object3D[] = [];
  object.traverse((child) => {
    if ((child as Partial<Mesh>).isMesh || (child as { isLine?: boolean }).isLine) found.push(child);
  });
  return found;
}

describe("the airplane", () => {
  const plane = new Airplane();
  const [surface, outline] = drawn(plane) as [Mesh<BufferGeometry>, Object3D & { geometry: BufferGeometry }];

  it("is one lit mesh and one set of edges: two draw calls", () => {
    expect(drawn(plane)).toHaveLength(2);
    expect(surface.isMesh).toBe(true);
    expect((outline as { isLineSegments?: boolean }).isLineSegments).toBe(true);
  });

  it("has every part where it belongs: the same box as the parts built one by one", () => {
    // The parts as the airplane describes them, each a mesh of its own.
    const nose = new ConeGeometry(0.17, 0.45, 16).rotateZ(-Math.PI / 2);
    const parts: [BufferGeometry, [number, number, number]][] = [
      [new BoxGeometry(1.3, 0.26, 0.26), [0, 0, 0]],
      [nose, [0.875, 0, 0]],
      [new BoxGeometry(0.42, 0.9, 0.06), [0.05, 0.58, 0]],
      [new BoxGeometry(0.42, 0.9, 0.06), [0.05, -0.58, 0]],
      [new BoxGeometry(0.3, 0.06, 0.5), [-0.5, 0, 0.38]],
    ];
    const separate = new Object3D();
    for (const [geometry, at] of parts) {
      const mesh = new Mesh(geometry);
      mesh.position.set(...at);
      separate.add(mesh);
    }
    const expected = new Box3().setFromObject(separate);
    const merged = new Box3().setFromBufferAttribute(surface.geometry.attributes.position as never);
    for (const corner of ["min", "max"] as const) {
      for (const axis of ["x", "y", "z"] as const)
        expect(merged[corner][axis]).toBeCloseTo(expected[corner][axis], 6);
    }
    // Every part's edges, none lost or doubled.
    const edges = parts.reduce(
      (total, [geometry]) => total + new EdgesGeometry(geometry, 20).attributes.position.count,
      0,
    );
    expect(outline.geometry.attributes.position.count).toBe(edges);
  });

  it("colours each part in its own palette colour, vertex by vertex", () => {
    const colours = surface.geometry.attributes.color;
    const seen = new Set<string>();
    for (let k = 0; k < colours.count; k++) {
      seen.add(new Color(colours.getX(k), colours.getY(k), colours.getZ(k)).getHexString());
    }
    expect([...seen].sort()).toEqual(
      Object.values(AIRPLANE_COLOURS)
        .map((hex) => hex.slice(1))
        .sort(),
    );
  });
});
