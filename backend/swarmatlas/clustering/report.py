"""A static ``index.html`` showing a taxonomy's representatives (GIF, genome, seed, size)."""

from __future__ import annotations

import html
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from swarmatlas.genome import format_genome

_STYLE = """
body { font-family: system-ui, sans-serif; margin: 2rem; color: #222; }
h1 { font-size: 1.4rem; margin-bottom: .25rem; }
p.meta { color: #555; margin-top: 0; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(240px, 1fr)); gap: 1rem; }
figure { margin: 0; border: 1px solid #ddd; border-radius: 6px; padding: .5rem; }
figure img { width: 100%; height: auto; image-rendering: pixelated; }
figcaption { font-size: .8rem; line-height: 1.35; }
code { font-size: .75rem; word-break: break-all; }
"""


def _card(member: dict[str, Any]) -> str:
    title = f"Cluster {member['cluster']} &middot; {member['size']} members"
    img = ""
    picture = member.get("gif") or member.get("png")
    if picture:
        alt = f"swarm of cluster {member['cluster']}"
        img = f'<img src="{html.escape(picture)}" alt="{html.escape(alt)}" loading="lazy">'
    genome = html.escape(format_genome(member["genome"]))
    return (
        f"<figure>{img}<figcaption><strong>{title}</strong><br>"
        f"archive #{member['index']}, generation {member['generation']}, "
        f"seed {member['seed']}<br><code>{genome}</code></figcaption></figure>"
    )


def index_html(title: str, subtitle: str, members: Sequence[dict[str, Any]]) -> str:
    """The page as a string; ``members`` are representative JSON objects (with ``gif``/``png``)."""
    cards = "\n".join(_card(m) for m in members)
    return (
        '<!doctype html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_STYLE}</style>\n</head>\n<body>\n"
        f'<h1>{html.escape(title)}</h1>\n<p class="meta">{html.escape(subtitle)}</p>\n'
        f'<div class="grid">\n{cards}\n</div>\n</body>\n</html>\n'
    )


def write_index_html(
    path: str | os.PathLike[str], title: str, subtitle: str, members: Sequence[dict[str, Any]]
) -> None:
    Path(path).write_text(index_html(title, subtitle, members), encoding="utf-8")
