"""SimCLR training of the ssl embeddings: a tiny run, determinism, export to NumPy, the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch  # CI installs torch from disk: a missing torch must fail here, not skip

from swarmatlas.cli import main
from swarmatlas.representations._convnet import check_net, forward
from swarmatlas.representations.ssl import ssl, ssl_aware
from swarmatlas.training.contrastive import (
    SslConfig,
    SslTrainingError,
    nt_xent,
    train_ssl,
    views,
)
from swarmatlas.training.ssl_dataset import build_ssl_dataset, load_ssl_dataset
from swarmatlas.training.ssl_model import (
    Architecture,
    export_params,
    import_net,
    new_net,
    save_ssl_weights,
)

TINY = SslConfig(steps=3, batch_size=6, threads=1)
SMALL = Architecture(aware=True, widths=(4, 8), strides=(1, 2), hidden=(16,), dim=8)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ssl") / "ds"
    return load_ssl_dataset(build_ssl_dataset(folder, size=10, seed=0, steps=200))


def test_nt_xent_rewards_matching_pairs() -> None:
    gen = torch.Generator().manual_seed(0)
    z = torch.nn.functional.normalize(torch.randn(8, 5, generator=gen), dim=1)
    matched = nt_xent(torch.cat([z, z]), 0.1)
    shuffled = nt_xent(torch.cat([z, z.roll(1, 0)]), 0.1)
    assert float(matched) < float(shuffled)


def test_training_is_deterministic_and_moves_the_weights(dataset) -> None:
    net_a, hist = train_ssl(dataset, SMALL, seed=4, config=TINY)
    net_b, _ = train_ssl(dataset, SMALL, seed=4, config=TINY)
    for (name, pa), pb in zip(net_a.state_dict().items(), net_b.state_dict().values(), strict=True):
        assert torch.equal(pa, pb), name
    assert len(hist.losses) == 3 and all(np.isfinite(hist.losses))
    fresh = new_net(SMALL, 4).state_dict()
    assert not torch.equal(fresh["conv1.weight"], net_a.state_dict()["conv1.weight"])
    net_c, _ = train_ssl(dataset, SMALL, seed=5, config=TINY)
    assert not torch.equal(net_c.state_dict()["fc2.weight"], net_a.state_dict()["fc2.weight"])


def test_numpy_inference_is_torch_inference(dataset, tmp_path: Path) -> None:
    net, _ = train_ssl(dataset, SMALL, seed=1, config=TINY)
    x = views(dataset, np.arange(10), np.zeros(10, dtype=np.int64), np.full(10, 160), True, SMALL)
    with torch.no_grad():
        expected = import_net(export_params(net, "aware."), "aware.").double()(x.double()).numpy()
    got = forward(check_net(export_params(net, "aware."), "aware."), x.numpy())
    assert np.allclose(got, expected, atol=1e-5)
    assert np.allclose(np.linalg.norm(got, axis=1), 1.0)
    path = save_ssl_weights(tmp_path / "w.npz", [("aware.", net)], {"seed": 1})
    assert json.loads((tmp_path / "w.json").read_text())["seed"] == 1
    rep = ssl_aware(path)
    assert rep.dim == 8 and np.array_equal(rep.embed_inputs(x.numpy()), got)


def test_bad_settings_name_the_field(dataset) -> None:
    with pytest.raises(SslTrainingError, match="steps must be an integer >= 1"):
        SslConfig(steps=0)
    with pytest.raises(SslTrainingError, match="at least 2 genomes"):
        train_ssl(dataset, SMALL, config=TINY, genomes=np.array([3]))


def test_the_cli_builds_a_dataset_and_trains_both_networks(tmp_path: Path, capsys) -> None:
    data, out = tmp_path / "ds", tmp_path / "ssl.npz"
    assert (
        main(
            [
                "train",
                "ssl-dataset",
                "--out",
                str(data),
                "--genomes",
                "8",
                "--steps",
                "60",
                "--no-progress",
            ]
        )
        == 0
    )
    assert (
        main(
            [
                "train",
                "ssl",
                "--data",
                str(data),
                "--out",
                str(out),
                "--steps",
                "2",
                "--aware-steps",
                "1",
                "--batch-size",
                "4",
                "--holdout",
                "2",
                "--threads",
                "1",
                "--no-progress",
            ]
        )
        == 0
    )
    card = json.loads(out.with_suffix(".json").read_text())
    assert card["dataset"]["size"] == 8 and card["dataset"]["runs"] == 16
    assert card["dataset"]["build"]["command"].startswith("swarmatlas train ssl-dataset")
    assert card["training"]["trained_genomes"] == 6
    assert set(card["networks"]) == {"agnostic", "aware"}
    assert card["networks"]["agnostic"]["steps_run"] == 2
    assert card["networks"]["aware"]["steps_run"] == 1
    assert card["command"].startswith("swarmatlas train ssl --data")
    assert ssl(out).dim == 32 and ssl_aware(out).type_aware
    assert main(["train", "ssl", "--data", str(tmp_path / "none"), "--out", str(out)]) == 2
    assert "not an ssl dataset" in capsys.readouterr().err
