"""The generated reference pages of the documentation site: every command and flag of the real
parsers, every route of the committed OpenAPI schema, put where the pages ask for them."""

from __future__ import annotations

import argparse
import importlib.util
import json
from pathlib import Path
from types import ModuleType

from swarmatlas.cli import build_parser
from swarmatlas.cli.reference import MARKER, cli_markdown, commands

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"


def _hook() -> ModuleType:
    spec = importlib.util.spec_from_file_location("docs_hook", DOCS / "hooks" / "reference.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_cli_reference_names_every_command_and_every_flag() -> None:
    text = cli_markdown()
    found = list(commands(build_parser()))
    assert len(found) > 15  # the subcommands are walked, not only the top level
    for words, parser in found:
        assert f"## {' '.join(words)}\n" in text
        section = text.split(f"## {' '.join(words)}\n", 1)[1].split("\n## ", 1)[0]
        for action in parser._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            for name in action.option_strings or [action.metavar or action.dest]:
                assert f"`{name}`" in section, (words, name)


def test_a_new_flag_appears_in_the_reference_without_writing_it_down() -> None:
    parser = build_parser()
    for words, sub in commands(parser):
        if words == ("swarmatlas", "serve"):
            sub.add_argument("--brand-new-flag", help="a | b <c>")
    text = cli_markdown(parser)
    assert "| `--brand-new-flag` `BRAND_NEW_FLAG` |  | a \\| b &lt;c&gt; |" in text


def test_the_hook_fills_the_cli_page_and_the_rest_page() -> None:
    hook = _hook()
    cli_page = (DOCS / "reference" / "cli.md").read_text()
    assert MARKER in cli_page
    filled = hook.on_page_markdown(cli_page, None, None, None)
    assert MARKER not in filled and "## swarmatlas serve\n" in filled

    rest_page = (DOCS / "reference" / "rest-api.md").read_text()
    assert hook.ROUTES_MARKER in rest_page
    filled = hook.on_page_markdown(rest_page, None, None, None)
    schema = json.loads((ROOT / "frontend" / "src" / "api" / "openapi.json").read_text())
    for path, operations in schema["paths"].items():
        for method in operations:
            assert f"| `{method.upper()}` | `{path}` |" in filled


def test_every_mode_page_lists_every_option_its_sessions_take() -> None:
    from swarmatlas.sessions.mode_options import MODE_OPTIONS

    hook = _hook()
    for mode, model in MODE_OPTIONS.items():
        page = DOCS / "modes" / f"{mode.value}.md"
        text = page.read_text()
        assert f"<!-- swarmatlas-session-options {mode.value} -->" in text, page
        filled = hook.on_page_markdown(text, None, None, None)
        for name, field in model.model_fields.items():
            assert f"| `{name}` | `{json.dumps(field.default)}` |" in filled, (mode, name)
