"""Settings from SWARMATLAS_* variables; the serve subcommand's options."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from swarmatlas.cli.serve import add_serve_parser, run_serve
from swarmatlas.config import LIMITS, Settings


def test_settings_read_the_environment(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("SWARMATLAS_PORT", "8123")
    monkeypatch.setenv("SWARMATLAS_WORKERS", "0")
    monkeypatch.setenv("SWARMATLAS_DATA_DIR", str(tmp_path))
    s = Settings()
    assert (s.port, s.workers, s.host) == (8123, 0, "127.0.0.1")
    assert s.db_url == f"sqlite:///{(tmp_path / 'swarmatlas.db').resolve()}"
    assert s.renders_dir == tmp_path / "renders"


def test_explicit_database_url_wins(tmp_path: Path) -> None:
    s = Settings(data_dir=tmp_path, database_url="sqlite:///elsewhere.db")
    assert s.db_url == "sqlite:///elsewhere.db"


def test_bad_environment_value_names_the_field(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SWARMATLAS_PORT", "99999")
    with pytest.raises(ValueError, match="port"):
        Settings()


def test_serve_parser_options_and_bad_workers(capsys: pytest.CaptureFixture[str]) -> None:
    parser = argparse.ArgumentParser(prog="swarmatlas")
    add_serve_parser(parser.add_subparsers())
    args = parser.parse_args(["serve", "--port", "9001", "--workers", "-3", "--data-dir", "d"])
    assert args.func is run_serve
    assert (args.port, args.workers, args.data_dir) == (9001, -3, Path("d"))
    assert args.func(args) == 2
    assert "workers" in capsys.readouterr().out


def test_limits_are_the_documented_ones() -> None:
    assert LIMITS.population == (2, 1000)
    assert LIMITS.generations == (1, 500)
    assert LIMITS.steps == (1, 20000)
    assert LIMITS.agents == (2, 200)
    assert LIMITS.k == (2, 100)
    assert LIMITS.samples == (1, 100_000)
