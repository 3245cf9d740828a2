"""What a report is made from: a taxonomy of a data folder or an export file, and its GIFs.

A GIF comes from the server's render cache (``<data_dir>/renders/<key>.gif``, the key of
:func:`swarmatlas.sessions.renders.render_key` with the server's picture settings) when it is
there, else it is simulated and rendered here (:mod:`swarmatlas.render.gif`), with the same
settings, so it is the same picture. Nothing is written to the data folder.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from sqlmodel import Session, col, select

from swarmatlas.errors import InvalidInputError, NotFoundError
from swarmatlas.sessions.renders import render_key
from swarmatlas.share.extras import ReportExtra, report_extras
from swarmatlas.store import exchange
from swarmatlas.store.models import Taxonomy


class ReportSourceError(InvalidInputError):
    """A TAXONOMY argument that names no taxonomy or file (the message says what was tried)."""


def read_export_file(path: Path) -> dict[str, Any]:
    """A JSON export file, checked as an import would check it."""
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise ReportSourceError(f"cannot read {path}: {exc}") from None
    except json.JSONDecodeError as exc:
        raise ReportSourceError(f"{path} is not JSON: {exc}") from None
    return exchange.check_export(payload)


def find_taxonomy(db: Session, ref: str) -> Taxonomy:
    """A taxonomy by id (digits) or by exact name (the first of that name)."""
    if ref.isdigit():
        tax = db.get(Taxonomy, int(ref))
        if tax is not None:
            return tax
    tax = db.exec(select(Taxonomy).where(Taxonomy.name == ref).order_by(col(Taxonomy.id))).first()
    if tax is None:
        names = [t.name for t in db.exec(select(Taxonomy).order_by(col(Taxonomy.id))).all()]
        raise NotFoundError(
            f"no taxonomy {ref!r} in this data folder (an id or a name: "
            f"{', '.join(repr(n) for n in names[:20]) or 'there are none'}), and no file "
            "of that name"
        )
    return tax


def taxonomy_export(db: Session, ref: str) -> tuple[dict[str, Any], dict[int, list[ReportExtra]]]:
    """The export of a data folder's taxonomy and each discovery's extras."""
    tax = find_taxonomy(db, ref)
    assert tax.id is not None
    export = exchange.export_json(db, taxonomy_id=tax.id)
    extras = {d["id"]: report_extras(db, d["id"]) for d in export["discoveries"]}
    return export, {k: v for k, v in extras.items() if v}


class CachedGifs:
    """GIF bytes of export records: the render cache first, else simulated and rendered.

    Args:
        renders_dir: the server's render folder (may not exist).
        settings: the server's picture settings, ``{"size": int, "frame_every": int}``.
    """

    def __init__(self, renders_dir: Path | None, settings: Mapping[str, Any]) -> None:
        self.renders_dir = renders_dir
        self.settings = dict(settings)
        self.cached = 0
        self.rendered = 0

    def cache_path(self, rec: Mapping[str, Any]) -> Path | None:
        if self.renders_dir is None:
            return None
        key = render_key(rec["genome"], rec["seed"], rec["n_agents"], rec["steps"], self.settings)
        return self.renders_dir / f"{key}.gif"

    def __call__(self, rec: dict[str, Any]) -> bytes:
        path = self.cache_path(rec)
        if path is not None and path.is_file():
            self.cached += 1
            return path.read_bytes()
        self.rendered += 1
        return render_gif_bytes(
            rec["genome"], rec["seed"], rec["n_agents"], rec["steps"], self.settings
        )


def render_gif_bytes(
    genome: Sequence[float], seed: int, n_agents: int, steps: int, settings: Mapping[str, Any]
) -> bytes:
    """Simulate one run with its trajectory and render its GIF (the server's render)."""
    import numpy as np

    from swarmatlas.render.gif import render_gif
    from swarmatlas.sim.simulate import simulate

    res = simulate(
        np.asarray(genome, dtype=np.float64),
        int(seed),
        n_agents=n_agents,
        steps=steps,
        trajectory=True,
    )
    assert res.trajectory is not None
    return render_gif(
        res.trajectory, size=int(settings["size"]), frame_every=int(settings["frame_every"])
    )
