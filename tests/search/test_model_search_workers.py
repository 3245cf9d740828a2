"""Searches of other capability models end to end through real worker processes, the
``swarmatlas search --model`` command, and the errors a bad model or genome gives."""

from __future__ import annotations

import functools
import json

import numpy as np
import pytest
from test_cli_search import run_cli
from test_model_search import in_domain

from swarmatlas.capability import get_model
from swarmatlas.errors import InvalidInputError
from swarmatlas.genome import GenomeError
from swarmatlas.search.novelty import NoveltyConfig
from swarmatlas.search.runs import read_archive, run_novelty, run_random
from swarmatlas.workers import tasks
from swarmatlas.workers.pool import SerialPool, WorkerPool

STEPS = 30


@pytest.fixture(scope="module")
def pool():
    with WorkerPool(2, steps=STEPS) as p:
        p.warm()
        yield p


@pytest.mark.parametrize(
    ("name", "representation"),
    [("three-types", "handcrafted-aware"), ("two-sensor", "handcrafted"), ("large", "ssl")],
)
def test_a_models_search_runs_in_worker_processes(pool, tmp_path, name, representation) -> None:
    model = get_model(name)
    cfg = NoveltyConfig(
        population=6, generations=2, k=3, top=2, steps=STEPS, model=model,
        representation=representation,
    )  # fmt: skip
    search = run_novelty(cfg, 4, tmp_path / "run", functools.partial(pool.evaluate, model=model))
    archive = read_archive(tmp_path / "run")
    assert archive.model == model and archive.genomes.shape == (12, model.genome_length)
    assert in_domain(model, archive.genomes)
    assert np.array_equal(archive.vectors, search.archive.vectors)
    if representation == "handcrafted-aware":
        assert archive.vectors.shape[1] == 5 * (model.n_types + 1)
    # the workers' vectors are this process's, bit for bit
    here = tasks.evaluate(
        archive.genomes, archive.seeds, representation, steps=STEPS, threads=1, model=model
    )
    assert np.array_equal(here, archive.vectors)
    meta = json.loads((tmp_path / "run" / "meta.json").read_text())
    assert meta["config"]["model"] == name and meta["config"]["n_agents"] == model.n_agents


def test_a_random_run_of_a_model_resumes_from_its_file(pool, tmp_path) -> None:
    model = get_model("three-types")
    evaluate = functools.partial(pool.evaluate, model=model)
    first = run_random(2, 8, "handcrafted", tmp_path / "r", evaluate, n_agents=24, steps=STEPS,
                       model=model)  # fmt: skip
    again = run_random(2, 8, "handcrafted", tmp_path / "r", evaluate, n_agents=24, steps=STEPS,
                       model=model, resume=True)  # fmt: skip
    assert np.array_equal(first.archive.genomes, again.archive.genomes)
    assert read_archive(tmp_path / "r").genomes.shape == (8, 14)


def test_pools_refuse_a_wrong_genome_length_and_another_n_naming_the_field(pool) -> None:
    model = get_model("three-types")
    nine = np.zeros((2, 9)) + 0.5
    for p in (pool, SerialPool(steps=STEPS)):
        with pytest.raises(GenomeError, match="exactly 14 genes"):
            p.submit_evaluate(nine, np.array([0, 1]), "handcrafted", model=model)
        with pytest.raises(InvalidInputError, match="N = 96") as exc:
            p.evaluate(nine, np.array([0, 1]), "handcrafted", model=get_model("large"), n_agents=24)
        assert exc.value.field == "n_agents"
        with pytest.raises(InvalidInputError, match="2 types") as exc:
            p.evaluate(nine, np.array([0, 1]), "learned-aware", model=model)
        assert exc.value.field == "representation"
    empty = pool.evaluate(np.zeros((0, 14)), np.zeros(0, np.int64), "handcrafted-aware",
                          model=model)  # fmt: skip
    assert empty.shape == (0, 20)


def test_search_command_takes_a_model_name_or_file(tmp_path, capsys) -> None:
    base = ["--population", "4", "--generations", "2", "--k", "2", "--steps", str(STEPS),
            "--no-progress"]  # fmt: skip
    out = tmp_path / "three"
    assert run_cli(["search", "novelty", "--model", "three-types", *base, "--out", str(out)]) == 0
    assert json.loads((out / "archive.jsonl").read_text().splitlines()[0]) == {
        "model": "three-types"
    }
    tax = tmp_path / "tax"
    argv = ["cluster", str(out), "--k", "2", "--size", "48", "--frame-every", "10"]
    assert run_cli([*argv, "--out", str(tax)]) == 0  # rendered under the archive's model
    summary = json.loads((tax / "representatives.json").read_text())
    assert summary["model"] == "three-types" and len(summary["members"]) == 2
    assert (tax / "cluster_00.gif").read_bytes()[:6] == b"GIF89a"
    own = get_model("two-sensor").to_json() | {"name": "my-two-sensor"}
    (tmp_path / "mine.json").write_text(json.dumps(own))
    out2 = tmp_path / "mine"
    argv = ["search", "random", "--model", str(tmp_path / "mine.json"), "--samples", "5",
            "--representation", "handcrafted", "--steps", str(STEPS), "--no-progress"]  # fmt: skip
    assert run_cli([*argv, "--out", str(out2)]) == 0
    loaded = read_archive(out2)
    assert loaded.model.name == "my-two-sensor" and loaded.genomes.shape == (5, 9)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--model", "nope"], "--model: model 'nope' is not a capability model"),
        (["--model", "missing.json"], "--model: model file 'missing.json' does not exist"),
        (["--model", "large", "--agents", "30"], "--agents: n_agents is set by"),
        (["--model", "three-types", "--representation", "learned-aware"], "2 types"),
    ],
)
def test_search_command_with_a_bad_model_exits_2(tmp_path, capsys, args, message) -> None:
    argv = ["search", "random", *args, "--samples", "3", "--steps", "5", "--no-progress"]
    assert run_cli([*argv, "--out", str(tmp_path / "x")]) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_a_dask_cluster_evaluates_a_models_genomes(dask_cluster) -> None:
    from swarmatlas.workers.dask_pool import DaskPool

    model = get_model("three-types")
    genomes = model.random_genomes(np.random.default_rng(8), 10)
    seeds = np.arange(10, dtype=np.int64)
    with DaskPool(dask_cluster.address, chunk=4, steps=STEPS) as dask:
        dask.warm()
        got = dask.evaluate(genomes, seeds, "handcrafted-aware", model=model)
    want = tasks.evaluate(genomes, seeds, "handcrafted-aware", steps=STEPS, threads=1, model=model)
    assert got.shape == (10, 20) and np.array_equal(got, want)
