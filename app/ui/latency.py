"""Slider-to-plot latency in a real browser, beside a minimal viser echo page (``robodyn bench --latency``).

One change = on a settled page (no long task, such as a software-WebGL
frame, in the last 300 ms), type a new goal value into joint 1's number box
(as a user does), then wait until the page shows the torque plot AND the
numeric table of the resulting run.  The echo page has the same kind of slider and shows
the value back in an HTML element; its latency is the floor set by the
browser, the websocket and Playwright.  Changes alternate between the two
pages so both see the same machine load.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import viser

from app.ui import browser

RUN_JS = """(prev) => {
  const plots = [...document.querySelectorAll('.js-plotly-plot')];
  const torque = plots.find(p => p.layout && p.layout.title && String(p.layout.title.text).startsWith('Joint torques'));
  const table = document.querySelector('[data-run]');
  const a = torque && torque.layout.meta ? torque.layout.meta.run : -1;
  const b = table ? Number(table.dataset.run) : -1;
  return a > prev && b > prev ? Math.min(a, b) : 0;
}"""
ECHO_JS = "(v) => document.querySelector('[data-echo]')?.dataset.echo === v"
OBSERVE_JS = """() => { window.__robodynLongTask = performance.now();
  new PerformanceObserver(l => l.getEntries().forEach(e => { window.__robodynLongTask = e.startTime + e.duration; }))
    .observe({entryTypes: ['longtask']}); }"""
QUIET_JS = "(ms) => performance.now() - window.__robodynLongTask > ms"


@dataclass(frozen=True)
class Latency:
    """Latencies [ms] of the app and of the echo page, per change."""

    app: np.ndarray
    echo: np.ndarray

    def table(self) -> str:
        rows = ["| page | changes | p50 [ms] | p95 [ms] |", "|---|---|---|---|"]
        for name, x in (("robodyn (torque plot + numeric table)", self.app), ("viser echo page", self.echo)):
            rows.append(f"| {name} | {len(x)} | {np.percentile(x, 50):.0f} | {np.percentile(x, 95):.0f} |")
        ratio = np.percentile(self.app, 95) / np.percentile(self.echo, 95)
        return "\n".join(rows) + f"\n\np95 ratio app / echo = {ratio:.2f} (target <= 1.5)"


def start_echo() -> tuple[viser.ViserServer, str]:
    """A minimal viser page: one slider whose value is echoed into an HTML element."""
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)

    def connect(client: viser.ClientHandle) -> None:
        slider = client.gui.add_slider("value", min=-170.0, max=170.0, step=0.5, initial_value=0.0)
        echo = client.gui.add_html('<div data-echo="0">0</div>')
        slider.on_update(lambda _: setattr(echo, "content", f'<div data-echo="{slider.value:g}">{slider.value:g}</div>'))

    server.on_client_connect(connect)
    return server, f"http://127.0.0.1:{server.get_port()}"


def _box(page, uuid: str):
    return page.locator(f'[id="{uuid}"]').locator("xpath=..").locator("input.mantine-NumberInput-input")


def _settle(page, quiet_ms: float = 300.0) -> None:
    """Wait until the page has had no long task (e.g. a 3D frame) for ``quiet_ms``: each change starts on a settled page."""
    page.wait_for_function(QUIET_JS, arg=quiet_ms, polling=50, timeout=30000)


def _timed(page, box, value: float, script: str, arg) -> float:
    _settle(page)
    t0 = time.perf_counter()
    box.fill(f"{value:g}")
    page.wait_for_function(script, arg=arg, polling="raf", timeout=30000)
    return (time.perf_counter() - t0) * 1e3


def measure(changes: int = 50, robot: str = "NS", chromium: str | None = None) -> Latency:
    """p50/p95 material: ``changes`` goal changes on the app and as many on the echo page."""
    from playwright.sync_api import sync_playwright

    from app.ui.server import start_app

    app = start_app(robot, port=0)
    echo_server, echo_url = start_echo()
    try:
        with sync_playwright() as p:
            chrome = browser.launch(p, chromium)
            page_app = chrome.new_page(viewport={"width": 1600, "height": 1000})
            page_app.goto(app.url)
            page_echo = chrome.new_page(viewport={"width": 1600, "height": 1000})
            page_echo.goto(echo_url)
            session = _session(app)
            page_echo.wait_for_selector("[data-echo]")
            for page in (page_app, page_echo):
                page.evaluate(OBSERVE_JS)
            echo_box = page_echo.locator("input.mantine-NumberInput-input").first
            app_box = _box(page_app, session.controls.goal.sliders[0]._impl.uuid)
            app_ms, echo_ms = [], []
            for i in range(changes):
                value = 100.0 + (i % 2) * 30.0 + i * 0.5
                echo_ms.append(_timed(page_echo, echo_box, value, ECHO_JS, f"{value:g}"))
                _idle(session)
                previous = session.run.id
                app_ms.append(_timed(page_app, app_box, value, RUN_JS, previous))
                _idle(session)
            chrome.close()
    finally:
        app.stop()
        echo_server.stop()
    return Latency(app=np.array(app_ms), echo=np.array(echo_ms))


def _session(app, timeout: float = 30.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with app.lock:
            sessions = list(app.sessions.values())
        if sessions and sessions[0].run is not None and sessions[0].computer_idle():
            return sessions[0]
        time.sleep(0.05)
    raise TimeoutError("the app session did not start")


def _idle(session, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not session.computer_idle() and time.monotonic() < deadline:
        time.sleep(0.005)
    time.sleep(0.05)
