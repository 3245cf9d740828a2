"""The ``swarmatlas`` command line: simulate, gallery, search, cluster, serve."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from swarmatlas import __version__


def build_parser() -> argparse.ArgumentParser:
    from swarmatlas.cli import gallery as gallery_cmd
    from swarmatlas.cli import search as search_cmd
    from swarmatlas.cli import serve as serve_cmd
    from swarmatlas.cli import simulate as simulate_cmd

    parser = argparse.ArgumentParser(
        prog="swarmatlas",
        description="Discover the emergent behaviours of heterogeneous robot swarms.",
    )
    parser.add_argument("--version", action="version", version=f"swarmatlas {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    simulate_cmd.add_simulate_parser(sub)
    gallery_cmd.add_gallery_parser(sub)
    search_cmd.add_search_parser(sub)
    search_cmd.add_cluster_parser(sub)
    serve_cmd.add_serve_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``swarmatlas`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
