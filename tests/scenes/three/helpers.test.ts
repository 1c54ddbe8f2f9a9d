// @vitest-environment happy-dom
import {
  BoxGeometry,
  type BufferAttribute,
  Color,
  ConeGeometry,
  type Material,
  Mesh,
  MeshBasicMaterial,
  type Object3D,
  SphereGeometry,
  Texture,
  Vector3,
} from "three";
import { mergeGeometries } from "three/addons/utils/BufferGeometryUtils.js";
import { describe, expect, it } from "vitest";
import { Quaternion } from "../../../src/math/quaternion";
import { type Colour, colourIn, cssColour, PALETTE } from "../../../src/scenes/palette";
import {
  Arrow,
  Axes,
  circleAbout,
  mergeIndexed,
  Polyline,
  THIN_SIDES,
  Trail,
  tubeGeometry,
} from "../../../src/scenes/three/helpers";
import { Label, textColourOn } from "../../../src/scenes/three/labels";
import { axisLegendItems, createLegend } from "../../../src/scenes/three/legend";
import { ResourceTracker } from "../../../src/scenes/three/resources";

/** The meshes an object draws (not its labels), each vertex in world coordinates. */
function drawnVertices(object: Object3D): { mesh: Mesh; points: Vector3[] }[] {
  object.updateMatrixWorld(true);
  const meshes: Mesh[] = [];
  object.traverse((child) => {
    if (child instanceof Mesh) meshes.push(child);
  });
  return meshes.map((mesh) => {
    const position = mesh.geometry.attributes.position as BufferAttribute;
    const points = Array.from({ length: position.count }, (_, n) =>
      new Vector3().fromBufferAttribute(position, n).applyMatrix4(mesh.matrixWorld),
    );
    return { mesh, points };
  });
}

/** The drawn point of the arrow furthest along `v` from its origin: where the head ends. */
/**
 * Half the width, across the x axis, of points along it, seen from every side (a degree
 * apart): the narrowest and the widest, as one would see a shaft or a tube turning round.
 */
function halfWidthsAcrossX(points: readonly Vector3[]): { narrowest: number; widest: number } {
  const widths = Array.from({ length: 360 }, (_, degree) => {
    const [c, s] = [Math.cos((degree * Math.PI) / 180), Math.sin((degree * Math.PI) / 180)];
    const across = points.map((p) => c * p.y + s * p.z);
    return (Math.max(...across) - Math.min(...across)) / 2;
  });
  return { narrowest: Math.min(...widths), widest: Math.max(...widths) };
}

function tip(arrow: Arrow, v: readonly [number, number, number]): Vector3 {
  const along = new Vector3(...v).normalize();
  const points = drawnVertices(arrow).flatMap(({ points }) => points);
  return points.reduce((best, p) =>
    p.clone().sub(arrow.position).dot(along) > best.clone().sub(arrow.position).dot(along) ? p : best,
  );
}

describe("Arrow", () => {
  it.each([[[1, 0, 0]], [[0, -2, 0]], [[0.3, -1.2, 2.5]], [[0, 0, -1]]] as const)(
    "ends at the tip of %j",
    (v) => {
      const arrow = new Arrow({ colour: PALETTE.vector, label: "p" });
      arrow.setVector(v);
      const end = tip(arrow, v);
      // Vertices are float32: about seven significant digits.
      expect(end.x).toBeCloseTo(v[0], 6);
      expect(end.y).toBeCloseTo(v[1], 6);
      expect(end.z).toBeCloseTo(v[2], 6);
      expect(arrow.tipPosition).toEqual(v);
      expect(arrow.label?.value).toBe("p");
    },
  );

  it("starts at the origin it is given", () => {
    const arrow = new Arrow({ colour: PALETTE.vector });
    arrow.setVector([0, 1, 0], [1, 1, 1]);
    const end = tip(arrow, [0, 1, 0]);
    expect([end.x, end.y, end.z].map((c) => Number(c.toFixed(6)))).toEqual([1, 2, 1]);
  });

  it("hides its shaft and head for the zero vector, keeping the label", () => {
    const arrow = new Arrow({ colour: PALETTE.vector, label: "p" });
    arrow.setVector([0, 0, 0]);
    const drawn = arrow.children.filter((child) => child !== arrow.label);
    expect(drawn.length).toBeGreaterThan(0);
    for (const child of drawn) expect(child.visible).toBe(false);
    expect(arrow.label?.visible).toBe(true);
  });
});

