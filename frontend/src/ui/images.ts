// GIF preloading. Render URLs are content-addressed and immutable, so a loaded image is kept
// (decoded) for the life of the page and the next generation is loaded before it is swapped in.

const loaded = new Map<string, Promise<HTMLImageElement>>();
const MAX_KEPT = 400;

/** Load and decode ``url`` once; later calls share the same promise. */
export function preload(url: string): Promise<HTMLImageElement> {
  let p = loaded.get(url);
  if (!p) {
    p = new Promise<HTMLImageElement>((resolve, reject) => {
      const img = new Image();
      img.decoding = "async";
      img.onload = () => resolve(img);
      img.onerror = () => reject(new Error(`could not load ${url}`));
      img.src = url;
    });
    p.catch(() => loaded.delete(url));
    loaded.set(url, p);
    if (loaded.size > MAX_KEPT) loaded.delete(loaded.keys().next().value as string);
  }
  return p;
}

export function isLoaded(url: string): boolean {
  return loaded.has(url);
}

export interface PreloadReport {
  loaded: number;
  failed: string[];
  timedOut: boolean;
}

/**
 * Preload every URL; resolves when all have loaded or failed, or after ``timeoutMs``
 * (so a slow render never blocks the screen for long). ``onEach`` reports progress.
 */
export function preloadAll(
  urls: readonly string[],
  timeoutMs = 15000,
  onEach?: (done: number, total: number) => void,
): Promise<PreloadReport> {
  return new Promise((resolve) => {
    let done = 0;
    let ok = 0;
    const failed: string[] = [];
    let settled = false;
    const timer = window.setTimeout(() => {
      settled = true;
      resolve({ loaded: ok, failed, timedOut: true });
    }, timeoutMs);
    if (!urls.length) {
      window.clearTimeout(timer);
      resolve({ loaded: 0, failed, timedOut: false });
      return;
    }
    for (const url of urls) {
      preload(url)
        .then(() => ok++)
        .catch(() => failed.push(url))
        .finally(() => {
          done++;
          onEach?.(done, urls.length);
          if (done === urls.length && !settled) {
            settled = true;
            window.clearTimeout(timer);
            resolve({ loaded: ok, failed, timedOut: false });
          }
        });
    }
  });
}
