// Pure merges of the session's pushed events into the session state the screen shows. The
// screens never copy an event's fields by hand: a field the backend adds to Progress (or to
// an event) arrives here without an edit.

import type { Progress, SessionEvent, SessionState } from "../api/client";

export type ProgressEvent = Extract<SessionEvent, { type: "progress" }>;

/** The Progress a progress event carries: every field of it but the event's own. */
export function progressOf(e: ProgressEvent): Progress {
  // Rest, not a list of names: a list is what dropped queue_position once.
  const { type: _type, session_id: _session, ...progress } = e;
  return progress;
}

/** The session state after event ``e`` (a new object when anything changed; ``s`` unchanged). */
export function applyEvent(s: SessionState, e: SessionEvent): SessionState {
  if (e.type === "progress") return { ...s, progress: progressOf(e) };
  if (e.type === "discoveries") return { ...s, discovery_count: e.discovery_count };
  return s;
}
