"""Give the resnet representations a weights file: a randomly initialised ResNet18 saved in the
torchvision state-dict format (no ImageNet weights can be downloaded here)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session", autouse=True)
def random_resnet_weights(tmp_path_factory):
    from swarmatlas.representations.resnet import write_random_state_dict

    path = write_random_state_dict(tmp_path_factory.mktemp("resnet") / "resnet18.pth", seed=0)
    mp = pytest.MonkeyPatch()
    mp.setenv("SWARMATLAS_RESNET_WEIGHTS", str(path))
    yield path
    mp.undo()
