"""The viewer in a real browser (headless Chromium, WebGL in software): the live viewer of a shipped
scenario and an exported page show the robot and the crop in their colours, the time slider changes
the picture, no request leaves the machine, and the server stops cleanly."""

import socket
import threading

import numpy as np
import pytest

from _browser import VIEWPORT, browser, free_port, hue_mask, scene_region, screenshot, wait_for  # noqa: F401
from _limits import GENEROUS_LIMIT_S
from harvestbench._render import KIND_COLOURS, ROBOT_COLOUR
from harvestbench.viewer import Viewer, export_html, scenario_content

#: at least this many pixels of a colour: the robot or the crop is really drawn, not a stray pixel
pytestmark = pytest.mark.slow  # the fast tier leaves it out


MIN_PIXELS = 300


@pytest.fixture(scope="module")
def approach():
    return scenario_content("harvest_approach", "rrt_connect_native", seed=0, time_limit_s=GENEROUS_LIMIT_S)


def _counts(image):
    region = scene_region(image)
    return {"robot": int(hue_mask(region, ROBOT_COLOUR, hue_tol_deg=8).sum()),
            "crop": int((hue_mask(region, KIND_COLOURS["stem"]) | hue_mask(region, KIND_COLOURS["leaf"])).sum())}


def _drawn(page):
    """The screenshot once the robot and the crop are both on it (None until then)."""
    image = screenshot(page)
    counts = _counts(image)
    return image if counts["robot"] >= MIN_PIXELS and counts["crop"] >= MIN_PIXELS else None


def _changed(page, before):
    image = screenshot(page)
    moved = np.abs(scene_region(image).astype(int) - scene_region(before).astype(int)).max(axis=-1) > 40
    return image if moved.sum() >= MIN_PIXELS else None


def _network_guard(page, origin: str | None = None) -> list[str]:
    """Abort (and list) every request and websocket that is not the page's own: file:, data: and blob:
    URLs, and `origin` (the live viewer's http://localhost:PORT and its ws://) where given."""
    allowed = ("file:", "data:", "blob:") + ((origin, origin.replace("http", "ws", 1)) if origin else ())
    refused = []

    def route(r):
        if r.request.url.startswith(allowed):
            return r.continue_()
        refused.append(r.request.url)
        return r.abort()

    def route_socket(ws):
        if ws.url.startswith(allowed):
            return ws.connect_to_server()
        refused.append(ws.url)
        return ws.close()

    page.route("**/*", route)
    page.route_web_socket("**/*", route_socket)
    return refused


def _centred(image) -> bool:
    """The robot's pixels are centred in the scene region (the camera looks at the motion's centre)."""
    region = scene_region(image)
    ys, xs = np.nonzero(hue_mask(region, ROBOT_COLOUR, hue_tol_deg=8))
    h, w = region.shape[:2]
    return bool(0.2 * w < xs.mean() < 0.8 * w and 0.1 * h < ys.mean() < 0.9 * h)


def _timeline_button(page):
    """The export's play / pause button: the leftmost button of the timeline at the bottom."""
    buttons = [b for b in page.locator("button").all() if (box := b.bounding_box()) and box["y"] > VIEWPORT["height"] - 60]
    return min(buttons, key=lambda b: b.bounding_box()["x"])


def test_the_live_viewer_shows_the_scene_and_its_slider_moves_the_robot(browser, approach):
    viewer = Viewer(approach, port=free_port())
    try:
        page = browser.new_page(viewport=VIEWPORT)
        refused = _network_guard(page, viewer.url)
        page.goto(viewer.url)
        page.get_by_text("Connected").wait_for(timeout=60_000)  # its websocket passed the guard
        first = wait_for(lambda: _drawn(page), "the robot and the crop")
        assert _centred(first)
        joints_before = page.get_by_text("deg").all_inner_texts()
        slider = page.get_by_role("slider").first
        slider.focus()
        page.keyboard.press("End")  # the slider to the end of the motion
        last = wait_for(lambda: _changed(page, first), "a new picture after moving the time slider")
        assert _counts(last)["robot"] >= MIN_PIXELS
        assert viewer.slider.value == pytest.approx(approach.clips[0].duration, abs=0.01)  # at the end
        assert page.get_by_text("deg").all_inner_texts() != joints_before  # the joint values follow
        assert refused == []
        page.close()
    finally:
        viewer.stop()
    with pytest.raises(ConnectionRefusedError):  # nothing listens on the port any more
        socket.create_connection(("127.0.0.1", viewer.port), timeout=10).close()
    assert not any(t.name == "harvestbench-viewer" and t.is_alive() for t in threading.enumerate())
    with Viewer(approach, port=viewer.port) as again:  # and a new viewer gets the same port
        assert again.port == viewer.port


def test_an_exported_page_plays_without_a_server_or_network(browser, approach, tmp_path):
    out = export_html(approach, tmp_path / "approach.html")
    assert "__VISER_EMBED_DATA__" in out.read_text()[:4_000_000]
    page = browser.new_page(viewport=VIEWPORT)
    refused = _network_guard(page)
    page.goto(out.resolve().as_uri())
    assert _centred(wait_for(lambda: _drawn(page), "the robot and the crop"))
    # the live page's info (its GUI panel is not recorded): scenario, planner, seed, the motion's duration
    info = page.locator("#harvestbench-info")
    info.wait_for(timeout=60_000)
    assert approach.title in info.inner_text() and f"motion {approach.clips[0].duration:.2f} s" in info.inner_text()
    _timeline_button(page).click()  # pause the playback
    time_field = page.locator("input.mantine-NumberInput-input").first

    def still():  # the time field the same twice, half a second apart
        before = time_field.input_value()
        page.wait_for_timeout(500)
        return before if time_field.input_value() == before else None

    paused_at = wait_for(still, "the playback paused")
    page.wait_for_timeout(1000)
    assert time_field.input_value() == paused_at  # and it stays paused

    def seek(t):
        time_field.fill(f"{t:.2f}")
        time_field.press("Enter")

    seek(0.0)  # the start of the motion
    early = wait_for(lambda: _drawn(page) if float(time_field.input_value()) < 0.1 else None,
                     "the robot at the start")
    seek(approach.clips[0].duration - 0.1)  # near its end
    late = wait_for(lambda: _changed(page, early), "a new picture after seeking on the timeline")
    assert _counts(late)["robot"] >= MIN_PIXELS
    assert refused == []
    page.close()


def test_an_invalid_start_is_drawn_in_the_contact_colour_with_its_name(browser):
    import dataclasses

    import harvestbench as hb
    from harvestbench.viewer._scene3d import CONTACT_COLOUR

    s = hb.load_scenario("paper_2dof")
    stem = hb.Obstacle("stem_x", "stem", hb.Box((0.04, 0.04, 1.0)), hb.pose([0.7, 0.0, 0.0]))
    content = scenario_content(dataclasses.replace(s, scene=s.scene.with_obstacles(stem), start=np.zeros(2)))
    with Viewer(content, port=free_port()) as viewer:
        page = browser.new_page(viewport=VIEWPORT)
        page.goto(viewer.url)
        page.get_by_text("Connected").wait_for(timeout=60_000)
        def in_contact_colour():
            image = screenshot(page)
            return image if hue_mask(scene_region(image), CONTACT_COLOUR, hue_tol_deg=8).sum() >= MIN_PIXELS else None

        wait_for(in_contact_colour, "the obstacle in contact in the contact colour")
        page.get_by_text("start: link").first.wait_for(timeout=60_000)  # the contact's label
        assert "stem_x" in page.get_by_text("start: link").first.inner_text()
        page.close()
