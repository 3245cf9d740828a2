"""Triplet training: augmentation, determinism, export to the NumPy weights, label stage."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from swarmatlas.representations._cnn import check_weights, forward, load_weights
from swarmatlas.training.augment import augment, augment_affine, random_flips
from swarmatlas.training.model import _conv3x3, export_params, new_model, save_weights
from swarmatlas.training.triplet import (
    LabelConfig,
    TrainingError,
    TripletConfig,
    train_self_supervised,
    train_with_labels,
)

TINY = TripletConfig(epochs=3, batch_size=16, batches_per_epoch=2, threads=1)


def blobs(n: int, seed: int = 0) -> np.ndarray:
    """Capture-like images: a few bright squares on black, at random places."""
    rng = np.random.default_rng(seed)
    img = np.zeros((n, 50, 50), dtype=np.uint8)
    for i in range(n):
        for _ in range(rng.integers(1, 4)):
            r, c = rng.integers(0, 44, 2)
            img[i, r : r + 6, c : c + 6] = rng.integers(100, 256)
    return img


def test_fast_conv_is_the_same_operation_as_conv2d() -> None:
    gen = torch.Generator().manual_seed(0)
    x = torch.rand(5, 1, 12, 12, generator=gen)
    w, b = torch.rand(1, 1, 3, 3, generator=gen), torch.rand(1, generator=gen)
    assert torch.allclose(_conv3x3(x, w, b), torch.nn.functional.conv2d(x, w, b), atol=1e-6)


def test_augmentations_are_seeded_and_keep_the_value_range() -> None:
    x = torch.from_numpy(blobs(6).astype(np.float32)).unsqueeze(1)
    a = augment(x, torch.Generator().manual_seed(1))
    b = augment(x, torch.Generator().manual_seed(1))
    assert a.shape == x.shape and torch.equal(a, b)
    assert float(a.min()) >= 0.0 and float(a.max()) <= float(x.max()) + 1e-4
    assert not torch.equal(a, x)
    const = torch.full((3, 1, 50, 50), 7.0)
    assert torch.allclose(augment(const, torch.Generator().manual_seed(2)), const)
    theta = augment_affine(200, torch.Generator().manual_seed(3))
    det = theta[:, 0, 0] * theta[:, 1, 1] - theta[:, 0, 1] * theta[:, 1, 0]
    assert torch.all(det.abs() >= 0.6 - 1e-5) and torch.all(det.abs() <= 1.0 + 1e-5)  # area scale
    assert torch.all(det[det < 0] < 0) and (det < 0).any() and (det > 0).any()  # flips happen
    flipped = random_flips(x, torch.Generator().manual_seed(4))
    assert torch.equal(flipped.sum(dim=(2, 3)), x.sum(dim=(2, 3)))


def test_training_is_deterministic_and_exports_what_numpy_runs(tmp_path) -> None:
    images = blobs(32)
    net_a, hist = train_self_supervised(images, seed=3, config=TINY)
    net_b, _ = train_self_supervised(images, seed=3, config=TINY)
    for (name, pa), pb in zip(net_a.state_dict().items(), net_b.state_dict().values(), strict=True):
        assert torch.equal(pa, pb), name
    assert len(hist.losses) == 3 and all(np.isfinite(hist.losses))
    fresh = new_model(3).state_dict()
    assert not torch.equal(fresh["fc1.weight"], net_a.state_dict()["fc1.weight"])
    path = save_weights(tmp_path / "w.npz", net_a, {"seed": 3})
    assert (tmp_path / "w.json").is_file()
    with torch.no_grad():
        expected = net_a.double()(torch.from_numpy(images.astype(np.float64)).unsqueeze(1))
    assert np.allclose(forward(load_weights(path), images), expected.numpy(), atol=1e-5)
    assert np.array_equal(
        forward(check_weights(export_params(net_a.float())), images),
        forward(load_weights(path), images),
    )


def test_bad_settings_name_the_field() -> None:
    with pytest.raises(TrainingError, match="epochs must be an integer >= 1"):
        TripletConfig(epochs=0)
    with pytest.raises(TrainingError, match="lr_decay must be in"):
        TripletConfig(lr_decay=1.5)
    with pytest.raises(TrainingError, match="at least 2 captures"):
        train_self_supervised(blobs(1), config=TINY)


def test_label_stage_pulls_same_label_captures_together() -> None:
    images = np.concatenate([blobs(12, seed=1), np.zeros((12, 50, 50), dtype=np.uint8)])
    images[12:, 20:30, :] = 255  # a second, clearly different "behaviour"
    labels = ["Blobs"] * 12 + ["Band"] * 12
    net = new_model(0)
    cfg = LabelConfig(epochs=15, triplets_per_epoch=64, batch_size=64, lr=3e-3, threads=1)
    net, hist = train_with_labels(net, images, labels, seed=1, config=cfg)
    assert hist.losses[-1] < hist.losses[0]
    w = check_weights(export_params(net))
    emb = forward(w, images)
    within = np.linalg.norm(emb[:12, None] - emb[None, :12], axis=-1).mean()
    between = np.linalg.norm(emb[:12, None] - emb[None, 12:], axis=-1).mean()
    assert between > within
    with pytest.raises(TrainingError, match="at least two labels besides the random class"):
        train_with_labels(new_model(0), images, ["Random"] * 12 + ["Band"] * 12, config=cfg)
    with pytest.raises(TrainingError, match="24 captures"):
        train_with_labels(new_model(0), images, ["Band"], config=cfg)
