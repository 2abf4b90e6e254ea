"""The explorer (issue 15) in a real browser: Debian's headless Chromium driven by Selenium
against ``python -m rollerwalk.explore`` on a free local port.

CI (``.ci/run``) installs chromium and chromium-driver with apt-get; without them these tests
are skipped locally, never in CI (``CI`` set).  Every number the page shows is checked against
``rollerwalk.solve`` / ``shoot --json`` for the same inputs.
"""

import io
import json
import os
import socket
import subprocess
import sys
import time
from urllib.parse import urlsplit

import numpy as np
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.explore.upload import page_words
from rollerwalk.explore.view import NUMBERS, gait_view, stability_map
from rollerwalk.model import paper

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
BROWSER_FLAGS = (
    "--headless=new --no-sandbox --disable-gpu --disable-dev-shm-usage --disable-quic "
    "--no-first-run --disable-background-networking --disable-component-update --disable-sync "
    "--window-size=1600,1800 --disable-background-timer-throttling "
    "--disable-renderer-backgrounding --disable-backgrounding-occluded-windows"
).split()
#: Finds an element through the page's nested shadow roots: arguments[0] a CSS selector of
#: the host, arguments[1] a selector inside the host's shadow roots ('' for the host).
FIND = """
function deep(sel, root) {
  let el = root.querySelector(sel);
  if (el) return el;
  for (const n of root.querySelectorAll('*')) {
    if (n.shadowRoot) { el = deep(sel, n.shadowRoot); if (el) return el; }
  }
  return null;
}
const host = deep(arguments[0], document);
if (!host) return null;
if (arguments[1] === '') return host;
return deep(arguments[1], host.shadowRoot || host);
"""
WAIT_S = 90.0  # a first solve in a fresh server may load the compiled kernels


def _browser_available() -> bool:
    return os.path.exists(CHROMIUM) and os.path.exists(CHROMEDRIVER)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """The explorer on a free port; yields (url, process, log path: its stdout + stderr).
    Its temporary files go to ``log.parent / "tmp"``."""
    port = _free_port()
    log = tmp_path_factory.mktemp("explorer") / "server.log"
    (log.parent / "tmp").mkdir()
    with open(log, "w") as out:
        process = subprocess.Popen(
            [sys.executable, "-m", "rollerwalk.explore", "--port", str(port)],
            stdout=out,
            stderr=subprocess.STDOUT,
            text=True,
            env={**os.environ, "TMPDIR": str(log.parent / "tmp")},
        )
    want = f"rollerwalk explorer at http://127.0.0.1:{port}/"
    wait_for(lambda: want in log.read_text() or process.poll() is not None, what="the server")
    assert want in log.read_text(), f"server did not start: {log.read_text()!r}"
    yield f"http://127.0.0.1:{port}/", process, log
    workers = _children(process.pid)
    process.terminate()  # SIGTERM: stops as Ctrl-C does, with its worker processes
    assert process.wait(timeout=20) == 0 and log.read_text().rstrip().endswith("stopped")
    assert len(workers) >= 3
    wait_for(lambda: not any(os.path.exists(f"/proc/{pid}") for pid in workers), 10, "workers")


def _children(pid: int) -> list[int]:
    """The process ids whose parent is ``pid`` (Linux /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as stat:
                    parent = int(stat.read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            if parent == pid:
                found.append(int(entry))
    return found


def _chrome():
    if not _browser_available() and not os.environ.get("CI"):
        pytest.skip("Debian chromium + chromium-driver not installed (CI installs them)")
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    options = Options()
    options.binary_location = CHROMIUM
    for flag in BROWSER_FLAGS:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"performance": "ALL"})  # websocket frames
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)


@pytest.fixture(scope="module")
def browser():
    driver = _chrome()
    yield driver
    driver.quit()


def find(driver, host, inner=""):
    return driver.execute_script(FIND, host, inner)


def wait_for(condition, timeout=WAIT_S, what="condition"):
    from selenium.common.exceptions import TimeoutException

    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            value = condition()
        except TimeoutException:  # a page busy rendering let a script time out: ask again
            value = None
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError(f"timed out waiting for {what}")


def shown(driver, element_id):
    """The text of the element with this id, read in one script (the page re-renders panes
    while it updates, so a held element reference can go stale)."""
    return driver.execute_script(
        FIND.replace("if (arguments[1] === '') return host;", "return host.textContent;"),
        f"#{element_id}",
        "",
    )


def _open(driver, url):
    driver.get(url)
    wait_for(lambda: shown(driver, "step_length") or shown(driver, "status"), what="first gait")


def _expected(gait) -> dict:
    result = gait.to_dict()
    return {name: f"{result[name]:.6g}" for name in NUMBERS}


def _page_numbers(driver) -> dict:
    return {name: shown(driver, name) for name in NUMBERS}


def _input(driver, name):
    return find(driver, f".{name}", "input")


def value_of(driver, name):
    """The text in the number box of input ``name``, read in one script."""
    script = FIND.replace(
        "return deep(arguments[1], host.shadowRoot || host);",
        "return deep(arguments[1], host.shadowRoot || host).value;",
    )
    return driver.execute_script(script, f".{name}", "input")


def _type(driver, name, value):
    """Select the number box's text and type ``value`` + Enter, as a user does (keys go to the
    focused box; WebElement.send_keys would put the caret at the end first)."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    box = _input(driver, name)
    driver.execute_script("arguments[0].focus(); arguments[0].select();", box)
    ActionChains(driver).send_keys(str(value)).send_keys(Keys.ENTER).perform()
    wait_for(lambda: value_of(driver, name) == str(value), what=name)


