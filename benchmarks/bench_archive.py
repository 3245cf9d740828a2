"""Time GET /api/sessions/{id}/archive for a finished 100 x 50 HIL-NS session (5000 x 15)."""

import tempfile
import time
from pathlib import Path

import numpy as np
from sqlmodel import Session
from tests.api.support import running_client

from swarmatlas.search.novelty import NoveltySearch
from swarmatlas.sessions.base import tile_dicts
from swarmatlas.sessions.hil_ns import novelty_config
from swarmatlas.store import records as record_rows
from swarmatlas.store import sessions as session_rows
from swarmatlas.store import taxonomies
from swarmatlas.store.db import init_db, make_engine

params = {
    "representation": "handcrafted-aware",
    "population": 100,
    "generations": 50,
    "novelty_k": None,
    "top": 3,
    "n_agents": 24,
    "steps": 1200,
}
with tempfile.TemporaryDirectory() as d:
    data = Path(d) / "data"
    data.mkdir()
    engine = make_engine(f"sqlite:///{(data / 'swarmatlas.db').resolve()}")
    init_db(engine)
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    with Session(engine) as db:
        tax = taxonomies.ensure_default_taxonomy(db)
        row = session_rows.create_session_row(
            db, mode="hil-ns", seed=1, taxonomy_id=tax.id, params=params
        )
        search = NoveltySearch(novelty_config(params), 1)
        for g in range(50):
            genomes, seeds = search.ask()
            vectors = rng.random((100, 15))
            rep = search.tell(vectors)
            top = [int(i) for i in rep.top]
            record_rows.save_record(
                db,
                session_id=row.id,
                kind="generation",
                number=g,
                payload={
                    "genomes": genomes.tolist(),
                    "seeds": seeds.tolist(),
                    "vectors": vectors.tolist(),
                    "novelty": rep.novelty.tolist(),
                    "top": top,
                    "tiles": tile_dicts(
                        genomes[top], seeds[top], [float(rep.novelty[i]) for i in top]
                    ),
                },
            )
        session_rows.save_session_state(db, session_id=row.id, state={"shown": 49}, status="ready")
        sid = row.id
    engine.dispose()
    print(f"setup {time.perf_counter() - t0:.1f} s")

    with running_client(data) as c:
        for label, q in [
            ("first (cold: query + parse + render links)", ""),
            ("warm, all 5000", ""),
            ("warm, all 5000", ""),
            ("warm, ?max=2000", "?max=2000"),
            ("warm, ?max=500", "?max=500"),
        ]:
            t = time.perf_counter()
            r = c.get(f"/api/sessions/{sid}/archive{q}")
            dt = time.perf_counter() - t
            b = r.json()
            print(
                f"{label:45s} {dt * 1000:7.1f} ms  {len(r.content) / 1e6:5.2f} MB  "
                f"entries={len(b['entries'])} total={b['total']}"
            )
