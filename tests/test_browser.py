"""The real page in headless Chromium, driven by Playwright against the real server.

Skips only where no Chromium exists; .ci/run sets ROBODYN_REQUIRE_BROWSER=1,
which turns that skip into a failure.
"""

from __future__ import annotations

import re
import subprocess
import sys
import time
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

import app as robodyn
from app.dynamics.api import METHOD_TITLES
from app.ui.panels import TABS
from app.ui.pixels import changed_fraction, non_background_fraction
from browser_support import Tab, chromium_or_skip, open_tab

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def chrome():
    path = chromium_or_skip()
    from playwright.sync_api import sync_playwright

    from app.ui import browser

    with sync_playwright() as p:
        chromium = browser.launch(p, path)
        yield chromium
        chromium.close()


@pytest.fixture(scope="module")
def server():
    from app.ui.server import start_app

    app = start_app("NS", port=0)
    yield app
    app.stop()


@pytest.fixture
def tab(chrome, server) -> Tab:
    t = open_tab(chrome, server)
    yield t
    t.page.close()


def wait_for_pixels(tab: Tab, fraction: float, timeout: float = 20.0) -> bool:
    """Whether the canvas shows more than ``fraction`` coloured pixels within ``timeout`` (software WebGL is slow)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if non_background_fraction(tab.canvas_png()) > fraction:
            return True
        time.sleep(0.25)
    return False


def numbers(text: str) -> list[str]:
    """The numbers in a table's text, as printed."""
    return re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]\d+)?", text)


def test_page_shows_every_panel(tab: Tab) -> None:
    page = tab.page
    for label, _key, kinds in TABS:
        tab.click_tab(label)
        page.wait_for_function("() => document.querySelectorAll('.js-plotly-plot').length > 0")
        drawn = page.evaluate("() => [...document.querySelectorAll('.js-plotly-plot')].filter(p => p.data && p.data.length).length")
        assert drawn >= len(kinds), f"tab {label}: {drawn} plots drawn"
    tab.click_tab("Equations")
    for text in ("Robot", "Method", "Goal joint values", "Initial joint values", "Trajectory", "Playback", "Show", "Export"):
        assert page.get_by_text(text, exact=True).count() >= 1, text
    table = tab.table_text()
    for symbol in ("τ", "λ(M)", "Mass matrix", "Cartesian", "K =", "cond(J)"):
        assert symbol in table, symbol
    assert "agreement" in page.inner_text("body")


@pytest.mark.parametrize("name", robodyn.robot_names())
def test_every_robot_renders_a_solid_arm_and_a_torque_plot(tab: Tab, name: str) -> None:
    session = tab.session
    if name != session.robot.name:
        before = session.run.id
        label = next(k for k, v in session.robot_by_label.items() if v == name)
        tab.choose(session.controls.robot, label)
        tab.wait_for_new_run(before)
        tab.wait_for_idle_run()
    assert session.robot.name == name
    assert wait_for_pixels(tab, 0.01), f"{name}: the 3D view looks blank"
    traces = tab.page.evaluate("""() => {
        const p = [...document.querySelectorAll('.js-plotly-plot')].find(p => String(p.layout.title.text).startsWith('Joint torques'));
        return p ? p.data.filter(t => t.meta !== 'step').length : 0; }""")
    assert traces == session.robot.n


def test_changing_a_goal_value_changes_the_numeric_table(tab: Tab) -> None:
    before_text, before_run = tab.table_text(), tab.session.run.id
    slider = tab.session.controls.goal.sliders[0]
    tab.set_number(slider, 100)
    tab.wait_for_new_run(before_run)
    tab.wait_for_idle_run()
    after = tab.table_text()
    assert after != before_text
    assert np.isclose(np.rad2deg(tab.session.q1[0]), 100)
    assert "100" in numbers(after), "the goal value reached the table (last step shows q1 = goal)"


def test_methods_give_the_same_numbers_to_the_displayed_precision(tab: Tab) -> None:
    tables = {}
    for title in ("Lagrange-Euler", "Newton-Euler", "Pinocchio (reference)"):
        before = tab.session.run.id
        if tab.session.controls.method.value != title:
            tab.choose(tab.session.controls.method, title)
            tab.wait_for_new_run(before)
            tab.wait_for_idle_run()
        assert METHOD_TITLES[tab.session.run.request.method] == title
        tables[title] = numbers(tab.table_text().split("\n", 1)[1])
    first = tables["Lagrange-Euler"]
    assert len(first) > 60
    for title, values in tables.items():
        assert values == first, f"{title} prints different numbers"


