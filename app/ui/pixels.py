"""Pixel checks on screenshots (PNG bytes), for "is the robot drawn" and "did it move".

The scene background, the ground grid and shadows are white and light grey;
robot links are coloured or dark, so those pixels measure how much robot is
in view.
PNG decoding uses imageio, which viser already depends on.
"""

from __future__ import annotations

import imageio.v3 as iio
import numpy as np


def decode(png: bytes) -> np.ndarray:
    """(H, W, 3) uint8 RGB image from PNG bytes."""
    image = iio.imread(png)
    return image[..., :3] if image.ndim == 3 else np.repeat(image[..., None], 3, axis=2)


def non_background_fraction(png: bytes, threshold: int = 40, dark: int = 110) -> float:
    """Fraction of pixels that are coloured or dark (robot), not white/light grey (background, grid, shadow)."""
    rgb = decode(png).astype(np.int16)
    coloured = rgb.max(axis=2) - rgb.min(axis=2) > threshold
    return float(np.mean(coloured | (rgb.max(axis=2) < dark)))


def changed_fraction(a: bytes, b: bytes, threshold: int = 30) -> float:
    """Fraction of pixels that differ by more than ``threshold`` in some channel between two same-size images."""
    x, y = decode(a).astype(np.int16), decode(b).astype(np.int16)
    if x.shape != y.shape:
        return 1.0
    return float(np.mean(np.abs(x - y).max(axis=2) > threshold))
