// The typed REST client. Request and response types come from the generated schema.d.ts
// (npm run gen:api), never written by hand.

import type { components, paths } from "./schema";
import { errorDetail } from "../lib/format";

export type Schemas = components["schemas"];
export type SessionState = Schemas["SessionState"];
export type Tile = Schemas["Tile"];
export type Mode = Schemas["Mode"];
export type Genome = Schemas["SimulationCreate"]["genome"];
export type SessionEvent = Schemas["SessionEvent"];
export type TaxonomyPublic = Schemas["TaxonomyPublic"];
export type TaxonomyDetail = Schemas["TaxonomyDetail"];
export type DiscoveryPublic = Schemas["DiscoveryPublic"];
export type GalleryItem = Schemas["GalleryItem"];
export type SimulationPublic = Schemas["SimulationPublic"];
export type SimulationCreate = Schemas["SimulationCreate"];
export type HealthPublic = Schemas["HealthPublic"];
export type Progress = Schemas["Progress"];
export type SessionCreate =
  | Schemas["HilNsCreate"]
  | Schemas["ChemistryCreate"]
  | Schemas["HilRandCreate"]
  | Schemas["AutomatedCreate"]
  | Schemas["GuidedCreate"];
export type DiscoveryCreate = Schemas["TileDiscoveryCreate"] | Schemas["RunDiscoveryCreate"];
export type EventCreate = Schemas["EventCreate"];
export type ArchivePublic = Schemas["ArchivePublic"];
export type ArchiveEntryPublic = Schemas["ArchiveEntryPublic"];
export type TreeNode = Schemas["TreeNode"];
export type OptionsPublic = Schemas["OptionsPublic"];
export type RepresentationOption = Schemas["RepresentationOption"];
export type LimitsPublic = Schemas["LimitsPublic"];
export type DiscoveryUpdate = Schemas["DiscoveryUpdate"];
export type SweepTablePublic = Schemas["SweepTablePublic"];
export type SweepCellPublic = Schemas["SweepCellPublic"];
export type AuthPublic = Schemas["AuthPublic"];
export type StudyCreate = Schemas["StudyCreate"];
export type StudyPublic = Schemas["StudyPublic"];
export type ConditionPublic = Schemas["ConditionPublic"];
export type ParticipantPublic = Schemas["ParticipantPublic"];
export type ParticipantLink = Schemas["ParticipantLink"];
export type ParticipantState = Schemas["ParticipantState"];
export type ConditionState = Schemas["ConditionState"];
export type BudgetUse = Schemas["BudgetUse"];
export type QuestionnairePublic = Schemas["QuestionnairePublic"];
export type StudyResults = Schemas["StudyResults"];
export type ConditionResults = Schemas["ConditionResults"];
export type Stat = Schemas["Stat"];

type Method = "get" | "post" | "patch" | "delete";
type Json<R> = R extends { content: { "application/json": infer T } } ? T : void;
/** The JSON body of the success response (200, 201 or 204) of an operation. */
type Ok<Op> = Op extends { responses: infer Rs }
  ? Rs extends { 200: infer R }
    ? Json<R>
    : Rs extends { 201: infer R }
      ? Json<R>
      : void
  : never;
type Body<Op> = Op extends { requestBody: { content: { "application/json": infer B } } } ? B : never;
type OpOf<P extends keyof paths, M extends Method> = paths[P][M];

/** An error the server (or the network) gave; ``message`` is a sentence a person can act on. */
export class ApiError extends Error {
  constructor(
    message: string,
    readonly status: number,
    readonly path: string,
  ) {
    super(message);
    this.name = "ApiError";
  }
}

export type FetchLike = (input: string, init?: RequestInit) => Promise<Response>;

/** Fill ``{name}`` placeholders of an OpenAPI path. */
export function fillPath(template: string, params: Record<string, string | number> = {}): string {
  return template.replace(/\{(\w+)\}/g, (_, name: string) => {
    if (!(name in params)) throw new Error(`path ${template} needs ${name}`);
    return encodeURIComponent(String(params[name]));
  });
}

