"""A real headless browser for the viewer's tests: Debian's Chromium (`.ci/run` installs it) driven
by Playwright, with WebGL in software (SwiftShader) and no network but this machine's.

Without Chromium the browser tests are skipped, unless HARVESTBENCH_REQUIRE_BROWSER=1 (CI sets it),
where a missing browser fails them.
"""

from __future__ import annotations

import io
import os
import shutil
import time

import numpy as np
import pytest

CHROMIUM_FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                  "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1200, "height": 800}
#: how long a page may take to show what is awaited [s]: a bound for a hang, not a timing target
PATIENCE_S = 120.0


def free_port() -> int:
    """A port nothing listens on now (the OS's choice), for a test's server."""
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def chromium_path() -> str | None:
    return os.environ.get("HARVESTBENCH_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def browser():
    path = chromium_path()
    if path is None:
        if os.environ.get("HARVESTBENCH_REQUIRE_BROWSER") == "1":
            pytest.fail("HARVESTBENCH_REQUIRE_BROWSER=1 but no chromium found (apt install chromium)")
        pytest.skip("no chromium on this machine (apt install chromium, or set HARVESTBENCH_CHROMIUM)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=path, args=CHROMIUM_FLAGS)
        yield b
        b.close()


def screenshot(page) -> np.ndarray:
    """The page as an (H, W, 3) uint8 RGB array."""
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"))


def hue_mask(image: np.ndarray, colour: str, hue_tol_deg: float = 12.0, min_saturation: float = 0.35) -> np.ndarray:
    """(H, W) bool: the pixels of `colour`'s hue (any shading of it), saturated enough to not be grey."""
    from matplotlib.colors import rgb_to_hsv, to_rgb

    hsv = rgb_to_hsv(image.astype(float) / 255)
    target_hue = rgb_to_hsv(np.array(to_rgb(colour)))[0]
    gap = np.abs((hsv[..., 0] - target_hue + 0.5) % 1.0 - 0.5) * 360
    return (gap <= hue_tol_deg) & (hsv[..., 1] >= min_saturation) & (hsv[..., 2] > 0.15)


def scene_region(image: np.ndarray) -> np.ndarray:
    """The part of the viewport where the 3-D scene is drawn: below viser's notices (top 170 px), left
    of its control panel (right 420 px), above the export's timeline (bottom 60 px)."""
    return image[170:-60, :-420]


def wait_for(predicate, what: str, patience_s: float = PATIENCE_S, poll_s: float = 0.5):
    """Poll `predicate()` until it returns something other than None (returned) or fail after `patience_s`."""
    deadline = time.monotonic() + patience_s
    while True:
        value = predicate()
        if value is not None:
            return value
        if time.monotonic() > deadline:
            pytest.fail(f"the browser did not show {what} within {patience_s:.0f} s")
        time.sleep(poll_s)