describe("Axes", () => {
  it("labels x, y, z in the palette's axis colours along the right-handed axes", () => {
    const axes = new Axes({ length: 2 });
    // Each axis ends in a drawn point at its tip, in its colour (material colour × vertex colour).
    const drawn = drawnVertices(axes);
    const colours = [0, 1, 2].map((n) => {
      let found: Color | undefined;
      for (const { mesh, points } of drawn) {
        const material = mesh.material as MeshBasicMaterial;
        points.forEach((p, k) => {
          const tipHere = Math.abs(p.getComponent(n) - 2) < 1e-6 && p.length() < 2 + 1e-6;
          if (!tipHere) return;
          const colour = material.color.clone();
          const perVertex = mesh.geometry.attributes.color as BufferAttribute | undefined;
          if (material.vertexColors && perVertex)
            colour.multiply(new Color().fromBufferAttribute(perVertex, k));
          found = colour;
        });
      }
      return found ? `#${found.getHexString()}` : undefined;
    });
    expect(colours).toEqual([PALETTE.axisX, PALETTE.axisY, PALETTE.axisZ]);
    expect(axes.labels.map((label) => label.value)).toEqual(["x", "y", "z"]);
    expect(axes.tipPositions).toEqual([
      [2, 0, 0],
      [0, 2, 0],
      [0, 0, 2],
    ]);
    // Each label lies beyond its axis' tip.
    axes.labels.forEach((label, n) => {
      expect(label.position.getComponent(n)).toBeGreaterThan(2);
      expect(label.position.length()).toBeCloseTo(label.position.getComponent(n), 12);
    });
  });

  it("draws the negative halves dashed, faint, in the axis colours", () => {
    const axes = new Axes({ length: 1.5 });
    const lines = axes.children.filter(
      (child): child is Object3D & { material: Material & { isLineDashedMaterial?: boolean } } =>
        "isLine" in child && child.isLine === true,
    );
    expect(lines.length).toBeGreaterThan(0);
    for (const line of lines) {
      expect(line.material.isLineDashedMaterial).toBe(true);
      expect(line.material.opacity).toBeLessThan(1);
      // Each half-axis is dashed from the origin out, as a line of its own would be.
      const geometry = (line as unknown as Mesh).geometry;
      const position = geometry.attributes.position as BufferAttribute;
      const distance = geometry.attributes.lineDistance as BufferAttribute;
      for (let n = 0; n < position.count; n += 1) {
        const fromOrigin = new Vector3().fromBufferAttribute(position, n).length();
        expect(distance.getX(n)).toBeCloseTo(fromOrigin, 6);
      }
    }
    expect(new Axes({ negative: false }).children.some((child) => "isLine" in child)).toBe(false);
  });

  it("keeps its shafts 1.25 CSS pixels in radius or more, like an arrow's", () => {
    const axes = new Axes({ length: 1.5, radius: 0.014 });
    /** The x shaft's far end: the points along +x nearer the axis than the head's rim (2.8 radii). */
    const halfWidths = (about: number) =>
      halfWidthsAcrossX(
        drawnVertices(axes)
          .flatMap(({ points }) => points)
          .filter((p) => p.x > 0.5 && Math.hypot(p.y, p.z) < 2 * about),
      );
    axes.setPixelScale(0.001); // a big figure: the shaft keeps its own radius
    let seen = halfWidths(0.014);
    expect(seen.narrowest).toBeGreaterThan(0.92 * 0.014);
    expect(seen.widest).toBeLessThan(1.08 * 0.014);
    axes.setPixelScale(0.1); // a tiny one: 1.25 pixels of 0.1 world units
    seen = halfWidths(0.125);
    expect(seen.narrowest).toBeGreaterThan(0.92 * 0.125);
    expect(seen.widest).toBeLessThan(1.08 * 0.125);
  });
});