def test_every_number_of_the_preferred_gait_matches_shoot_json(server, browser):
    url, *_ = server
    _open(browser, url)
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.shoot", "--json"], capture_output=True, text=True
    )
    result = json.loads(out.stdout)
    want = {name: f"{result[name]:.6g}" for name in NUMBERS}
    wait_for(lambda: _page_numbers(browser) == want, what=f"the numbers {want}")
    verdict = shown(browser, "verdict")
    assert verdict.startswith("unstable") and "1.908" in verdict


def test_moving_the_stiffness_slider_resolves_the_gait(server, browser):
    from selenium.webdriver.common.keys import Keys

    url, *_ = server
    _open(browser, url)
    handle = find(browser, ".stiffness-slider", ".noUi-handle")
    for _ in range(8):
        handle.send_keys(Keys.ARROW_RIGHT)
    wait_for(lambda: value_of(browser, "stiffness") == "24000", what="K")
    want = _expected(solve(ModelParameters(radius=0.3, stiffness=24000.0, angle=25.25), 1.35))
    wait_for(lambda: _page_numbers(browser) == want, what="the gait at K = 24000")


def test_twenty_rapid_moves_show_the_last_ones_gait(server, browser):
    from selenium.webdriver.common.keys import Keys

    url, *_ = server
    _open(browser, url)
    handle = find(browser, ".angle-slider", ".noUi-handle")
    for _ in range(20):
        handle.send_keys(Keys.ARROW_LEFT)  # 0.05 deg each
    wait_for(lambda: value_of(browser, "angle") == "24.25", what="Theta")
    want = _expected(solve(ModelParameters(radius=0.3, stiffness=22000.0, angle=24.25), 1.35))
    wait_for(lambda: _page_numbers(browser) == want, what="the last move's gait")
    assert find(browser, ".stiffness", "input").is_enabled()  # still responsive


def test_an_impossible_gait_shows_the_reason(server, browser):
    url, *_ = server
    _open(browser, url)
    _type(browser, "stiffness", 60000)
    text = wait_for(
        lambda: (
            (shown(browser, "status") or "").startswith("No limit cycle")
            and shown(browser, "status")
        ),
        what="the reason",
    )
    assert solve(ModelParameters(stiffness=60000.0), 1.35).failure_message in text
    # nothing to download: the buttons are disabled and say why
    wait_for(lambda: shown(browser, "download_note"), what="the download note")
    assert "downloads need a limit cycle" in shown(browser, "download_note")
    assert all(_download_disabled(browser))


def _download_disabled(driver) -> list[bool]:
    """Whether each download button (its <button>/<a> in the page) is disabled."""
    return driver.execute_script(
        """
        const found = [];
        function walk(root) {
          for (const n of root.querySelectorAll('*')) {
            if (n.tagName === 'BUTTON' && /gait CSV|gait JSON|figure PNG/.test(n.textContent))
              found.push(n.disabled);
            if (n.shadowRoot) walk(n.shadowRoot);
          }
        }
        walk(document);
        return found;
        """
    )


def test_out_of_range_input_is_refused_with_a_message(server, browser):
    url, *_ = server
    _open(browser, url)
    want = _expected(solve(ModelParameters(), 1.35))
    wait_for(lambda: _page_numbers(browser) == want, what="the default gait")
    _type(browser, "angle", 95)
    wait_for(lambda: "refused" in (shown(browser, "message") or ""), what="the message")
    message = shown(browser, "message")
    assert "impact angle Theta must be in [1, 70] deg, got 95" in message
    assert "Still shown: the walk at radius 0.3 m, stiffness 22000 N/m, angle 25.25 deg" in message
    assert _page_numbers(browser) == want  # the last valid gait stays on the page
    assert "angle=25.25" in browser.current_url  # the URL keeps the accepted value
    assert "95" not in urlsplit(browser.current_url).query  # (the port may hold a 95)
    assert _message_is_above_the_numbers(browser)


def _message_is_above_the_numbers(driver) -> bool:
    """The refusal is at the top of the main area: above the status line, right of the
    sidebar."""
    script = FIND.replace(
        "if (arguments[1] === '') return host;",
        "return host.getBoundingClientRect().toJSON();",
    )
    message, status = (driver.execute_script(script, f"#{i}", "") for i in ("message", "status"))
    sidebar = driver.execute_script(script, ".stiffness", "")
    return message["bottom"] <= status["top"] and message["left"] > sidebar["right"]


def test_a_comma_is_refused_not_read_as_ten_times_the_number(server, browser):
    url, *_ = server
    _open(browser, url)
    want = _expected(solve(ModelParameters(), 1.35))
    wait_for(lambda: _page_numbers(browser) == want, what="the default gait")
    _type(browser, "speed", "1,5")
    wait_for(lambda: "refused" in (shown(browser, "message") or ""), what="the message")
    assert "speed v: write '1,5' with a decimal point, not a comma" in shown(browser, "message")
    assert "speed=1.35" in browser.current_url
    time.sleep(1.0)
    assert _page_numbers(browser) == want


