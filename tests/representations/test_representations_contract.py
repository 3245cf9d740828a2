"""Contract test over every registered representation, plus the registry's behaviour."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from swarmatlas.genome import random_genomes
from swarmatlas.representations import (
    REQUIREMENTS,
    RepresentationError,
    get_representation,
    register,
    register_factory,
    representation_names,
)
from swarmatlas.representations.base import needs_trajectory
from swarmatlas.representations.registry import unregister
from swarmatlas.sim.simulate import simulate_batch

STEPS = 150
GENOMES = random_genomes(np.random.default_rng(7), 3)
SEEDS = np.array([11, 12, 13])


def _batch(rep, genomes=GENOMES, seeds=SEEDS):
    return simulate_batch(genomes, seeds, steps=STEPS, trajectory=needs_trajectory(rep))


@pytest.mark.parametrize("name", representation_names())
def test_every_representation_honours_the_contract(name: str, weight_files) -> None:
    rep = get_representation(name, weight_files)
    assert rep.name == name
    assert isinstance(rep.dim, int) and rep.dim >= 1
    assert isinstance(rep.type_aware, bool)
    assert set(rep.requires) <= REQUIREMENTS
    vectors = rep.embed(_batch(rep))
    assert vectors.shape == (3, rep.dim)
    assert vectors.dtype == np.float64
    assert np.all(np.isfinite(vectors))
    # deterministic, and row b depends only on simulation b
    assert np.array_equal(rep.embed(_batch(rep)), vectors)
    alone = rep.embed(_batch(rep, GENOMES[1:2], SEEDS[1:2]))
    assert np.array_equal(alone[0], vectors[1])


def test_builtins_are_registered_with_paper_dimensions() -> None:
    assert {"handcrafted", "handcrafted-aware"} <= set(representation_names())
    assert get_representation("handcrafted").dim == 5
    assert not get_representation("handcrafted").type_aware
    aware = get_representation("handcrafted-aware")
    assert aware.dim == 15 and aware.type_aware


def test_handcrafted_vectors_are_the_simulator_features() -> None:
    batch = simulate_batch(GENOMES, SEEDS, steps=STEPS)
    agn = get_representation("handcrafted").embed(batch)
    aware = get_representation("handcrafted-aware").embed(batch)
    assert np.array_equal(agn, batch.agnostic)
    assert np.array_equal(aware, batch.aware)
    assert np.array_equal(aware[:, 10:], agn)  # [A(5), B(5), all(5)]
    agn[0, 0] = 99.0  # a copy: the batch is untouched
    assert batch.agnostic[0, 0] != 99.0


def test_unknown_name_lists_the_registered_ones() -> None:
    with pytest.raises(RepresentationError, match="registered: .*handcrafted-aware"):
        get_representation("resnet-9000")


@dataclass(frozen=True)
class _Constant:
    name: str = "test-constant"
    dim: int = 2
    type_aware: bool = False
    requires: frozenset[str] = frozenset({"features"})

    def embed(self, batch):
        return np.ones((len(batch), self.dim))


def test_register_refuses_duplicates_and_bad_requirements() -> None:
    try:
        register(_Constant())
        assert "test-constant" in representation_names()
        with pytest.raises(RepresentationError, match="already registered"):
            register(_Constant())
        with pytest.raises(RepresentationError, match="unknown"):
            register(_Constant(name="test-bad", requires=frozenset({"telepathy"})))
    finally:
        unregister("test-constant")
    assert "test-constant" not in representation_names()


def test_factories_build_lazily_once() -> None:
    calls = []

    def factory():
        calls.append(1)
        return _Constant(name="test-lazy")

    try:
        register_factory("test-lazy", factory)
        assert "test-lazy" in representation_names() and not calls
        rep = get_representation("test-lazy")
        assert get_representation("test-lazy") is rep and calls == [1]
    finally:
        unregister("test-lazy")


def test_a_factory_runs_once_when_threads_ask_for_it_first_at_once(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import dataclasses
    import threading

    from tests.support import wait_for

    from swarmatlas.representations import registry
    from swarmatlas.representations.handcrafted import HANDCRAFTED, HandcraftedRepresentation

    class CountingLock:
        """The registry's lock, counting the threads that asked for it."""

        def __init__(self) -> None:
            self.lock, self.count, self.asked = threading.RLock(), threading.Lock(), 0

        def __enter__(self) -> None:
            with self.count:
                self.asked += 1
            self.lock.acquire()

        def __exit__(self, *exc: object) -> None:
            self.lock.release()

    lock, release = CountingLock(), threading.Event()
    monkeypatch.setattr(registry, "_building", lock)
    built: list[int] = []

    def slow_factory() -> HandcraftedRepresentation:
        built.append(1)
        assert release.wait(30)  # every thread arrives while the first one builds
        return dataclasses.replace(HANDCRAFTED, name="test-slow")

    registry.register_factory("test-slow", slow_factory)
    try:
        got: list[object] = []
        threads = [
            threading.Thread(target=lambda: got.append(registry.get_representation("test-slow")))
            for _ in range(4)
        ]
        for t in threads:
            t.start()
        wait_for(lambda: lock.asked == 4 and built, what="four threads ask, one builds")
        release.set()
        for t in threads:
            t.join()
        assert len(got) == 4 and len({id(r) for r in got}) == 1 and built == [1]
    finally:
        registry.unregister("test-slow")
