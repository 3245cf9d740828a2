"""The ``search novelty``, ``search random`` and ``cluster`` subcommands, end to end."""

from __future__ import annotations

import argparse
import json

import pytest

from swarmatlas.cli.search import add_cluster_parser, add_search_parser

NOVELTY = [
    "search",
    "novelty",
    "--population",
    "10",
    "--generations",
    "3",
    "--k",
    "4",
    "--steps",
    "100",
    "--seed",
    "1",
    "--no-progress",
]


def run_cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="swarmatlas")
    sub = parser.add_subparsers(dest="command", required=True)
    add_search_parser(sub)
    add_cluster_parser(sub)
    args = parser.parse_args(argv)
    return args.func(args)


def _files(run):
    return {p.name: p.read_bytes() for p in sorted(run.iterdir())}


def test_novelty_run_writes_the_documented_files_and_repeats_byte_for_byte(tmp_path) -> None:
    assert run_cli([*NOVELTY, "--out", str(tmp_path / "a")]) == 0
    assert run_cli([*NOVELTY, "--out", str(tmp_path / "b")]) == 0
    a = _files(tmp_path / "a")
    assert set(a) == {"archive.jsonl", "top3.jsonl", "meta.json"}
    assert a == _files(tmp_path / "b")
    lines = [json.loads(x) for x in a["archive.jsonl"].decode().splitlines()]
    assert len(lines) == 30 and [x["generation"] for x in lines] == [i // 10 for i in range(30)]
    assert list(lines[0]) == ["generation", "genome", "seed", "vector", "novelty"]
    assert len(lines[0]["genome"]) == 9 and len(lines[0]["vector"]) == 15
    assert all(isinstance(x["novelty"], float) for x in lines)
    top = [json.loads(x) for x in a["top3.jsonl"].decode().splitlines()]
    assert [t["generation"] for t in top] == [0, 1, 2]
    gen1 = sorted((x for x in lines if x["generation"] == 1), key=lambda x: -x["novelty"])
    assert top[1]["members"] == gen1[:3]


def test_an_interrupted_novelty_run_resumes_to_the_same_bytes(tmp_path) -> None:
    full, cut = tmp_path / "full", tmp_path / "cut"
    assert run_cli([*NOVELTY, "--out", str(full)]) == 0
    assert run_cli([*NOVELTY, "--out", str(cut)]) == 0
    text = (cut / "archive.jsonl").read_text()
    lines = text.splitlines(keepends=True)
    (cut / "archive.jsonl").write_text("".join(lines[:14]) + lines[14][:20])  # crash mid-write
    assert run_cli([*NOVELTY, "--out", str(cut)]) == 2  # refuses without --resume
    assert run_cli([*NOVELTY, "--out", str(cut), "--resume"]) == 0
    assert _files(cut) == _files(full)


def test_resume_with_other_settings_and_bad_representation_are_refused(tmp_path, capsys) -> None:
    run = tmp_path / "r"
    assert run_cli([*NOVELTY, "--out", str(run)]) == 0
    assert run_cli([*NOVELTY, "--out", str(run), "--resume", "--seed", "2"]) == 2
    assert "seed: 1 there, 2 asked" in capsys.readouterr().err
    assert run_cli([*NOVELTY, "--out", str(tmp_path / "x"), "--representation", "nope"]) == 2
    assert "representation must be one of" in capsys.readouterr().err


def test_random_run_then_cluster_writes_representatives_gifs_and_index(tmp_path) -> None:
    run, out = tmp_path / "rand", tmp_path / "tax"
    argv = [
        "search",
        "random",
        "--samples",
        "120",
        "--steps",
        "60",
        "--seed",
        "3",
        "--representation",
        "handcrafted",
        "--no-progress",
        "--out",
        str(run),
    ]
    assert run_cli(argv) == 0
    lines = [json.loads(x) for x in (run / "archive.jsonl").read_text().splitlines()]
    assert len(lines) == 120 and lines[0]["novelty"] is None and len(lines[0]["vector"]) == 5
    assert lines[119]["generation"] == 1
    assert (
        run_cli(
            [
                "cluster",
                str(run),
                "--method",
                "hierarchical",
                "--k",
                "4",
                "--size",
                "48",
                "--frame-every",
                "30",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    summary = json.loads((out / "representatives.json").read_text())
    assert summary["method"] == "hierarchical" and summary["rule"] == "mean"
    members = summary["members"]
    assert len(members) == 4 and sum(m["size"] for m in members) == 120
    for m in members:
        assert m["genome"] == lines[m["index"]]["genome"] and m["seed"] == lines[m["index"]]["seed"]
        assert (out / m["gif"]).read_bytes()[:3] == b"GIF" and (out / m["png"]).exists()
    html = (out / "index.html").read_text()
    assert html.count("<figure>") == 4 and 'src="cluster_00.gif"' in html


def test_cluster_refuses_a_folder_without_a_run(tmp_path, capsys) -> None:
    assert run_cli(["cluster", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "not a SwarmAtlas run folder" in capsys.readouterr().err


@pytest.mark.parametrize(
    "argv", [["search", "novelty", "--population", "1"], ["search", "random", "--samples", "0"]]
)
def test_bad_sizes_exit_2(tmp_path, argv, capsys) -> None:
    assert run_cli([*argv, "--out", str(tmp_path / "z"), "--no-progress"]) == 2
    assert "must be an integer" in capsys.readouterr().err


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    run = tmp_path_factory.mktemp("cluster") / "rand"
    argv = ["search", "random", "--samples", "150", "--steps", "60", "--seed", "5"]
    assert (
        run_cli([*argv, "--representation", "handcrafted", "--no-progress", "--out", str(run)]) == 0
    )
    return run


def test_cluster_records_the_variant_it_ran(small_run, tmp_path, capsys) -> None:
    out = tmp_path / "tax"
    argv = ["cluster", str(small_run), "--method", "kmedoids-clara", "--k", "5"]
    assert run_cli([*argv, "--size", "32", "--frame-every", "60", "--out", str(out)]) == 0
    assert "(kmedoids-clara)" in capsys.readouterr().err
    summary = json.loads((out / "representatives.json").read_text())
    assert (summary["method"], summary["variant"], summary["rule"]) == (
        "kmedoids",
        "clara",
        "medoid",
    )
    assert len(summary["members"]) == 5 and sum(m["size"] for m in summary["members"]) == 150
    assert "kmedoids-clara, k = 5" in (out / "index.html").read_text()


def _between_k2_and_k150() -> str:
    """A budget in GiB that fits spectral-lanczos on 150 x 5 entries with k = 2 but not 150."""
    from swarmatlas.clustering import estimate_memory

    low, high = (estimate_memory("spectral-lanczos", 150, 5, k) for k in (2, 150))
    assert low < high
    return repr((low + high) / 2 / 2**30)


@pytest.mark.parametrize(
    ("argv", "start"),
    [
        (["--memory-budget", "0.001"], "swarmatlas: error: samples: 150 entries of dimension 5"),
        (
            [
                "--k",
                "150",
                "--method",
                "spectral-lanczos",
                "--memory-budget",
                _between_k2_and_k150(),
            ],
            "swarmatlas: error: k: 150 entries of dimension 5 with spectral-lanczos, k = 150",
        ),
    ],
)
def test_cluster_refuses_what_exceeds_the_memory_budget(
    small_run, tmp_path, capsys, argv, start
) -> None:
    out = tmp_path / "never"
    assert run_cli(["cluster", str(small_run), *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(start) and err.count("\n") == 1 and "the memory budget is" in err
    assert not out.exists()
