/**
 * Remembers every GPU-backed object a view made so `dispose()` can free them all, as in the
 * three.js manual ("Cleanup"): three.js never frees geometries, materials or textures by
 * itself, and a lesson that mounts and unmounts figures (language switch, embeds) would
 * otherwise leak GPU memory each time.
 */
import type { Material, Object3D, Texture } from "three";

interface Disposable {
  dispose(): void;
}

function isDisposable(value: unknown): value is Disposable {
  return typeof value === "object" && value !== null && typeof (value as Disposable).dispose === "function";
}

function isTexture(value: unknown): value is Texture {
  return typeof value === "object" && value !== null && (value as Texture).isTexture === true;
}

export class ResourceTracker {
  private readonly resources = new Set<Disposable>();

  /**
   * Tracks `resource` and returns it. An Object3D is walked: the geometry and material of it
   * and of every descendant, and every texture a material refers to (maps and uniforms).
   */
  track<T>(resource: T): T {
    if (Array.isArray(resource)) {
      for (const item of resource) this.track(item);
      return resource;
    }
    if (isDisposable(resource)) this.resources.add(resource);
    const object = resource as Partial<Object3D> & { geometry?: unknown; material?: unknown };
    if (object?.isObject3D) {
      this.track(object.geometry);
      this.track(object.material);
      for (const child of object.children ?? []) this.track(child);
    }
    if ((resource as Partial<Material>)?.isMaterial) this.trackTextures(resource as unknown as Material);
    return resource;
  }

  /** Frees `resource` now and forgets it (for a helper that replaces its own geometry). */
  release(resource: Disposable): void {
    this.resources.delete(resource);
    resource.dispose();
  }

  /** Frees everything tracked. Safe to call twice. */
  dispose(): void {
    for (const resource of this.resources) {
      // Object3Ds have no GPU memory of their own; some (helpers) have dispose() all the same.
      resource.dispose();
    }
    this.resources.clear();
  }

  get size(): number {
    return this.resources.size;
  }

  private trackTextures(material: Material): void {
    for (const value of Object.values(material)) {
      if (isTexture(value)) this.resources.add(value);
    }
    const uniforms = (material as { uniforms?: Record<string, { value: unknown }> }).uniforms;
    if (uniforms) {
      for (const { value } of Object.values(uniforms)) {
        if (isTexture(value)) this.resources.add(value);
      }
    }
  }
}
