"""The command line as Markdown, read from the argparse parsers themselves.

The documentation site's command-line page is made from this at every build (the mkdocs hook
``docs/hooks/reference.py``), so a new command or flag appears there without anyone writing it
down, and the page can never list a flag the program does not have.
"""

from __future__ import annotations

import argparse
import html
from collections.abc import Iterator

#: The line in ``docs/reference/cli.md`` that the generated reference replaces.
MARKER = "<!-- swarmatlas-cli-reference -->"


def commands(
    parser: argparse.ArgumentParser, path: tuple[str, ...] = ("swarmatlas",)
) -> Iterator[tuple[tuple[str, ...], argparse.ArgumentParser]]:
    """Every (sub)command, depth first in the order it was registered: ``(words, parser)``,
    e.g. ``(("swarmatlas", "search", "novelty"), <parser>)``."""
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from commands(sub, (*path, name))


#: Usage lines wrap at this width, whatever terminal builds the site ($COLUMNS would change it).
WIDTH = 88


def _usage(parser: argparse.ArgumentParser) -> str:
    formatter = argparse.HelpFormatter(prog=parser.prog, width=WIDTH)
    formatter.add_usage(parser.usage, parser._actions, parser._mutually_exclusive_groups, "")
    return formatter.format_help().strip()


def _cell(text: str) -> str:
    """Text safe inside a Markdown table cell (no HTML, no column breaks, one line)."""
    return html.escape(" ".join(text.split()), quote=False).replace("|", "\\|")


def _help(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    if not action.help or action.help == argparse.SUPPRESS:
        return ""
    # argparse's own expansion of %(default)s, %(choices)s, ... (as --help prints it)
    return parser._get_formatter()._expand_help(action)


def _metavar(action: argparse.Action) -> str:
    if isinstance(action.metavar, tuple):  # one name per value of nargs=N
        return " ".join(action.metavar)
    if action.metavar:
        return action.metavar
    if action.choices:
        return "{" + ",".join(map(str, action.choices)) + "}"
    return action.dest if not action.option_strings else action.dest.upper()


def _names(action: argparse.Action) -> str:
    if not action.option_strings:  # a positional argument
        return f"`{_metavar(action)}`"
    shown = ", ".join(f"`{n}`" for n in action.option_strings)
    if action.nargs != 0:
        shown += f" `{_metavar(action)}`"
    return shown


def _default(action: argparse.Action) -> str:
    if action.required and action.option_strings:
        return "required"
    if action.nargs == 0 or action.default in (None, argparse.SUPPRESS, []) or action.required:
        return ""
    return f"`{action.default}`"


def command_markdown(words: tuple[str, ...], parser: argparse.ArgumentParser) -> str:
    """One command's section: heading, usage, description and a table of its arguments."""
    usage = _usage(parser)
    lines = [f"## {' '.join(words)}", "", "```text", usage, "```", ""]
    if parser.description:
        lines += [" ".join(parser.description.split()), ""]
    rows = [
        a
        for a in parser._actions
        if not isinstance(a, (argparse._HelpAction, argparse._SubParsersAction))
    ]
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    for action in subs:
        names = ", ".join(f"`{n}`" for n in action.choices)
        lines += [f"Commands: {names}.", ""]
    if rows:
        lines += ["| argument | default | what |", "|---|---|---|"]
        lines += [f"| {_names(a)} | {_default(a)} | {_cell(_help(parser, a))} |" for a in rows]
        lines.append("")
    return "\n".join(lines)


def cli_markdown(parser: argparse.ArgumentParser | None = None) -> str:
    """The whole command line (``swarmatlas.cli.build_parser()`` unless ``parser`` is given)."""
    if parser is None:
        from swarmatlas.cli import build_parser

        parser = build_parser()
    return "\n".join(command_markdown(words, p) for words, p in commands(parser))