def test_moving_the_step_slider_moves_the_arm(tab: Tab) -> None:
    time.sleep(0.5)
    at_goal = tab.canvas_png()
    tab.set_number(tab.session.controls.step, 0)
    tab.page.wait_for_function("() => document.querySelector('[data-step]')?.dataset.step === '0'")
    time.sleep(0.8)
    at_start = tab.canvas_png()
    assert tab.session.step == 0
    assert changed_fraction(at_goal, at_start) > 0.005


def test_two_pages_are_independent(chrome, server) -> None:
    a, b = open_tab(chrome, server), open_tab(chrome, server)
    try:
        text_b, q1_b, run_b = b.table_text(), b.session.q1.copy(), b.session.run.id
        before = a.session.run.id
        a.set_number(a.session.controls.goal.sliders[1], 120)
        a.wait_for_new_run(before)
        a.wait_for_idle_run()
        time.sleep(0.5)
        assert np.allclose(b.session.q1, q1_b) and b.session.run.id == run_b
        assert b.table_text() == text_b
        assert a.table_text() != text_b
    finally:
        a.page.close(), b.page.close()


def test_a_crash_in_one_session_leaves_the_other_working(chrome, server) -> None:
    a, b = open_tab(chrome, server), open_tab(chrome, server)
    try:
        def broken(*args, **kwargs):
            raise RuntimeError("injected fault in session A")

        a.session.panel.show_run = broken
        a.page.get_by_role("button", name="Update", exact=True).click()
        a.page.get_by_text("injected fault in session A").wait_for(timeout=15000)
        before = b.session.run.id
        b.set_number(b.session.controls.goal.sliders[0], 90)
        b.wait_for_new_run(before)
        assert np.isclose(np.rad2deg(b.session.q1[0]), 90)
    finally:
        a.page.close(), b.page.close()


def test_bad_values_are_rejected_with_a_message_and_the_state_kept(tab: Tab) -> None:
    page, session = tab.page, tab.session
    page.get_by_text("Edit boxes", exact=True).click()
    q1, run = session.q1.copy(), session.run.id
    goal_box = tab.text_box(session.controls.q1_text)
    goal_box.fill("150, 45, abc, 85, 25, 120")
    page.get_by_role("button", name="Apply edit boxes").click()
    page.get_by_text("'abc' is not a number").wait_for(timeout=10000)
    goal_box.fill("150, 45, 5.0, 85, 25, 120")
    page.get_by_role("button", name="Apply edit boxes").click()
    page.get_by_text(re.compile(r"joint 3 value 5 m is outside its limits")).wait_for(timeout=10000)
    time.sleep(0.5)
    assert np.allclose(session.q1, q1) and session.run.id == run


def test_closing_a_tab_frees_its_session(chrome, server) -> None:
    extra = open_tab(chrome, server)
    session = extra.session
    extra.page.close()
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline and not session.closed:
        time.sleep(0.1)
    assert session.closed
    with server.lock:
        assert session not in server.sessions.values()


def test_download_run_as_csv(tab: Tab) -> None:
    page = tab.page
    page.get_by_text("Export", exact=True).click()
    with page.expect_download(timeout=15000) as info:
        page.get_by_role("button", name="Download run (CSV)").click()
    text = Path(info.value.path()).read_text()
    assert text.startswith("k,t,q1,") and len(text.splitlines()) == 32


def test_screenshot_command_writes_a_png_of_the_requested_size(tmp_path: Path) -> None:
    chromium_or_skip()
    out = tmp_path / "shot.png"
    result = subprocess.run([sys.executable, "-m", "app", "screenshot", "NS", "--out", str(out), "--size", "900x700", "--step", "12", "--panel", "energy"],
                            capture_output=True, text=True, cwd=ROOT, timeout=240)
    assert result.returncode == 0, result.stderr
    image = iio.imread(out)
    assert image.shape[:2] == (700, 900)
    assert non_background_fraction(out.read_bytes()) > 0.01


