/**
 * Every label of a view's scene in one draw call. A figure carries five to nine labels (the
 * axes, the arrows, the ends of a path), and a split figure draws each view's labels again:
 * as three.js Sprites that was ten of slerp's 22 draw calls a frame. Here the labels' pictures
 * are copied into one texture atlas, and one instanced quad per visible label faces the camera,
 * as a Sprite does: the quad is laid out in view space, so it keeps its world size, shrinking
 * with distance (three.js's sizeAttenuation).
 *
 * The batch reads the scene just before each render (scene.onBeforeRender, after three.js has
 * updated the world matrices): which labels are visible now (so a split figure's per-view
 * objects keep their labels to their own view), where they are and how big, and whether one
 * has a new picture (Label.version), which repacks the atlas. Labels are drawn far to near,
 * without depth test, like the Sprites they replace.
 *
 * Given the viewport's height, the batch also keeps labels from covering each other: in the
 * scene's order (axes first, as the figures add them), a label that would overlap one already
 * placed on screen moves up or down until it clears it (see moveApart).
 */
import {
  type Camera,
  CanvasTexture,
  InstancedBufferAttribute,
  InstancedBufferGeometry,
  LinearFilter,
  Mesh,
  type Object3D,
  PerspectiveCamera,
  PlaneGeometry,
  ShaderMaterial,
  SRGBColorSpace,
  Vector3,
} from "three";
import { Label } from "./labels";

/** Widest atlas row in pixels before the next label starts a new row. */
const ROW_PX = 1024;
/** Empty pixels around each picture, so linear filtering never reads a neighbour's edge. */
const GAP_PX = 2;
/** Screen pixels between labels moved apart. */
const CLEARANCE_PX = 3;

const VERTEX = /* glsl */ `
attribute vec3 labelCentre;
attribute vec2 labelSize;
attribute vec4 labelUv;
attribute float labelOpacity;
attribute float labelShift;
varying vec2 vUv;
varying float vOpacity;
void main() {
  vec4 centre = viewMatrix * vec4(labelCentre, 1.0);
  centre.xy += position.xy * labelSize;
  centre.y += labelShift;
  gl_Position = projectionMatrix * centre;
  vUv = mix(labelUv.xy, labelUv.zw, uv);
  vOpacity = labelOpacity;
}
`;

const FRAGMENT = /* glsl */ `
uniform sampler2D atlas;
varying vec2 vUv;
varying float vOpacity;
void main() {
  vec4 texel = texture2D(atlas, vUv);
  gl_FragColor = vec4(texel.rgb, texel.a * vOpacity);
  #include <colorspace_fragment>
}
`;

interface Placed {
  version: number;
  /** u0, v0 (bottom), u1, v1 (top) in the atlas. */
  uv: [number, number, number, number];
}

const axis = new Vector3();

interface Shown {
  label: Label;
  world: Vector3;
  /** Position in the camera's space: x right, y up, looking down −z. */
  view: Vector3;
  /** World width and height. */
  size: [number, number];
  /** How far up to move it, in view-space units, so that it covers no other label. */
  shift: number;
}

/**
 * Sets `shift` so that no label covers one before it in `shown`: each, in turn, moves up or
 * down on screen (whichever way it is off the other's centre) past every placed label it
 * would come within CLEARANCE_PX of, so a label drifting against another is pushed along
 * smoothly and hops over only where the two centres pass; and never past the top or bottom
 * of the viewport. Screen lengths are CSS pixels; a label behind the camera is left alone.
 */
