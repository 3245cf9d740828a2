"""Serving the built frontend (``static/``) at ``/`` with an SPA fallback to index.html."""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import FileResponse, HTMLResponse, Response
from starlette.exceptions import HTTPException

HOW_TO_BUILD = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>SwarmAtlas</title></head>
<body style="font-family: sans-serif; max-width: 40em; margin: 3em auto">
<h1>SwarmAtlas</h1>
<p>The API is running (see <a href="/docs">/docs</a>), but the frontend has not been built.</p>
<p>Build it with <code>npm ci &amp;&amp; npm run build</code> in the repository root; the
output goes to <code>backend/swarmatlas/static/</code>. Then reload this page.</p>
</body></html>
"""


def mount_frontend(app: FastAPI, root: Path) -> None:
    """Serve files under ``root``; unknown non-API paths get index.html (client routing)."""
    base = root.resolve()

    @app.get("/{path:path}", include_in_schema=False)
    async def frontend(path: str) -> Response:
        if path.startswith("api/") or path == "api":  # an API path without a GET: 405 or 404
            raise HTTPException(status_code=405)
        index = base / "index.html"
        if not index.is_file():
            return HTMLResponse(HOW_TO_BUILD)
        if path:
            candidate = (base / path).resolve()
            if candidate.is_relative_to(base) and candidate.is_file():
                return FileResponse(candidate)
        return FileResponse(index, headers={"Cache-Control": "no-cache"})
