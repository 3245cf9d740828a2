"""A taxonomy as a self-contained static folder: opens from disk, serves from any web server.

Layout of the folder (every link in ``index.html`` is relative; the page makes no request
outside the folder: inline CSS, no script, no font or image from elsewhere)::

    index.html              the discoveries by label: GIF, label, genome, run size, link
    taxonomy.json           the JSON export (store/exchange.py), as imported elsewhere
    taxonomy.csv            the CSV export
    gifs/<stem>.gif         one animation per discovery (stem = "discovery-<id>")
    genomes/<stem>.json     the run of each discovery: genome, seed, agents, steps, its link
    robustness/<stem>/...   the robustness files of a discovery, when some were computed

Each discovery's link opens it in the playground of the server at ``link_base``.
"""

from __future__ import annotations

import html
import json
import zipfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from swarmatlas.genome import agent_counts, format_genome
from swarmatlas.share.extras import ReportExtra
from swarmatlas.share.links import LINK_MODEL, playground_link
from swarmatlas.store.exchange import csv_from_export

GifSource = Callable[[dict[str, Any]], bytes]


@dataclass(frozen=True)
class ReportSummary:
    """What was written: the folder, how many discoveries, how many extras files."""

    folder: Path
    discoveries: int
    extras: int


def stem_of(record: dict[str, Any], index: int) -> str:
    """A discovery's file stem: its id, else its place in the export."""
    rid = record.get("id")
    return f"discovery-{rid}" if isinstance(rid, int) else f"discovery-n{index}"


def write_report(
    out: Path,
    export: dict[str, Any],
    gif_for: GifSource,
    *,
    link_base: str,
    extras: Mapping[int, Sequence[ReportExtra]] | None = None,
) -> ReportSummary:
    """Write the folder for a JSON export (format of :func:`swarmatlas.store.exchange.
    export_json`); ``gif_for(record)`` gives each discovery's GIF bytes; ``extras`` maps a
    discovery id to its robustness files."""
    out.mkdir(parents=True, exist_ok=True)
    for sub in ("gifs", "genomes"):
        (out / sub).mkdir(exist_ok=True)
    cards: list[dict[str, Any]] = []
    n_extras = 0
    for i, rec in enumerate(export["discoveries"]):
        stem = stem_of(rec, i)
        (out / "gifs" / f"{stem}.gif").write_bytes(gif_for(rec))
        link = playground_link(
            link_base,
            genome=rec["genome"],
            seed=rec["seed"],
            n_agents=rec["n_agents"],
            steps=rec["steps"],
            name=rec.get("label") or "",
            model=rec.get("model", LINK_MODEL),
        )
        (out / "genomes" / f"{stem}.json").write_text(json.dumps(_run_file(rec, link), indent=1))
        files = _write_extras(out, stem, (extras or {}).get(rec.get("id", -1), ()))
        n_extras += len(files)
        cards.append({"stem": stem, "rec": rec, "link": link, "extras": files})
    (out / "taxonomy.json").write_text(json.dumps(export, indent=1))
    (out / "taxonomy.csv").write_text(csv_from_export(export))
    (out / "index.html").write_text(index_html(export, cards), encoding="utf-8")
    return ReportSummary(out, len(cards), n_extras)


def _genome_text(rec: dict[str, Any]) -> str:
    """The paper's notation for the paper's genomes; the plain numbers under any other model."""
    if rec.get("model", LINK_MODEL) == LINK_MODEL:
        return format_genome(rec["genome"])
    return "[" + ", ".join(f"{float(v):.4g}" for v in rec["genome"]) + "]"


def _run_file(rec: dict[str, Any], link: str) -> dict[str, Any]:
    model = rec.get("model", LINK_MODEL)
    n_a: int | None
    n_b: int | None
    if model == LINK_MODEL:
        n_a, n_b = agent_counts(rec["genome"][8], rec["n_agents"])
    else:
        n_a, n_b = rec.get("n_a"), rec.get("n_b")
    out = {
        "model": model,
        "label": rec.get("label") or "",
        "genome": list(rec["genome"]),
        "genome_text": _genome_text(rec),
        "seed": rec["seed"],
        "n_agents": rec["n_agents"],
        "n_a": n_a,
        "n_b": n_b,
        "steps": rec["steps"],
        "link": link,
    }
    if "counts" in rec:
        out["counts"] = list(rec["counts"])
    return out


def _model_name(rec: dict[str, Any]) -> str:
    """ "model three-types · " for a model other than the paper's; "" for the paper's."""
    ref = rec.get("model", LINK_MODEL)
    if ref == LINK_MODEL:
        return ""
    return f"model {ref if isinstance(ref, str) else ref.get('name', 'custom')} · "


