// GET /api/models: the capability models this server runs (the contract's ModelPublic, §3 of
// the issue-19 wiring). Written by hand until the route is in the generated schema; the shapes
// are resolve.model_summary(model) plus what the browser's picker and editor need.

import { errorDetail } from "../lib/format";
import { ApiError } from "./client";

/** What a session, a tile or a discovery shows of its model (the legend's data). */
export interface ModelSummary {
  name: string;
  /** The model is a named preset (else a user's JSON model). */
  preset: boolean;
  digest: string;
  n_types: number;
  n_agents: number;
  genome_length: number;
  n_sensors: number;
  /** ``[M]`` "A", "B", ... */
  type_letters: string[];
  /** ``[M]`` ``#rrggbb``, type 0 first. */
  type_colours: string[];
}

/** Whether a representation can describe this model's runs, and why not. */
export interface ModelRepresentation {
  name: string;
  available: boolean;
  reason?: string | null;
}

export interface ModelPublic extends ModelSummary {
  /** One line for people. */
  title: string;
  /** ``model.to_json()``. */
  definition: Record<string, unknown>;
  /** ``[L]`` gene names, the layout's order. */
  gene_names: string[];
  /** ``[min, max]`` of a wheel speed. */
  wheel_range: number[];
  /** The count splits of the search domain, each ``[M]`` whole counts adding up to N. */
  splits: number[][];
  /** The values an angle gene may take (radians); empty without angle genes. */
  angle_values: number[];
  representations: ModelRepresentation[];
}

export interface ModelsPublic {
  default: string;
  models: ModelPublic[];
}

// One request per page load; a failure is not kept, so the next screen asks again.
let modelsRequest: Promise<ModelsPublic> | null = null;

/** GET /api/models, fetched once. */
export function fetchModels(fetcher: typeof fetch = fetch): Promise<ModelsPublic> {
  modelsRequest ??= getModels(fetcher).catch((e: unknown) => {
    modelsRequest = null;
    throw e;
  });
  return modelsRequest;
}

async function getModels(fetcher: typeof fetch): Promise<ModelsPublic> {
  const what = "GET /api/models";
  let response: Response;
  try {
    response = await fetcher("/api/models", { credentials: "same-origin" });
  } catch (e) {
    throw new ApiError(`Cannot reach the server (${what}): ${(e as Error).message}`, 0, what);
  }
  const body: unknown = await response.json().catch(() => null);
  if (!response.ok) throw new ApiError(errorDetail(response.status, body, `${response.status} ${response.statusText}`), response.status, what);
  const models = body && typeof body === "object" ? (body as { models?: unknown }).models : undefined;
  if (!Array.isArray(models)) throw new ApiError("the server lists no capability models (GET /api/models answered no list)", response.status, what);
  return body as ModelsPublic;
}
