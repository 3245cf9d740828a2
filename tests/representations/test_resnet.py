"""ResNet18: torchvision-format state dicts, preprocessing, features, and the errors people see.

CI installs torch from disk, so these run there with a randomly initialised network saved in the
torchvision format (no ImageNet weights can be downloaded here).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from swarmatlas.genome import random_genomes
from swarmatlas.representations import RepresentationError, registry
from swarmatlas.representations._resnet18 import ResNet18
from swarmatlas.representations.resnet import (
    IMAGENET_MEAN,
    IMAGENET_STD,
    WEIGHTS_ENV,
    build_network,
    preprocess,
    resnet,
    resnet_aware,
    write_random_state_dict,
)
from swarmatlas.representations.weights import WeightFiles
from swarmatlas.sim.simulate import simulate_batch

#: A sample of torchvision resnet18's state-dict entries and shapes (torchvision 0.x, 122 keys).
TORCHVISION_SAMPLE = {
    "conv1.weight": (64, 3, 7, 7),
    "bn1.weight": (64,),
    "bn1.running_mean": (64,),
    "bn1.num_batches_tracked": (),
    "layer1.0.conv1.weight": (64, 64, 3, 3),
    "layer1.1.bn2.running_var": (64,),
    "layer2.0.conv1.weight": (128, 64, 3, 3),
    "layer2.0.downsample.0.weight": (128, 64, 1, 1),
    "layer2.0.downsample.1.running_mean": (128,),
    "layer3.0.downsample.0.weight": (256, 128, 1, 1),
    "layer4.0.downsample.1.weight": (512,),
    "layer4.1.conv2.weight": (512, 512, 3, 3),
    "fc.weight": (1000, 512),
    "fc.bias": (1000,),
}


@pytest.fixture(scope="module")
def weights(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_random_state_dict(tmp_path_factory.mktemp("resnet") / "resnet18.pth", seed=1)


def test_state_dict_has_torchvision_names_and_shapes() -> None:
    state = ResNet18().state_dict()
    assert len(state) == 122
    for name, shape in TORCHVISION_SAMPLE.items():
        assert tuple(state[name].shape) == shape, name
    assert not any(k.startswith("layer1.0.downsample") for k in state)
    assert not any(".1.downsample" in k for k in state)
    assert sum(p.numel() for p in ResNet18().parameters()) == 11_689_512  # torchvision's count


def test_a_torchvision_format_file_loads_strictly_and_gives_512_features(weights: Path) -> None:
    net = build_network(weights)
    assert not net.training
    saved = torch.load(weights, weights_only=True)
    for name, tensor in net.state_dict().items():
        assert torch.equal(tensor, saved[name]), name
    x = torch.from_numpy(preprocess(np.zeros((2, 50, 50), dtype=np.uint8)))
    with torch.no_grad():
        assert net.features(x).shape == (2, 512)
        assert net(x).shape == (2, 1000)


def test_a_file_with_missing_or_extra_keys_is_refused(tmp_path: Path, weights: Path) -> None:
    state = torch.load(weights, weights_only=True)
    del state["layer3.1.bn1.running_mean"]
    torch.save(state, tmp_path / "missing.pth")
    with pytest.raises(RepresentationError, match="not a torchvision ResNet18 state dict"):
        build_network(tmp_path / "missing.pth")
    state = torch.load(weights, weights_only=True)
    state["head.weight"] = torch.zeros(3)
    torch.save(state, tmp_path / "extra.pth")
    with pytest.raises(RepresentationError, match="not a torchvision ResNet18 state dict"):
        build_network(tmp_path / "extra.pth")
    (tmp_path / "junk.pth").write_bytes(b"junk")
    with pytest.raises(RepresentationError, match="cannot read ResNet18 weights"):
        build_network(tmp_path / "junk.pth")


def test_missing_weights_say_where_to_put_the_file(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv(WEIGHTS_ENV, str(tmp_path / "ignored.pth"))  # only a command reads it
    with pytest.raises(RepresentationError, match=f"set {WEIGHTS_ENV}="):
        resnet()
    with pytest.raises(RepresentationError, match="does not exist"):
        resnet_aware(tmp_path / "nope.pth")
    # the registry fails the same way without a file, and stays registered for a later retry
    with pytest.raises(RepresentationError, match=WEIGHTS_ENV):
        registry.get_representation("resnet")
    assert "resnet" in registry.representation_names()


def test_preprocess_upscales_repeats_grey_and_normalises() -> None:
    grey = np.zeros((1, 50, 50), dtype=np.uint8)
    grey[0, 0, 1] = 255
    x = preprocess(grey)
    assert x.shape == (1, 3, 200, 200) and x.dtype == np.float32
    for c in range(3):
        lit = (1.0 - IMAGENET_MEAN[c]) / IMAGENET_STD[c]
        dark = -IMAGENET_MEAN[c] / IMAGENET_STD[c]
        assert np.allclose(x[0, c, 0:4, 4:8], lit)  # one capture cell = a 4 x 4 block
        assert np.allclose(x[0, c, 4:, :], dark)
    colour = np.zeros((1, 50, 50, 3), dtype=np.uint8)
    colour[..., 1] = 255
    y = preprocess(colour)
    assert np.allclose(y[0, 1], (1.0 - IMAGENET_MEAN[1]) / IMAGENET_STD[1])
    assert np.allclose(y[0, 0], -IMAGENET_MEAN[0] / IMAGENET_STD[0])
    with pytest.raises(RepresentationError, match="images must be"):
        preprocess(np.zeros((1, 50, 50, 4)))


def test_representations_embed_simulations_row_by_row(weights: Path) -> None:
    files = WeightFiles.of(resnet=weights)
    agn = registry.get_representation("resnet", files)
    aware = registry.get_representation("resnet-aware", files)
    assert (agn.name, agn.dim, agn.type_aware) == ("resnet", 512, False)
    assert (aware.name, aware.dim, aware.type_aware) == ("resnet-aware", 512, True)
    genomes = random_genomes(np.random.default_rng(2), 3)
    batch = simulate_batch(genomes, [4, 5, 6], steps=120, trajectory=True)
    for rep in (agn, aware):
        v = rep.embed(batch)
        assert v.shape == (3, 512) and v.dtype == np.float64 and np.all(np.isfinite(v))
        alone = rep.embed(simulate_batch(genomes[2:], [6], steps=120, trajectory=True))
        assert np.array_equal(alone[0], v[2])
        assert np.array_equal(rep.embed(batch), v)  # eval mode: no running-stat updates
    assert not np.allclose(agn.embed(batch), aware.embed(batch))
