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
 * vertex: one draw call instead of ten, which the split figures (two airplanes, each drawn in
 * its own half) would pay twice every frame. The edges are drawn by the same draw call (see
 * `outlinedLambert`), not as lines.
 */
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  type BufferGeometry,
  Color,
  ConeGeometry,
  DirectionalLight,
  Group,
  Mesh,
  MeshLambertMaterial,
  SRGBColorSpace,
} from "three";
import type { Bilingual, Lang } from "../../i18n/lang";
import type { Quaternion, Vec3 } from "../../math/quaternion";
import { toXYZW } from "../../math/xyzw";
import { mergeIndexed } from "./helpers";
import type { LegendItem } from "./legend";

export const AIRPLANE_COLOURS = {
  body: "#c5ccd3",
  nose: "#e69f00",
  leftWing: "#56b4e9",
  rightWing: "#cc79a7",
  fin: "#f0e442",
} as const;

/** The point the figures follow with trails, in the airplane's own (rest) coordinates. */
export const NOSE_TIP: Vec3 = [1.05, 0, 0];
/** The top of the tail fin, for a turn about the nose itself, which leaves the nose where it is. */
export const FIN_TIP: Vec3 = [-0.5, 0, 0.63];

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

/** How a part's faces are outlined (see `outlinedLambert`). */
type Outline = "box" | "cone";

interface Part {
  geometry: BufferGeometry;
  colour: string;
  outline: Outline;
  /** Where the part's own origin sits in the airplane. */
  at: Vec3;
}

/** The nose cone's sides: its outline draws an edge between every two of them. */
const NOSE_SEGMENTS = 16;
/** The edges' colour and how strongly they darken a face: dark grey, over half-way. */
const EDGE_COLOUR = "#1b1f24";
const EDGE_STRENGTH = 0.55;

/**
 * Every vertex's place on its face, for the outline: (u, v, kind), where kind 0 is a box's
 * face (u, v from 0 to 1 across it, its four sides outlined), 1 the cone's side (u from 0 to
 * 1 round it, an edge every 1/NOSE_SEGMENTS; v = 0 at the rim) and 2 its base (u, v on a
 * disc of radius ½ about (½, ½), its rim outlined). three.js's box and cone UVs are exactly
 * these; the cone's base is its second group of triangles.
 */
function outlineFrame(geometry: BufferGeometry, outline: Outline): BufferAttribute {
  const uv = geometry.attributes.uv;
  const frame = new Float32Array(3 * uv.count);
  for (let k = 0; k < uv.count; k++) {
    frame[3 * k] = uv.getX(k);
    frame[3 * k + 1] = uv.getY(k);
    frame[3 * k + 2] = outline === "box" ? 0 : 1;
  }
  if (outline === "cone") {
    const index = geometry.index;
    for (const group of geometry.groups.slice(1)) {
      for (let n = group.start; n < group.start + group.count; n++)
        frame[3 * (index ? index.getX(n) : n) + 2] = 2;
    }
  }
  return new BufferAttribute(frame, 3);
}

/**
 * The parts as one geometry (positions, normals for the light, a colour per vertex, the
 * outline frame). Frees the parts.
 */
function mergeParts(parts: readonly Part[]): BufferGeometry {
  const placed = parts.map(({ geometry, colour, outline, at }) => {
    geometry.translate(at[0], at[1], at[2]);
    const rgb = new Color(colour).toArray();
    const colours = Float32Array.from(
      { length: 3 * geometry.attributes.position.count },
      (_, k) => rgb[k % 3],
    );
    geometry.setAttribute("color", new BufferAttribute(colours, 3));
    geometry.setAttribute("outlineFrame", outlineFrame(geometry, outline));
    return geometry;
  });
  const surface = mergeIndexed(placed);
  for (const geometry of placed) geometry.dispose();
  return surface;
}

/**
 * A Lambert material that darkens each face along its edges, in the fragment shader, by how
 * far the pixel is from the nearest edge on screen (the frame's derivatives give pixels per
 * unit): about a pixel's width of EDGE_COLOUR where two faces meet, as the lines the airplane
 * had, blended in the same (sRGB) values as those were over the face.
 *
 * Why not lines: a rasteriser pays for every scanline a primitive spans, and on SwiftShader
 * (WebGL on the CPU) the two airplanes' 1-pixel edge lines cost 2.3 of slerp's 23 ms of CPU
 * per frame, more than their lit faces (bench/page). In the shader they cost a few
 * instructions per pixel of the faces.
 */
