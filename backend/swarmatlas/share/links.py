"""Links that open a run in the playground as it was: the model, genome, seed, agents, steps.

The same format as the browser's ``frontend/src/lib/shareLink.ts`` (``formatLink``)::

    <base>/playground?model=paper&genome=0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24&seed=0&agents=24&steps=1200

``model`` is the run's capability model: a preset's name (``paper``, ``three-types``, ...) or a
user's model as its compact JSON (a value starting with ``{``); a discovery opens only under its
own model. Genes are written as their shortest round-trip decimal (``repr``); under the paper's
model eta as ``k/24`` when that is exactly its value: the browser reads back the very same
floats. Commas and slashes are
left as they are (both are allowed in a query), everything else is percent-encoded.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any
from urllib.parse import quote

#: The paper's model: the default, and what links made before other models existed name.
LINK_MODEL = "paper"
DEFAULT_LINK_BASE = "http://127.0.0.1:8000"


def link_genome(genome: Sequence[float], *, paper: bool = True) -> str:
    """``(L,)`` genes as the link's ``genome`` value (exact: parsing gives the same floats);
    ``paper``: the paper's 9 genes, whose eta is written as ``k/24`` when exact."""
    values = [float(x) for x in genome]
    if not paper:
        return ",".join(_number(v) for v in values)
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
    model: str | dict[str, Any] = LINK_MODEL,
) -> str:
    """The playground URL of one run on the server at ``base`` (``name``: a label to show;
    ``model``: the run's model as stored, ``capability.resolve.model_ref``)."""
    if isinstance(model, dict):
        model_text = json.dumps(model, sort_keys=True, separators=(",", ":"))
    else:
        model_text = model
    query = [
        ("model", model_text),
        ("genome", link_genome(genome, paper=model == LINK_MODEL)),
        ("seed", str(int(seed))),
        ("agents", str(int(n_agents))),
        ("steps", str(int(steps))),
    ]
    if name:
        query.append(("name", name))
    text = "&".join(f"{k}={quote(v, safe=',/')}" for k, v in query)
    return f"{base.rstrip('/')}/playground?{text}"
