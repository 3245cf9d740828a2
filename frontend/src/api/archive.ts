// A session's archive for the behaviour map: GET /api/sessions/{id}/archive (HIL-NS: every
// evaluated genome of the finished generations; automated: the clustered archive).

import type { Api, ArchiveEntryPublic, ArchivePublic } from "./client";

export type ArchiveEntry = ArchiveEntryPublic;
export type Archive = ArchivePublic;

/** The most points the map asks for; the server keeps the shown tiles and spaces the rest. */
export const MAP_MAX_POINTS = 5000;

export function fetchArchive(api: Api, sessionId: number, max = MAP_MAX_POINTS): Promise<Archive> {
  return api.archive(sessionId, max);
}

/** "5000 behaviours" or "2000 of 7300 behaviours (evenly sampled)". */
export function archiveNote(archive: Archive): string {
  return archive.sampled ? `Showing ${archive.entries.length} of ${archive.total}, evenly sampled.` : "";
}
