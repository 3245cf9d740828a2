// Placeholder until the browser-app issue: shows the server's health and links to the API docs.
const app = document.querySelector<HTMLDivElement>("#app")!;
app.innerHTML = `<main style="font:16px system-ui;margin:2rem">
  <h1>SwarmAtlas</h1>
  <p id="health">Checking the server...</p>
  <p><a href="/docs">API documentation</a></p>
</main>`;
fetch("/api/health")
  .then((r) => r.json())
  .then((h) => { document.querySelector("#health")!.textContent = `Server: ${JSON.stringify(h)}`; })
  .catch((e) => { document.querySelector("#health")!.textContent = `Server unreachable: ${e}`; });
