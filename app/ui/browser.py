"""Headless Chromium through Playwright, shared by ``robodyn screenshot`` and the browser tests.

Playwright cannot download its own browsers here, so the system Chromium is
used (Debian's ``chromium`` package: /usr/bin/chromium) with software WebGL.
"""

from __future__ import annotations

import os
import shutil
import time
from pathlib import Path
from typing import Any

CHROMIUM_ARGS = [
    "--no-sandbox",
    "--use-gl=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]
CANDIDATES = ("/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome")


class NoChromium(FileNotFoundError):
    """No Chromium binary was found (install Debian's chromium, or pass --chromium PATH)."""


def find_chromium(path: str | None = None) -> str:
    """Path of a Chromium binary: ``path``, $ROBODYN_CHROMIUM, /usr/bin/chromium, or one on PATH."""
    if path:
        if Path(path).is_file() and os.access(path, os.X_OK):
            return path
        raise NoChromium(f"no Chromium executable at {path}")
    for candidate in (os.environ.get("ROBODYN_CHROMIUM"), *CANDIDATES, shutil.which("chromium")):
        if candidate and Path(candidate).is_file() and os.access(candidate, os.X_OK):
            return candidate
    raise NoChromium("no Chromium found: install it (apt-get install -y chromium) or pass --chromium PATH")


def launch(playwright: Any, path: str | None = None) -> Any:
    """A headless Chromium browser from a started ``sync_playwright()``."""
    return playwright.chromium.launch(executable_path=find_chromium(path), args=CHROMIUM_ARGS, headless=True)


def dismiss_notifications(page: Any) -> None:
    """Remove viser's "Software WebGL rendering detected" notice so it does not cover the scene in pictures."""
    page.evaluate("() => document.getElementById('webgl-software-rendering')?.remove()")


def wait_for_plots(page: Any, run_id: int | None = None, timeout: float = 30.0) -> None:
    """Wait until every plotly plot on the page has been drawn (for ``run_id`` if given)."""
    script = """(run) => {
        const plots = [...document.querySelectorAll('.js-plotly-plot')];
        const drawn = plots.filter(p => p._fullLayout && p.data && p.data.length > 0);
        if (drawn.length === 0) return false;
        if (run === null) return true;
        return drawn.some(p => p.layout && p.layout.meta && p.layout.meta.run === run);
    }"""
    page.wait_for_function(script, arg=run_id, timeout=timeout * 1000)


def canvas_box(page: Any) -> dict:
    """Bounding box of the 3D canvas on the page."""
    return page.locator("canvas").first.bounding_box()


def wait_for_scene(page: Any, timeout: float = 30.0) -> None:
    """Wait until the 3D canvas shows more than a blank background (a robot is drawn)."""
    from app.ui.pixels import non_background_fraction

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        box = canvas_box(page)
        if box and box["width"] > 10 and non_background_fraction(page.screenshot(clip=box)) > 0.01:
            return
        time.sleep(0.3)
    raise TimeoutError("the 3D view stayed blank")