def test_a_hostile_url_is_refused_while_another_tab_answers(server, browser):
    """Issue 30 case 12: ?mass=1e308&speed=1e308 used to hold the server for hours."""
    url, *_ = server
    _open(browser, url)
    other = browser.current_window_handle
    browser.switch_to.new_window("tab")
    hostile = browser.current_window_handle
    try:
        browser.get(f"{url}?mass=1e308&speed=1e308&gait=fly&stiffness=20000")
        wait_for(lambda: "refused" in (shown(browser, "message") or ""), 10, "the refusal")
        message = shown(browser, "message")
        assert "mass M must be in [10, 300] kg, got 1e+308" in message
        assert "speed v must be in [0.1, 12] m/s, got 1e+308" in message
        assert "gait must be walk or run, got 'fly'" in message
        # the accepted value is used and kept, the refused ones are not in the URL
        want = _expected(solve(ModelParameters(stiffness=20000.0), 1.35))
        wait_for(lambda: _page_numbers(browser) == want, 10, "the accepted inputs' gait")
        assert "1e308" not in browser.current_url and "fly" not in browser.current_url
        assert "stiffness=20000" in browser.current_url
        want = _expected(solve(ModelParameters(stiffness=24000.0), 1.35))
        step = want["step_length"]
        browser.switch_to.window(other)
        start = time.time()
        _type(browser, "stiffness", 24000)
        wait_for(lambda: shown(browser, "step_length") == step, 10, "the other tab's gait")
        elapsed = time.time() - start
        assert elapsed < 5.0, f"the other tab answered in {elapsed:.1f} s"
        assert _page_numbers(browser) == want
    finally:
        browser.switch_to.window(hostile)
        browser.close()
        browser.switch_to.window(other)


def test_a_shared_url_restores_the_view(server, browser):
    url, *_ = server
    shared = f"{url}?stiffness=20000&angle=24&speed=1.2&gait=walk"
    want = _expected(solve(ModelParameters(radius=0.3, stiffness=20000.0, angle=24.0), 1.2))
    for _ in range(2):  # the link, then a reload
        _open(browser, shared)
        wait_for(lambda: _page_numbers(browser) == want, what="the shared gait")
        assert value_of(browser, "stiffness") == "20000"
        assert value_of(browser, "speed") == "1.2"


def test_a_run_is_shown_with_its_flight(server, browser):
    url, *_ = server
    _open(browser, f"{url}?radius=0&stiffness=20000&angle=22&speed=5&gait=run")
    want = _expected(
        solve(ModelParameters(radius=0.0, stiffness=20000.0, angle=22.0), 5.0, gait="run")
    )
    wait_for(lambda: _page_numbers(browser) == want, what="the run")
    assert float(shown(browser, "flight_time")) > 0


def test_the_first_load_is_not_a_blank_page(server):
    """Issue 27: the first load was blank for 3-14 s.  The served page carries Panel's
    loading spinner until the document is built; the document starts with a placeholder."""
    from urllib.request import urlopen

    from rollerwalk.explore.app import Explorer

    url, *_ = server
    with urlopen(url, timeout=60) as response:
        html = response.read().decode()
    assert '<body class="pn-loading' in html
    assert "Building the first gait" in Explorer().status.object


def test_plot_areas_are_not_blank(server, browser, tmp_path):
    from PIL import Image

    url, *_ = server
    _open(browser, url)
    wait_for(lambda: shown(browser, "step_length"), what="a gait")
    wait_for(lambda: "limit cycles of" in (shown(browser, "map_note") or ""), what="the map")
    time.sleep(1.0)
    png = browser.get_screenshot_as_png()
    (tmp_path / "explorer.png").write_bytes(png)
    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
    canvases = browser.execute_script(
        """
        const found = [];
        function walk(root) {
          for (const n of root.querySelectorAll('*')) {
            if (n.tagName === 'CANVAS') found.push(n.getBoundingClientRect().toJSON());
            if (n.shadowRoot) walk(n.shadowRoot);
          }
        }
        walk(document);
        return found;
        """
    )
    plots = [c for c in canvases if c["width"] > 200 and c["height"] > 150]
    assert len(plots) >= 7  # GRF x2, COP, energy, multipliers, stride, map
    scale = image.shape[1] / browser.execute_script("return window.innerWidth")
    for rect in plots:
        top, left = int(rect["y"] * scale), int(rect["x"] * scale)
        crop = image[
            top : top + int(rect["height"] * scale), left : left + int(rect["width"] * scale)
        ]
        if crop.size == 0:
            continue  # below the fold
        colours = len(np.unique(crop.reshape(-1, 3), axis=0))
        assert colours > 20, f"a plot at {rect} looks blank ({colours} colours)"


