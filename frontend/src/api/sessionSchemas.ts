// The create-request schema of every mode, from the OpenAPI document (vite.config.ts puts
// them in the build; `npm run gen:api` regenerates the document from the backend).

/** One property of a create-request schema, as OpenAPI (JSON Schema) states it. */
export interface PropertySchema {
  type?: string;
  enum?: readonly string[];
  const?: string;
  minimum?: number;
  maximum?: number;
  default?: unknown;
  title?: string;
  description?: string;
  anyOf?: readonly PropertySchema[];
}

export interface CreateSchema {
  title?: string;
  properties: Record<string, PropertySchema>;
  required?: readonly string[];
}

declare const __SESSION_CREATE_SCHEMAS__: Record<string, CreateSchema>;

/** mode -> its create-request schema (HilNsCreate, …). */
export const SESSION_CREATE_SCHEMAS: Readonly<Record<string, CreateSchema>> = __SESSION_CREATE_SCHEMAS__;

/** A nullable property's non-null branch (``anyOf: [{type: integer, …}, {type: null}]``). */
export function nonNull(p: PropertySchema): PropertySchema {
  const branch = p.anyOf?.find((b) => b.type !== "null");
  return branch ? { ...branch, default: p.default, title: p.title, description: p.description ?? branch.description } : p;
}
