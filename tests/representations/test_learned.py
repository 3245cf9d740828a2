"""The learned embedding: NumPy/numba inference against torch, the shipped weights, the variants."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from swarmatlas.genome import random_genomes
from swarmatlas.representations import RepresentationError, WeightFiles, get_representation
from swarmatlas.representations._cnn import (
    PARAM_SHAPES,
    WeightsError,
    check_weights,
    forward,
    forward_reference,
    load_weights,
)
from swarmatlas.representations.learned import (
    AWARE_THRESHOLD,
    aware_channels,
    embed_colour,
    embed_grey,
    learned,
    learned_aware,
    shipped_card,
    shipped_weights_path,
)
from swarmatlas.sim.simulate import simulate_batch

RNG = np.random.default_rng(3)


def random_params(seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {k: rng.normal(0, 0.2, size=s).astype(np.float32) for k, s in PARAM_SHAPES.items()}


def sparse_images(n: int, seed: int = 1) -> np.ndarray:
    """Capture-like images: mostly black, some lit cells up to 255."""
    rng = np.random.default_rng(seed)
    img = np.where(rng.random((n, 50, 50)) < 0.15, rng.integers(0, 256, (n, 50, 50)), 0)
    return img.astype(np.uint8)


def test_kernel_matches_the_slow_numpy_reference() -> None:
    w = check_weights(random_params())
    x = sparse_images(7)
    assert np.allclose(forward(w, x), forward_reference(w, x), rtol=0, atol=1e-10)


def test_a_row_does_not_depend_on_the_rest_of_the_batch() -> None:
    w = check_weights(random_params(2))
    x = sparse_images(9)
    full = forward(w, x)
    for i in (0, 4, 8):
        assert np.array_equal(forward(w, x[i : i + 1])[0], full[i])
    assert forward(w, np.zeros((0, 50, 50))).shape == (0, 5)


def test_numpy_inference_matches_the_torch_forward_pass() -> None:
    import torch  # CI installs torch from disk; a missing torch must fail here, not skip

    from swarmatlas.training.model import export_params, new_model

    net = new_model(5).eval()
    x = sparse_images(16, seed=4)
    w = check_weights(export_params(net))
    mine = forward(w, x)
    with torch.no_grad():
        t32 = net(torch.from_numpy(x.astype(np.float32)).unsqueeze(1)).numpy()
        t64 = net.double()(torch.from_numpy(x.astype(np.float64)).unsqueeze(1)).numpy()
    assert np.allclose(mine, t64, rtol=0, atol=1e-5)
    assert np.allclose(mine, t32, rtol=1e-4, atol=1e-4)
    assert np.ptp(mine, axis=0).min() > 1e-3  # a non-constant network, so the check means something


def test_bad_weights_name_the_parameter(tmp_path: Path) -> None:
    params = random_params()
    del params["fc2.bias"]
    with pytest.raises(WeightsError, match="missing \\['fc2.bias'\\]"):
        check_weights(params)
    params = random_params()
    params["conv3.weight"] = np.zeros((1, 1, 5, 5))
    with pytest.raises(WeightsError, match="conv3.weight has shape"):
        check_weights(params)
    with pytest.raises(WeightsError, match="does not exist"):
        load_weights(tmp_path / "nope.npz")
    with pytest.raises(WeightsError, match=r"images must have shape \(B, 50, 50\)"):
        forward(check_weights(random_params()), np.zeros((2, 40, 40)))


def test_aware_channels_threshold_red_and_green_then_or_them() -> None:
    colour = np.zeros((1, 50, 50, 3), dtype=np.uint8)
    colour[0, 0, 0] = (AWARE_THRESHOLD - 1, 200, 7)  # red below the threshold vanishes
    colour[0, 0, 1] = (AWARE_THRESHOLD, 0, 0)
    colour[0, 1, 1] = (0b1100_1000, 0b1010_0000, 255)  # both lit: C is the bitwise OR
    ch = aware_channels(colour)
    assert ch.shape == (1, 3, 50, 50) and ch.dtype == np.uint8
    red, green, both = ch[0]
    assert red[0, 0] == 0 and green[0, 0] == 200 and both[0, 0] == 200
    assert red[0, 1] == AWARE_THRESHOLD and both[0, 1] == AWARE_THRESHOLD
    assert both[1, 1] == 0b1110_1000
    assert int(ch.sum()) == int(red.sum()) + int(green.sum()) + int(both.sum())
    assert red[5:, 5:].max() == 0  # the blue channel is never used


def test_aware_vector_is_the_embedding_of_r_g_and_their_or() -> None:
    w = check_weights(random_params(7))
    colour = RNG.integers(0, 256, (3, 50, 50, 3)).astype(np.uint8)
    vec = embed_colour(colour, w)
    ch = aware_channels(colour)
    assert vec.shape == (3, 15)
    for j in range(3):
        assert np.array_equal(vec[:, 5 * j : 5 * j + 5], embed_grey(ch[:, j], w))


def test_shipped_weights_are_small_and_documented() -> None:
    path = shipped_weights_path()
    assert path.is_file()
    assert path.stat().st_size < 5 * 1024 * 1024
    load_weights(path)
    card = shipped_card()
    for key in ("command", "seed", "dataset", "stage1", "seconds_total"):
        assert key in card
    assert card["dataset"]["size"] >= 1000
    assert card["stage1"]["margin"] == 1.0


def test_registered_learned_representations_embed_simulations() -> None:
    agn, aware = get_representation("learned"), get_representation("learned-aware")
    assert (agn.dim, agn.type_aware, aware.dim, aware.type_aware) == (5, False, 15, True)
    assert agn.requires == aware.requires == frozenset({"trajectory", "capture"})
    batch = simulate_batch(
        random_genomes(np.random.default_rng(1), 3), [0, 1, 2], steps=200, trajectory=True
    )
    a, b = agn.embed(batch), aware.embed(batch)
    assert a.shape == (3, 5) and b.shape == (3, 15)
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    assert not np.allclose(a[0], a[1])  # different swarms, different vectors


def test_another_weights_file_can_be_chosen(tmp_path: Path, monkeypatch) -> None:
    path = tmp_path / "w.npz"
    np.savez(path, **random_params(9))
    x = sparse_images(2)
    direct = learned(path).embed_images(x)
    monkeypatch.setenv("SWARMATLAS_LEARNED_WEIGHTS", str(path))  # read where a command starts
    chosen = get_representation("learned", WeightFiles.from_environ())
    assert np.array_equal(chosen.embed_images(x), direct)
    assert not np.array_equal(learned().embed_images(x), direct)  # the shipped file
    assert learned_aware(path).dim == 15
    with pytest.raises(RepresentationError, match="not found"):
        learned(tmp_path / "missing.npz")


def test_shipped_training_reduced_the_triplet_loss_below_the_margin() -> None:
    card = shipped_card()
    assert card["stage1"]["final_loss"] < card["stage1"]["margin"]


_NO_TORCH = """
import sys, json
sys.modules['torch'] = None  # `import torch` now raises ImportError
import numpy as np
from swarmatlas.representations import get_representation
from swarmatlas.sim.simulate import simulate_batch
out = {}
rep = get_representation('learned-aware')
g = [[0.5, -0.5, 1, 0.2, -0.3, 0.4, 0.9, -1, 0.5]]
batch = simulate_batch(g, [0], steps=60, trajectory=True)
out['learned'] = rep.embed(batch).shape[1]
for name in ('resnet', 'resnet-aware'):
    try:
        get_representation(name)
        out[name] = 'built'
    except ValueError as exc:
        out[name] = str(exc)