def test_the_server_survives_a_browser_that_leaves_mid_update(server):
    url, process, log = server
    leaving = _chrome()
    try:
        leaving.get(url)
        wait_for(lambda: shown(leaving, "step_length"), what="a gait")
        _type(leaving, "stiffness", 30000)  # an update (and a new map) starts ...
    finally:
        leaving.quit()  # ... and the browser is gone
    time.sleep(1.0)
    assert process.poll() is None
    fresh = _chrome()
    try:
        _open(fresh, url)
        want = _expected(
            solve(ModelParameters(**paper.PREFERRED_PARAMETERS), paper.PREFERRED_SPEED)
        )
        wait_for(lambda: _page_numbers(fresh) == want, what="a fresh page")
        assert len(_download_disabled(fresh)) == 3 and not any(_download_disabled(fresh))
    finally:
        fresh.quit()
    time.sleep(2.0)  # the closed sessions' clean-up
    # a clean terminal: the URL line, and no traceback or warning from any closed tab
    text = log.read_text()
    for word in ("Traceback", "WARNING", "ERROR", "Error", "Warning", "Exception"):
        assert word not in text, text


# ----- without a browser: the view the page draws, and the command line -----


def test_view_numbers_are_the_gaits():
    view = gait_view({"stiffness": 21000.0, "angle": 23.5, "speed": 1.07})
    gait = solve(ModelParameters(radius=0.3, stiffness=21000.0, angle=23.5), 1.07)
    assert view.converged and view.numbers == {k: gait.to_dict()[k] for k in NUMBERS}
    # the stride's second half is the first mirrored one step on
    frames = view.frames
    half = len(frames["x"]) // 2
    np.testing.assert_allclose(frames["x"][half:], frames["x"][:half] + gait.step_length)
    np.testing.assert_allclose(
        frames["limb1_x"][half:], frames["limb2_x"][:half] + gait.step_length
    )
    # a limb in contact has its roller centre at roller height
    assert np.allclose(frames["limb1_y"][:5], 0.3)


def test_stability_map_cells_are_the_gaits():
    result = stability_map({"speed": 1.35})
    i, j = 10, 15  # (Theta, K) cell
    gait = solve(
        ModelParameters(radius=0.3, stiffness=result["stiffness"][j], angle=result["angle"][i]),
        1.35,
    )
    value = result["largest"][i, j]
    if gait.converged:
        assert value == pytest.approx(float(np.abs(gait.multipliers[1:]).max()), rel=1e-6)
    else:
        assert np.isnan(value)
    assert np.isfinite(result["largest"]).sum() > 100


def test_bad_port_is_a_one_line_error():
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.explore", "--port", "0"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2
    assert out.stderr.strip().splitlines()[-1].endswith("--port must be in 1-65535, got 0")


def test_ci_runs_the_browser_tests():
    """In CI the browser tests must run, not skip: .ci/run installs the browser."""
    if os.environ.get("CI"):
        assert _browser_available(), "CI must install chromium and chromium-driver"


def test_a_click_on_the_map_picks_that_gait(server, browser):
    from selenium.webdriver.common.action_chains import ActionChains

    url, *_ = server
    _open(browser, url)
    wait_for(lambda: "limit cycles of" in (shown(browser, "map_note") or ""), what="the map")
    canvas = find(browser, ".map-figure", "canvas")
    ActionChains(browser).move_to_element(canvas).click().perform()  # the map's centre
    wait_for(lambda: value_of(browser, "stiffness") != "22000", what="K")
    K = float(value_of(browser, "stiffness"))
    angle = float(value_of(browser, "angle"))
    assert 10000 < K < 40000 and 12 < angle < 34
    gait = solve(ModelParameters(radius=0.3, stiffness=K, angle=angle), 1.35)
    if gait.converged:
        wait_for(lambda: _page_numbers(browser) == _expected(gait), what="the picked gait")
    else:
        wait_for(lambda: (shown(browser, "status") or "").startswith("No limit"), what="reason")


def test_downloads_are_what_shoot_writes(tmp_path):
    """The page's CSV and JSON downloads have the content of shoot --csv / --json."""
    from rollerwalk.explore.app import Explorer

    explorer = Explorer()
    explorer.view = gait_view({})
    csv_path = tmp_path / "shoot.csv"
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.shoot", "--json", "--csv", str(csv_path)],
        capture_output=True,
        text=True,
    )
    assert explorer._csv().getvalue() == csv_path.read_text()
    assert json.loads(explorer._json().getvalue()) == json.loads(out.stdout)
    assert explorer._png().getvalue()[:8] == b"\x89PNG\r\n\x1a\n"


#: The map's plot view's frame on the page: the canvas rectangle (CSS px) and a function
#: from (K, Theta) to page coordinates, through BokehJS's own scales.
MAP_CELLS = """
const plot = Bokeh.documents[0].get_model_by_name('map');
function* walk(view) { yield view; for (const c of (view.child_views ?? [])) yield* walk(c); }
let view = null;
for (const root of Bokeh.index.roots) for (const v of walk(root)) if (v.model === plot) view = v;
if (arguments[1]) view.canvas_view.el.scrollIntoView({block: 'center'});
const rect = view.canvas_view.el.getBoundingClientRect();
const cells = Bokeh.documents[0].get_model_by_name('map_cells');
const mapper = cells.glyph.fill_color.transform;
const bar = Bokeh.documents[0].get_model_by_name('map_colour_bar');
return {
  points: arguments[0].map(([K, a]) => [rect.left + view.frame.x_scale.compute(K),
                                        rect.top + view.frame.y_scale.compute(a)]),
  mapper: {palette: mapper.palette, low: mapper.low, high: mapper.high,
           nan_color: mapper.nan_color, type: mapper.type, id: mapper.id},
  bar: {mapper: bar.color_mapper.id, title: bar.title},
};
"""