describe("labels", () => {
  it("write black on light pills and white on dark ones", () => {
    expect(textColourOn("#ffffff")).toBe("#000000");
    expect(textColourOn("#000000")).toBe("#ffffff");
    expect(textColourOn(PALETTE.second)).toBe("#000000"); // yellow
    expect(textColourOn(PALETTE.rotationAxis)).toBe("#ffffff"); // dark grey
  });

  it("change text and keep their height in screen pixels", () => {
    const label = new Label("x", { colour: PALETTE.axisX, pixelHeight: 20 });
    label.setPixelScale(0.01);
    expect(label.scale.y).toBeCloseTo(0.2, 12);
    label.setText("R·i");
    expect(label.value).toBe("R·i");
    expect(label.scale.y).toBeCloseTo(0.2, 12);
    expect(label.scale.x).toBeGreaterThan(label.scale.y);
    label.setPixelScale(0.02);
    expect(label.scale.y).toBeCloseTo(0.4, 12);
  });

  it("an arrow's label sits beyond its tip, clear of it by at least half the label", () => {
    const arrow = new Arrow({ colour: PALETTE.vector, label: "p" });
    arrow.setPixelScale(0.01);
    arrow.setVector([0, 0, 2]);
    arrow.updateMatrixWorld(true);
    const centre = new Vector3().setFromMatrixPosition(arrow.label?.matrixWorld ?? arrow.matrixWorld);
    const [, height] = arrow.label?.pixelSize ?? [0, 0];
    expect(centre.x).toBeCloseTo(0, 9);
    expect(centre.y).toBeCloseTo(0, 9);
    expect(centre.z).toBeGreaterThan(2 + (height / 2) * 0.01);
  });
});

describe("legend", () => {
  it("names every colour in visible text, in the page's language", () => {
    const en = createLegend(axisLegendItems("en"));
    const pl = createLegend(axisLegendItems("pl"));
    expect([...en.querySelectorAll("li")].map((li) => li.textContent)).toEqual([
      "x axis",
      "y axis",
      "z axis",
    ]);
    expect([...pl.querySelectorAll("li")].map((li) => li.textContent)).toEqual(["oś x", "oś y", "oś z"]);
    const swatch = en.querySelector<HTMLElement>(".three-legend-swatch");
    // The swatch follows the page's theme (and prints light): both of the colour's values.
    expect(swatch?.style.getPropertyValue("--swatch")).toBe(
      `light-dark(${colourIn("axisX", "light")}, ${colourIn("axisX", "dark")})`,
    );
    expect(swatch?.getAttribute("aria-hidden")).toBe("true");
  });

  it("every palette colour, in either theme, finds its own pair for the page's CSS", () => {
    // cssColour looks a pair up by value: no value may stand in two pairs.
    for (const name of Object.keys(PALETTE) as Colour[]) {
      const pair = `light-dark(${colourIn(name, "light")}, ${colourIn(name, "dark")})`;
      expect(cssColour(colourIn(name, "light")), name).toBe(pair);
      expect(cssColour(colourIn(name, "dark")), name).toBe(pair);
    }
    expect(cssColour("#123456")).toBe("#123456");
  });
});

describe("Polyline and Trail", () => {
  it("a polyline draws exactly the points it was given, within its capacity", () => {
    const line = new Polyline({ colour: "#333333", capacity: 3 });
    line.setPoints([
      [0, 0, 0],
      [1, 2, 3],
      [4, 5, 6],
      [7, 8, 9],
    ]);
    expect(line.geometry.drawRange.count).toBe(3);
    expect([...line.geometry.attributes.position.array]).toEqual([0, 0, 0, 1, 2, 3, 4, 5, 6]);
  });

  it("a trail shows the fraction of its path it was told to", () => {
    const trail = new Trail({ colour: PALETTE.result });
    trail.setPath(circleAbout([0, 0, 1], [1, 0, 0], 10)); // 10 steps
    trail.setProgress(0);
    expect(trail.visible).toBe(false);
    trail.setProgress(0.5);
    const perSegment = THIN_SIDES * 6; // sides × two triangles × three indices
    expect(trail.geometry.drawRange.count).toBe(5 * perSegment);
    trail.setProgress(1);
    expect(trail.geometry.drawRange.count).toBe(trail.geometry.index?.count);
  });

  it("a trail looks as wide as a round tube of its radius, from every side", () => {
    const trail = new Trail({ colour: PALETTE.result, radius: 0.02 });
    trail.setPath([
      [0, 0, 0],
      [1, 0, 0],
    ]);
    const position = trail.geometry.attributes.position as BufferAttribute;
    const points = Array.from({ length: position.count }, (_, n) =>
      new Vector3().fromBufferAttribute(position, n),
    );
    const seen = halfWidthsAcrossX(points);
    expect(seen.narrowest).toBeGreaterThan(0.92 * 0.02);
    expect(seen.widest).toBeLessThan(1.08 * 0.02);
    trail.dispose();
  });

  it("by default a trail has one segment per step of its path", () => {
    const trail = new Trail({ colour: PALETTE.result });
    const circle = circleAbout([0, 0, 1], [1, 0, 0]); // 96 steps
    trail.setPath(circle);
    expect(trail.geometry.index?.count).toBe(96 * THIN_SIDES * 6);
    trail.setProgress(0.25);
    expect(trail.geometry.drawRange.count).toBe(24 * THIN_SIDES * 6);
    expect(trail.visible).toBe(true);
    trail.setPath([[1, 2, 3]]);
    expect(trail.visible).toBe(false);
    trail.dispose();
  });
});

