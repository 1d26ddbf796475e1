"""``robodyn screenshot``: the real app, in-process on a free loopback port, photographed by headless Chromium."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from app.robots import load_robot
from app.ui import browser
from app.ui.panels import TABS

PANEL_NAMES = {key: label for label, key, _ in TABS} | {
    "torques": "Torque", "mass_matrix": "M.M.", "eigenvalues": "Eig", "numbers": "Num. Val.", "equations": "Equations",
    "qdd": "J.A.", "xdd": "C.A.", "force": "C.F.",
}


def parse_size(text: str) -> tuple[int, int]:
    """'1600x1000' -> (1600, 1000); ValueError naming the option otherwise."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise ValueError(f"--size: expected WIDTHxHEIGHT such as 1600x1000, got {text!r}") from None
    if not (320 <= width <= 8000 and 240 <= height <= 8000):
        raise ValueError(f"--size: {width}x{height} is outside 320x240 .. 8000x8000")
    return width, height


def panel_label(name: str | None) -> str | None:
    """The tab label for a --panel name (case-insensitive key or label)."""
    if name is None:
        return None
    for key, label in PANEL_NAMES.items():
        if name.lower() in (key.lower(), label.lower(), label.lower().rstrip(".")):
            return label
    raise ValueError(f"--panel: unknown panel {name!r}; use one of {', '.join(sorted(set(PANEL_NAMES)))}")


def _wait_for_session(app, timeout: float = 30.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with app.lock:
            sessions = list(app.sessions.values())
        if sessions and sessions[0].run is not None:
            return sessions[0]
        time.sleep(0.1)
    raise TimeoutError("the app did not finish its first run")


def take_screenshot(robot_name: str, out: str | Path, step: int | None = None, panel: str | None = None,
                    size: tuple[int, int] = (1600, 1000), chromium: str | None = None) -> Path:
    """Render the app for ``robot_name`` at ``step`` with tab ``panel`` in front; write a PNG of ``size``."""
    from playwright.sync_api import sync_playwright

    from app.ui.server import start_app

    executable = browser.find_chromium(chromium)
    load_robot(robot_name)
    label = panel_label(panel)
    out = Path(out)
    if out.is_dir():
        raise ValueError(f"--out: {out} is a directory; give a .png file name")
    out.parent.mkdir(parents=True, exist_ok=True)
    app = start_app(robot_name, port=0)
    try:
        with sync_playwright() as p:
            chrome = browser.launch(p, executable)
            page = chrome.new_page(viewport={"width": size[0], "height": size[1]})
            page.goto(app.url)
            session = _wait_for_session(app)
            browser.wait_for_plots(page, session.run.id)
            browser.dismiss_notifications(page)
            if step is not None:
                session.show_step_now(step)
            if label is not None:
                page.get_by_role("tab", name=label, exact=True).click()
            browser.wait_for_scene(page)
            time.sleep(1.0)
            page.screenshot(path=str(out))
            chrome.close()
    finally:
        app.stop()
    return out


def screenshot_command(args: argparse.Namespace) -> int:
    path = take_screenshot(args.robot, args.out, step=args.step, panel=args.panel, size=parse_size(args.size), chromium=args.chromium)
    print(f"wrote {path}")
    return 0