out['torch_loaded'] = 'torch' in sys.modules and sys.modules['torch'] is not None
print(json.dumps(out))
"""


def test_default_install_without_torch_has_learned_and_a_clear_resnet_error(tmp_path) -> None:
    weights = tmp_path / "resnet18.pth"
    weights.write_bytes(b"not needed: torch is missing first")
    env = {**os.environ, "SWARMATLAS_RESNET_WEIGHTS": str(weights)}
    done = subprocess.run(
        [sys.executable, "-c", _NO_TORCH],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=True,
    )
    out = json.loads(done.stdout.strip().splitlines()[-1])
    assert out["learned"] == 15
    assert out["torch_loaded"] is False
    for name in ("resnet", "resnet-aware"):
        assert "need PyTorch" in out[name] and "pip install" in out[name]


def test_simulate_json_adds_each_named_representation(capsys: pytest.CaptureFixture[str]) -> None:
    from swarmatlas.cli import main

    genome = "-0.7,0.3,1,1,-0.7,0.3,1,1,0.5"
    argv = [
        "simulate",
        "--genome",
        genome,
        "--seed",
        "0,1",
        "--steps",
        "80",
        "--json",
        "--representation",
        "learned",
        "--representation",
        "learned-aware",
    ]
    assert main(argv) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(rows) == 2
    for row in rows:
        assert len(row["features"]["learned"]) == 5
        assert len(row["features"]["learned-aware"]) == 15
        assert len(row["features"]["aware"]) == 15  # the built-in blocks stay
    batch = simulate_batch([[float(x) for x in genome.split(",")]], [1], steps=80, trajectory=True)
    assert np.allclose(rows[1]["features"]["learned"], learned().embed(batch)[0], atol=1e-12)
    assert main(["simulate", "--genome", genome, "--representation", "nope"]) == 2
    assert "unknown representation 'nope'" in capsys.readouterr().err
