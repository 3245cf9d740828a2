// GET /api/models: the capability models this server runs (the contract's ModelPublic, §3 of
// the issue-19 wiring), typed by the generated schema: ``model_summary(model)`` plus what the
// browser's picker and editor need (gene names, wheel range, splits, angle values, which
// representations the model can use).

import { api as defaultApi, type Api, type Schemas } from "./client";

/** What a session, a tile or a discovery shows of its model (the legend's data). */
export type ModelSummary = Schemas["ModelSummary"];
/** Whether a representation can describe this model's runs, and why not. */
export type ModelRepresentation = Schemas["ModelRepresentation"];
export type ModelPublic = Schemas["ModelPublic"];
export type ModelsPublic = Schemas["ModelsPublic"];

// One request per page load; a failure is not kept, so the next screen asks again.
let modelsRequest: Promise<ModelsPublic> | null = null;

/** GET /api/models, fetched once. */
export function fetchModels(api: Api = defaultApi): Promise<ModelsPublic> {
  modelsRequest ??= api.models().catch((e: unknown) => {
    modelsRequest = null;
    throw e;
  });
  return modelsRequest;
}
