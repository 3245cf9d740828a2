"""Settings from SWARMATLAS_* variables; the serve subcommand's options."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from swarmatlas.cli.serve import add_serve_parser, run_serve
from swarmatlas.config import LIMITS, Settings
from tests.api.support import running_client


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


def test_weights_settings_come_from_the_environment(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    from swarmatlas.representations import learned, resnet, ssl
    from swarmatlas.representations.weights import WeightFiles

    monkeypatch.setenv(resnet.WEIGHTS_ENV, str(tmp_path / "r.pth"))
    monkeypatch.setenv(learned.WEIGHTS_ENV, "")  # empty = not set
    monkeypatch.setenv(ssl.WEIGHTS_ENV, str(tmp_path / "s.npz"))
    s = Settings()
    assert (s.resnet_weights, s.learned_weights) == (tmp_path / "r.pth", None)
    assert s.ssl_weights == tmp_path / "s.npz"
    files = WeightFiles(str((tmp_path / "r.pth").resolve()), None, str(tmp_path / "s.npz"))
    assert s.weight_files() == files == WeightFiles.from_environ()
    both = Settings(resnet_weights=Path("a.pth"), learned_weights=Path("b.npz"))
    assert both.weight_files() == WeightFiles(
        str(Path("a.pth").resolve()), str(Path("b.npz").resolve()), str(tmp_path / "s.npz")
    )


def test_a_server_with_resnet_weights_offers_resnet(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    from swarmatlas.representations import resnet

    pytest.importorskip("torch")
    monkeypatch.setenv(resnet.WEIGHTS_ENV, "")  # not set here; restored after the test
    with running_client(tmp_path / "without") as client:
        reps = {r["name"]: r for r in client.get("/api/options").json()["representations"]}
        assert not reps["resnet"]["available"] and "weights" in reps["resnet"]["reason"]
    weights = resnet.write_random_state_dict(tmp_path / "resnet18.pth", seed=0)
    with running_client(tmp_path / "with", resnet_weights=weights) as client:
        reps = {r["name"]: r for r in client.get("/api/options").json()["representations"]}
        for name in ("resnet", "resnet-aware"):
            assert reps[name]["available"], reps[name]
            assert reps[name]["reason"] is None and reps[name]["dim"] == 512


def test_serve_takes_resnet_weights_and_rejects_a_missing_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    parser = argparse.ArgumentParser(prog="swarmatlas")
    add_serve_parser(parser.add_subparsers())
    missing = tmp_path / "nope.pth"
    args = parser.parse_args(["serve", "--resnet-weights", str(missing), "--data-dir", "d"])
    assert args.resnet_weights == missing
    assert args.func(args) == 2
    out = capsys.readouterr().out
    assert "resnet_weights" in out and str(missing) in out