def _rgb(colour: str) -> np.ndarray:
    return np.array([int(colour[i : i + 2], 16) for i in (1, 3, 5)])


def _pixels(driver, points) -> list[np.ndarray]:
    from PIL import Image

    image = np.asarray(Image.open(io.BytesIO(driver.get_screenshot_as_png())).convert("RGB"))
    scale = image.shape[1] / driver.execute_script("return window.innerWidth")
    return [image[int(round(y * scale)), int(round(x * scale))].astype(int) for x, y in points]


@pytest.fixture(scope="module")
def map_cells():
    """A stable, an unstable and a no-limit-cycle cell of the default map, each confirmed by
    its own solve (not by the map), far from each other and from the default gait's star."""
    result = stability_map({"speed": 1.35})
    K, angles, largest = result["stiffness"], result["angle"], result["largest"]
    picked = {}
    tests = {
        "stable": lambda g: g.converged and g.stable,
        "unstable": lambda g: g.converged and not g.stable,
        "none": lambda g: not g.converged,
    }
    found = np.nan_to_num(largest, nan=-1.0)
    wanted = {
        "stable": (0 <= found) & (found < 0.95),
        "unstable": (1.5 < found) & (found < 3.5),
        "none": np.isnan(largest),
    }
    for name in tests:
        for i, j in zip(*np.nonzero(wanted[name])):
            cell = (float(K[j]), float(angles[i]))
            far = all(
                abs(cell[0] - other[0]) > 2500 or abs(cell[1] - other[1]) > 2.5
                for other in [(22000.0, 25.0), *picked.values()]
            )
            if not far or not (0 < i < len(angles) - 1 and 0 < j < len(K) - 1):
                continue
            gait = solve(ModelParameters(stiffness=cell[0], angle=cell[1]), 1.35)
            if tests[name](gait):
                if gait.converged:
                    assert float(np.abs(gait.multipliers[1:]).max()) == pytest.approx(
                        largest[i, j], rel=1e-6
                    )
                picked[name] = cell
                break
        assert name in picked, f"no {name} cell on the default map"
    return picked, result


def test_map_colours_read_as_the_colour_bar_says(server, browser, map_cells):
    """Issue 27: the palette was reversed (the unstable default gait's star on blue).  The
    rendered colour of a stable cell is blue, an unstable one red, a cell with no limit cycle
    the grey of its legend entry; each is the colour bar's mapper's colour for its value."""
    from selenium.webdriver.common.action_chains import ActionChains

    url, *_ = server
    cells, result = map_cells
    _open(browser, url)
    wait_for(lambda: "limit cycles of" in (shown(browser, "map_note") or ""), what="the map")
    time.sleep(1.0)
    order = ["stable", "unstable", "none"]
    page = browser.execute_script(MAP_CELLS, [cells[n] for n in order], True)
    time.sleep(0.5)
    page = browser.execute_script(MAP_CELLS, [cells[n] for n in order], False)
    mapper, bar = page["mapper"], page["bar"]
    assert bar["mapper"] == mapper["id"] and mapper["type"] == "LogColorMapper"
    assert "blue < 1 stable, red > 1 unstable" in bar["title"]
    assert mapper["low"] * mapper["high"] == pytest.approx(1.0)  # diverging at |lambda| = 1
    before = dict(zip(order, _pixels(browser, page["points"])))
    r, g, b = before["stable"]
    assert b > r + 40, f"a stable cell is drawn {before['stable']}, not blue"
    r, g, b = before["unstable"]
    assert r > b + 40, f"an unstable cell is drawn {before['unstable']}, not red"
    assert np.abs(before["none"] - _rgb(mapper["nan_color"])).max() <= 3
    assert np.ptp(before["none"]) <= 3  # grey, unlike every palette colour near 1
    # each cell has the mapper's colour for its value (log bins between low and high)
    palette, low, high = mapper["palette"], mapper["low"], mapper["high"]
    for name in ("stable", "unstable"):
        i = list(result["angle"]).index(cells[name][1])
        j = list(result["stiffness"]).index(cells[name][0])
        fraction = np.log(result["largest"][i, j] / low) / np.log(high / low)
        colour = palette[min(int(fraction * len(palette)), len(palette) - 1)]
        assert np.abs(before[name] - _rgb(colour)).max() <= 3, name
    # a click picks the stable cell: it gets an outline, the other cells keep their colour
    x, y = page["points"][0]
    canvas = find(browser, ".map-figure", "canvas")
    box = browser.execute_script("return arguments[0].getBoundingClientRect().toJSON()", canvas)
    offset = (int(x - box["x"] - box["width"] / 2), int(y - box["y"] - box["height"] / 2))
    ActionChains(browser).move_to_element_with_offset(canvas, *offset).click().perform()
    K, angle = cells["stable"]
    wait_for(lambda: value_of(browser, "stiffness") == f"{K:g}", what="the picked K")
    assert value_of(browser, "angle") == f"{angle:g}"
    wait_for(lambda: (shown(browser, "verdict") or "").startswith("stable"), what="verdict")
    time.sleep(1.0)
    page = browser.execute_script(MAP_CELLS, [cells[n] for n in order], False)
    after = dict(zip(order, _pixels(browser, page["points"])))
    for name in ("unstable", "none"):
        assert np.abs(after[name] - before[name]).max() <= 3, f"the {name} cell faded"
    edge = browser.execute_script(
        MAP_CELLS, [(K, angle + 0.5 * float(np.diff(result["angle"])[0]))], False
    )["points"]
    assert _pixels(browser, edge)[0].max() < 80  # the black outline on the cell's edge


