"""Write the backend's OpenAPI schema to a file (input of ``npm run gen:api``).

Usage: ``python frontend/scripts/dump_openapi.py OUT.json``. The app is built but its lifespan
never runs, so no database, pool or data folder is touched (the data folder is a temporary one).
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from swarmatlas.api.app import create_app
from swarmatlas.config import Settings


def openapi_text() -> str:
    """The schema as stable, pretty-printed JSON (keys in the app's order, newline at the end)."""
    with tempfile.TemporaryDirectory() as tmp:
        # the committed schema is the single-user server's (an admin token in the environment
        # would add the bearer security scheme, which the frontend's types do not depend on)
        settings = Settings(
            data_dir=Path(tmp) / "data", workers=0, admin_token=None, admin_token_file=None
        )
        app = create_app(settings)
        return json.dumps(app.openapi(), indent=2, ensure_ascii=False) + "\n"


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: dump_openapi.py OUT.json", file=sys.stderr)
        return 2
    Path(argv[0]).write_text(openapi_text(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
