import {
  Box3,
  BoxGeometry,
  type BufferAttribute,
  type BufferGeometry,
  Color,
  ConeGeometry,
  Mesh,
  type MeshLambertMaterial,
  Object3D,
  ShaderLib,
} from "three";
import { describe, expect, it } from "vitest";
import { AIRPLANE_COLOURS, Airplane } from "../../../src/scenes/three/airplane";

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
  const [surface] = drawn(plane) as [Mesh<BufferGeometry, MeshLambertMaterial>];

  it("is one lit mesh, its edges drawn by its own shader: one draw call", () => {
    expect(drawn(plane)).toHaveLength(1);
    expect(surface.isMesh).toBe(true);
    expect(surface.material.isMeshLambertMaterial).toBe(true);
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
  });

  it("marks every face for its outline: box faces corner to corner, the cone's sides and base", () => {
    const frame = surface.geometry.attributes.outlineFrame as BufferAttribute;
    const index = surface.geometry.index?.array ?? [];
    const kinds = new Map<number, number>();
    for (let t = 0; t < index.length; t += 3) {
      const corners = [0, 1, 2].map((k) => index[t + k]);
      const kind = frame.getZ(corners[0]);
      // A triangle lies on one face: its three corners have one kind.
      for (const corner of corners) expect(frame.getZ(corner)).toBe(kind);
      kinds.set(kind, (kinds.get(kind) ?? 0) + 1);
    }
    // Four boxes of six faces, two triangles each; a 16-sided cone: 16 side triangles and
    // 16 slices of its base.
    expect(Object.fromEntries(kinds)).toEqual({ 0: 4 * 6 * 2, 1: 16, 2: 16 });
    const ofKind = (kind: number): [number, number][] =>
      Array.from({ length: frame.count }, (_, k) => k)
        .filter((k) => frame.getZ(k) === kind)
        .map((k) => [frame.getX(k), frame.getY(k)]);
    // Box faces run from corner (0, 0) to corner (1, 1): every side is an edge.
    expect(new Set(ofKind(0).map(([u, v]) => `${u},${v}`))).toEqual(new Set(["0,0", "0,1", "1,0", "1,1"]));
    // The cone's sides: u at every 1/16 round it, v = 0 at the rim.
    const side = ofKind(1);
    expect(new Set(side.map(([u]) => Math.round(u * 16)))).toEqual(
      new Set(Array.from({ length: 17 }, (_, k) => k)),
    );
    for (const [u] of side) expect(u * 16).toBeCloseTo(Math.round(u * 16), 5);
    expect(new Set(side.map(([, v]) => v))).toEqual(new Set([0, 1]));
    // Its base: a disc of radius ½ about (½, ½), the rim on it.
    const rim = ofKind(2).map(([u, v]) => Math.hypot(u - 0.5, v - 0.5));
    expect(Math.max(...rim)).toBeCloseTo(0.5, 6);
    for (const r of rim) expect(r === 0 || Math.abs(r - 0.5) < 1e-6).toBe(true);
  });

  it("puts the outline into three.js's Lambert shaders, after the output's sRGB conversion", () => {
    const shader = {
      vertexShader: ShaderLib.lambert.vertexShader,
      fragmentShader: ShaderLib.lambert.fragmentShader,
      uniforms: {},
      defines: {},
    };
    surface.material.onBeforeCompile(shader as never, undefined as never);
    expect(shader.vertexShader).toContain("vOutlineFrame = outlineFrame;");
    expect(shader.fragmentShader).toContain("float outlineDistance()");
    const convert = shader.fragmentShader.indexOf("#include <colorspace_fragment>");
    const mix = shader.fragmentShader.indexOf("outlineDistance(),");
    expect(convert).toBeGreaterThan(0);
    expect(mix).toBeGreaterThan(convert);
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
