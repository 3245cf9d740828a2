"""The positive of a self-supervised triplet: an augmented anchor (spec §9.3). Imports torch.

Per image, in this order (as the reference's torchvision pipeline): a random resized crop back
to 50 x 50 (area scale U(0.6, 1.0), aspect ratio 1), a horizontal flip with probability 0.5,
then a rotation by 90, 180 or 270 degrees. All three are one affine map per image, applied in a
single bilinear ``grid_sample`` call; every draw comes from the ``torch.Generator`` passed in.
"""

from __future__ import annotations

import math

import torch
from torch.nn import functional as F  # noqa: N812 (the usual torch alias)

SCALE = (0.6, 1.0)
FLIP_P = 0.5


def _uniform(n: int, lo: float, hi: float, gen: torch.Generator) -> torch.Tensor:
    return lo + (hi - lo) * torch.rand(n, generator=gen, dtype=torch.float64)


def augment_affine(n: int, gen: torch.Generator) -> torch.Tensor:
    """``(n, 2, 3) float32`` affine maps (output -> input, normalised coordinates) of n images."""
    side = torch.sqrt(_uniform(n, *SCALE, gen))  # crop side / image side
    # crop centre anywhere the crop stays inside the image
    cx = (1.0 - side) * (2.0 * torch.rand(n, generator=gen, dtype=torch.float64) - 1.0)
    cy = (1.0 - side) * (2.0 * torch.rand(n, generator=gen, dtype=torch.float64) - 1.0)
    flip = torch.where(torch.rand(n, generator=gen, dtype=torch.float64) < FLIP_P, -1.0, 1.0)
    quarter = torch.randint(1, 4, (n,), generator=gen).to(torch.float64)  # 90, 180, 270 deg
    angle = quarter * (math.pi / 2.0)
    cos, sin = torch.round(torch.cos(angle)), torch.round(torch.sin(angle))  # exact 0 / +-1
    # output coords u -> rotate -> flip x -> scale by side -> shift to crop centre
    a = torch.zeros(n, 2, 3, dtype=torch.float64)
    a[:, 0, 0] = side * flip * cos
    a[:, 0, 1] = -side * flip * sin
    a[:, 1, 0] = side * sin
    a[:, 1, 1] = side * cos
    a[:, 0, 2] = cx
    a[:, 1, 2] = cy
    return a.to(torch.float32)


def augment(images: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """Augmented copies of ``(B, 1, H, W) float`` images (same shape, same value range)."""
    if images.ndim != 4 or images.shape[1] != 1:
        raise ValueError(f"images must be (B, 1, H, W), got {tuple(images.shape)}")
    theta = augment_affine(images.shape[0], gen)
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    return F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)


def random_flips(images: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """Independent horizontal and vertical flips, each with probability 0.5 (label stage)."""
    out = images.clone()
    n = images.shape[0]
    h = torch.rand(n, generator=gen) < 0.5
    v = torch.rand(n, generator=gen) < 0.5
    out[h] = out[h].flip(-1)
    out[v] = out[v].flip(-2)
    return out
