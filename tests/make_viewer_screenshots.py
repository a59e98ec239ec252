"""Make the viewer's pictures that the README shows: screenshots of the live viewer in headless
Chromium (the software-rendering notice hidden) and an animated GIF of the approach.

    python tests/make_viewer_screenshots.py               # into reports/runs/viewer/ (untracked)
    python tests/make_viewer_screenshots.py --out reports # the README's pictures, replaced on purpose

It needs Debian's `chromium` (or HARVESTBENCH_CHROMIUM naming a Chromium), not Playwright's download.
"""

import argparse
import sys
from pathlib import Path

from playwright.sync_api import sync_playwright

import harvestbench as hb
from _browser import CHROMIUM_FLAGS, chromium_path
from harvestbench.harvest import CycleSettings, generate_row, simulate_row
from harvestbench.viewer import Viewer, export_gif, row_content, scenario_content

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "reports" / "runs" / "viewer",
                        help="folder for viewer_*.png and harvest_approach.gif (default: reports/runs/viewer)")
    out = parser.parse_args(argv).out
    if chromium_path() is None:
        print("no Chromium found: install Debian's (`sudo apt install chromium`, or as root `apt install chromium`) "
              "or set HARVESTBENCH_CHROMIUM to a Chromium executable; Playwright's own browser download is not "
              "used", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    approach = scenario_content("harvest_approach", seed=0, time_limit_s=60)
    row = row_content(simulate_row(hb.load_robot("rv_e2_slide"), generate_row(0, 6.4), CycleSettings(seed=0)))
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium_path(), args=CHROMIUM_FLAGS)
        for name, content, t in (("approach", approach, 1.2), ("row", row, 0.0)):  # the row: its fruits in place
            with Viewer(content, port=8800) as viewer:
                viewer.seek(t)
                page = browser.new_page(viewport={"width": 1280, "height": 800})
                page.goto(viewer.url)
                page.get_by_text("Connected").wait_for(timeout=60_000)
                page.add_style_tag(content=".mantine-Notification-root{display:none !important}")
                page.wait_for_timeout(6000)  # the scene arrives and is drawn (software WebGL)
                page.screenshot(path=out / f"viewer_{name}.png")
                print(f"wrote {out / f'viewer_{name}.png'}")
                page.close()
        browser.close()
    print(f"wrote {export_gif(approach, out / 'harvest_approach.gif', fps=6, size_px=(480, 360))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
