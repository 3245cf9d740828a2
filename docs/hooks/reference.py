"""mkdocs hook: the reference pages written from the program itself at every build.

- ``<!-- swarmatlas-cli-reference -->`` becomes every command and flag, read from the argparse
  parsers (``swarmatlas.cli.reference``);
- ``<!-- swarmatlas-rest-routes -->`` becomes every route of the committed OpenAPI schema
  (``frontend/src/api/openapi.json``, which a test keeps equal to the served one);
- ``<!-- swarmatlas-session-options MODE -->`` becomes the options a session of MODE takes,
  with defaults and limits, from the options model the API validates with.

So neither list can drift from the code. The hook imports this checkout's ``backend/``.
"""

from __future__ import annotations

import html
import json
import re
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
OPENAPI = ROOT / "frontend" / "src" / "api" / "openapi.json"
ROUTES_MARKER = "<!-- swarmatlas-rest-routes -->"
OPTIONS_MARKER = re.compile(r"<!-- swarmatlas-session-options ([a-z-]+) -->")
sys.path.insert(0, str(ROOT / "backend"))

from swarmatlas.cli.reference import MARKER, cli_markdown  # noqa: E402


def _first_sentence(text: str) -> str:
    text = " ".join(text.split())
    end = text.find(". ")
    return text if end < 0 else text[: end + 1]


def routes_markdown(schema: dict[str, Any]) -> str:
    """A table of every operation of an OpenAPI ``schema``: method, path, what it does."""
    rows = ["| method | path | what |", "|---|---|---|"]
    for path, operations in schema["paths"].items():
        for method, op in operations.items():
            what = _first_sentence(op.get("description") or op.get("summary") or "")
            what = html.escape(what, quote=False).replace("|", "\\|")
            rows.append(f"| `{method.upper()}` | `{path}` | {what} |")
    return "\n".join(rows) + "\n"


def _allowed(prop: dict[str, Any]) -> str:
    if "anyOf" in prop:  # an optional value: its own schema, or null
        kinds = [p for p in prop["anyOf"] if p.get("type") != "null"]
        return " or ".join(_allowed(p) for p in kinds) + " or null"
    if "enum" in prop:
        return ", ".join(f"`{v}`" for v in prop["enum"])
    if "minimum" in prop or "maximum" in prop:
        return f"{prop.get('minimum', '')} to {prop.get('maximum', '')}"
    return str(prop.get("type", ""))


def options_markdown(mode: str) -> str:
    """A table of the session options of ``mode`` (``hil-ns``, ...): name, default, allowed
    values, what it does, read from the JSON schema of its options model."""
    from swarmatlas.sessions.mode_options import MODE_OPTIONS

    models = {str(getattr(m, "value", m)): model for m, model in MODE_OPTIONS.items()}
    if mode not in models:
        raise KeyError(f"no session mode {mode!r}: the modes are {', '.join(models)}")
    rows = ["| option | default | allowed | what |", "|---|---|---|---|"]
    for name, prop in models[mode].model_json_schema()["properties"].items():
        default = json.dumps(prop.get("default"))
        what = html.escape(prop.get("description", ""), quote=False).replace("|", "\\|")
        rows.append(f"| `{name}` | `{default}` | {_allowed(prop)} | {what} |")
    return "\n".join(rows) + "\n"


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    if MARKER in markdown:
        markdown = markdown.replace(MARKER, cli_markdown())
    if ROUTES_MARKER in markdown:
        schema = json.loads(OPENAPI.read_text(encoding="utf-8"))
        markdown = markdown.replace(ROUTES_MARKER, routes_markdown(schema))
    return OPTIONS_MARKER.sub(lambda m: options_markdown(m.group(1)), markdown)