@pytest.mark.parametrize("width", [1280, 1920])
def test_the_page_follows_the_window_width(server, browser, width):
    """Issue 27: the stride plot was 900 px wide and ran off a 1280 px screen."""
    url, *_ = server
    browser.set_window_size(width, 1000)
    try:
        _open(browser, url)
        wait_for(lambda: shown(browser, "step_length"), what="a gait")
        time.sleep(1.0)
        inner, scroll, rights = browser.execute_script(
            """
            const rights = [];
            function walk(root) {
              for (const n of root.querySelectorAll('*')) {
                if (n.tagName === 'CANVAS') rights.push(n.getBoundingClientRect().right);
                if (n.shadowRoot) walk(n.shadowRoot);
              }
            }
            walk(document);
            return [window.innerWidth, document.documentElement.scrollWidth, rights];
            """
        )
        assert scroll <= inner and len(rights) >= 7
        assert max(rights) <= inner, f"a plot ends at {max(rights)} px of {inner}"
        stride = find(browser, ".stick-figure", "canvas")
        box = browser.execute_script("return arguments[0].getBoundingClientRect().toJSON()", stride)
        assert box["width"] > 0.45 * inner  # it grows with the window
    finally:
        browser.set_window_size(1600, 1800)


def test_the_measured_trial_is_labelled_and_shown_on_walks_only(monkeypatch):
    from rollerwalk.cli.explore import DEFAULT_DATA
    from rollerwalk.data.loader import load
    from rollerwalk.explore.app import Explorer

    path, mass, speed = DEFAULT_DATA
    if not path.is_file():
        pytest.skip("the repository's GATK trial is not here")
    monkeypatch.setattr(Explorer, "_request_map", lambda *args: None)
    explorer = Explorer(load(path, mass, speed))
    label = explorer.human_label()
    assert "gatk-subject7" in label and "0.98 m/s" in label and path.name in label
    legends = [item.label.value for fig in (explorer.fy_figure,) for item in fig.legend.items]
    assert label in legends
    walk = gait_view({})
    run = gait_view({"radius": 0.0, "stiffness": 20000.0, "angle": 22.0, "speed": 5.0}, "run")
    for view, kind, visible in ((run, "run", False), (walk, "walk", True)):
        explorer._show(explorer.accepted, kind, view)
        assert [r.visible for r in explorer.human_renderers] == [visible] * 4


def test_a_map_estimated_over_its_cap_is_not_started():
    from rollerwalk.explore.app import MAP_WALL_S, Explorer

    explorer = Explorer()
    explorer._request_map({**explorer.accepted, "mass": 123.0}, "walk", 2 * MAP_WALL_S)
    assert explorer._map_running is None
    assert f"it would take about {2 * MAP_WALL_S:.0f} s" in explorer.map_note.object


# ----- your own trial: upload, fit, download (issue 27 item 5) -----


@pytest.fixture(scope="module")
def averaged_trial(tmp_path_factory):
    """The repository's GATK trial as a rollerwalk averaged CSV (what fit --export-csv
    writes), and what ``rollerwalk fit FILE --json`` prints for it (run in the background
    while the page fits it; collected by ``fit_json()``)."""
    from rollerwalk.cli.explore import DEFAULT_DATA
    from rollerwalk.data.loader import load

    path, mass, speed = DEFAULT_DATA
    if not path.is_file():
        pytest.skip("the repository's GATK trial is not here")
    folder = tmp_path_factory.mktemp("trial")
    trial = folder / "gatk_averaged.csv"
    load(path, mass, speed).to_csv(trial)
    command = subprocess.Popen(
        [sys.executable, "-m", "rollerwalk.fit", trial.name, "--json", "--plot", "fit.png"],
        cwd=folder,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )

    def fit_json() -> str:
        out, err = command.communicate(timeout=600)
        assert command.returncode == 0, err
        return out

    yield trial, fit_json
    command.kill()
    command.wait()


def _upload(driver, path, **fields):
    """Choose ``path`` in the upload box, type the ``fields`` (upload.FIELDS names) and wait
    for the page to have the file."""
    find(driver, ".upload-file", "input[type=file]").send_keys(str(path))
    for key, value in fields.items():
        _type(driver, f"upload-{key}", value)
    wait_for(lambda: f"ready: {path.name}" in (shown(driver, "fit_status") or ""), 20, "upload")


