"""Changes ``init_db`` makes to a data folder an older version left, so that it keeps opening.

Each step looks at what is there (it runs on every start) and changes nothing twice.
"""

from __future__ import annotations

from sqlalchemy import inspect, text
from sqlalchemy.engine import Engine

#: Which kind an old ``generation_record`` row is, and its number in that kind. An Automated
#: session numbered everything in one sequence: its representatives at 0, archive block b at
#: b + 1, re-cluster pages after the blocks; only pages hold ``tiles``. The pages keep their
#: numbers (the state's ``shown``, saved discoveries and decision events name them).
_KIND = """CASE
    WHEN s.mode = 'swarm-chemistry' THEN 'node'
    WHEN s.mode = 'automated' AND (r."index" = 0 OR json_type(r.payload, '$.tiles') IS NOT NULL)
        THEN 'representatives'
    WHEN s.mode = 'automated' THEN 'block'
    ELSE 'generation'
END"""

_MOVE = f"""
INSERT INTO session_record (session_id, kind, number, payload, created_at)
SELECT session_id, kind, CASE WHEN kind = 'block' THEN idx - 1 ELSE idx END, payload, created_at
FROM (SELECT r.id, r.session_id, r."index" AS idx, r.payload, r.created_at, {_KIND} AS kind
      FROM generation_record AS r LEFT JOIN discovery_session AS s ON s.id = r.session_id)
ORDER BY id
"""


def move_generation_records(engine: Engine) -> int:
    """Move the rows of an old ``generation_record`` table into ``session_record`` (with their
    kind and number), then drop it; one transaction. Returns how many rows moved."""
    if "generation_record" not in inspect(engine).get_table_names():
        return 0
    with engine.begin() as conn:
        moved = conn.execute(text(_MOVE)).rowcount
        conn.execute(text("DROP TABLE generation_record"))
    return int(moved or 0)


#: Tables that record a capability model (a nullable text column, NULL = the paper's model).
MODEL_TABLES: tuple[str, ...] = ("discovery_session", "discovery", "render_spec")


def add_model_columns(engine: Engine) -> list[str]:
    """Add the nullable ``model`` column to a folder's tables made before capability models;
    their rows keep NULL, which reads as the paper's model. Returns the tables changed."""
    inspector = inspect(engine)
    present = set(inspector.get_table_names())
    changed = []
    for table in MODEL_TABLES:
        if table not in present:
            continue
        if any(c["name"] == "model" for c in inspector.get_columns(table)):
            continue
        with engine.begin() as conn:
            conn.execute(text(f'ALTER TABLE "{table}" ADD COLUMN model VARCHAR'))
        changed.append(table)
    return changed
