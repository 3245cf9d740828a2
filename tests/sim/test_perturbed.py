"""The perturbed path: nominal settings give the paper's bytes; noise, delay and gains do what
they say; the same request gives the same numbers."""

from __future__ import annotations

import numpy as np
import pytest

from swarmatlas.gallery import gallery
from swarmatlas.genome import GenomeError
from swarmatlas.sim.perturbed import Perturbation, simulate_perturbed_batch, wheel_gains
from swarmatlas.sim.simulate import simulate_batch

GALLERY = np.array([b.genome for b in gallery()])
#: Turns differently with the sensor off and on (so a heading change tells which was applied).
TURNER = np.array([0.9, 0.3, -0.4, 0.8, 0.2, 0.9, 0.7, -0.6, 0.5])


def _same(a, b, *, sensors: bool = True) -> bool:
    same = np.array_equal(a.aware, b.aware) and np.array_equal(a.final_positions, b.final_positions)
    if a.trajectories is not None:
        for ta, tb in zip(a.trajectories, b.trajectories, strict=True):
            same = same and np.array_equal(ta.positions, tb.positions)
            same = same and np.array_equal(ta.headings, tb.headings)
            same = same and (not sensors or np.array_equal(ta.sensors, tb.sensors))
    return bool(same)


@pytest.mark.parametrize("n_agents", [12, 24, 48])
def test_nominal_perturbation_reproduces_the_paper_run_bit_for_bit(n_agents):
    seeds = np.arange(GALLERY.shape[0])
    paper = simulate_batch(GALLERY, seeds, n_agents=n_agents, steps=300, trajectory=True)
    forced = simulate_perturbed_batch(
        GALLERY, seeds, Perturbation(), n_agents=n_agents, steps=300, trajectory=True, force=True
    )
    assert _same(paper, forced)


def test_the_same_request_gives_the_same_numbers_alone_or_in_a_batch():
    p = Perturbation(false_positive=0.05, false_negative=0.1, gain_spread=0.2, delay=3)
    a = simulate_perturbed_batch(GALLERY[:6], [0, 1, 2, 3, 4, 5], p, steps=400)
    b = simulate_perturbed_batch(GALLERY[:6], [0, 1, 2, 3, 4, 5], p, steps=400)
    alone = simulate_perturbed_batch(GALLERY[3:4], [3], p, steps=400, threads=1)
    assert _same(a, b)
    assert np.array_equal(a.aware[3], alone.aware[0])
    assert not np.array_equal(a.aware, simulate_batch(GALLERY[:6], range(6), steps=400).aware)


def test_full_false_negative_rate_makes_a_sensor_never_fire():
    p = Perturbation(false_negative=1.0)
    run = simulate_perturbed_batch([TURNER], [4], p, steps=300, trajectory=True)
    assert run.trajectories is not None
    assert run.trajectories[0].sensors.max() == 0
    # a sensor that never fires moves each agent as its sensor-off wheels say, always
    blind = TURNER.copy()
    blind[2:4], blind[6:8] = blind[0:2], blind[4:6]
    # (whose own readings do fire: only what the agents do is compared)
    assert _same(run, simulate_batch([blind], [4], steps=300, trajectory=True), sensors=False)
    # the true readings of the nominal run do fire (so the check above is not vacuous)
    nominal = simulate_batch([TURNER], [4], steps=300, trajectory=True)
    assert nominal.trajectories is not None and nominal.trajectories[0].sensors.max() == 1


@pytest.mark.parametrize("delay", [0, 1, 5])
def test_delay_shifts_actuation_by_that_many_ticks(delay):
    run = simulate_perturbed_batch(
        [TURNER], [2], Perturbation(delay=delay), steps=200, trajectory=True
    )
    assert run.trajectories is not None
    traj = run.trajectories[0]
    types = traj.types.astype(int)
    w = (TURNER[:8].reshape(2, 4)[:, [0, 2]] - TURNER[:8].reshape(2, 4)[:, [1, 3]]) / 10.0
    turn = np.diff(traj.headings.astype(np.float64), axis=0)  # (steps, N): tick t + 1's turn
    applied = np.abs(turn - w[types, 1]) < np.abs(turn - w[types, 0])  # sensor on was applied
    readings = traj.sensors.astype(bool)  # readings[f]: after tick f
    expected = np.zeros_like(applied)
    expected[delay:] = readings[: readings.shape[0] - 1 - delay]
    assert readings.any() and not readings.all()
    assert np.array_equal(applied, expected)


def test_wheel_gains_spread_within_their_range_and_change_the_run():
    gains = wheel_gains(3, 48, 0.2)
    assert gains.shape == (48, 2) and gains.min() >= 0.8 and gains.max() <= 1.2
    assert np.array_equal(gains, wheel_gains(3, 48, 0.2))
    assert not np.array_equal(gains, wheel_gains(4, 48, 0.2))
    assert np.array_equal(wheel_gains(3, 48, 0.0), np.ones((48, 2)))
    spread = simulate_perturbed_batch(GALLERY[:3], [0, 1, 2], Perturbation(gain_spread=0.2))
    assert not np.array_equal(spread.aware, simulate_batch(GALLERY[:3], [0, 1, 2]).aware)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"false_positive": 1.5}, "false_positive"),
        ({"false_negative": -0.1}, "false_negative"),
        ({"gain_spread": 1.0}, "gain_spread"),
        ({"delay": -1}, "delay"),
        ({"delay": 2.5}, "delay"),
    ],
)
def test_a_perturbation_out_of_range_is_refused_naming_the_field(kwargs, field):
    with pytest.raises(GenomeError, match=field):
        Perturbation(**kwargs)
