"""The paper's model keeps every byte of a run folder, a random run and the samples.

The digests were computed from main's code before the capability model reached the search
(main at b0b8416, the same computations on ``PYTHONPATH=/work/main/backend``): a seeded short
novelty run's three files, a random run's two, HIL-Rand and random samples, a batch of vectors
and the default config's JSON. Each must stay exactly these bytes.
"""

from __future__ import annotations

import hashlib
import json

import pytest

from swarmatlas.search.novelty import NoveltyConfig
from swarmatlas.search.random_archive import hil_rand_sequence, random_samples
from swarmatlas.search.runs import run_novelty, run_random
from swarmatlas.workers import tasks

RECORDED = {
    "novelty/archive.jsonl": "1e3db613eb341f6bb6fa20f2b87e581f4bc9e3c4b93ca1353f8a8dead5b55bad",
    "novelty/meta.json": "2718be6edc35a79fc0bd9973eb4c117a5dac568d8e6e0908bc27cb02da5dfa97",
    "novelty/top3.jsonl": "10305350d7ef2c76bd2cb6c43c5bdbed63f1009deef639cbf4a849af23446612",
    "random/archive.jsonl": "00f2f086bc96b34578e9291920ec77924471407a03a484a92dac5d04a052113f",
    "random/meta.json": "6600b9396ce1d782837930c5eb9271beea590bfb9a33f20bd36add122d9bec94",
    "hil_rand": "b0300099f2ac05f9e9702dc2137b2bf19b4698becfd40ec26980884a086b4869",
    "random_samples": "66754d07943f35fa0aa02c4943ab10b10321a7a77b1c76f741b642e574c03599",
    "evaluate_aware": "514b17ff08cffec4b3c67779733d564b4f76c1ccff50ca132da3ff218a850580",
}
CONFIG_JSON = (
    '{"crossover_rate": 0.7, "eta_step_bound": 2, "generations": 50, "k": 14, '
    '"mutation_rate": 0.15, "n_agents": 24, "population": 100, "representation": '
    '"handcrafted-aware", "steps": 1200, "top": 3, "tournament_p": 0.9, "tournament_size": 10, '
    '"velocity_step_bound": 4}'
)


def sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("paper-runs")
    cfg = NoveltyConfig(population=8, generations=3, n_agents=8, steps=40, top=3, k=3)

    def evaluate(g, s, rep):
        return tasks.evaluate(g, s, rep, 8, 40, threads=1)

    run_novelty(cfg, 7, root / "nov", evaluate)
    run_random(11, 30, "handcrafted-aware", root / "rnd", evaluate, n_agents=8, steps=40)
    return root


@pytest.mark.parametrize(
    "name",
    ["novelty/archive.jsonl", "novelty/meta.json", "novelty/top3.jsonl", "random/archive.jsonl",
     "random/meta.json"],
)  # fmt: skip
def test_run_folders_keep_their_bytes(runs, name) -> None:
    folder, file = name.split("/")
    path = runs / {"novelty": "nov", "random": "rnd"}[folder] / file
    assert sha(path.read_bytes()) == RECORDED[name]


def test_samples_vectors_and_config_keep_their_bytes() -> None:
    g, s = hil_rand_sequence(5, 20)
    assert sha(g.tobytes() + s.tobytes()) == RECORDED["hil_rand"]
    g, s = random_samples(5, 20)
    assert sha(g.tobytes() + s.tobytes()) == RECORDED["random_samples"]
    v = tasks.evaluate(g, s, "handcrafted-aware", 10, 50, threads=1)
    assert sha(v.tobytes()) == RECORDED["evaluate_aware"]
    assert json.dumps(NoveltyConfig().to_dict(), sort_keys=True) == CONFIG_JSON
    assert "model" not in NoveltyConfig().to_dict()
