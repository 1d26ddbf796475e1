"""Driving the real app in headless Chromium: open a tab, set inputs, read what the page shows.

A test may skip only where no Chromium exists; with ROBODYN_REQUIRE_BROWSER=1
(set by .ci/run) a missing Chromium is a failure instead.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from typing import Any

import pytest

from app.ui import browser

REQUIRE = os.environ.get("ROBODYN_REQUIRE_BROWSER") == "1"
RUNS_JS = """() => {
  const plots = [...document.querySelectorAll('.js-plotly-plot')];
  const torque = plots.find(p => p.layout && p.layout.title && String(p.layout.title.text).startsWith('Joint torques'));
  const table = document.querySelector('[data-run]');
  return [torque && torque.layout.meta ? torque.layout.meta.run : -1, table ? Number(table.dataset.run) : -1];
}"""


def chromium_or_skip() -> str:
    """The Chromium path; skip (or fail under ROBODYN_REQUIRE_BROWSER=1) when there is none."""
    try:
        return browser.find_chromium()
    except browser.NoChromium as exc:
        if REQUIRE:
            pytest.fail(f"ROBODYN_REQUIRE_BROWSER=1 but {exc}")
        pytest.skip(str(exc))


@dataclass
class Tab:
    """One browser tab on the app and the server-side session it created."""

    page: Any
    session: Any

    def number_box(self, handle: Any) -> Any:
        """The number box of a slider, or a number input, by its viser handle."""
        element = self.page.locator(f'[id="{handle._impl.uuid}"]')
        box = element.locator("xpath=..").locator("input.mantine-NumberInput-input")
        return box if box.count() else element

    def text_box(self, handle: Any) -> Any:
        """The input of a viser text field (it has no id): the one showing the handle's current value."""
        marker = f"rd-{handle._impl.uuid}"
        found = self.page.evaluate(
            """([value, marker]) => { const el = [...document.querySelectorAll('input')].find(i => i.value === value);
                 if (el) el.dataset.robodyn = marker; return !!el; }""",
            [str(handle.value), marker],
        )
        assert found, f"no input shows {handle.value!r}"
        return self.page.locator(f'[data-robodyn="{marker}"]')

    def set_number(self, handle: Any, value: float) -> None:
        """Type ``value`` into the number box of ``handle`` as a user would (one input event)."""
        box = self.number_box(handle)
        box.fill(f"{value:g}")

    def choose(self, handle: Any, option: str) -> None:
        """Pick ``option`` in a dropdown."""
        self.page.locator(f'[id="{handle._impl.uuid}"]').click()
        self.page.get_by_role("option", name=option, exact=True).click()

    def click_tab(self, label: str) -> None:
        self.page.get_by_role("tab", name=label, exact=True).click()

    def runs_shown(self) -> tuple[int, int]:
        """(run id of the torque plot, run id of the numeric table) as drawn in the page."""
        torque, table = self.page.evaluate(RUNS_JS)
        return int(torque), int(table)

    def wait_for_new_run(self, previous: int, timeout: float = 30.0) -> int:
        """Wait until both the torque plot and the numeric table show a run newer than ``previous``."""
        script = f"(prev) => {{ const r = ({RUNS_JS})(); return r[0] > prev && r[1] > prev; }}"
        self.page.wait_for_function(script, arg=previous, timeout=timeout * 1000, polling="raf")
        return min(self.runs_shown())

    def wait_for_idle_run(self, timeout: float = 30.0) -> int:
        """Wait until the page shows the session's latest run."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            run = self.session.run
            if run is not None and min(self.runs_shown()) >= run.id and self.session.computer_idle():
                return run.id
            time.sleep(0.05)
        raise TimeoutError(f"page did not catch up with the session (session run {self.session.run and self.session.run.id})")

    def table_text(self) -> str:
        return self.page.locator("[data-run]").locator("xpath=..").inner_text()

    def canvas_png(self) -> bytes:
        return self.page.screenshot(clip=browser.canvas_box(self.page))


def open_tab(chrome: Any, app: Any, size: tuple[int, int] = (1600, 1000), timeout: float = 30.0) -> Tab:
    """Open a new page on ``app`` and wait for its session's first run to be drawn."""
    with app.lock:
        before = set(app.sessions)
    page = chrome.new_page(viewport={"width": size[0], "height": size[1]})
    page.goto(app.url)
    deadline = time.monotonic() + timeout
    session = None
    while time.monotonic() < deadline and session is None:
        with app.lock:
            new = [s for cid, s in app.sessions.items() if cid not in before]
        session = new[0] if new else None
        time.sleep(0.05)
    assert session is not None, "no session was created for the new tab"
    tab = Tab(page=page, session=session)
    tab.wait_for_idle_run(timeout)
    browser.dismiss_notifications(page)
    return tab
