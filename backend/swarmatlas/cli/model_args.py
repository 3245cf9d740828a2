"""``--model NAME|FILE.json`` and genomes in a capability model's layout, for the CLI commands.

A model is read with :func:`swarmatlas.capability.load_model` (a preset name or a JSON file of
``CapabilityModel.to_json``'s form). A genome of a model other than the paper's is L numbers
(``model.genome_length``) in the model's gene order (``swarmatlas models show NAME`` lists the
names), comma- or space-separated, optionally in brackets, each a decimal or a fraction ``a/b``;
the model validates it and the message names the gene.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import NUMBER_PATTERN, GenomeError, parse_numbers

if TYPE_CHECKING:
    from swarmatlas.capability import CapabilityModel


def add_model_option(p: argparse.ArgumentParser, what: str) -> None:
    """The ``--model`` option (default: the paper's model, everything as before)."""
    p.add_argument(
        "--model",
        default=None,
        metavar="MODEL",
        help=f"the capability model {what} (a preset: `swarmatlas models` lists them, or a "
        "JSON file of a model; default: the paper's)",
    )


def model_from_args(args: argparse.Namespace) -> CapabilityModel:
    """``--model``'s model (the paper's when not given).

    Raises:
        InvalidInputError: an unknown name, a missing file, a file that does not parse or a
            model not allowed; the message says ``--model`` and the JSON field.
    """
    from swarmatlas.capability import PAPER_MODEL, load_model

    if args.model is None:
        return PAPER_MODEL
    try:
        return load_model(args.model)
    except InvalidInputError as exc:
        where = "" if exc.field in (None, "", "model") else f" (field {exc.field})"
        raise InvalidInputError(f"--model{where}: {exc}", field="model") from None


def parse_model_genome(text: str, model: CapabilityModel) -> np.ndarray:
    """One genome of ``model``'s layout from text: ``(L,) float64``, validated by the model."""
    return model.validate_genome(parse_numbers(text))


def read_model_genomes_csv(path: Path, model: CapabilityModel) -> list[np.ndarray]:
    """Genomes of ``model``'s layout from a CSV file, one per row; a first row whose first cell
    is not a number is a header (the gene names, say)."""
    if not path.is_file():
        raise GenomeError(f"no such file {str(path)!r}")
    genomes = []
    with path.open(newline="") as fh:
        for line_no, row in enumerate(csv.reader(fh), start=1):
            cells = [c.strip() for c in row if c.strip()]
            if not cells:
                continue
            if line_no == 1 and not NUMBER_PATTERN.match(cells[0]):
                continue
            try:
                genomes.append(parse_model_genome(",".join(cells), model))
            except GenomeError as exc:
                raise GenomeError(f"{path}:{line_no}: {exc}") from None
    return genomes


def parse_counts(text: str) -> list[int]:
    """``--counts 8,8,8`` -> whole numbers (checked against a model by :func:`with_counts`)."""
    try:
        return [int(part) for part in text.split(",")]
    except ValueError:
        raise InvalidInputError(
            f"whole agent counts per type, comma-separated (e.g. 8,8,8), got {text!r}",
            field="counts",
        ) from None


def with_counts(genome: np.ndarray, model: CapabilityModel, counts: list[int]) -> np.ndarray:
    """``genome`` with its split genes set so the types get ``counts`` agents.

    Raises:
        InvalidInputError: counts that are not ``M`` whole numbers >= 1 adding up to N.
    """
    if len(counts) != model.n_types or min(counts) < 1 or sum(counts) != model.n_agents:
        raise InvalidInputError(
            f"must be {model.n_types} whole counts >= 1 (one per type) adding up to "
            f"the model's N = {model.n_agents}, got {','.join(map(str, counts))} "
            f"= {sum(counts)}",
            field="counts",
        )
    out = np.array(genome, dtype=np.float64)
    start = model.n_wheel_genes
    out[start : start + model.n_split_genes] = model.split_genes(counts)
    return model.validate_genome(out)


def format_model_genome(genome: np.ndarray) -> str:
    """A genome as ``[g0, g1, ...]`` with up to 4 significant digits per gene."""
    return "[" + ", ".join(f"{float(v):.4g}" for v in genome) + "]"