function moveApart(shown: readonly Shown[], camera: PerspectiveCamera, viewportHeight: number): void {
  const gap = CLEARANCE_PX;
  const tanHalfFov = Math.tan((camera.getEffectiveFOV() * Math.PI) / 360);
  const placed: { left: number; right: number; bottom: number; top: number }[] = [];
  for (const item of shown) {
    // View-space units per screen unit at the label's depth.
    const perUnit = (2 * tanHalfFov * -item.view.z) / viewportHeight;
    if (!(perUnit > 0)) continue;
    const halfWidth = item.size[0] / perUnit / 2;
    const halfHeight = item.size[1] / perUnit / 2;
    const x = item.view.x / perUnit;
    const y0 = item.view.y / perUnit;
    /** From `start`, past every placed label in the way, the way `towards` says (0: either). */
    const settle = (start: number, towards: number): number => {
      let y = start;
      let direction = towards;
      // At most one pass per placed label: each pass moves past at least one of them.
      for (let pass = 0; pass <= placed.length; pass++) {
        const blocking = placed.find(
          (p) =>
            x - halfWidth < p.right + gap &&
            x + halfWidth > p.left - gap &&
            y - halfHeight < p.top + gap &&
            y + halfHeight > p.bottom - gap,
        );
        if (!blocking) break;
        // The way it is already off centre, and the same way past every further one.
        direction ||= y >= (blocking.top + blocking.bottom) / 2 ? 1 : -1;
        y = direction > 0 ? blocking.top + gap + halfHeight : blocking.bottom - gap - halfHeight;
      }
      return y;
    };
    // Inside the viewport too: a label cut by its edge is no better than a covered one.
    const edge = viewportHeight / 2 - gap;
    let y = settle(y0, 0);
    if (y + halfHeight > edge) y = settle(Math.min(y0, edge - halfHeight), -1);
    else if (y - halfHeight < -edge) y = settle(Math.max(y0, halfHeight - edge), 1);
    placed.push({ left: x - halfWidth, right: x + halfWidth, bottom: y - halfHeight, top: y + halfHeight });
    item.shift = (y - y0) * perUnit;
  }
}

export class LabelBatch extends Mesh<InstancedBufferGeometry, ShaderMaterial> {
  private readonly atlas: HTMLCanvasElement;
  private readonly texture: CanvasTexture;
  private placed = new Map<Label, Placed>();
  private capacity = 0;

  constructor() {
    const atlas = document.createElement("canvas");
    const texture = new CanvasTexture(atlas);
    texture.colorSpace = SRGBColorSpace;
    texture.minFilter = LinearFilter;
    texture.generateMipmaps = false;
    super(
      new InstancedBufferGeometry(),
      new ShaderMaterial({
        uniforms: { atlas: { value: texture } },
        vertexShader: VERTEX,
        fragmentShader: FRAGMENT,
        transparent: true,
        depthTest: false,
        depthWrite: false,
      }),
    );
    this.atlas = atlas;
    this.texture = texture;
    this.renderOrder = 10;
    // The quads are placed in the shader: the geometry's own bounds say nothing.
    this.frustumCulled = false;
    this.visible = false;
  }

  /** How many labels the last render drew. */
  get labelsDrawn(): number {
    return this.visible ? this.geometry.instanceCount : 0;
  }

  /**
   * Lays out the labels of `scene` for a render from `camera` (scene.onBeforeRender). Given
   * the height of the viewport in CSS pixels, labels that would overlap on screen are moved
   * apart.
   */
  update(scene: Object3D, camera: Camera, viewportHeight?: number): void {
    const all: Label[] = [];
    scene.traverse((object) => {
      if (object instanceof Label) all.push(object);
    });
    if (
      all.length !== this.placed.size ||
      all.some((label) => this.placed.get(label)?.version !== label.version)
    )
      this.pack(all);
    const shown: Shown[] = [];
    scene.traverseVisible((object) => {
      if (!(object instanceof Label)) return;
      const m = object.matrixWorld.elements;
      const world = new Vector3(m[12], m[13], m[14]);
      shown.push({
        label: object,
        world,
        view: world.clone().applyMatrix4(camera.matrixWorldInverse),
        // The world scale, parents' included, as a Sprite's shader reads it off its model matrix.
        size: [axis.set(m[0], m[1], m[2]).length(), axis.set(m[4], m[5], m[6]).length()],
        shift: 0,
      });
    });
    if (viewportHeight && viewportHeight > 0 && camera instanceof PerspectiveCamera)
      moveApart(shown, camera, viewportHeight);
    // Far first (view-space z is more negative further away), as three.js sorts transparent objects.
    shown.sort((a, b) => a.view.z - b.view.z);
    this.visible = shown.length > 0;
    if (!this.visible) return;
    if (shown.length > this.capacity) this.grow(shown.length);
    const geometry = this.geometry;
    const centres = geometry.attributes.labelCentre as InstancedBufferAttribute;
    const sizes = geometry.attributes.labelSize as InstancedBufferAttribute;
    const uvs = geometry.attributes.labelUv as InstancedBufferAttribute;
    const opacities = geometry.attributes.labelOpacity as InstancedBufferAttribute;
    const shifts = geometry.attributes.labelShift as InstancedBufferAttribute;
    // Values are compared after rounding to float32: an unchanged frame (a split figure's
    // second view, mostly) uploads nothing.
    const write = (attribute: InstancedBufferAttribute, offset: number, value: number): void => {
      const array = attribute.array as Float32Array;
      const stored = Math.fround(value);
      if (array[offset] === stored) return;
      array[offset] = stored;
      attribute.needsUpdate = true;
    };
    shown.forEach(({ label, world, size, shift }, n) => {
      write(centres, 3 * n, world.x);
      write(centres, 3 * n + 1, world.y);
      write(centres, 3 * n + 2, world.z);
      write(sizes, 2 * n, size[0]);
      write(sizes, 2 * n + 1, size[1]);
      const uv = this.placed.get(label)?.uv ?? [0, 0, 0, 0];
      for (let k = 0; k < 4; k++) write(uvs, 4 * n + k, uv[k]);
      write(opacities, n, label.opacity);
      write(shifts, n, shift);
    });
    geometry.instanceCount = shown.length;
  }