#: Clicks the page's button whose text is arguments[0] (through the shadow roots; a
#: FileDownload listens on the link inside its button).
CLICK = """
const label = arguments[0];
function walk(root) {
  for (const n of root.querySelectorAll('*')) {
    if (n.tagName === 'BUTTON' && n.textContent.trim() === label) return n;
    if (n.shadowRoot) { const found = walk(n.shadowRoot); if (found) return found; }
  }
  return null;
}
const button = walk(document);
if (button) (button.querySelector('a') ?? button).click();  // a download: its link
return button !== null;
"""


def test_a_bad_file_is_refused_in_one_line(server, browser, tmp_path):
    url, _process, log = server
    _open(browser, url)
    want = _expected(solve(ModelParameters(), 1.35))
    wait_for(lambda: _page_numbers(browser) == want, what="the default gait")
    bad = tmp_path / "bad.csv"
    bad.write_text("hello\nworld\n")
    _upload(browser, bad)
    assert browser.execute_script(CLICK, "fit this trial")
    wait_for(lambda: "refused" in (shown(browser, "message") or ""), what="the refusal")
    message = shown(browser, "message")
    assert message.startswith("refused: bad.csv: no column TimeStamp") and "\n" not in message
    assert "Still shown: the walk at radius 0.3 m" in message
    assert str(log.parent) not in message  # the upload's name, not its temporary file
    assert _page_numbers(browser) == want
    assert not list((log.parent / "tmp").glob("rollerwalk-upload-*"))  # removed


def test_an_uploaded_trial_is_fitted_as_fit_json(server, browser, averaged_trial, tmp_path):
    """Issue 27 item 5: the page fits an uploaded trial as ``rollerwalk fit FILE --json``
    does: the same K, Theta and rms errors shown, the same JSON downloaded, the temporary
    file removed; a fit in work is cancelled within a few seconds.  Takes the README's
    screenshot of the fit (figures/explorer_fit.png is a copy of tmp_path / "explorer_fit.png")."""
    url, _process, log = server
    trial, fit_json = averaged_trial
    _open(browser, url)
    wait_for(lambda: shown(browser, "step_length"), what="a gait")
    _upload(browser, trial)
    assert browser.execute_script(CLICK, "fit this trial")
    wait_for(lambda: "fitting" in (shown(browser, "fit_status") or ""), 10, "the progress")
    wait_for(lambda: shown(browser, "fit_stiffness"), what="the fit")
    text = fit_json()
    result = json.loads(text)
    for name in ("stiffness", "angle", "radius"):
        assert shown(browser, f"fit_{name}") == f"{result[name]:.6g}", name
    for comp in ("fx", "fy"):
        assert shown(browser, f"fit_rms_{comp}") == f"{result[f'rms_{comp}_percent_bw']:.6g}"
    low, high = result["intervals"]["stiffness"]
    assert shown(browser, "fit_stiffness_interval") == f"{low:.6g} - {high:.6g}"
    assert "rollerwalk fit gatk_averaged.csv" in shown(browser, "fit_status")
    notes = shown(browser, "fit_notes")
    assert all(note in notes for note in result["notes"])
    assert all(page_words(note) in notes for note in result["input_notes"])
    assert not list((log.parent / "tmp").glob("rollerwalk-upload-*"))
    # the download is what the command prints
    browser.execute_cdp_cmd(
        "Browser.setDownloadBehavior", {"behavior": "allow", "downloadPath": str(tmp_path)}
    )
    assert browser.execute_script(CLICK, "fit JSON")
    saved = tmp_path / "gatk_averaged_fit.json"
    wait_for(saved.is_file, 20, "the download")
    wait_for(lambda: saved.read_text() == text, 5, "the downloaded JSON to equal fit --json")
    time.sleep(1.0)
    (tmp_path / "explorer_fit.png").write_bytes(browser.get_screenshot_as_png())
    # another fit (another H: not the grid the worker holds), cancelled while in work
    _type(browser, "upload-height", "0.95")
    assert browser.execute_script(CLICK, "fit this trial")
    wait_for(lambda: "fitting: " in (shown(browser, "fit_status") or ""), 20, "the fit in work")
    start = time.time()
    assert browser.execute_script(CLICK, "cancel")
    wait_for(lambda: "was cancelled" in (shown(browser, "fit_status") or ""), 10, "the cancel")
    assert time.time() - start < 5.0
    assert shown(browser, "fit_stiffness") == f"{result['stiffness']:.6g}"  # the last fit stays


#: The stride player's state in the browser: [frame index, frames held, the drawn mass x and
#: the held frame's x at that index].
PLAYER = """
const doc = Bokeh.documents[0];
const frames = doc.get_model_by_name('stride_frames');
const stick = doc.get_model_by_name('stride_stick');
const player = frames.rollerwalk_player;
if (!player || !stick.data.x.length) return null;
return [player.frame, frames.get_length(), stick.data.x[0], frames.data.x[player.frame]];
"""


def _websocket_frames(driver) -> list:
    """WebSocket frames the page sent or received since the last call (Chrome's log)."""
    found = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] in ("Network.webSocketFrameSent", "Network.webSocketFrameReceived"):
            found.append((message["method"], message["params"]["response"]["payloadData"]))
    return found


