// A session's archive for the behaviour map. The backend has no archive route yet
// (requested: GET /api/sessions/{id}/archive); until it answers, the map is built from the
// generations this browser has seen, projected in genome space.

import { ApiError, type Api, type TilePublic } from "./client";

export interface ArchiveEntry {
  generation: number;
  genome: number[];
  seed: number;
  /** Behaviour vector (archive route) or the genome itself (fallback). */
  vector: number[];
  novelty: number | null;
  cluster: number | null;
  gif_url?: string;
  tile?: number;
}

export interface Archive {
  /** "behaviour" when the vectors are behaviour vectors, "genome" for the fallback. */
  space: "behaviour" | "genome";
  representation: string | null;
  entries: ArchiveEntry[];
}

/** The server's archive, or null when the route does not exist on this server. */
export async function fetchArchive(api: Api, sessionId: number): Promise<Archive | null> {
  try {
    const data = (await api.raw(`/api/sessions/${sessionId}/archive`)) as {
      representation?: string;
      entries?: Partial<ArchiveEntry>[];
    };
    const entries = (data.entries ?? []).map((e) => ({
      generation: e.generation ?? 0,
      genome: e.genome ?? [],
      seed: e.seed ?? 0,
      vector: e.vector ?? e.genome ?? [],
      novelty: e.novelty ?? null,
      cluster: e.cluster ?? null,
      gif_url: e.gif_url,
    }));
    return { space: "behaviour", representation: data.representation ?? null, entries };
  } catch (e) {
    if (e instanceof ApiError && (e.status === 404 || e.status === 405) && /no API route|Not Found/i.test(e.message)) return null;
    throw e;
  }
}

/** Tiles seen per generation, kept in localStorage so a reload keeps the map. */
export class SeenTiles {
  private readonly byGen = new Map<number, TilePublic[]>();

  constructor(private readonly key: string) {
    try {
      const raw = JSON.parse(localStorage.getItem(key) ?? "{}") as Record<string, TilePublic[]>;
      for (const [g, tiles] of Object.entries(raw)) this.byGen.set(Number(g), tiles);
    } catch {
      /* a corrupt entry is dropped */
    }
  }

  add(generation: number, tiles: TilePublic[]): boolean {
    if (this.byGen.has(generation)) return false;
    this.byGen.set(generation, tiles);
    localStorage.setItem(this.key, JSON.stringify(Object.fromEntries(this.byGen)));
    return true;
  }

  archive(clusterOf?: (t: TilePublic) => number | null): Archive {
    const entries: ArchiveEntry[] = [];
    for (const [generation, tiles] of [...this.byGen.entries()].sort((a, b) => a[0] - b[0])) {
      for (const t of tiles) {
        entries.push({ generation, genome: t.genome, seed: t.seed, vector: t.genome, novelty: t.score ?? null, cluster: clusterOf?.(t) ?? null, gif_url: t.gif_url, tile: t.tile });
      }
    }
    return { space: "genome", representation: null, entries };
  }
}
