"""Links that open a run in the playground as it was: the model, genome, seed, agents, steps.

The same format as the browser's ``frontend/src/lib/shareLink.ts`` (``formatLink``)::

    <base>/playground?model=paper&genome=0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24&seed=0&agents=24&steps=1200

Velocities are written as their shortest round-trip decimal (``repr``), eta as ``k/24`` when
that is exactly its value: the browser reads back the very same floats. Commas and slashes are
left as they are (both are allowed in a query), everything else is percent-encoded.
"""

from __future__ import annotations

from collections.abc import Sequence
from urllib.parse import quote

#: The only model there is (the paper's): links name it so they stay valid once others exist.
LINK_MODEL = "paper"
DEFAULT_LINK_BASE = "http://127.0.0.1:8000"


def link_genome(genome: Sequence[float]) -> str:
    """``(9,)`` genes as the link's ``genome`` value (exact: parsing gives the same floats)."""
    values = [float(x) for x in genome]
    parts = [_number(v) for v in values[:8]]
    eta = values[8]
    k = round(eta * 24)
    parts.append(f"{k}/24" if k / 24 == eta else _number(eta))
    return ",".join(parts)


def _number(value: float) -> str:
    text = repr(value)
    return text[:-2] if text.endswith(".0") else text  # "1" as JavaScript writes it


def playground_link(
    base: str,
    *,
    genome: Sequence[float],
    seed: int,
    n_agents: int,
    steps: int,
    name: str = "",
) -> str:
    """The playground URL of one run on the server at ``base`` (``name``: a label to show)."""
    query = [
        ("model", LINK_MODEL),
        ("genome", link_genome(genome)),
        ("seed", str(int(seed))),
        ("agents", str(int(n_agents))),
        ("steps", str(int(steps))),
    ]
    if name:
        query.append(("name", name))
    text = "&".join(f"{k}={quote(v, safe=',/')}" for k, v in query)
    return f"{base.rstrip('/')}/playground?{text}"
