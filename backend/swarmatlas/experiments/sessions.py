"""Automated sessions for the sweep's taxonomies, created in a data folder's SQLite database.

Each (representation, source, method, seed) taxonomy becomes one ``automated`` session whose
archive, clustering and representatives are already computed: its row is ``status="ready"``
with ``state = {"representatives": tiles, "shown": 0}`` and its generation 0 holds the tiles
and their archive indices, exactly what :class:`swarmatlas.sessions.automated.AutomatedSession`
writes when it finishes by itself. So ``swarmatlas serve --data-dir SAME`` shows them ready to
label, without simulating again. ``params["sweep"]`` identifies the taxonomy (re-runs find the
session instead of creating another) and points at the results folder.

All writes go through :mod:`swarmatlas.store`, the render specs through the same
:meth:`RenderStore.register <swarmatlas.sessions.renders.RenderStore.register>` the server
uses. Run
this while no server writes to the same database (SQLite allows it, but the server would not
see the new sessions until it restarts).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from sqlalchemy.engine import Engine
from sqlmodel import Session

from swarmatlas.capability.resolve import model_ref
from swarmatlas.experiments.plan import SweepConfig, family, is_aware
from swarmatlas.sessions.mode_options import AutomatedOptions
from swarmatlas.sessions.renders import RenderStore
from swarmatlas.sessions.services import spec_writer
from swarmatlas.sessions.tiles import register_tiles, stored_tiles
from swarmatlas.sessions.vocabulary import Mode, StoredTile
from swarmatlas.store import records as record_rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies

SWEEP_TAXONOMY = "Automated sweep (Table I)"


def open_store(data_dir: str | os.PathLike[str]) -> Engine:
    """The engine of ``<data_dir>/swarmatlas.db`` (the server's default), tables created."""
    from swarmatlas.store.db import init_db, make_engine

    path = Path(data_dir).resolve() / "swarmatlas.db"
    engine = make_engine(f"sqlite:///{path}")
    init_db(engine)
    return engine


def sweep_taxonomy_id(db: Session) -> int:
    """The taxonomy the sweep's labels are saved into (created with the paper's labels)."""
    for tax in taxonomies.list_taxonomies(db):
        if tax.name == SWEEP_TAXONOMY:
            assert tax.id is not None
            return tax.id
    tax = taxonomies.create_taxonomy(db, name=SWEEP_TAXONOMY)
    assert tax.id is not None
    return tax.id


def session_params(config: SweepConfig, taxonomy: dict[str, Any], results: Path) -> dict[str, Any]:
    """The session's params: its ``AutomatedOptions`` (checked as a request's are) plus the
    sweep identity (a key the options do not read)."""
    rep = taxonomy["representation"]
    paper = config.model.is_paper
    # another model's sessions name it (the sessions layer's ``model`` option); the paper's
    # params keep the bytes they had before models existed
    extra: dict[str, Any] = {} if paper else {"model": model_ref(config.model)}
    options = AutomatedOptions(
        n_agents=config.n_agents,
        steps=config.steps,
        source=taxonomy["source"],
        representation=rep,
        clustering=taxonomy["method"],
        k=config.k,
        samples=config.run_size(taxonomy["source"]),
        population=config.population,
        novelty_k=None,
        **extra,
    )
    return {
        **options.model_dump(exclude={"model"} if paper else None),
        "sweep": {
            "key": taxonomy["key"],
            "results": str(results.resolve()),
            "family": family(rep),
            "aware": is_aware(rep),
            "method": taxonomy["method"],
            "source": taxonomy["source"],
            "seed": taxonomy["seed"],
        },
    }


def tiles_of(taxonomy: dict[str, Any]) -> list[StoredTile]:
    """Stored tiles (score = cluster size) of the representatives."""
    reps = taxonomy["representatives"]
    return stored_tiles(
        [m["genome"] for m in reps], [m["seed"] for m in reps], [m["size"] for m in reps]
    )


def existing_sessions(db: Session) -> dict[str, int]:
    """Sweep key -> session id of every sweep session already in the database."""
    out: dict[str, int] = {}
    for row in session_rows.list_session_rows(db):
        sweep = (row.params or {}).get("sweep", {})
        key = sweep.get("key") if row.mode == Mode.AUTOMATED else None
        if key and row.id is not None:
            out.setdefault(key, row.id)
    return out


def create_sessions(
    engine: Engine,
    config: SweepConfig,
    taxonomies_of_sweep: list[dict[str, Any]],
    results: Path,
) -> dict[str, int]:
    """One ready Automated session per taxonomy (existing ones are kept); key -> session id."""
    renders = RenderStore(results, None, config.render_settings(), save_specs=spec_writer(engine))
    with Session(engine) as db:
        tax_id = sweep_taxonomy_id(db)
        known = existing_sessions(db)
        out: dict[str, int] = {}
        for tax in taxonomies_of_sweep:
            key = tax["key"]
            if key in known:
                out[key] = known[key]
                continue
            row = session_rows.create_session_row(
                db,
                mode=Mode.AUTOMATED.value,
                seed=int(tax["seed"]),
                taxonomy_id=tax_id,
                params=session_params(config, tax, results),
            )
            assert row.id is not None
            tiles = tiles_of(tax)
            register_tiles(
                renders,
                tiles,
                n_agents=config.n_agents,
                steps=config.steps,
                **({} if config.model.is_paper else {"model": config.model}),
            )
            record_rows.save_record(
                db,
                session_id=row.id,
                kind="representatives",
                number=0,
                payload={
                    "tiles": tiles,
                    "archive_index": [int(m["index"]) for m in tax["representatives"]],
                },
            )
            session_rows.save_session_state(
                db, session_id=row.id, state={"representatives": tiles, "shown": 0}, status="ready"
            )
            out[key] = row.id
    return out