def _write_extras(out: Path, stem: str, extras: Sequence[ReportExtra]) -> list[dict[str, str]]:
    files = []
    for extra in extras:
        name = Path(extra.name).name  # a plain file name: nothing is written outside the folder
        folder = out / "robustness" / stem
        folder.mkdir(parents=True, exist_ok=True)
        (folder / name).write_bytes(extra.data)
        files.append(
            {"href": f"robustness/{stem}/{name}", "title": extra.title, "kind": extra.kind}
        )
    return files


_CSS = (
    "body{font:14px system-ui,sans-serif;margin:20px;background:#fafafa;color:#222}"
    "h2{margin:24px 0 8px}main{display:grid;gap:16px;"
    "grid-template-columns:repeat(auto-fill,minmax(320px,1fr))}"
    "figure{margin:0;background:#fff;padding:10px;border-radius:8px;box-shadow:0 1px 3px #0002}"
    "figcaption p{margin:4px 0}code{font-size:12px;word-break:break-all}.muted{color:#555}"
    "a{color:#0645ad}"
)


def _card(card: dict[str, Any]) -> str:
    rec, stem = card["rec"], card["stem"]
    label = rec.get("label") or "(unlabelled)"
    e = html.escape
    extras = "".join(
        f'<img src="{e(f["href"])}" alt="{e(f["title"])}" width="300">'
        if f["kind"] == "image"
        else f'<a href="{e(f["href"])}">{e(f["title"])}</a> '
        for f in card["extras"]
    )
    lineage = rec.get("lineage") or []
    came = ""
    if lineage:
        src = lineage[0].get("source") or {}
        came = f'<p class="muted">imported from {e(str(src.get("taxonomy_name") or "a file"))}</p>'
    note = f"<p>{e(rec['note'])}</p>" if rec.get("note") else ""
    return (
        f'<figure data-discovery="{e(stem)}"><img src="gifs/{e(stem)}.gif" width="300" '
        f'height="300" alt="{e(label)}"><figcaption><p><b class="label">{e(label)}</b></p>'
        f'<p><code class="genome">{e(_genome_text(rec))}</code></p>'
        f'<p class="muted">{e(_model_name(rec))}seed {rec["seed"]} · {rec["n_agents"]} agents · '
        f"{rec['steps']} steps"
        f"</p>{note}{came}"
        f'<p><a class="link" href="{e(card["link"])}">Open in the playground</a> · '
        f'<a href="genomes/{e(stem)}.json">genome file</a></p>'
        f"{f'<div class=robustness>{extras}</div>' if extras else ''}</figcaption></figure>"
    )


def index_html(export: dict[str, Any], cards: list[dict[str, Any]]) -> str:
    """The page: discoveries grouped by label, in the taxonomy's label order."""
    tax = export.get("taxonomy") or {}
    name = html.escape(str(tax.get("name") or "Taxonomy"))
    order = {label: i for i, label in enumerate(tax.get("labels") or [])}
    groups: dict[str, list[dict[str, Any]]] = {}
    for card in sorted(cards, key=lambda c: order.get(c["rec"].get("label") or "", len(order))):
        groups.setdefault(card["rec"].get("label") or "(unlabelled)", []).append(card)
    sections = "".join(
        f"<h2>{html.escape(label)} <span class=muted>{len(items)}</span></h2>"
        f"<main>{''.join(_card(c) for c in items)}</main>"
        for label, items in groups.items()
    )
    prov = export.get("provenance") or {}
    made = " ".join(
        html.escape(str(x))
        for x in ("exported", prov.get("exported_at"), "from", prov.get("host"))
        if x
    )
    return (
        f"<!doctype html><html lang=en><meta charset=utf-8><title>{name} · SwarmAtlas</title>"
        f"<meta name=viewport content='width=device-width,initial-scale=1'><style>{_CSS}</style>"
        f"<h1>{name}</h1><p class=muted>{len(cards)} discoveries. {made}. Type A red, type B "
        "green. <a href='taxonomy.json'>taxonomy.json</a> (import it into SwarmAtlas) · "
        f"<a href='taxonomy.csv'>taxonomy.csv</a></p>{sections}</html>"
    )


def zip_folder(folder: Path, target: Path, *, root: str) -> Path:
    """Zip every file of ``folder`` under the top-level folder name ``root``."""
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zf:
        for path in sorted(folder.rglob("*")):
            if path.is_file():
                # GIFs are compressed already: stored, so zipping costs no time
                kind = zipfile.ZIP_STORED if path.suffix == ".gif" else zipfile.ZIP_DEFLATED
                zf.write(path, f"{root}/{path.relative_to(folder).as_posix()}", kind)
    return target