def test_screenshot_without_chromium_is_one_clear_error(tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, "-m", "app", "screenshot", "NS", "--out", str(tmp_path / "x.png"), "--chromium", "/nonexistent/chromium"],
                            capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert result.returncode == 2 and "no Chromium executable at /nonexistent/chromium" in result.stderr
    assert "Traceback" not in result.stderr


def test_a_bad_trajectory_setting_is_rejected_and_reverted(tab: Tab) -> None:
    steps = tab.session.controls.steps
    run = tab.session.run.id
    tab.set_number(steps, 0)
    tab.page.get_by_text("Steps must be a whole number from 1 to 500, got 0").wait_for(timeout=10000)
    time.sleep(0.5)
    assert steps.value == 30 and tab.session.run.id == run


def test_equations_panel_shows_mathematics_for_every_library_robot(tab: Tab) -> None:
    """Derive (first three joints) in the browser for each library robot; MathML appears, with op counts."""
    session, page = tab.session, tab.page
    tab.click_tab("Equations")
    for name in robodyn.robot_names():
        if name != session.robot.name:
            before = session.run.id
            tab.choose(session.controls.robot, next(k for k, v in session.robot_by_label.items() if v == name))
            tab.wait_for_new_run(before)
        page.get_by_role("button", name="Derive equations").click()
        page.wait_for_function("(name) => { const e = document.querySelector('[data-equations]');"
                               " return e && e.querySelector('math mtable') && document.body.innerText.includes(name + ', '); }",
                               arg=name, timeout=120000)
        text = page.locator("[data-equations]").locator("xpath=..").inner_text()
        assert "multiplications" in text and "additions" in text, name
        assert page.locator("[data-equations] math msub").count() > 0, f"{name}: no subscripted symbols rendered"


def test_a_derivation_can_be_cancelled(tab: Tab) -> None:
    session, page = tab.session, tab.page
    tab.click_tab("Equations")
    session.equations.joints.value = session.equations.joints.options[-1]
    session.equations.parameters.value = list(session.equations.parameters.options)[1]
    page.get_by_role("button", name="Derive equations").click()
    page.get_by_role("button", name="Cancel").click()
    page.get_by_text("cancelled", exact=True).wait_for(timeout=20000)
    assert session.equations.job is None and session.equations.result is None


def test_dragging_a_goal_slider_computes_and_shows_the_last_value(tab: Tab) -> None:
    """A real mouse drag sends many values; the latest one is computed and shown, overtaken ones are dropped."""
    session, page = tab.session, tab.page
    slider = session.controls.goal.sliders[0]
    track = page.locator(f'[id="{slider._impl.uuid}"]')
    box = track.bounding_box()
    before_run, before_png = session.run.id, tab.canvas_png()
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + box["width"] * 0.9, y)
    page.mouse.down()
    for k in range(40):
        page.mouse.move(box["x"] + box["width"] * (0.9 - 0.015 * k), y)
    page.mouse.up()
    tab.wait_for_new_run(before_run)
    tab.wait_for_idle_run()
    shown = float(tab.number_box(slider).input_value())
    assert np.isclose(np.rad2deg(session.q1[0]), shown), "the last dragged value is the one computed"
    assert np.isclose(np.rad2deg(session.run.traj.q[-1, 0]), shown)
    assert session.run.id > before_run
    assert changed_fraction(before_png, tab.canvas_png()) > 0.002, "the arm moved"


def test_shared_lecture_mode_shows_one_session_in_every_browser(chrome) -> None:
    from app.ui.server import start_app

    app = start_app("NS", port=0, shared=True)
    try:
        session = app.sessions[-1]
        pages = [chrome.new_page(viewport={"width": 1600, "height": 1000}) for _ in range(2)]
        for page in pages:
            page.goto(app.url)
            page.wait_for_selector("[data-run]", timeout=30000)
        teacher, student = (Tab(page=p, session=session) for p in pages)
        before = session.run.id
        teacher.set_number(session.controls.goal.sliders[0], 60)
        student.wait_for_new_run(before)
        assert np.isclose(np.rad2deg(session.q1[0]), 60)
        assert teacher.runs_shown() == student.runs_shown()
    finally:
        for page in pages:
            page.close()
        app.stop()
