"""``swarmatlas report``: a data folder's taxonomy (by id or name) or an export file becomes a
static folder; the render cache is reused; bad arguments are one clear line."""

from __future__ import annotations

import html
import json
from pathlib import Path

import pytest
from sqlmodel import Session

from swarmatlas.cli import main
from swarmatlas.config import Settings
from swarmatlas.sessions.renders import render_key
from swarmatlas.store import exchange
from swarmatlas.store import taxonomies as repo
from swarmatlas.store.db import init_db, make_engine

GENOMES = (
    [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24],
    [-0.7, 0.3, 1.0, 1.0, -0.7, 0.3, 1.0, 1.0, 0.5],
)


def _data_folder(root: Path) -> Path:
    data = root / "data"
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    init_db(engine)
    with Session(engine) as db:
        tax = repo.create_taxonomy(db, name="Lab shapes", labels=["Eye", "Snake"])
        assert tax.id is not None
        for i, (genome, label) in enumerate(zip(GENOMES, ("Eye", ""), strict=True)):
            repo.create_discovery(
                db, taxonomy_id=tax.id, genome=genome, seed=i, n_agents=12, steps=60, label=label
            )
    engine.dispose()
    return data


def test_a_taxonomy_of_the_data_folder_by_name_reuses_the_render_cache(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = _data_folder(tmp_path)
    settings = Settings(data_dir=data)
    picture = {"size": settings.render_size, "frame_every": settings.render_frame_every}
    cached = settings.renders_dir / f"{render_key(GENOMES[0], 0, 12, 60, picture)}.gif"
    cached.parent.mkdir(parents=True)
    cached.write_bytes(b"GIF89a the cached render")  # not a real picture: proves it was reused
    out = tmp_path / "report"
    code = main(["report", "Lab shapes", "--out", str(out), "--data-dir", str(data)])
    assert code == 0
    assert "1 GIFs from the render cache, 1 rendered" in capsys.readouterr().out
    assert (out / "gifs" / "discovery-1.gif").read_bytes() == cached.read_bytes()
    assert (out / "gifs" / "discovery-2.gif").read_bytes()[:6] == b"GIF89a"
    run = json.loads((out / "genomes" / "discovery-2.json").read_text())
    assert run["genome"] == GENOMES[1] and (run["seed"], run["n_agents"], run["steps"]) == (
        1,
        12,
        60,
    )
    assert run["link"] == (
        "http://127.0.0.1:8000/playground?model=paper&genome=-0.7,0.3,1,1,-0.7,0.3,1,1,12/24"
        "&seed=1&agents=12&steps=60"
    )
    assert json.loads((out / "taxonomy.json").read_text())["taxonomy"]["name"] == "Lab shapes"
    page = (out / "index.html").read_text()
    assert 'src="gifs/discovery-1.gif"' in page and "Eye" in page and "(unlabelled)" in page
    assert "http://127.0.0.1:8000/playground?model=paper" in page
    assert "<script" not in page and 'src="http' not in page  # nothing fetched from elsewhere
    assert not (out / "robustness").exists()  # nothing computed: no section


def test_an_export_file_by_path_with_another_link_base(tmp_path: Path) -> None:
    data = _data_folder(tmp_path)
    engine = make_engine(f"sqlite:///{data / 'swarmatlas.db'}")
    with Session(engine) as db:
        export = exchange.export_json(db, taxonomy_id=1)
    engine.dispose()
    export["discoveries"] = export["discoveries"][1:]
    file = tmp_path / "shared.json"
    file.write_text(json.dumps(export))
    out = tmp_path / "r2"
    base = "https://atlas.example.org/lab"
    code = main(
        [
            "report",
            str(file),
            "--out",
            str(out),
            "--link-base",
            base,
            "--data-dir",
            str(tmp_path / "none"),
        ]
    )
    assert code == 0
    assert [p.name for p in (out / "gifs").iterdir()] == ["discovery-2.gif"]
    page = html.unescape((out / "index.html").read_text())
    assert f"{base}/playground?model=paper&genome=" in page


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["Nope"], "no taxonomy 'Nope' in this data folder (an id or a name: 'Lab shapes')"),
        (["missing.json"], "missing.json: no such export file"),
        (["1", "--link-base", "atlas.org"], "--link-base must be an http:// or https:// URL"),
        (["@newer"], "export format version 3, made by a newer SwarmAtlas; this one reads 1 to 2"),
    ],
)  # fmt: skip
def test_bad_arguments_are_one_line_naming_what_is_wrong(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], message: str
) -> None:
    data = _data_folder(tmp_path)
    if args == ["@newer"]:
        newer = tmp_path / "newer.json"
        newer.write_text(json.dumps({"format": "swarmatlas-taxonomy", "version": 3}))
        args = [str(newer)]
    code = main(["report", *args, "--out", str(tmp_path / "o"), "--data-dir", str(data)])
    assert code == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
