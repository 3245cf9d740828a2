"""Give the resnet representations a weights file: a randomly initialised ResNet18 saved in the
torchvision state-dict format (no ImageNet weights can be downloaded here)."""

from __future__ import annotations

from pathlib import Path

import pytest

from swarmatlas.representations.weights import WeightFiles


@pytest.fixture(scope="session")
def random_resnet_weights(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from swarmatlas.representations.resnet import write_random_state_dict

    return write_random_state_dict(tmp_path_factory.mktemp("resnet") / "resnet18.pth", seed=0)


@pytest.fixture(scope="session")
def weight_files(random_resnet_weights: Path) -> WeightFiles:
    """The files every registered representation is built from in these tests."""
    return WeightFiles.of(resnet=random_resnet_weights)
