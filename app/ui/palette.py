"""Colours shared by the 3D scene and the plots: link i and the traces of joint i have one colour."""

from __future__ import annotations

LINK_HEX = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")
BASE_RGB = (58, 60, 66)


def rgb(hex_colour: str) -> tuple[int, int, int]:
    """'#rrggbb' -> (r, g, b) in 0..255."""
    return tuple(int(hex_colour[k : k + 2], 16) for k in (1, 3, 5))  # type: ignore[return-value]


LINK_RGB = tuple(rgb(h) for h in LINK_HEX)
