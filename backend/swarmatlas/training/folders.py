"""The ``meta.json`` of a dataset folder: written atomically, read with errors that name it."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any


def write_meta(folder: Path, meta: dict[str, Any]) -> None:
    """Replace ``folder/meta.json`` in one step (a crash never leaves half a file)."""
    tmp = folder / "meta.json.tmp"
    tmp.write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, folder / "meta.json")


def read_meta(
    folder: str | os.PathLike[str],
    *,
    kind: str,
    error: type[ValueError],
    what: str,
    hint: str = "",
) -> dict[str, Any]:
    """``folder/meta.json``, checked to be a dataset of ``kind``.

    Raises:
        error: missing, not JSON, or another kind (``what`` names the kind for people).
    """
    path = Path(folder) / "meta.json"
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise error(f"{path} not found: {folder} is not {what}") from None
    except json.JSONDecodeError as exc:
        raise error(f"{path} is not valid JSON: {exc.msg}") from None
    if not isinstance(meta, dict) or meta.get("kind") != kind:
        raise error(f"{path}: kind must be {kind!r}{hint}")
    return meta
