"""``swarmatlas report TAXONOMY --out DIR``: a taxonomy as a self-contained static folder.

TAXONOMY is a JSON export file (``GET /api/taxonomies/{id}/export``), or the id or exact name
of a taxonomy in the data folder (``--data-dir``, default ``SWARMATLAS_DATA_DIR`` or
``./data``; the server may be running). The folder (layout in :mod:`swarmatlas.share.report`)
opens from disk (file://) and from any web server. GIFs come from the data folder's render
cache where they are, else they are rendered here with the server's picture settings.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from swarmatlas.cli.common import fail


def add_report_parser(subparsers: Any) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "report",
        help="write a taxonomy as a static folder (index.html, GIFs, genomes, JSON export)",
        description="Write a self-contained folder for a taxonomy: index.html (no server, no "
        "network), a GIF per discovery, genome files, the JSON and CSV export, robustness "
        "files if computed.",
    )
    p.add_argument(
        "taxonomy",
        metavar="TAXONOMY",
        help="an export file (.json), or a taxonomy's id or exact name in the data folder",
    )
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument(
        "--data-dir",
        type=Path,
        default=None,
        metavar="DATA",
        help="the server's data folder (default SWARMATLAS_DATA_DIR or ./data)",
    )
    p.add_argument(
        "--link-base",
        default=None,
        metavar="URL",
        help="the server each discovery's playground link opens (default http://127.0.0.1:8000)",
    )
    p.set_defaults(func=run_report)
    return p


def _link_base(text: str | None) -> str:
    from swarmatlas.share.links import DEFAULT_LINK_BASE

    base = DEFAULT_LINK_BASE if text is None else text.strip()
    if not base.startswith(("http://", "https://")) or len(base) < 10:
        raise ValueError(f"--link-base must be an http:// or https:// URL, got {text!r}")
    return base


def _source(ref: str, data_dir: Path) -> tuple[dict[str, Any], dict[int, Any], str]:
    """The export, the extras per discovery and a sentence saying where it came from."""
    from sqlmodel import Session

    from swarmatlas.share import sources
    from swarmatlas.store.db import init_db, make_engine

    path = Path(ref)
    if ref.endswith(".json") or path.is_file():
        if not path.is_file():
            raise sources.ReportSourceError(f"{ref}: no such export file")
        return sources.read_export_file(path), {}, f"the export {path}"
    db_file = data_dir / "swarmatlas.db"
    if not db_file.is_file():
        raise sources.ReportSourceError(
            f"{ref!r} is not a file, and {data_dir} holds no SwarmAtlas data (no {db_file}); "
            "give an export file, or --data-dir"
        )
    engine = make_engine(f"sqlite:///{db_file.resolve()}")
    try:
        init_db(engine)
        with Session(engine) as db:
            export, extras = sources.taxonomy_export(db, ref)
    finally:
        engine.dispose()
    return export, extras, f"taxonomy {export['taxonomy']['id']} of {data_dir}"


def run_report(args: argparse.Namespace) -> int:
    from swarmatlas.config import Settings
    from swarmatlas.errors import SwarmAtlasError
    from swarmatlas.share.report import write_report
    from swarmatlas.share.sources import CachedGifs

    try:
        base = _link_base(args.link_base)
        settings = Settings(**({"data_dir": args.data_dir} if args.data_dir else {}))
        export, extras, where = _source(args.taxonomy, settings.data_dir)
    except (SwarmAtlasError, ValueError) as exc:
        return fail(str(exc))
    gifs = CachedGifs(
        settings.renders_dir,
        {"size": settings.render_size, "frame_every": settings.render_frame_every},
    )
    summary = write_report(args.out, export, gifs, link_base=base, extras=extras)
    print(
        f"wrote {summary.discoveries} discoveries of {where} into {args.out}/index.html "
        f"({gifs.cached} GIFs from the render cache, {gifs.rendered} rendered"
        f"{f', {summary.extras} robustness files' if summary.extras else ''})"
    )
    return 0
