"""The ssl embeddings: NumPy inference against a slow twin and torch, shipped weights, quality."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from swarmatlas.genome import random_genomes
from swarmatlas.representations import RepresentationError, get_representation, quality
from swarmatlas.representations._convnet import (
    CHUNK,
    ConvNetError,
    check_net,
    forward,
    forward_reference,
)
from swarmatlas.representations.ssl import (
    batch_inputs,
    shipped_card,
    shipped_weights_path,
    ssl,
    ssl_aware,
)
from swarmatlas.sim.simulate import simulate_batch


def random_params(prefix: str = "aware.", seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    shapes = {
        "conv1.weight": (6, 16, 3, 3),
        "conv1.bias": (6,),
        "conv2.weight": (10, 6, 3, 3),
        "conv2.bias": (10,),
        "fc1.weight": (12, 20),
        "fc1.bias": (12,),
        "fc2.weight": (7, 12),
        "fc2.bias": (7,),
    }
    params = {prefix + k: rng.normal(0, 0.3, size=s).astype(np.float32) for k, s in shapes.items()}
    meta = {"strides": [1, 2], "grid": 25, "slices": 8, "normalise": True, "aware": True}
    params[prefix + "meta"] = np.array(json.dumps(meta))
    return params


def inputs(n: int, channels: int = 16, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    x = np.where(rng.random((n, channels, 25, 25)) < 0.1, rng.random((n, channels, 25, 25)), 0)
    return x.astype(np.float32)


def test_numpy_inference_matches_the_slow_reference_and_is_per_row() -> None:
    net = check_net(random_params(), "aware.")
    x = inputs(9)
    full = forward(net, x)
    assert full.shape == (9, 7) and np.allclose(np.linalg.norm(full, axis=1), 1.0)
    assert np.allclose(full, forward_reference(net, x), atol=1e-5)
    for i in (0, 4, 8):
        assert np.array_equal(forward(net, x[i : i + 1])[0], full[i])
    assert forward(net, x[:0]).shape == (0, 7)
    many = inputs(2 * CHUNK + 3, seed=2)  # several chunks: still row by row
    big = forward(net, many)
    assert np.array_equal(big[CHUNK + 1 : CHUNK + 4], forward(net, many[CHUNK + 1 : CHUNK + 4]))
    assert np.array_equal(big[-1], forward(net, many[-1:])[0])


def test_the_shipped_networks_match_torch() -> None:
    import torch  # CI installs torch from disk; a missing torch must fail here, not skip

    from swarmatlas.training.ssl_model import import_net

    params = dict(np.load(shipped_weights_path()))
    batch = simulate_batch(
        random_genomes(np.random.default_rng(5), 6), np.arange(6), trajectory=True
    )
    for rep, prefix in ((ssl(), "agnostic."), (ssl_aware(), "aware.")):
        x = batch_inputs(batch, aware=rep.type_aware)
        mine = rep.embed(batch)
        with torch.no_grad():
            theirs = import_net(params, prefix).double()(torch.from_numpy(x).double()).numpy()
        assert np.allclose(mine, theirs, rtol=0, atol=1e-5)
        assert np.ptp(mine, axis=0).max() > 0.1  # a non-constant network


def test_bad_weights_and_inputs_are_named(tmp_path) -> None:
    params = random_params()
    del params["aware.fc2.bias"]
    with pytest.raises(ConvNetError, match="fc2.bias"):
        check_net(params, "aware.")
    with pytest.raises(ConvNetError, match="no network 'agnostic'"):
        check_net(random_params(), "agnostic.")
    net = check_net(random_params(), "aware.")
    with pytest.raises(ConvNetError, match=r"inputs must have shape \(B, 16, 25, 25\)"):
        forward(net, inputs(2, channels=8))
    with pytest.raises(RepresentationError, match="not found"):
        ssl(tmp_path / "missing.npz")
    path = tmp_path / "aware-only.npz"
    np.savez(path, **random_params())
    assert ssl_aware(path).dim == 7
    with pytest.raises(RepresentationError, match="no network 'agnostic'"):
        ssl(path)


def test_registered_shipped_variants_and_their_card() -> None:
    agn, aware = get_representation("ssl"), get_representation("ssl-aware")
    assert (agn.dim, agn.type_aware, aware.dim, aware.type_aware) == (32, False, 32, True)
    assert agn.requires == frozenset({"trajectory"})
    card = shipped_card()
    assert card["command"].startswith("swarmatlas train ssl ")
    assert card["dataset"]["gallery_genomes_excluded"] is True
    assert set(card["networks"]) == {"agnostic", "aware"}
    assert shipped_weights_path().stat().st_size < 3_000_000


def test_type_awareness_sees_which_type_is_which() -> None:
    genome = [0.7, 1.0, 0.3, 0.4, 0.2, 0.7, -0.5, -0.1, 0.5]  # A mills, B disperse
    swapped = genome[4:8] + genome[0:4] + [0.5]
    batch = simulate_batch([genome, swapped], [0, 0], trajectory=True)
    aware = get_representation("ssl-aware").embed(batch)
    agn = get_representation("ssl").embed(batch)
    # the same swarm with the roles swapped: type-blind vectors stay close, aware ones do not
    assert np.linalg.norm(aware[0] - aware[1]) > np.linalg.norm(agn[0] - agn[1])


def test_the_env_variable_points_to_other_weights(tmp_path) -> None:
    path = tmp_path / "w.npz"
    np.savez(path, **random_params())
    code = (
        "from swarmatlas.representations import WeightFiles, get_representation; "
        "print(get_representation('ssl-aware', WeightFiles.from_environ()).dim)"
    )
    env = {**os.environ, "SWARMATLAS_SSL_WEIGHTS": str(path)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "7"


def test_quality_reads_the_benchmark_figures() -> None:
    for name in ("handcrafted-aware", "ssl", "ssl-aware"):
        q = quality(name)
        assert q is not None and 0 < q["nn1_accuracy"] <= 1 and 0 < q["triplet_accuracy"] <= 1
        assert q["behaviours"] == 23 and q["command"].startswith("python benchmarks/")
    assert quality("no-such-representation") is None
    q = quality("ssl")
    assert q is not None
    q["nn1_accuracy"] = -1.0  # a copy: the table is untouched
    assert quality("ssl")["nn1_accuracy"] != -1.0  # type: ignore[index]
