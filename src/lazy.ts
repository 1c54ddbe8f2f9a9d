/**
 * Code loaded on first need (the quaternion reader, the error sentences): imported once and
 * kept, so that later uses are synchronous. A failed load is forgotten, so the next need asks
 * again; browsers may answer that from their record of the failed fetch, which is why the
 * messages for a failed load say to reload the page.
 */
export interface Lazy<T> {
  /** What was loaded, once it is here. */
  readonly value: T | undefined;
  /** Loads it once; rejects, with whatever `failure` makes, when the import fails. */
  load(): Promise<T>;
}

export function lazy<T>(load: () => Promise<T>, failure: () => Error): Lazy<T> {
  let value: T | undefined;
  let loading: Promise<T> | undefined;
  return {
    get value() {
      return value;
    },
    load() {
      loading ??= load().then(
        (loaded) => {
          value = loaded;
          return loaded;
        },
        () => {
          loading = undefined;
          throw failure();
        },
      );
      return loading;
    },
  };
}
