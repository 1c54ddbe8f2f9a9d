/**
 * A small airplane whose orientation reads at a glance: no two of its parts look alike, so
 * every rotation, even a half turn, visibly changes it. The nose points along +x, the tail fin
 * up along +z (the view's up), the left wing along +y and the right wing along −y, each part
 * in its own colour of the Okabe–Ito set and with dark edges, so shape tells the parts apart
 * as well as colour does (the legend names them).
 *
 * `setOrientation(q)` turns it from that rest pose by the project's quaternion q, through
 * ../math/xyzw.ts (three.js stores [x, y, z, w]).
 *
 * The parts never move against each other, so they are drawn as one mesh with a colour per
 * vertex and their edges as one set of lines: two draw calls instead of ten, which the split
 * figures (two airplanes, each drawn in its own half) would pay twice every frame.
 */
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  type BufferGeometry,
  Color,
  ConeGeometry,
  DirectionalLight,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
} from "three";
import { mergeGeometries } from "three/addons/utils/BufferGeometryUtils.js";
import type { Bilingual, Lang } from "../i18n/lang";
import type { Quaternion, Vec3 } from "../math/quaternion";
import { toXYZW } from "../math/xyzw";
import type { LegendItem } from "./three/legend";

export const AIRPLANE_COLOURS = {
  body: "#c5ccd3",
  nose: "#e69f00",
  leftWing: "#56b4e9",
  rightWing: "#cc79a7",
  fin: "#f0e442",
} as const;

/** The points the figures follow with trails, in the airplane's own (rest) coordinates. */
export const NOSE_TIP: Vec3 = [1.05, 0, 0];
export const FIN_TIP: Vec3 = [-0.62, 0, 0.62];

const PART_NAMES: Bilingual<Record<keyof typeof AIRPLANE_COLOURS, string>> = {
  en: {
    body: "body",
    nose: "nose (points along +x at rest)",
    leftWing: "left wing",
    rightWing: "right wing",
    fin: "tail fin (up)",
  },
  pl: {
    body: "kadłub",
    nose: "dziób (w spoczynku wzdłuż +x)",
    leftWing: "lewe skrzydło",
    rightWing: "prawe skrzydło",
    fin: "statecznik (w górę)",
  },
};

/** Legend entries for the airplane's parts (the body is plain grey and needs none). */
export function airplaneLegendItems(lang: Lang): LegendItem[] {
  const names = PART_NAMES[lang];
  return (["nose", "leftWing", "rightWing", "fin"] as const).map((part) => ({
    colour: AIRPLANE_COLOURS[part],
    label: names[part],
  }));
}

interface Part {
  geometry: BufferGeometry;
  colour: string;
  /** Where the part's own origin sits in the airplane. */
  at: Vec3;
}

/**
 * The parts as one geometry (positions, normals for the light, a colour per vertex) and their
 * edges (each part's own, at the 20° crease angle) as another, by three.js's own merge.
 * Frees the parts.
 */
function mergeParts(parts: readonly Part[]): { surface: BufferGeometry; outline: BufferGeometry } {
  const placed = parts.map(({ geometry, colour, at }) => {
    geometry.translate(at[0], at[1], at[2]);
    const rgb = new Color(colour).toArray();
    const colours = Float32Array.from(
      { length: 3 * geometry.attributes.position.count },
      (_, k) => rgb[k % 3],
    );
    geometry.setAttribute("color", new BufferAttribute(colours, 3));
    return geometry;
  });
  const outlines = placed.map((geometry) => new EdgesGeometry(geometry, 20));
  const surface = mergeGeometries(placed);
  const outline = mergeGeometries(outlines);
  for (const geometry of [...placed, ...outlines]) geometry.dispose();
  return { surface, outline };
}

export class Airplane extends Group {
  private readonly geometries: BufferGeometry[] = [];
  private readonly materials: (MeshLambertMaterial | LineBasicMaterial)[] = [];

  /** `opacity` below 1 draws a faint "ghost", e.g. of the starting orientation. */
  constructor(options: { opacity?: number } = {}) {
    super();
    const opacity = options.opacity ?? 1;
    const edges = new LineBasicMaterial({
      color: "#1b1f24",
      transparent: true,
      opacity: 0.55 * opacity,
      depthWrite: opacity >= 1,
    });
    const material = new MeshLambertMaterial({
      color: "#ffffff",
      vertexColors: true,
      transparent: opacity < 1,
      opacity,
      depthWrite: opacity >= 1,
    });
    // The cone's axis is its local y; turned a quarter turn so that it points along +x.
    const nose = new ConeGeometry(0.17, 0.45, 16);
    nose.rotateZ(-Math.PI / 2);
    const { surface, outline } = mergeParts([
      { geometry: new BoxGeometry(1.3, 0.26, 0.26), colour: AIRPLANE_COLOURS.body, at: [0, 0, 0] },
      { geometry: nose, colour: AIRPLANE_COLOURS.nose, at: [0.875, 0, 0] },
      { geometry: new BoxGeometry(0.42, 0.9, 0.06), colour: AIRPLANE_COLOURS.leftWing, at: [0.05, 0.58, 0] },
      {
        geometry: new BoxGeometry(0.42, 0.9, 0.06),
        colour: AIRPLANE_COLOURS.rightWing,
        at: [0.05, -0.58, 0],
      },
      { geometry: new BoxGeometry(0.3, 0.06, 0.5), colour: AIRPLANE_COLOURS.fin, at: [-0.5, 0, 0.38] },
    ]);
    this.geometries.push(surface, outline);
    this.materials.push(material, edges);
    this.add(new Mesh(surface, material), new LineSegments(outline, edges));
  }

  /** Turns the airplane from its rest pose by q (any non-zero q; three.js wants it unit). */
  setOrientation(q: Quaternion): void {
    const [x, y, z, w] = toXYZW(q.normalize());
    this.quaternion.set(x, y, z, w);
  }

  override dispose(): void {
    for (const geometry of this.geometries) geometry.dispose();
    for (const material of this.materials) material.dispose();
  }
}

/** Soft light from above and the front, so the faces of the boxes shade differently. */
export function airplaneLights(): Group {
  const lights = new Group();
  lights.add(new AmbientLight("#ffffff", 1.6));
  const sun = new DirectionalLight("#ffffff", 2.2);
  sun.position.set(3, 2, 5);
  lights.add(sun);
  return lights;
}
