/**
 * Text in the 3D view that always faces the camera. Every coloured thing in a figure carries
 * one of these, because colour must never be the only cue (see palette.ts). The text sits on
 * a pill of the object's own colour, in black or white, whichever contrasts more, so even the
 * palette's yellow stays readable.
 *
 * A Label is an Object3D with a picture on a small canvas; it draws nothing itself. Its view's
 * LabelBatch (./label-batch.ts) draws every label of the scene in one draw call, at the
 * label's world position, as big as its scale (world units), always on top.
 */
import { Object3D } from "three";

const FONT_PX = 64;
const PADDING_PX = 18;
const FONT = `600 ${FONT_PX}px system-ui, -apple-system, "Segoe UI", Roboto, "Noto Sans", sans-serif`;

/**
 * Objects whose size is set in screen pixels rather than world units. The view tells them how
 * many world units one CSS pixel spans at the camera's target, on every resize and zoom, so
 * labels stay readable on a 320px phone and do not balloon on a wide screen.
 */
export interface PixelSized {
  setPixelScale(worldPerPixel: number): void;
}

export function isPixelSized(object: unknown): object is PixelSized {
  return typeof (object as Partial<PixelSized>).setPixelScale === "function";
}

/** Until the view measures itself: about right for a 600px-wide figure. */
export const DEFAULT_WORLD_PER_PIXEL = 0.012;

export interface LabelOptions {
  /** Background colour of the pill, `#rrggbb`. */
  colour: string;
  /** Height of the label in CSS pixels. */
  pixelHeight?: number;
  /** 0..1; faint labels for "before" objects. */
  opacity?: number;
  /**
   * "solid": text on a pill of the colour. "outline": dark text on white inside a ring of the
   * colour, for faint objects, whose label must stay readable although the object is pale.
   */
  style?: "solid" | "outline";
}

const INK = "#1b1f24";

/** WCAG relative luminance of `#rrggbb`. */
export function luminance(colour: string): number {
  const channel = (offset: number): number => {
    const c = Number.parseInt(colour.slice(offset, offset + 2), 16) / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * channel(1) + 0.7152 * channel(3) + 0.0722 * channel(5);
}

/** Black or white text, whichever has the higher contrast ratio on `colour`. */
export function textColourOn(colour: string): "#000000" | "#ffffff" {
  const l = luminance(colour);
  return (l + 0.05) / 0.05 >= 1.05 / (l + 0.05) ? "#000000" : "#ffffff";
}

export class Label extends Object3D implements PixelSized {
  /** The picture: the pill and its text, at FONT_PX. The batch copies it into its atlas. */
  readonly canvas: HTMLCanvasElement;
  /** 0..1, times the picture's own alpha. */
  readonly opacity: number;
  /** Goes up with every new picture, so the batch knows to copy it again. */
  version = 0;
  private readonly pixelHeight: number;
  private readonly colour: string;
  private readonly outline: boolean;
  private text = "";
  private worldPerPixel = DEFAULT_WORLD_PER_PIXEL;

  constructor(text: string, options: LabelOptions) {
    super();
    this.canvas = document.createElement("canvas");
    this.opacity = options.opacity ?? 1;
    this.pixelHeight = options.pixelHeight ?? 22;
    this.colour = options.colour;
    this.outline = options.style === "outline";
    this.setText(text);
  }

  get value(): string {
    return this.text;
  }

  setText(text: string): void {
    if (text === this.text) return;
    this.text = text;
    const context = this.canvas.getContext("2d");
    // Without a 2D canvas (tests, exotic browsers) the label keeps a sensible shape but no text.
    let textWidth = text.length * FONT_PX * 0.6;
    if (context) {
      context.font = FONT;
      textWidth = context.measureText(text).width;
    }
    const height = FONT_PX + 2 * PADDING_PX;
    const width = Math.max(height, Math.ceil(textWidth) + 2 * PADDING_PX);
    if (width !== this.canvas.width) this.canvas.width = width;
    if (height !== this.canvas.height) this.canvas.height = height;
    if (context) {
      context.clearRect(0, 0, width, height);
      context.font = FONT;
      const ring = this.outline ? 7 : 0;
      context.fillStyle = this.colour;
      context.beginPath();
      context.roundRect(1, 1, width - 2, height - 2, height / 2 - 1);
      context.fill();
      if (this.outline) {
        context.fillStyle = "#ffffff";
        context.beginPath();
        context.roundRect(
          1 + ring,
          1 + ring,
          width - 2 - 2 * ring,
          height - 2 - 2 * ring,
          height / 2 - 1 - ring,
        );
        context.fill();
      }
      context.fillStyle = this.outline ? INK : textColourOn(this.colour);
      context.textAlign = "center";
      context.textBaseline = "middle";
      context.fillText(text, width / 2, height / 2 + FONT_PX * 0.04);
    }
    this.version += 1;
    this.applyScale();
  }

  /** The label's size on screen in CSS pixels, `[width, height]`. */
  get pixelSize(): [number, number] {
    return [(this.pixelHeight * this.canvas.width) / this.canvas.height, this.pixelHeight];
  }

  setPixelScale(worldPerPixel: number): void {
    this.worldPerPixel = worldPerPixel;
    this.applyScale();
  }

  private applyScale(): void {
    const [width, height] = this.pixelSize;
    this.scale.set(width * this.worldPerPixel, height * this.worldPerPixel, 1);
  }
}