export class Api {
  constructor(private readonly fetcher: FetchLike = (i, init) => fetch(i, init)) {}

  /** One typed call: ``call("/api/sessions/{session_id}", "get", {session_id: 3})``. */
  async call<P extends keyof paths, M extends Method & keyof paths[P]>(
    template: P,
    method: M,
    params: Record<string, string | number> = {},
    body?: Body<OpOf<P, M>>,
    query?: Record<string, string>,
  ): Promise<Ok<OpOf<P, M>>> {
    let path = fillPath(template as string, params);
    if (query) path += `?${new URLSearchParams(query).toString()}`;
    return (await this.raw(path, method.toUpperCase(), body)) as Ok<OpOf<P, M>>;
  }

  /** An untyped call for routes the schema does not (yet) have; same errors. */
  async raw(path: string, method = "GET", body?: unknown): Promise<unknown> {
    let res: Response;
    try {
      res = await this.fetcher(path, {
        method,
        headers: body === undefined ? {} : { "content-type": "application/json" },
        body: body === undefined ? undefined : JSON.stringify(body),
      });
    } catch (e) {
      throw new ApiError(`Cannot reach the server (${method} ${path}): ${(e as Error).message}`, 0, path);
    }
    const text = await res.text();
    let data: unknown = undefined;
    if (text) {
      try {
        data = JSON.parse(text);
      } catch {
        data = text;
      }
    }
    if (!res.ok) {
      const fallback = typeof data === "string" && data.length < 300 ? data : `${res.status} ${res.statusText}`;
      throw new ApiError(errorDetail(res.status, data, fallback), res.status, path);
    }
    return data;
  }

