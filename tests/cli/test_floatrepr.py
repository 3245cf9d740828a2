"""The CLI's compiled JSON writer prints exactly what ``repr`` and ``json.dumps`` print."""

from __future__ import annotations

import functools
import json

import numpy as np
import pytest

from swarmatlas.cli import simulate as cli_simulate
from swarmatlas.cli.floatrepr import json_lines, reprs, shortest
from swarmatlas.genome import random_genomes
from swarmatlas.sim.simulate import simulate_batch


def _written(values: np.ndarray) -> list[str | None]:
    buf, ends = reprs(np.ascontiguousarray(values, dtype=np.float64))
    text, out, start = buf.tobytes().decode(), [], 0
    for end in ends:
        if end < 0:
            out.append(None)
            continue
        out.append(text[start:end])
        start = end
    return out


@functools.cache
def _cases() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(0)
    powers2 = np.array([2.0**k for k in range(-1022, 1024)])
    return {
        # every exponent: random bit patterns of both signs
        "bits": rng.integers(-(2**63), 2**63 - 1, 400_000, dtype=np.int64).view(np.float64),
        "positions": rng.random(200_000) * 500.0,
        "features": rng.normal(size=200_000) * 10.0 ** rng.integers(-9, 3, 200_000),
        "headings": rng.normal(size=100_000) * 1000.0,
        "powers of 2 and neighbours": np.concatenate(
            [powers2, np.nextafter(powers2, 0.0), np.nextafter(powers2, np.inf)]
        ),
        "powers of 10 and neighbours": np.concatenate(
            [10.0 ** np.arange(-307, 309), np.nextafter(10.0 ** np.arange(-307, 309), 0.0)]
        ),
        "integers": np.concatenate([np.arange(0.0, 5000.0), 2.0 ** np.arange(40, 80)]),
        "notation edges": np.array(
            [
                1e-5,
                1e-4,
                9.999999999999999e-05,
                0.00011,
                1e15,
                1e16,
                9999999999999998.0,
                1e22,
                2.0**53 - 1,
                2.0**53,
                2.0**53 + 2,
                0.1,
                0.2,
                0.3,
                1 / 3,
                2.2250738585072014e-308,
                1.7976931348623157e308,
                0.0,
                -0.0,
                123456789012345678.0,
            ]  # fmt: skip
        ),
    }


@pytest.mark.parametrize("name", list(_cases()))
def test_every_double_is_written_as_repr_writes_it(name: str) -> None:
    values = _cases()[name]
    got = _written(values)
    for x, text in zip(values.tolist(), got, strict=True):
        if text is None:  # left to Python: NaN, infinities, subnormal numbers only
            assert x != x or abs(x) == float("inf") or 0 < abs(x) < 2.2250738585072014e-308
        else:
            assert text == repr(x), (x, text)


def test_nan_infinity_and_subnormals_are_left_to_python() -> None:
    assert _written(np.array([np.nan, np.inf, -np.inf, 5e-324, 1e-310, 1.5])) == [
        None, None, None, None, None, "1.5"
    ]  # fmt: skip


def test_shortest_gives_digits_without_trailing_zeros() -> None:
    assert shortest(1 << 52, 0 - 52) == (1, 0)  # 1.0
    assert shortest(0x1999999999999A, -56) == (1, -1)  # 0.1


@pytest.mark.parametrize(("n_agents", "steps"), [(24, 1200), (2, 100), (31, 300)])
def test_json_lines_are_the_bytes_of_json_dumps(n_agents: int, steps: int) -> None:
    genomes = random_genomes(np.random.default_rng(3), 40)
    batch = simulate_batch(genomes, np.arange(40), n_agents=n_agents, steps=steps)
    want = "".join(
        json.dumps(cli_simulate.result_json(batch.result(i))) + "\n" for i in range(len(batch))
    )
    assert json_lines(batch) == want.encode()


def test_a_batch_with_a_number_it_does_not_write_goes_to_json_dumps() -> None:
    batch = simulate_batch(random_genomes(np.random.default_rng(4), 3), [0, 1, 2], steps=30)
    batch.aware[1, 3] = np.nan
    assert json_lines(batch) is None
