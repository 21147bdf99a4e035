"""The 3D plan viewer (`fold-plan --html`) in a real browser: Debian's Chromium, headless,
driven by Playwright. The page is opened from a file with the network cut off; the test
checks that it renders (a screenshot that is not blank, with the robot, table and garment
colours in it), that dragging the time slider changes the picture, that play moves the
clock, and that the page asked for nothing outside itself.

Needs FOLD_PLAN_EXE (the fold-plan binary) and a Chromium (FOLD_PLAN_BROWSER, default
/usr/bin/chromium). Without them the tests skip, unless FOLD_PLAN_REQUIRE_BROWSER is set
(CI sets it, so that a missing browser fails instead of passing unseen). Screenshots go to
FOLD_PLAN_SCREENSHOTS when it is set.
"""

import io
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXE = os.environ.get("FOLD_PLAN_EXE")
BROWSER = os.environ.get("FOLD_PLAN_BROWSER", "/usr/bin/chromium")
REQUIRED = bool(os.environ.get("FOLD_PLAN_REQUIRE_BROWSER"))

playwright_api = pytest.importorskip("playwright.sync_api") if not REQUIRED else __import__(
    "playwright.sync_api", fromlist=["sync_playwright"]
)
from PIL import Image, ImageChops, ImageStat  # noqa: E402

missing = [w for w, ok in (("FOLD_PLAN_EXE", EXE and os.path.exists(EXE)),
                           (BROWSER, os.path.exists(BROWSER))) if not ok]
if missing and REQUIRED:
    raise RuntimeError(f"FOLD_PLAN_REQUIRE_BROWSER is set but missing: {', '.join(missing)}")
pytestmark = pytest.mark.skipif(bool(missing), reason=f"missing: {', '.join(missing)}")

FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("viewer") / "plan.html"
    subprocess.run(
        [EXE, "--robot", str(ROOT / "robots/clopema.urdf"), "--fold", "x_f=0.4",
         "--seed", "1", "--html", str(out), "--quiet"],
        check=True,
    )
    return out


def shot(page, name):
    png = page.locator("#view").screenshot()
    target = os.environ.get("FOLD_PLAN_SCREENSHOTS")
    if target:
        pathlib.Path(target).mkdir(parents=True, exist_ok=True)
        (pathlib.Path(target) / f"{name}.png").write_bytes(png)
    return Image.open(io.BytesIO(png)).convert("RGB")


def pixels(img):
    b = img.tobytes()
    return [tuple(b[i:i + 3]) for i in range(0, len(b), 3)]


def share(img, test):
    """Fraction of the pixels for which test(r, g, b) holds."""
    px = pixels(img)
    return sum(1 for p in px if test(*p)) / len(px)


# The page's colours under its lights: the table is warm (red well above blue), the
# garment blue (blue well above red), the robot grey, the background near white.
def table(r, g, b):
    return r > b + 40


def garment(r, g, b):
    return b > r + 60


def background(r, g, b):
    return min(r, g, b) > 235


def test_the_viewer_renders_and_the_slider_moves_the_robot(page_file):
    requests = []
    with playwright_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=BROWSER, args=FLAGS)
        ctx = browser.new_context(viewport={"width": 1200, "height": 800}, offline=True)
        page = ctx.new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("request", lambda r: requests.append(r.url))
        page.goto(page_file.as_uri())
        page.wait_for_selector("body[data-ready=true]", timeout=60_000)
        assert not errors, errors
        assert page.evaluate("document.body.dataset.error") is None

        first = shot(page, "viewer-start")
        stat = ImageStat.Stat(first)
        # Not blank: the picture varies, and holds the table's and garment's colours
        # besides the background.
        assert max(stat.stddev) > 10, stat.stddev
        assert len(set(pixels(first))) > 50
        assert share(first, table) > 0.02, "no table in the picture"
        assert share(first, garment) > 0.002, "no garment in the picture"
        assert share(first, background) < 0.9, "the picture is mostly background"

        # Drag the slider's thumb to about 60 % (the fold step) as a user would.
        box = page.locator("#time").bounding_box()
        y = box["y"] + box["height"] / 2
        page.mouse.move(box["x"] + 4, y)
        page.mouse.down()
        page.mouse.move(box["x"] + 0.6 * box["width"], y, steps=10)
        page.mouse.up()
        page.wait_for_timeout(300)
        t = page.evaluate("window.foldPlanViewer.time")
        duration = page.evaluate("window.foldPlanViewer.duration")
        assert 0.4 * duration < t < 0.8 * duration, (t, duration)
        assert "fold" in page.inner_text("#clock")
        second = shot(page, "viewer-mid-fold")
        diff = ImageChops.difference(first, second)
        changed = share(diff, lambda r, g, b: max(r, g, b) > 30)
        assert changed > 0.01, f"the slider changed only {changed:.4f} of the picture"

        # Play runs the clock on.
        page.click("#play")
        page.wait_for_timeout(800)
        assert page.evaluate("window.foldPlanViewer.time") > t
        page.click("#play")
        browser.close()
    outside = [u for u in requests if not u.startswith("file:")]
    assert not outside, f"the page asked for {outside}"


@pytest.fixture(scope="module")
def volume_page(tmp_path_factory):
    out = tmp_path_factory.mktemp("volume") / "volume.html"
    subprocess.run(
        [EXE, "sweep", "volume", "--robot", str(ROOT / "robots/clopema.urdf"),
         "--x-f", "0.3:0.5", "--near-side", "0.8:0.9", "--yaw", "0:15",
         "--tolerance", "0.1,0.1,15", "--levels", "1", "--cases", "0,3",
         "--jobs", "2", "--html", str(out), "--quiet"],
        check=True, cwd=ROOT, stdout=subprocess.DEVNULL,
    )
    return out


def test_the_volume_page_renders_and_the_case_menu_changes_it(volume_page):
    requests = []
    with playwright_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=BROWSER, args=FLAGS)
        ctx = browser.new_context(viewport={"width": 1000, "height": 700}, offline=True)
        page = ctx.new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("request", lambda r: requests.append(r.url))
        page.goto(volume_page.as_uri())
        page.wait_for_selector("body[data-ready=true]", timeout=60_000)
        assert not errors, errors
        # Case 3 is shown first: its cells (green or orange) are in the picture.
        three = shot(page, "volume-case-3")
        assert share(three, lambda r, g, b: (g > r + 30 and g > b + 30) or (r > b + 80)) > 0.01
        page.select_option("#case", "0")
        page.wait_for_timeout(300)
        zero = shot(page, "volume-case-0")
        diff = ImageChops.difference(three, zero)
        assert share(diff, lambda r, g, b: max(r, g, b) > 30) > 0.005
        browser.close()
    assert not [u for u in requests if not u.startswith("file:")]