  health() {
    return this.call("/api/health", "get");
  }
  options() {
    return this.call("/api/options", "get");
  }
  gallery() {
    return this.call("/api/gallery", "get");
  }
  simulate(body: SimulationCreate) {
    return this.call("/api/simulations", "post", {}, body);
  }
  taxonomies() {
    return this.call("/api/taxonomies", "get");
  }
  taxonomy(id: number) {
    return this.call("/api/taxonomies/{taxonomy_id}", "get", { taxonomy_id: id });
  }
  createTaxonomy(name: string) {
    return this.call("/api/taxonomies", "post", {}, { name });
  }
  addLabel(taxonomyId: number, label: string) {
    return this.call("/api/taxonomies/{taxonomy_id}/labels", "post", { taxonomy_id: taxonomyId }, { label });
  }
  renameLabel(taxonomyId: number, label: string, name: string) {
    return this.call("/api/taxonomies/{taxonomy_id}/labels/{label}", "patch", { taxonomy_id: taxonomyId, label }, { name });
  }
  deleteLabel(taxonomyId: number, label: string) {
    return this.call("/api/taxonomies/{taxonomy_id}/labels/{label}", "delete", { taxonomy_id: taxonomyId, label });
  }
  mergeLabels(taxonomyId: number, sources: string[], into: string) {
    return this.call("/api/taxonomies/{taxonomy_id}/labels/merge", "post", { taxonomy_id: taxonomyId }, { sources, into });
  }
  saveDiscovery(taxonomyId: number, body: DiscoveryCreate) {
    return this.call("/api/taxonomies/{taxonomy_id}/discoveries", "post", { taxonomy_id: taxonomyId }, body);
  }
  updateDiscovery(id: number, body: DiscoveryUpdate) {
    return this.call("/api/discoveries/{discovery_id}", "patch", { discovery_id: id }, body);
  }
  deleteDiscovery(id: number) {
    return this.call("/api/discoveries/{discovery_id}", "delete", { discovery_id: id });
  }
  sessions() {
    return this.call("/api/sessions", "get");
  }
  /** The paper's Table I from the automated sweep's sessions (empty cells without a sweep). */
  automatedTable() {
    return this.call("/api/experiments/automated/table", "get");
  }
  session(id: number) {
    return this.call("/api/sessions/{session_id}", "get", { session_id: id });
  }
  createSession(body: SessionCreate) {
    return this.call("/api/sessions", "post", {}, body);
  }
  advance(id: number, selected: number[]) {
    return this.call("/api/sessions/{session_id}/advance", "post", { session_id: id }, { selected });
  }
  back(id: number) {
    return this.call("/api/sessions/{session_id}/back", "post", { session_id: id });
  }
  skip(id: number) {
    return this.call("/api/sessions/{session_id}/skip", "post", { session_id: id });
  }
  next(id: number) {
    return this.call("/api/sessions/{session_id}/next", "post", { session_id: id });
  }
  /** Automated with learn_from_labels: cluster again in the metric learned from the labels. */
  recluster(id: number) {
    return this.call("/api/sessions/{session_id}/recluster", "post", { session_id: id });
  }
  /** Run a failed session again (its ``error`` said why it stopped). */
  retry(id: number) {
    return this.call("/api/sessions/{session_id}/retry", "post", { session_id: id });
  }
  /** Log a decision made here: a generation shown (tile null), a tile selected or deselected. */
  logEvent(id: number, body: EventCreate) {
    return this.call("/api/sessions/{session_id}/events", "post", { session_id: id }, body);
  }
  /** Swarm Chemistry: show any node of the tree (``generation`` is a node id). */
  goto(id: number, generation: number) {
    return this.call("/api/sessions/{session_id}/goto", "post", { session_id: id }, { generation });
  }
  /** Swarm Chemistry: every generation ever made, in id order. */
  tree(id: number) {
    return this.call("/api/sessions/{session_id}/tree", "get", { session_id: id });
  }
  /** HIL-NS / automated: the archive behind the behaviour map (at most ``max`` entries). */
  archive(id: number, max?: number) {
    return this.call("/api/sessions/{session_id}/archive", "get", { session_id: id }, undefined, max === undefined ? undefined : { max: String(max) });
  }
  // --- who am I; logging in keeps the token in an HttpOnly cookie ---------------------------
  auth() {
    return this.call("/api/auth", "get");
  }
  login(token: string) {
    return this.call("/api/login", "post", {}, { token });
  }
  logout() {
    return this.call("/api/logout", "post");
  }
  // --- a participant's own study ------------------------------------------------------------
  me() {
    return this.call("/api/me", "get");
  }
  begin() {
    return this.call("/api/me/begin", "post");
  }
  finish() {
    return this.call("/api/me/finish", "post");
  }
  answer(answers: Record<string, number | string>) {
    return this.call("/api/me/answers", "post", {}, { answers });
  }
  // --- studies (the researcher) -------------------------------------------------------------
  studies() {
    return this.call("/api/studies", "get");
  }
  study(id: number) {
    return this.call("/api/studies/{study_id}", "get", { study_id: id });
  }
  createStudy(body: StudyCreate) {
    return this.call("/api/studies", "post", {}, body);
  }
  participants(studyId: number) {
    return this.call("/api/studies/{study_id}/participants", "get", { study_id: studyId });
  }
  addParticipants(studyId: number, count: number) {
    return this.call("/api/studies/{study_id}/participants", "post", { study_id: studyId }, { count });
  }
  revoke(studyId: number, participantId: number) {
    return this.call("/api/studies/{study_id}/participants/{participant_id}/revoke", "post", { study_id: studyId, participant_id: participantId });
  }
  newLink(studyId: number, participantId: number) {
    return this.call("/api/studies/{study_id}/participants/{participant_id}/link", "post", { study_id: studyId, participant_id: participantId });
  }
  results(studyId: number) {
    return this.call("/api/studies/{study_id}/results", "get", { study_id: studyId });
  }
  /** The URL of a study export (the browser downloads it; the cookie carries the token). */
  studyExportUrl(studyId: number, format: "json" | "csv" | "answers-csv"): string {
    return `${fillPath("/api/studies/{study_id}/export", { study_id: studyId })}?format=${format}`;
  }
  /** The URL of a taxonomy export (the browser downloads it). */
  exportUrl(taxonomyId: number, format: "json" | "csv"): string {
    return `${fillPath("/api/taxonomies/{taxonomy_id}/export", { taxonomy_id: taxonomyId })}?format=${format}`;
  }
}

export const api = new Api();
