// The REST client: openapi-fetch typed by the generated schema.d.ts (npm run gen:api), so every
// path, parameter, request body and response type is the OpenAPI document's. This file only
// names the calls the screens make and turns a failure into an ApiError a person can act on
// (the login is an HttpOnly cookie the browser sends by itself).

import createClient from "openapi-fetch";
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
export type ModelGalleryPublic = Schemas["ModelGalleryPublic"];
export type ModelGalleryItem = Schemas["ModelGalleryItem"];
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
export type LineageStep = Schemas["LineageStep"];
export type TaxonomyImport = Schemas["TaxonomyImport"];
export type DiscoveryFile = Schemas["DiscoveryFile"];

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

export type FetchLike = (input: Request) => Promise<Response>;

/** What every openapi-fetch call answers. */
interface Answer<D> {
  data?: D;
  error?: unknown;
  response: Response;
}

/** Fill ``{name}`` placeholders of an OpenAPI path. */
export function fillPath(template: string, params: Record<string, string | number> = {}): string {
  return template.replace(/\{(\w+)\}/g, (_, name: string) => {
    if (!(name in params)) throw new Error(`path ${template} needs ${name}`);
    return encodeURIComponent(String(params[name]));
  });
}

/** The success body of ``pending``, or an ApiError naming what went wrong. */
export async function ok<D>(what: string, pending: Promise<Answer<D>>): Promise<D> {
  let answer: Answer<D>;
  try {
    answer = await pending;
  } catch (e) {
    throw new ApiError(`Cannot reach the server (${what}): ${(e as Error).message}`, 0, what);
  }
  const { response, error } = answer;
  if (!response.ok) {
    const fallback = typeof error === "string" && error && error.length < 300 ? error : `${response.status} ${response.statusText}`;
    throw new ApiError(errorDetail(response.status, error, fallback), response.status, what);
  }
  return answer.data as D;
}


export class Api {
  private readonly client: ReturnType<typeof createClient<paths>>;

  constructor(fetcher?: FetchLike) {
    // a relative base: the app and the API share one origin
    this.client = createClient<paths>({ baseUrl: typeof location === "undefined" ? "http://localhost" : location.origin, fetch: fetcher });
  }

