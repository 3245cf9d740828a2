"""``open_taxonomy``: a taxonomy's discoveries as records, from wherever it lives.

Three sources give the same records, because all three are the one export format of
:mod:`swarmatlas.store.exchange` (``{"format": "swarmatlas-taxonomy", "version": 2, ...}``;
versions 1 and 2 are read):

- a data folder (or its ``swarmatlas.db``): the SQLite file opened read-only, so a running
  server's file is never written;
- an export file (``GET /api/taxonomies/{id}/export``, the browser's Export button);
- a running server's URL (``http://host:port``): its export endpoint, read with urllib.
"""

from __future__ import annotations

import json
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterator, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GENE_NAMES

if TYPE_CHECKING:
    import pandas as pd

    from swarmatlas.pyapi.run import Run

EXPORT_FORMAT = "swarmatlas-taxonomy"
#: the newest export version read: ``store.exchange.EXPORT_VERSION`` (a test keeps them equal;
#: importing the store here would load sqlmodel with ``import swarmatlas.pyapi``)
EXPORT_VERSION = 2
DB_FILE = "swarmatlas.db"
SQLITE_HEADER = b"SQLite format 3\x00"
URL_TIMEOUT = 60.0


@dataclass(frozen=True)
class TaxonomyRecord:
    """One saved discovery, as the export has it.

    Attributes:
        id: the discovery's id in its data folder.
        label: its label (``""`` when unlabelled).
        note: the researcher's note.
        genome: 9 floats ``[vA_l0, ..., eta]``.
        seed: the seed of the saved run.
        n_agents: its swarm size N.
        n_a: its type-A agents.
        n_b: its type-B agents.
        steps: ticks of the saved run.
        mode: the session mode it was saved from (None: the playground or an import).
        session_id: the session (None when not from one).
        generation: the generation (page) it was shown in.
        tile: the tile it was shown on.
        created_at: ISO 8601 time it was saved.
        lineage: where it was imported from, newest step first (version 2 exports; empty for a
            discovery made where it is stored).
    """

    id: int | None
    label: str
    note: str
    genome: tuple[float, ...]
    seed: int
    n_agents: int
    n_a: int
    n_b: int
    steps: int
    mode: str | None
    session_id: int | None
    generation: int | None
    tile: int | None
    created_at: str | None
    lineage: tuple[dict[str, Any], ...] = ()

    def simulate(self) -> Run:
        """The saved run simulated again (its genome, seed, agents and steps)."""
        from swarmatlas.pyapi.run import simulate

        return simulate(self.genome, seed=self.seed, steps=self.steps, agents=self.n_agents)


