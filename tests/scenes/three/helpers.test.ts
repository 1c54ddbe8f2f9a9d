// @vitest-environment happy-dom
import { Mesh, MeshBasicMaterial, Texture, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { Quaternion } from "../../../src/math/quaternion";
import { PALETTE } from "../../../src/scenes/palette";
import { Arrow, Axes, circleAbout, Polyline, Trail } from "../../../src/scenes/three/helpers";
import { Label, textColourOn } from "../../../src/scenes/three/labels";
import { axisLegendItems, createLegend } from "../../../src/scenes/three/legend";
import { ResourceTracker } from "../../../src/scenes/three/resources";

/** Where the arrow's head ends, in world coordinates: its local +y end, scaled and rotated. */
function tip(arrow: Arrow): Vector3 {
  arrow.updateMatrixWorld(true);
  const head = arrow.children[1] as Mesh;
  return new Vector3(0, 1, 0).applyMatrix4(head.matrixWorld);
}

describe("Arrow", () => {
  it.each([[[1, 0, 0]], [[0, -2, 0]], [[0.3, -1.2, 2.5]], [[0, 0, -1]]] as const)(
    "ends at the tip of %j",
    (v) => {
      const arrow = new Arrow({ colour: PALETTE.vector, label: "p" });
      arrow.setVector(v);
      const end = tip(arrow);
      expect(end.x).toBeCloseTo(v[0], 9);
      expect(end.y).toBeCloseTo(v[1], 9);
      expect(end.z).toBeCloseTo(v[2], 9);
      expect(arrow.tipPosition).toEqual(v);
      expect(arrow.label?.value).toBe("p");
    },
  );

  it("starts at the origin it is given", () => {
    const arrow = new Arrow({ colour: PALETTE.vector });
    arrow.setVector([0, 1, 0], [1, 1, 1]);
    const end = tip(arrow);
    expect([end.x, end.y, end.z].map((c) => Number(c.toFixed(9)))).toEqual([1, 2, 1]);
  });

  it("hides its shaft and head for the zero vector, keeping the label", () => {
    const arrow = new Arrow({ colour: PALETTE.vector, label: "p" });
    arrow.setVector([0, 0, 0]);
    expect(arrow.children[0].visible).toBe(false);
    expect(arrow.children[1].visible).toBe(false);
    expect(arrow.label?.visible).toBe(true);
  });
});

describe("Axes", () => {
  it("labels x, y, z in the palette's axis colours along the right-handed axes", () => {
    const axes = new Axes({ length: 2 });
    const colours = axes.arrows.map(
      (arrow) => ((arrow.children[0] as Mesh).material as MeshBasicMaterial).color,
    );
    expect(colours.map((c) => `#${c.getHexString()}`)).toEqual([PALETTE.axisX, PALETTE.axisY, PALETTE.axisZ]);
    expect(axes.arrows.map((arrow) => arrow.label?.value)).toEqual(["x", "y", "z"]);
    expect(axes.arrows.map((arrow) => arrow.tipPosition)).toEqual([
      [2, 0, 0],
      [0, 2, 0],
      [0, 0, 2],
    ]);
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
    expect(swatch?.style.getPropertyValue("--swatch")).toBe(PALETTE.axisX);
    expect(swatch?.getAttribute("aria-hidden")).toBe("true");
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
    const trail = new Trail({ colour: PALETTE.result, segments: 10 });
    trail.setPath([
      [1, 0, 0],
      [0.7, 0.7, 0],
      [0, 1, 0],
    ]);
    trail.setProgress(0);
    expect(trail.visible).toBe(false);
    trail.setProgress(0.5);
    const perSegment = 6 * 6; // radial segments × two triangles × three indices
    expect(trail.geometry.drawRange.count).toBe(5 * perSegment);
    trail.setProgress(1);
    expect(trail.geometry.drawRange.count).toBe(trail.geometry.index?.count);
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
