"""``swarmatlas study create|participants|export|list`` on a data folder, and the admin token
settings (an owner-only file, never both, never a short token)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from swarmatlas.cli import main
from swarmatlas.config import AdminTokenError, Settings
from tests.api.study_support import ADMIN, QUICK, bearer, two_conditions
from tests.api.support import running_client


@pytest.fixture(autouse=True)
def no_token_in_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SWARMATLAS_ADMIN_TOKEN", raising=False)
    monkeypatch.delenv("SWARMATLAS_ADMIN_TOKEN_FILE", raising=False)


def token_file(tmp_path: Path, mode: int = 0o600, text: str = ADMIN) -> Path:
    path = tmp_path / "admin-token"
    path.write_text(text + "\n")
    path.chmod(mode)
    return path


def test_an_admin_token_file_must_be_owner_only_and_long_enough(tmp_path: Path) -> None:
    assert Settings(admin_token_file=token_file(tmp_path)).admin_secret() == ADMIN
    for mode in (0o644, 0o640, 0o604, 0o620):
        with pytest.raises(AdminTokenError, match="chmod 600"):
            Settings(admin_token_file=token_file(tmp_path, mode)).admin_secret()
    with pytest.raises(AdminTokenError, match="at least 16"):
        Settings(admin_token_file=token_file(tmp_path, text="short")).admin_secret()
    with pytest.raises(AdminTokenError, match="not both"):
        Settings(admin_token=ADMIN, admin_token_file=token_file(tmp_path)).admin_secret()
    with pytest.raises(AdminTokenError, match="No such file"):
        Settings(admin_token_file=tmp_path / "missing").admin_secret()
    assert Settings(admin_token="").admin_secret() is None


def test_study_create_needs_an_admin_token_and_checks_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    data = tmp_path / "data"
    spec = tmp_path / "study.json"
    spec.write_text(json.dumps(two_conditions()))
    assert main(["study", "create", str(spec), "--data-dir", str(data)]) == 2
    err = capsys.readouterr().err
    assert "SWARMATLAS_ADMIN_TOKEN" in err and "--admin-token-file" in err
    assert err.count("\n") == 1  # one line
    loose = token_file(tmp_path, 0o644)
    assert (
        main(
            [
                "study",
                "create",
                str(spec),
                "--data-dir",
                str(data),
                "--admin-token-file",
                str(loose),
            ]
        )
        == 2
    )
    assert "chmod 600" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**two_conditions(), "order": "shuffled"}))
    monkeypatch.setenv("SWARMATLAS_ADMIN_TOKEN", ADMIN)
    assert main(["study", "create", str(bad), "--data-dir", str(data)]) == 2
    err = capsys.readouterr().err
    assert "order" in err and err.count("\n") == 1
    assert main(["study", "create", str(tmp_path / "none.json"), "--data-dir", str(data)]) == 2
    assert "none.json" in capsys.readouterr().err


def test_the_cli_defines_hands_out_and_exports_a_study_the_server_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    data = tmp_path / "data"
    spec = tmp_path / "study.json"
    spec.write_text(json.dumps(two_conditions(name="CLI study")))
    monkeypatch.setenv("SWARMATLAS_ADMIN_TOKEN", ADMIN)
    assert main(["study", "create", str(spec), "--data-dir", str(data)]) == 0
    assert capsys.readouterr().out.startswith("study 1: CLI study (2 conditions, counterbalanced)")
    assert (
        main(
            [
                "study",
                "participants",
                "CLI study",
                "--add",
                "2",
                "--data-dir",
                str(data),
                "--base-url",
                "http://lab-pc.local:8000",
            ]
        )
        == 0
    )
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 2
    codes, urls = zip(*(line.split("\t") for line in lines), strict=True)
    assert all(
        u.startswith(f"http://lab-pc.local:8000/join/{c}#")
        for c, u in zip(codes, urls, strict=True)
    )
    tokens = [u.split("#", 1)[1] for u in urls]

    with running_client(data, admin_token=ADMIN) as client:  # the server runs the study
        for token in tokens:
            me = client.post("/api/me/begin", headers=bearer(token)).json()
            sid, tax = me["current"]["session_id"], me["taxonomy_id"]
            client.post(
                f"/api/sessions/{sid}/events",
                json={"kind": "shown", "generation": 0},
                headers=bearer(token),
            )
            client.post(
                f"/api/taxonomies/{tax}/discoveries",
                json={"session_id": sid, "generation": 0, "tile": 2, "label": "Ring"},
                headers=bearer(token),
            )
            client.post("/api/me/finish", headers=bearer(token))

    assert main(["study", "participants", "1", "--data-dir", str(data)]) == 0
    listing = capsys.readouterr().out
    assert all(code in listing for code in codes) and "0/2 done" in listing
    assert (
        main(["study", "participants", "1", "--revoke", codes[1].lower(), "--data-dir", str(data)])
        == 0
    )
    assert f"revoked {codes[1]}" in capsys.readouterr().out
    out = tmp_path / "export"
    assert main(["study", "export", "CLI study", "--out", str(out), "--data-dir", str(data)]) == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "answers.csv",
        "decisions.csv",
        "results.json",
        "study.json",
    ]
    rows = list(csv.DictReader((out / "decisions.csv").open()))
    saved = [r for r in rows if r["kind"] == "saved"]
    assert sorted(r["participant"] for r in saved) == sorted(codes)
    assert all(r["label"] == "Ring" and r["seed"] and r["vA_l0"] for r in saved)
    study = json.loads((out / "study.json").read_text())
    assert [p["revoked"] for p in study["participants"]] == [False, True]
    assert json.loads((out / "results.json").read_text())["participants"] == 2
    assert main(["study", "list", "--data-dir", str(data)]) == 0
    assert "CLI study" in capsys.readouterr().out
    assert main(["study", "export", "nope", "--out", str(out), "--data-dir", str(data)]) == 2
    assert "no study is called 'nope'" in capsys.readouterr().err


def test_participants_of_a_study_that_does_not_exist(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["study", "participants", "7", "--add", "1", "--data-dir", str(tmp_path)]) == 2
    assert "study 7 does not exist" in capsys.readouterr().err


def test_the_server_shows_the_study_the_cli_made(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("SWARMATLAS_ADMIN_TOKEN", ADMIN)
    spec = tmp_path / "s.json"
    spec.write_text(
        json.dumps({"name": "Q", "conditions": [{"mode": "hil-rand", "options": QUICK}]})
    )
    assert main(["study", "create", str(spec), "--data-dir", str(tmp_path / "d")]) == 0
    with running_client(tmp_path / "d", admin_token=ADMIN) as client:
        cond = client.get("/api/studies/1", headers=bearer(ADMIN)).json()["conditions"][0]
        assert cond["options"] == {  # a condition names its capability model
            "model": "paper",
            "seed": 0,
            "n_agents": 24,
            "steps": 60,
            "samples": 150,
            "page_size": 8,
        }
