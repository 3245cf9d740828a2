import { describe, expect, it } from "vitest";
import { Api, ApiError } from "./client";

/** An Api whose requests are answered by ``answer`` (and recorded in ``seen``). */
function fake(answer: (r: Request) => Response | Promise<Response>): { api: Api; seen: Request[] } {
  const seen: Request[] = [];
  const api = new Api(async (r) => {
    seen.push(r);
    return answer(r);
  });
  return { api, seen };
}

const json = (body: unknown, status = 200) => new Response(JSON.stringify(body), { status, headers: { "content-type": "application/json" } });

describe("Api (openapi-fetch)", () => {
  it("fills the path, serialises the query and the body, and answers the data", async () => {
    const { api, seen } = fake(() => json({ total: 0, entries: [] }));
    await expect(api.archive(3, 500)).resolves.toEqual({ total: 0, entries: [] });
    expect(new URL(seen[0].url).pathname + new URL(seen[0].url).search).toBe("/api/sessions/3/archive?max=500");
    await api.advance(3, [1, 4]);
    expect(seen[1].method).toBe("POST");
    expect(await seen[1].json()).toEqual({ selected: [1, 4] });
    await api.more(3, 6);
    expect([seen[2].method, new URL(seen[2].url).pathname, await seen[2].json()]).toEqual(["POST", "/api/sessions/3/more", { tile: 6 }]);
  });

  it("turns the server's detail into an ApiError with the status", async () => {
    const { api } = fake(() => json({ detail: "population must be between 2 and 1000" }, 422));
    const err = await api.session(9).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(ApiError);
    expect(err).toMatchObject({ status: 422, message: "population must be between 2 and 1000", path: "GET /api/sessions/9" });
  });

  it("joins a validation error's messages", async () => {
    const { api } = fake(() => json({ detail: [{ msg: "steps: greater than or equal to 1" }, { msg: "seed: not a number" }] }, 422));
    await expect(api.simulate({} as never)).rejects.toThrow("steps: greater than or equal to 1; seed: not a number");
  });

  it("says the server cannot be reached when the request fails", async () => {
    const { api } = fake(() => {
      throw new TypeError("Failed to fetch");
    });
    await expect(api.health()).rejects.toMatchObject({ status: 0, message: "Cannot reach the server (GET /api/health): Failed to fetch" });
  });

  it("answers nothing for a 204 and a plain-text error as itself", async () => {
    const { api } = fake((r) => (r.method === "DELETE" ? new Response(null, { status: 204 }) : new Response("upstream down", { status: 502 })));
    await expect(api.deleteDiscovery(4)).resolves.toBeUndefined();
    await expect(api.gallery()).rejects.toMatchObject({ status: 502, message: "upstream down" });
  });
});
