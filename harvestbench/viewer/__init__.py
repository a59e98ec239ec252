"""See the motion: an interactive 3-D viewer in the browser (viser) of scenarios, benchmark trials and
harvest rows, and exports of one motion as a self-contained HTML page or an animated GIF.

    import harvestbench as hb
    viewer = hb.view("harvest_approach")          # plans it, serves http://localhost:8080
    viewer.stop()
    hb.view("reports/runs/default", trial="paper_2dof|astar|0", export="trial.html")

The package is `harvestbench.viewer`; `harvestbench.view` calls its `view`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ._content import Clip, Segment, ViewContent, row_content, scenario_content, trial_content
from ._export import export_gif, export_html
from ._viewer import Viewer

__all__ = ["Clip", "Segment", "ViewContent", "Viewer", "export_gif", "export_html",
           "content_of", "row_content", "scenario_content", "trial_content", "view"]


def content_of(target: Any, *, trial: str | None = None, planner: str | None = "rrt_connect", seed: int = 0,
               time_limit_s: float = 30.0) -> ViewContent:
    """What to show for `target`: a `ViewContent` as it is; a harvest `RowResult`; a benchmark run folder
    (with `trial`, its id); a `Scenario`, shipped scenario name or scenario file (planned by `planner`
    with `seed` within `time_limit_s`; None: not planned)."""
    from .._errors import HarvestBenchError
    from .._scenario import Scenario
    from ..benchmark._store import META_FILE
    from ..harvest import RowResult

    if isinstance(target, ViewContent):
        return target
    if isinstance(target, RowResult):
        return row_content(target)
    path = Path(target) if isinstance(target, (str, Path)) else None
    if path is not None and path.is_dir():
        if (path / META_FILE).is_file():
            return trial_content(path, trial)
        raise HarvestBenchError(f"{target}: not a benchmark run folder (no {META_FILE})")
    if trial is not None:
        raise HarvestBenchError(f"{target}: no such run folder; --trial needs a folder that `harvestbench bench` "
                                f"wrote (with {META_FILE})")
    if isinstance(target, (Scenario, str, Path)):
        return scenario_content(target, planner, seed=seed, time_limit_s=time_limit_s)
    raise TypeError(f"cannot view a {type(target).__name__}")


def view(target: Any, *, trial: str | None = None, planner: str | None = "rrt_connect", seed: int = 0,
         time_limit_s: float = 30.0, host: str = "127.0.0.1", port: int = 8080, visual: bool = False,
         export: str | Path | None = None, gif: str | Path | None = None, clip: int = 0) -> Viewer | Path:
    """Show `target` (see `content_of`) in the browser and return the running `Viewer` (its `url`;
    `stop()` it), or, with `export` (*.html) or `gif` (*.gif), write clip `clip` there instead and
    return the path of the last file written."""
    content = content_of(target, trial=trial, planner=planner, seed=seed, time_limit_s=time_limit_s)
    written = None
    if export is not None:
        written = export_html(content, export, clip=clip, visual=visual)
    if gif is not None:
        written = export_gif(content, gif, clip=clip)
    if written is not None:
        return written
    return Viewer(content, host=host, port=port, visual=visual)
