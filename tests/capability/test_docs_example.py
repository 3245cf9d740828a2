"""The JSON example of docs/capability-models.md is a model, with the genes the page says."""

from __future__ import annotations

import json
import re
from pathlib import Path

from swarmatlas.capability import CapabilityModel

PAGE = Path(__file__).resolve().parents[2] / "docs" / "capability-models.md"


def test_the_pages_json_example_parses_to_what_it_says():
    blocks = re.findall(r"```json\n(.*?)```", PAGE.read_text(encoding="utf-8"), re.S)
    assert len(blocks) == 1
    model = CapabilityModel.from_json(json.loads(blocks[0]))
    assert (model.n_types, model.n_agents, model.genome_length) == (3, 30, 14)
    assert model.sensors[0].sees == 2