def test_the_stride_plays_in_the_browser_from_frames_sent_once(server, browser):
    """Issue 27 item 6: the stride's frames are sent once and a JavaScript timer plays them:
    the frame index advances while the page sends no WebSocket message and receives none about
    the stride, and pause stops it."""
    url, *_ = server
    _open(browser, url)
    wait_for(lambda: shown(browser, "step_length"), what="a gait")
    wait_for(lambda: "limit cycles of" in (shown(browser, "map_note") or ""), what="the map")
    frames = gait_view({}).frames
    wait_for(lambda: browser.execute_script(PLAYER), 10, "the player")
    _websocket_frames(browser)
    time.sleep(0.1)
    first = browser.execute_script(PLAYER)
    time.sleep(1.0)
    second = browser.execute_script(PLAYER)
    # no server round trip per frame: the page says nothing, and hears nothing of the stride
    # (a late message of the page's own start may still arrive on a loaded machine)
    messages = _websocket_frames(browser)
    assert not [m for m in messages if m[0].endswith("Sent")], messages
    ids = browser.execute_script(
        "const doc = Bokeh.documents[0];"
        "return ['stride_frames', 'stride_stick'].map(n => doc.get_model_by_name(n).id);"
    )
    assert not [m for m in messages if any(i in m[1] for i in ids)], messages
    assert first[1] == second[1] == len(frames["x"])
    assert second[0] != first[0]  # it moved: 1 s is about 20 frames of 50 ms
    for state in (first, second):
        k, _, x, held = state
        assert x == held == pytest.approx(frames["x"][k], abs=1e-12)
    assert browser.execute_script(CLICK, "play / pause")
    time.sleep(0.3)
    paused = browser.execute_script(PLAYER)
    time.sleep(0.5)
    assert browser.execute_script(PLAYER) == paused
    assert browser.execute_script(CLICK, "play / pause")


# ----- the upload and the player without a browser -----


@pytest.mark.parametrize(
    "texts, message",
    [
        ({"mass": "67,2"}, "body mass: write '67,2' with a decimal point, not a comma"),
        ({"mass": "-3"}, "body mass must be a number > 0 kg, got '-3'"),
        ({"speed": "inf"}, "speed must be a number > 0 m/s, got 'inf'"),
        ({"height": ""}, "leg length H is empty (give it in m)"),
        ({"height": "0.2"}, "leg length H"),  # the command's own check, in the page's words
    ],
)
def test_upload_inputs_are_refused_naming_the_field(texts, message):
    from rollerwalk.explore.upload import fit_arguments
    from rollerwalk.model.parameters import ParameterError

    with pytest.raises(ParameterError) as caught:
        fit_arguments("trial.c3d", {"height": "1", **texts})
    assert message in str(caught.value) and "--" not in str(caught.value)


def test_upload_arguments_are_the_commands_and_the_name_is_only_a_name():
    from rollerwalk.explore.upload import fit_arguments, upload_name
    from rollerwalk.model.parameters import ParameterError

    texts = {"mass": " 67.2 ", "speed": "", "height": "0.9"}
    assert fit_arguments("t.c3d", texts) == ["t.c3d", "--mass", "67.2", "--height", "0.9"]
    assert upload_name("C:\\lab\\trial 3.c3d") == "trial 3.c3d"
    assert upload_name("../../etc/passwd") == "passwd"
    for bad in ("", None, "-rf.csv", ".bashrc"):
        with pytest.raises(ParameterError):
            upload_name(bad)


def test_uploaded_bytes_are_private_and_removed():
    from rollerwalk.explore.upload import private_copy

    with pytest.raises(RuntimeError):
        with private_copy("trial.csv", b"bytes") as path:
            folder = os.path.dirname(path)
            assert open(path, "rb").read() == b"bytes"
            assert os.stat(folder).st_mode & 0o777 == 0o700
            assert os.stat(path).st_mode & 0o777 == 0o600
            raise RuntimeError("a failed fit")
    assert not os.path.exists(folder)


def test_a_cancelled_job_stops_its_worker_and_the_lane_recovers():
    import math
    import threading

    from rollerwalk.explore.work import Lane, WorkCancelled

    lane = Lane(1)
    try:
        lane.call(math.sqrt, 4.0, seconds=300)  # started and warm
        cancel = threading.Event()
        threading.Timer(0.5, cancel.set).start()
        start = time.monotonic()
        with pytest.raises(WorkCancelled):
            lane.call(time.sleep, 60, seconds=300, cancel=cancel)
        assert time.monotonic() - start < 3.0
        assert lane.call(math.sqrt, 9.0, seconds=300, cancel=threading.Event()) == 3.0
    finally:
        lane.close()


def test_the_player_is_fed_the_gaits_frames():
    """The browser's frames are the view's (x, y, roller centres) with the roller radius."""
    from rollerwalk.explore.stride import COLUMNS, StrideFigure

    view = gait_view({})
    stride = StrideFigure()
    stride.show(view.frames)
    assert set(stride.frames.data) == set(COLUMNS)
    for key in COLUMNS[:-1]:
        np.testing.assert_array_equal(stride.frames.data[key], view.frames[key])
    assert set(stride.frames.data["r"]) == {0.3}
    stride.clear()
    assert all(len(v) == 0 for v in stride.frames.data.values())