@dataclass(frozen=True)
class Taxonomy:
    """A taxonomy: its labels and its discoveries as :class:`TaxonomyRecord` values.

    Attributes:
        id: its id where it came from.
        name: its name.
        labels: every label, used or not.
        records: the discoveries in the export's order.
        source: where it was read from.
    """

    id: int | None
    name: str
    labels: tuple[str, ...]
    records: tuple[TaxonomyRecord, ...]
    source: str

    def __len__(self) -> int:
        return len(self.records)

    def __iter__(self) -> Iterator[TaxonomyRecord]:
        return iter(self.records)

    def __getitem__(self, index: int) -> TaxonomyRecord:
        return self.records[index]

    def with_label(self, label: str) -> tuple[TaxonomyRecord, ...]:
        """The records labelled ``label``."""
        return tuple(r for r in self.records if r.label == label)

    def to_dataframe(self) -> pd.DataFrame:
        """One row per record, the genome spread over the columns ``vA_l0 .. eta``.

        Raises:
            ImportError: pandas is not installed (``pip install 'swarmatlas[notebook]'``).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError(
                "to_dataframe() needs pandas, which the 'notebook' extra installs: "
                "pip install 'swarmatlas[notebook]'"
            ) from None
        rows = []
        for rec in self.records:
            row = {k: v for k, v in asdict(rec).items() if k != "genome"}
            row.update(zip(GENE_NAMES, rec.genome, strict=True))
            rows.append(row)
        columns = [f.name for f in fields(TaxonomyRecord) if f.name != "genome"]
        return pd.DataFrame(rows, columns=[*columns[:3], *GENE_NAMES, *columns[3:]])

    def _repr_html_(self) -> str:
        import html

        counts: dict[str, int] = {}
        for rec in self.records:
            counts[rec.label] = counts.get(rec.label, 0) + 1
        rows = "".join(
            f"<tr><td>{html.escape(label or '(unlabelled)')}</td><td>{n}</td></tr>"
            for label, n in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))
        )
        return (
            f"<p><b>{html.escape(self.name)}</b>: {len(self)} discoveries, "
            f"{len(self.labels)} labels ({html.escape(self.source)})</p>"
            f"<table><tr><th>label</th><th>discoveries</th></tr>{rows}</table>"
        )


def _record(rec: dict[str, Any], i: int) -> TaxonomyRecord:
    names = [f.name for f in fields(TaxonomyRecord)]
    missing = [n for n in names if n not in rec and n not in ("id", "created_at", "lineage")]
    if missing:
        raise InvalidInputError(f"discoveries[{i}] lacks {', '.join(missing)}")
    values: dict[str, Any] = {n: rec.get(n) for n in names}
    values["genome"] = tuple(float(x) for x in rec["genome"])
    values["note"] = rec.get("note") or ""
    values["label"] = rec.get("label") or ""
    values["lineage"] = tuple(dict(step) for step in rec.get("lineage") or ())
    return TaxonomyRecord(**values)


def from_export(payload: Any, *, source: str) -> Taxonomy:
    """A :class:`Taxonomy` from an export's parsed JSON.

    Raises:
        ValueError: not a taxonomy export, or a version this SwarmAtlas cannot read.
    """
    if not isinstance(payload, dict) or payload.get("format") != EXPORT_FORMAT:
        raise InvalidInputError(f"{source} is not a taxonomy export (format {EXPORT_FORMAT!r})")
    version = payload.get("version", 1)  # the first exports carried no version
    if (
        not isinstance(version, int)
        or isinstance(version, bool)
        or not 1 <= version <= (EXPORT_VERSION)
    ):
        raise InvalidInputError(
            f"{source} is an export of version {version!r}; "
            f"this SwarmAtlas reads versions 1 to {EXPORT_VERSION}"
        )
    tax = payload.get("taxonomy") or {}
    discoveries = payload.get("discoveries")
    if not isinstance(discoveries, list):
        raise InvalidInputError(f"{source}: discoveries must be a list")
    return Taxonomy(
        id=tax.get("id"),
        name=str(tax.get("name") or ""),
        labels=tuple(str(x) for x in tax.get("labels") or ()),
        records=tuple(_record(r, i) for i, r in enumerate(discoveries)),
        source=source,
    )


def choose(available: Sequence[tuple[int, str]], taxonomy: int | str | None, source: str) -> int:
    """The id of the taxonomy asked for among ``(id, name)`` pairs.

    ``taxonomy``: an id, a name, or None when the source holds exactly one taxonomy.
    """
    listing = "; ".join(f"{i} ({name!r})" for i, name in available) or "none"
    if taxonomy is None:
        if len(available) == 1:
            return available[0][0]
        raise InvalidInputError(
            f"{source} holds {len(available)} taxonomies: pass taxonomy= one of these ids or "
            f"names: {listing}",
            field="taxonomy",
        )
    for i, name in available:
        if (isinstance(taxonomy, int) and taxonomy == i) or taxonomy == name:
            return i
    raise InvalidInputError(
        f"taxonomy {taxonomy!r} is not in {source}; it holds: {listing}", field="taxonomy"
    )


def _from_sqlite(path: Path, taxonomy: int | str | None) -> Taxonomy:
    import sqlite3

    from sqlalchemy import create_engine
    from sqlalchemy.exc import SQLAlchemyError
    from sqlmodel import Session

    from swarmatlas.store import exchange
    from swarmatlas.store import taxonomies as repo

    uri = path.resolve().as_uri() + "?mode=ro"  # read-only: a server's file is never written
    engine = create_engine(
        "sqlite://", creator=lambda: sqlite3.connect(uri, uri=True, check_same_thread=False)
    )
    try:
        with Session(engine) as db:
            found = [(int(t.id), t.name) for t in repo.list_taxonomies(db) if t.id is not None]
            chosen = choose(found, taxonomy, str(path))
            payload = exchange.export_json(db, taxonomy_id=chosen)
    except SQLAlchemyError as exc:
        raise InvalidInputError(
            f"{path} cannot be read as a SwarmAtlas database ({exc.__class__.__name__}); an "
            "older data folder is brought up to date by starting `swarmatlas serve` on it once"
        ) from None
    finally:
        engine.dispose()
    return from_export(json.loads(json.dumps(payload)), source=str(path))


def _get_json(url: str, token: str | None) -> Any:
    headers = {"Accept": "application/json"}
    if token is not None:
        headers["Authorization"] = f"Bearer {token}"
    request = urllib.request.Request(url, headers=headers)
    try:
        with urllib.request.urlopen(request, timeout=URL_TIMEOUT) as response:  # noqa: S310
            return json.loads(response.read().decode("utf-8"))
    except urllib.error.HTTPError as exc:
        hint = " (pass token=... for a server with an admin token)" if exc.code == 401 else ""
        raise InvalidInputError(f"GET {url} answered {exc.code} {exc.reason}{hint}") from None
    except urllib.error.URLError as exc:
        raise InvalidInputError(f"cannot reach {url}: {exc.reason}") from None


def _from_server(url: str, taxonomy: int | str | None, token: str | None) -> Taxonomy:
    base = url.rstrip("/").removesuffix("/api")
    listed = _get_json(f"{base}/api/taxonomies", token)
    chosen = choose([(int(t["id"]), str(t["name"])) for t in listed], taxonomy, base)
    payload = _get_json(f"{base}/api/taxonomies/{chosen}/export?format=json", token)
    return from_export(payload, source=base)


def _from_file(path: Path, taxonomy: int | str | None) -> Taxonomy:
    with path.open("rb") as fh:
        head = fh.read(len(SQLITE_HEADER))
    if head == SQLITE_HEADER:
        return _from_sqlite(path, taxonomy)
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InvalidInputError(f"{path} is neither a SQLite file nor JSON: {exc}") from None
    tax = from_export(payload, source=str(path))
    if taxonomy is not None:
        choose([(tax.id if tax.id is not None else -1, tax.name)], taxonomy, str(path))
    return tax


def open_taxonomy(
    source: str | Path, *, taxonomy: int | str | None = None, token: str | None = None
) -> Taxonomy:
    """Open a taxonomy from a data folder, an export file or a running server.

    Args:
        source: a data folder (holding ``swarmatlas.db``) or that SQLite file, read
            read-only; a JSON export file; or a server's URL (``http://127.0.0.1:8000``).
        taxonomy: which taxonomy, by id or name, when the source holds several.
        token: the server's admin token, when it has one (sent as ``Authorization: Bearer``).

    Returns:
        A :class:`Taxonomy` (``records``: :class:`TaxonomyRecord` values, ``to_dataframe()``).

    Raises:
        TypeError: ``source`` is not a path or a URL.
        ValueError: nothing is there, it is not a taxonomy, or ``taxonomy`` is ambiguous or
            unknown (the message lists what the source holds).
    """
    if not isinstance(source, str | Path):
        raise TypeError(f"source must be a data folder, an export file or a URL, got {source!r}")
    if isinstance(source, str) and urllib.parse.urlsplit(source).scheme in ("http", "https"):
        return _from_server(source, taxonomy, token)
    path = Path(source).expanduser()
    if path.is_dir():
        db = path / DB_FILE
        if not db.is_file():
            raise InvalidInputError(f"{path} is not a SwarmAtlas data folder: no {DB_FILE}")
        return _from_sqlite(db, taxonomy)
    if path.is_file():
        return _from_file(path, taxonomy)
    raise InvalidInputError(
        f"source {str(source)!r} is neither a data folder, an export file nor an http(s) URL"
    )