  health() {
    return ok("GET /api/health", this.client.GET("/api/health"));
  }
  options() {
    return ok("GET /api/options", this.client.GET("/api/options"));
  }
  /** The capability models this server runs, the default first. */
  models() {
    return ok("GET /api/models", this.client.GET("/api/models"));
  }
  gallery() {
    // without ``model`` the answer is always the paper's list
    return ok("GET /api/gallery", this.client.GET("/api/gallery")) as Promise<GalleryItem[]>;
  }
  modelGallery(model: string) {
    const query = { params: { query: { model } } };
    return ok("GET /api/gallery", this.client.GET("/api/gallery", query)) as Promise<ModelGalleryPublic>;
  }
  simulate(body: SimulationCreate) {
    return ok("POST /api/simulations", this.client.POST("/api/simulations", { body }));
  }
  taxonomies() {
    return ok("GET /api/taxonomies", this.client.GET("/api/taxonomies"));
  }
  taxonomy(taxonomyId: number) {
    return ok(`GET /api/taxonomies/${taxonomyId}`, this.client.GET("/api/taxonomies/{taxonomy_id}", { params: { path: { taxonomy_id: taxonomyId } } }));
  }
  createTaxonomy(name: string) {
    return ok("POST /api/taxonomies", this.client.POST("/api/taxonomies", { body: { name } }));
  }
  addLabel(taxonomyId: number, label: string) {
    return ok(`POST /api/taxonomies/${taxonomyId}/labels`, this.client.POST("/api/taxonomies/{taxonomy_id}/labels", { params: { path: { taxonomy_id: taxonomyId } }, body: { label } }));
  }
  renameLabel(taxonomyId: number, label: string, name: string) {
    const path = { taxonomy_id: taxonomyId, label };
    return ok(`PATCH /api/taxonomies/${taxonomyId}/labels/${label}`, this.client.PATCH("/api/taxonomies/{taxonomy_id}/labels/{label}", { params: { path }, body: { name } }));
  }
  deleteLabel(taxonomyId: number, label: string) {
    const path = { taxonomy_id: taxonomyId, label };
    return ok(`DELETE /api/taxonomies/${taxonomyId}/labels/${label}`, this.client.DELETE("/api/taxonomies/{taxonomy_id}/labels/{label}", { params: { path } }));
  }
  mergeLabels(taxonomyId: number, sources: string[], into: string) {
    return ok(`POST /api/taxonomies/${taxonomyId}/labels/merge`, this.client.POST("/api/taxonomies/{taxonomy_id}/labels/merge", { params: { path: { taxonomy_id: taxonomyId } }, body: { sources, into } }));
  }
  saveDiscovery(taxonomyId: number, body: DiscoveryCreate) {
    return ok(`POST /api/taxonomies/${taxonomyId}/discoveries`, this.client.POST("/api/taxonomies/{taxonomy_id}/discoveries", { params: { path: { taxonomy_id: taxonomyId } }, body }));
  }
  updateDiscovery(discoveryId: number, body: DiscoveryUpdate) {
    return ok(`PATCH /api/discoveries/${discoveryId}`, this.client.PATCH("/api/discoveries/{discovery_id}", { params: { path: { discovery_id: discoveryId } }, body }));
  }
  deleteDiscovery(discoveryId: number) {
    return ok(`DELETE /api/discoveries/${discoveryId}`, this.client.DELETE("/api/discoveries/{discovery_id}", { params: { path: { discovery_id: discoveryId } } }));
  }
  sessions() {
    return ok("GET /api/sessions", this.client.GET("/api/sessions"));
  }
  /** The paper's Table I from the automated sweep's sessions (empty cells without a sweep). */
  automatedTable() {
    return ok("GET /api/experiments/automated/table", this.client.GET("/api/experiments/automated/table"));
  }
  session(sessionId: number) {
    return ok(`GET /api/sessions/${sessionId}`, this.client.GET("/api/sessions/{session_id}", { params: { path: { session_id: sessionId } } }));
  }
  createSession(body: SessionCreate) {
    return ok("POST /api/sessions", this.client.POST("/api/sessions", { body }));
  }
  advance(sessionId: number, selected: number[]) {
    return ok(`POST /api/sessions/${sessionId}/advance`, this.client.POST("/api/sessions/{session_id}/advance", { params: { path: { session_id: sessionId } }, body: { selected } }));
  }
  back(sessionId: number) {
    return ok(`POST /api/sessions/${sessionId}/back`, this.client.POST("/api/sessions/{session_id}/back", { params: { path: { session_id: sessionId } } }));
  }
  skip(sessionId: number) {
    return ok(`POST /api/sessions/${sessionId}/skip`, this.client.POST("/api/sessions/{session_id}/skip", { params: { path: { session_id: sessionId } } }));
  }
  next(sessionId: number) {
    return ok(`POST /api/sessions/${sessionId}/next`, this.client.POST("/api/sessions/{session_id}/next", { params: { path: { session_id: sessionId } } }));
  }
  /** Guided: "more like this": the next round looks near ``tile`` of the latest round. */
  more(sessionId: number, tile: number) {
    return ok(`POST /api/sessions/${sessionId}/more`, this.client.POST("/api/sessions/{session_id}/more", { params: { path: { session_id: sessionId } }, body: { tile } }));
  }
  /** Automated with learn_from_labels: cluster again in the metric learned from the labels. */
  recluster(sessionId: number) {
    return ok(`POST /api/sessions/${sessionId}/recluster`, this.client.POST("/api/sessions/{session_id}/recluster", { params: { path: { session_id: sessionId } } }));
  }
  /** Run a failed session again (its ``error`` said why it stopped). */
  retry(sessionId: number) {
    return ok(`POST /api/sessions/${sessionId}/retry`, this.client.POST("/api/sessions/{session_id}/retry", { params: { path: { session_id: sessionId } } }));
  }
  /** Log a decision made here: a generation shown (tile null), a tile selected or deselected. */
  logEvent(sessionId: number, body: EventCreate) {
    return ok(`POST /api/sessions/${sessionId}/events`, this.client.POST("/api/sessions/{session_id}/events", { params: { path: { session_id: sessionId } }, body }));
  }
  /** Swarm Chemistry: show any node of the tree (``generation`` is a node id). */
  goto(sessionId: number, generation: number) {
    return ok(`POST /api/sessions/${sessionId}/goto`, this.client.POST("/api/sessions/{session_id}/goto", { params: { path: { session_id: sessionId } }, body: { generation } }));
  }
  /** Swarm Chemistry: every generation ever made, in id order. */
  tree(sessionId: number) {
    return ok(`GET /api/sessions/${sessionId}/tree`, this.client.GET("/api/sessions/{session_id}/tree", { params: { path: { session_id: sessionId } } }));
  }
  /** HIL-NS / automated: the archive behind the behaviour map (at most ``max`` entries). */
  archive(sessionId: number, max?: number) {
    return ok(`GET /api/sessions/${sessionId}/archive`, this.client.GET("/api/sessions/{session_id}/archive", { params: { path: { session_id: sessionId }, query: max === undefined ? {} : { max } } }));
  }
  // --- who am I; logging in keeps the token in an HttpOnly cookie ---------------------------
  auth() {
    return ok("GET /api/auth", this.client.GET("/api/auth"));
  }
  login(token: string) {
    return ok("POST /api/login", this.client.POST("/api/login", { body: { token } }));
  }
  logout() {
    return ok("POST /api/logout", this.client.POST("/api/logout"));
  }
  // --- a participant's own study ------------------------------------------------------------
  me() {
    return ok("GET /api/me", this.client.GET("/api/me"));
  }
  begin() {
    return ok("POST /api/me/begin", this.client.POST("/api/me/begin"));
  }
  finish() {
    return ok("POST /api/me/finish", this.client.POST("/api/me/finish"));
  }
  answer(answers: Record<string, number | string>) {
    return ok("POST /api/me/answers", this.client.POST("/api/me/answers", { body: { answers } }));
  }
  // --- studies (the researcher) -------------------------------------------------------------
  studies() {
    return ok("GET /api/studies", this.client.GET("/api/studies"));
  }
  study(studyId: number) {
    return ok(`GET /api/studies/${studyId}`, this.client.GET("/api/studies/{study_id}", { params: { path: { study_id: studyId } } }));
  }
  createStudy(body: StudyCreate) {
    return ok("POST /api/studies", this.client.POST("/api/studies", { body }));
  }
  participants(studyId: number) {
    return ok(`GET /api/studies/${studyId}/participants`, this.client.GET("/api/studies/{study_id}/participants", { params: { path: { study_id: studyId } } }));
  }
  addParticipants(studyId: number, count: number) {
    return ok(`POST /api/studies/${studyId}/participants`, this.client.POST("/api/studies/{study_id}/participants", { params: { path: { study_id: studyId } }, body: { count } }));
  }
  revoke(studyId: number, participantId: number) {
    const path = { study_id: studyId, participant_id: participantId };
    return ok(`POST /api/studies/${studyId}/participants/${participantId}/revoke`, this.client.POST("/api/studies/{study_id}/participants/{participant_id}/revoke", { params: { path } }));
  }
  newLink(studyId: number, participantId: number) {
    const path = { study_id: studyId, participant_id: participantId };
    return ok(`POST /api/studies/${studyId}/participants/${participantId}/link`, this.client.POST("/api/studies/{study_id}/participants/{participant_id}/link", { params: { path } }));
  }
  results(studyId: number) {
    return ok(`GET /api/studies/${studyId}/results`, this.client.GET("/api/studies/{study_id}/results", { params: { path: { study_id: studyId } } }));
  }
  /** The URL of a study export (the browser downloads it; the cookie carries the token). */
  studyExportUrl(studyId: number, format: "json" | "csv" | "answers-csv"): string {
    return `${fillPath("/api/studies/{study_id}/export", { study_id: studyId })}?format=${format}`;
  }
  /** The URL of a taxonomy export (the browser downloads it). */
  exportUrl(taxonomyId: number, format: "json" | "csv"): string {
    return `${fillPath("/api/taxonomies/{taxonomy_id}/export", { taxonomy_id: taxonomyId })}?format=${format}`;
  }
  /** One discovery's file (another taxonomy can import it). */
  discoveryExportUrl(discoveryId: number): string {
    return fillPath("/api/discoveries/{discovery_id}/export", { discovery_id: discoveryId });
  }
  /** The taxonomy's static report folder as a zip; its links open ``linkBase``'s playground. */
  reportUrl(taxonomyId: number, linkBase: string): string {
    return `${fillPath("/api/taxonomies/{taxonomy_id}/report", { taxonomy_id: taxonomyId })}?${new URLSearchParams({ link_base: linkBase }).toString()}`;
  }
  importTaxonomy(body: TaxonomyImport) {
    return ok("POST /api/taxonomies/import", this.client.POST("/api/taxonomies/import", { body }));
  }
  importDiscovery(taxonomyId: number, body: DiscoveryFile) {
    return ok(`POST /api/taxonomies/${taxonomyId}/import`, this.client.POST("/api/taxonomies/{taxonomy_id}/import", { params: { path: { taxonomy_id: taxonomyId } }, body }));
  }
}

export const api = new Api();