/** The tube's rings: `sides` points around each path point, as offsets from it. */
function rings(
  points: readonly (readonly [number, number, number])[],
  radius: number,
  sides = 6,
): Vector3[][] {
  const geometry = tubeGeometry(points as [number, number, number][], radius, sides);
  if (!geometry) throw new Error("no tube");
  const position = geometry.attributes.position as BufferAttribute;
  expect(position.count).toBe(points.length * sides);
  return points.map((p, n) =>
    Array.from({ length: sides }, (_, k) =>
      new Vector3().fromBufferAttribute(position, n * sides + k).sub(new Vector3(...p)),
    ),
  );
}

describe("tubeGeometry", () => {
  const circle = circleAbout([0.6, 0, 0.8], [0, 1, 0], 48);

  it("puts a ring of the radius around every point, square to the path", () => {
    rings(circle, 0.02).forEach((ring, n) => {
      const a = new Vector3(...circle[Math.max(0, n - 1)]);
      const b = new Vector3(...circle[Math.min(circle.length - 1, n + 1)]);
      const tangent = b.sub(a).normalize();
      for (const offset of ring) {
        expect(offset.length()).toBeCloseTo(0.02, 6);
        // Float32 positions: square to within a millionth of the radius or so.
        expect(offset.dot(tangent) / 0.02).toBeCloseTo(0, 5);
      }
    });
  });

  it("does not twist along a circle: each ring's first vertex keeps its height above the plane", () => {
    const axis = new Vector3(0.6, 0, 0.8);
    const heights = rings(circle, 0.02).map((ring) => ring[0].dot(axis));
    for (const height of heights) expect(height).toBeCloseTo(heights[0], 6);
  });

  it("turns each ring no more than the path turns there (a rotation-minimising frame)", () => {
    const helix = Array.from(
      { length: 60 },
      (_, n) => [Math.cos(n / 5), Math.sin(n / 5), n / 20] as [number, number, number],
    );
    const tangent = (n: number): Vector3 =>
      new Vector3(...helix[Math.min(59, n + 1)]).sub(new Vector3(...helix[Math.max(0, n - 1)])).normalize();
    const normals = rings(helix, 0.02).map((ring) => ring[0].clone().normalize());
    for (let n = 1; n < helix.length; n++) {
      expect(normals[n].angleTo(normals[n - 1])).toBeLessThanOrEqual(
        tangent(n).angleTo(tangent(n - 1)) + 1e-5,
      );
    }
  });

  it("faces outwards, so a front-side material draws its outside", () => {
    const geometry = tubeGeometry(circle, 0.02);
    const position = geometry?.attributes.position as BufferAttribute;
    const index = geometry?.index?.array ?? [];
    expect(index.length).toBe(48 * THIN_SIDES * 6);
    for (let t = 0; t < index.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => new Vector3().fromBufferAttribute(position, index[t + k]));
      const normal = b.clone().sub(a).cross(c.clone().sub(a));
      const centroid = a.clone().add(b).add(c).divideScalar(3);
      // The nearest path point to the triangle is one of the two its ring vertices belong to.
      const ringOf = Math.floor(index[t] / THIN_SIDES);
      const near = [ringOf, Math.min(48, ringOf + 1)]
        .map((n) => new Vector3(...circle[n]))
        .reduce((best, p) => (p.distanceTo(centroid) < best.distanceTo(centroid) ? p : best));
      expect(normal.dot(centroid.sub(near))).toBeGreaterThan(0);
    }
  });

  it.each([[[0, 0, 1]], [[0, 1, 0]], [[1, 0, 0]], [[1, 1, 1]]] as const)(
    "neither twists nor collapses along a straight line along %j",
    (d) => {
      const line = Array.from(
        { length: 5 },
        (_, n) => [n * d[0], n * d[1], n * d[2]] as [number, number, number],
      );
      const all = rings(line, 0.05);
      for (const ring of all) {
        for (let k = 0; k < ring.length; k++) {
          expect(ring[k].length()).toBeCloseTo(0.05, 6);
          // Neighbouring vertices apart: a ring of six at radius r has sides r.
          expect(ring[k].distanceTo(ring[(k + 1) % ring.length])).toBeCloseTo(0.05, 6);
          // Every ring turned like the first: no twist.
          expect(ring[k].distanceTo(all[0][k])).toBeLessThan(1e-6);
        }
      }
    },
  );

  it("keeps its rings when the path turns through the up direction or doubles back", () => {
    const bent: [number, number, number][] = [
      [0, 0, 0],
      [0, 0, 1],
      [0, 0, 1], // a step of no length
      [1, 0, 1],
      [0, 0, 1], // back the way it came
      [0, 0, 2],
    ];
    for (const ring of rings(bent, 0.01)) {
      for (const offset of ring) {
        expect(Number.isFinite(offset.x + offset.y + offset.z)).toBe(true);
        expect(offset.length()).toBeCloseTo(0.01, 6);
      }
    }
    expect(
      tubeGeometry(
        [
          [1, 1, 1],
          [1, 1, 1],
        ],
        0.01,
      ),
    ).toBeUndefined();
  });
});