function outlinedLambert(options: { opacity: number }): MeshLambertMaterial {
  const material = new MeshLambertMaterial({
    color: "#ffffff",
    vertexColors: true,
    transparent: options.opacity < 1,
    opacity: options.opacity,
    depthWrite: options.opacity >= 1,
  });
  // In sRGB, because it is mixed in after the conversion to sRGB.
  const { r, g, b } = new Color(EDGE_COLOUR).getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);
  material.onBeforeCompile = (shader) => {
    shader.vertexShader = shader.vertexShader
      .replace(
        "#include <common>",
        "#include <common>\nattribute vec3 outlineFrame;\nvarying vec3 vOutlineFrame;",
      )
      .replace("#include <begin_vertex>", "#include <begin_vertex>\nvOutlineFrame = outlineFrame;");
    shader.fragmentShader = shader.fragmentShader
      .replace(
        "#include <common>",
        `#include <common>
varying vec3 vOutlineFrame;
// Pixels from this fragment to the nearest outlined edge of its face (see outlineFrame).
float outlineDistance() {
  vec2 uv = vOutlineFrame.xy;
  // Derivatives outside any branch: they are undefined in non-uniform control flow.
  vec2 box = min(uv, 1.0 - uv) / max(fwidth(uv), vec2(1e-6));
  float around = uv.x * ${NOSE_SEGMENTS}.0;
  float side = min(
    min(fract(around), 1.0 - fract(around)) / max(fwidth(around), 1e-6),
    uv.y / max(fwidth(uv.y), 1e-6)
  );
  float rim = 0.5 - length(uv - 0.5);
  float base = rim / max(fwidth(rim), 1e-6);
  float kind = vOutlineFrame.z;
  return kind < 0.5 ? min(box.x, box.y) : kind < 1.5 ? side : base;
}`,
      )
      .replace(
        "#include <colorspace_fragment>",
        `#include <colorspace_fragment>
// Full strength on the edge, nothing a pixel and a quarter away: with the face across the
// edge doing the same, a line about as wide as a 1-pixel one, smoothed.
gl_FragColor.rgb = mix(gl_FragColor.rgb, vec3(${r.toFixed(4)}, ${g.toFixed(4)}, ${b.toFixed(4)}), ${EDGE_STRENGTH} * clamp(1.25 - outlineDistance(), 0.0, 1.0));`,
      );
  };
  return material;
}

export class Airplane extends Group {
  private readonly geometry: BufferGeometry;
  private readonly material: MeshLambertMaterial;

  /** `opacity` below 1 draws a faint "ghost", e.g. of the starting orientation. */
  constructor(options: { opacity?: number } = {}) {
    super();
    this.material = outlinedLambert({ opacity: options.opacity ?? 1 });
    // The cone's axis is its local y; turned a quarter turn so that it points along +x.
    const nose = new ConeGeometry(0.17, 0.45, NOSE_SEGMENTS);
    nose.rotateZ(-Math.PI / 2);
    this.geometry = mergeParts([
      {
        geometry: new BoxGeometry(1.3, 0.26, 0.26),
        colour: AIRPLANE_COLOURS.body,
        outline: "box",
        at: [0, 0, 0],
      },
      { geometry: nose, colour: AIRPLANE_COLOURS.nose, outline: "cone", at: [0.875, 0, 0] },
      {
        geometry: new BoxGeometry(0.42, 0.9, 0.06),
        colour: AIRPLANE_COLOURS.leftWing,
        outline: "box",
        at: [0.05, 0.58, 0],
      },
      {
        geometry: new BoxGeometry(0.42, 0.9, 0.06),
        colour: AIRPLANE_COLOURS.rightWing,
        outline: "box",
        at: [0.05, -0.58, 0],
      },
      {
        geometry: new BoxGeometry(0.3, 0.06, 0.5),
        colour: AIRPLANE_COLOURS.fin,
        outline: "box",
        at: [-0.5, 0, 0.38],
      },
    ]);
    this.add(new Mesh(this.geometry, this.material));
  }

  /** Turns the airplane from its rest pose by q (any non-zero q; three.js wants it unit). */
  setOrientation(q: Quaternion): void {
    const [x, y, z, w] = toXYZW(q.normalize());
    this.quaternion.set(x, y, z, w);
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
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

/** Where the nose tip goes along a path of orientations, sampled from t = 0 to 1. */
export function nosePath(orientationAt: (t: number) => Quaternion, count = 64): Vec3[] {
  return Array.from({ length: count + 1 }, (_, n) => orientationAt(n / count).rotate(NOSE_TIP));
}