  /** Copies every label's picture into the atlas, in rows, and notes where each one went. */
  private pack(labels: readonly Label[]): void {
    const spots: { label: Label; x: number; y: number }[] = [];
    let x = GAP_PX;
    let y = GAP_PX;
    let rowHeight = 0;
    let width = 1;
    for (const label of labels) {
      const { width: w, height: h } = label.canvas;
      if (x > GAP_PX && x + w + GAP_PX > ROW_PX) {
        x = GAP_PX;
        y += rowHeight + GAP_PX;
        rowHeight = 0;
      }
      spots.push({ label, x, y });
      x += w + GAP_PX;
      width = Math.max(width, x);
      rowHeight = Math.max(rowHeight, h);
    }
    const height = Math.max(1, y + rowHeight + GAP_PX);
    if (width !== this.atlas.width || height !== this.atlas.height) {
      // three.js allocates texture storage once; a new size needs a fresh upload.
      this.texture.dispose();
      this.atlas.width = width;
      this.atlas.height = height;
    }
    const context = this.atlas.getContext("2d");
    context?.clearRect(0, 0, width, height);
    this.placed = new Map();
    for (const { label, x: left, y: top } of spots) {
      const { width: w, height: h } = label.canvas;
      if (context && w > 0 && h > 0) context.drawImage(label.canvas, left, top);
      // The texture is flipped on upload (flipY): v runs from the canvas's bottom up.
      this.placed.set(label, {
        version: label.version,
        uv: [left / width, 1 - (top + h) / height, (left + w) / width, 1 - top / height],
      });
    }
    this.texture.needsUpdate = true;
  }

  private grow(needed: number): void {
    let capacity = Math.max(8, this.capacity);
    while (capacity < needed) capacity *= 2;
    const old = this.geometry;
    const quad = new PlaneGeometry(1, 1);
    const geometry = new InstancedBufferGeometry();
    geometry.index = quad.index;
    geometry.setAttribute("position", quad.attributes.position);
    geometry.setAttribute("uv", quad.attributes.uv);
    geometry.setAttribute("labelCentre", new InstancedBufferAttribute(new Float32Array(3 * capacity), 3));
    geometry.setAttribute("labelSize", new InstancedBufferAttribute(new Float32Array(2 * capacity), 2));
    geometry.setAttribute("labelUv", new InstancedBufferAttribute(new Float32Array(4 * capacity), 4));
    geometry.setAttribute("labelOpacity", new InstancedBufferAttribute(new Float32Array(capacity), 1));
    geometry.setAttribute("labelShift", new InstancedBufferAttribute(new Float32Array(capacity), 1));
    geometry.instanceCount = 0;
    this.geometry = geometry;
    this.capacity = capacity;
    old.dispose();
  }

  override dispose(): void {
    super.dispose();
    this.geometry.dispose();
    this.material.dispose();
    this.texture.dispose();
  }
}