describe("mergeIndexed", () => {
  const parts = () => [
    new BoxGeometry(1.3, 0.26, 0.26).translate(0.2, 0, 0),
    new ConeGeometry(0.17, 0.45, 16).rotateZ(-Math.PI / 2),
    new SphereGeometry(0.05, 12, 8).translate(1, 2, 3),
  ];

  it("gives what three.js's mergeGeometries gives for the figures' parts (the oracle)", () => {
    const ours = mergeIndexed(parts());
    const theirs = mergeGeometries(parts());
    if (!theirs) throw new Error("three.js could not merge the parts");
    expect(Object.keys(ours.attributes).sort()).toEqual(Object.keys(theirs.attributes).sort());
    for (const name of Object.keys(theirs.attributes)) {
      expect(ours.getAttribute(name).itemSize).toBe(theirs.getAttribute(name).itemSize);
      expect([...ours.getAttribute(name).array]).toEqual([...theirs.getAttribute(name).array]);
    }
    expect([...(ours.index?.array ?? [])]).toEqual([...(theirs.index?.array ?? [])]);
  });

  it("shifts each part's indices past the vertices before it", () => {
    const [a, b] = [new BoxGeometry(), new BoxGeometry()];
    const merged = mergeIndexed([a, b]);
    const count = a.getAttribute("position").count;
    const index = merged.index?.array ?? [];
    expect(index.length).toBe(2 * (a.index?.count ?? 0));
    expect(Math.min(...[...index].slice(a.index?.count))).toBe(count);
    expect(Math.max(...index)).toBe(2 * count - 1);
  });

  it("gives an empty geometry for no parts", () => {
    expect(Object.keys(mergeIndexed([]).attributes)).toEqual([]);
  });
});

describe("circleAbout", () => {
  it("passes through p and keeps every point at p's distance from the axis, like the rotation does", () => {
    const axis: [number, number, number] = [0, 0.6, 0.8];
    const p: [number, number, number] = [1, 2, -0.5];
    const points = circleAbout(axis, p, 12);
    expect(points[0].map((c) => Number(c.toFixed(12)))).toEqual(p);
    // Each point is p turned by 30° more about the axis: compare with the quaternion module.
    points.forEach((point, n) => {
      const expected = Quaternion.fromAxisAngle(axis, (n * Math.PI) / 6).rotate(p);
      for (let c = 0; c < 3; c++) expect(point[c]).toBeCloseTo(expected[c], 12);
    });
  });
});

describe("ResourceTracker", () => {
  it("finds the geometry, material and textures under an object and frees them once", () => {
    const tracker = new ResourceTracker();
    const texture = new Texture();
    const material = new MeshBasicMaterial({ map: texture });
    const mesh = new Mesh(undefined, material);
    const freed: string[] = [];
    texture.addEventListener("dispose", () => freed.push("texture"));
    material.addEventListener("dispose", () => freed.push("material"));
    mesh.geometry.addEventListener("dispose", () => freed.push("geometry"));
    const parent = new Arrow({ colour: "#000000" });
    parent.add(mesh);
    tracker.track(parent);
    tracker.dispose();
    expect(freed.sort()).toEqual(["geometry", "material", "texture"]);
    tracker.dispose();
    expect(freed.length).toBe(3);
  });
});
