"""The ``swarmatlas`` command line: simulate, gallery, models, search, cluster, serve, train,
experiment, study, report."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from swarmatlas import __version__


def build_parser() -> argparse.ArgumentParser:
    from swarmatlas.cli import experiment as experiment_cmd
    from swarmatlas.cli import exports as exports_cmd
    from swarmatlas.cli import gallery as gallery_cmd
    from swarmatlas.cli import models as models_cmd
    from swarmatlas.cli import report as report_cmd
    from swarmatlas.cli import robustness as robustness_cmd
    from swarmatlas.cli import search as search_cmd
    from swarmatlas.cli import serve as serve_cmd
    from swarmatlas.cli import simulate as simulate_cmd
    from swarmatlas.cli import study as study_cmd
    from swarmatlas.cli import swarmsim as swarmsim_cmd
    from swarmatlas.cli import train as train_cmd

    parser = argparse.ArgumentParser(
        prog="swarmatlas",
        description="Discover the emergent behaviours of heterogeneous robot swarms.",
    )
    parser.add_argument("--version", action="version", version=f"swarmatlas {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    simulate_cmd.add_simulate_parser(sub)
    gallery_cmd.add_gallery_parser(sub)
    models_cmd.add_models_parser(sub)
    search_cmd.add_search_parser(sub)
    search_cmd.add_cluster_parser(sub)
    serve_cmd.add_serve_parser(sub)
    train_cmd.add_train_parser(sub)
    experiment_cmd.add_experiment_parser(sub)
    study_cmd.add_study_parser(sub)
    robustness_cmd.add_robustness_parser(sub)
    swarmsim_cmd.add_swarmsim_parser(sub)
    exports_cmd.add_export_controllers_parser(sub)
    report_cmd.add_report_parser(sub)
    return parser


#: Options whose value may start with "-" (a genome such as "-0.7,0.3,...").
_GENOME_OPTIONS = ("--genome",)  # robustness takes one too


def _join_negative_values(argv: Sequence[str]) -> list[str]:
    """Turn ``--genome -0.7,...`` into ``--genome=-0.7,...`` so argparse does not see an option."""
    out: list[str] = []
    tokens = list(argv)
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        if tok in _GENOME_OPTIONS and nxt is not None and nxt[:2] in ("-0", "-1", "-."):
            out.append(f"{tok}={nxt}")
            i += 2
            continue
        out.append(tok)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``swarmatlas`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else argv))
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
