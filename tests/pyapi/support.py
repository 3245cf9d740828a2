"""Helpers of the Python API tests: the GIFs inside a notebook's HTML."""

from __future__ import annotations

import base64
import io
import re

from PIL import Image

GIF_SRC = re.compile(r'<img src="data:image/gif;base64,([A-Za-z0-9+/=]+)"')


def inline_gifs(html: str) -> list[Image.Image]:
    """Every base64 GIF of an HTML fragment, decoded (each frame loaded)."""
    images = []
    for data in GIF_SRC.findall(html):
        image = Image.open(io.BytesIO(base64.b64decode(data, validate=True)))
        assert image.format == "GIF"
        for frame in range(getattr(image, "n_frames", 1)):
            image.seek(frame)
            image.load()
        images.append(image)
    return images
