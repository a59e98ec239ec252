"""Exports of one clip's animation: a self-contained HTML page (viser's recorded scene and its own
client in one file: no server and no network needed to view it) and an animated GIF (matplotlib
frames, for papers and READMEs)."""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np

from .._errors import HarvestBenchError
from .._paths import writable_file
from ._content import ViewContent
from ._scene3d import SceneView
from ._viewer import start_server, stop_server

log = logging.getLogger(__name__)

#: the port the exporter's private server starts its search at (any free one above it is used)
EXPORT_PORT = 8790


def _clip_index(content: ViewContent, clip: int) -> int:
    if not 0 <= clip < len(content.clips):
        raise HarvestBenchError(f"{content.title}: clip {clip} does not exist (it has {len(content.clips)})")
    return clip


def export_html(content: ViewContent, out: str | Path, *, clip: int = 0, fps: float = 20.0,
                visual: bool = False) -> Path:
    """Write clip `clip` of `content` as a self-contained HTML page `out` (*.html) that plays the
    motion with a timeline (play / pause, seek, speed) at `fps` frames per second; returns the path.
    `visual`: draw the URDF's visual meshes instead of the collision geometry (where it has them)."""
    out = writable_file(out, "export", (".html",))
    index = _clip_index(content, clip)
    visual = visual and bool(content.robot.visual_geometries())
    server = start_server("127.0.0.1", EXPORT_PORT)
    try:
        view = SceneView(server, content, collision=not visual, visual=visual)
        view.select(index)
        duration = view.clip.duration
        frames = max(2, math.ceil(duration * fps) + 1)
        recording = server.get_scene_serializer()
        for t in np.linspace(0.0, duration, frames):
            view.show(float(t))
            recording.insert_sleep(max(duration, 0.1) / (frames - 1))
        html = recording.as_html()
    finally:
        stop_server(server)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(html, encoding="utf-8")
    tmp.replace(out)
    log.info("wrote %s (%d frames, %.1f s, %.1f MB)", out, frames, duration, out.stat().st_size / 1e6)
    return out


def export_gif(content: ViewContent, out: str | Path, *, clip: int = 0, fps: float = 8.0,
               size_px: tuple[int, int] = (720, 540), max_frames: int = 120) -> Path:
    """Write clip `clip` of `content` as an animated GIF `out` (*.gif): a perspective view of the scene
    and the robot (matplotlib), `fps` frames per second (at most `max_frames`, spread over the clip so
    that it plays in real time), `size_px` (width, height) pixels; returns the path."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    from .._render import KIND_COLOURS, _draw_shape, _robot_parts, _set_3d, _view_box, new_figure
    from ._scene3d import PATH_COLOUR

    out = writable_file(out, "GIF", (".gif",))
    c = content.clips[_clip_index(content, clip)]
    duration = c.duration
    frames = int(min(max_frames, max(2, math.ceil(duration * fps) + 1)))
    times = np.linspace(0.0, duration, frames)
    obstacles = list(content.scene) + list(c.obstacles)
    parts = []
    for t in times:
        segment, q = c.at(t)
        parts.append((_robot_parts(segment.robot, q, segment.attached), c.picked(segment)))
    lo, hi = _view_box([p for p, _ in parts])
    tool = c.tool_path()
    images = []
    dpi = 90
    for (robot, picked), t in zip(parts, times):
        fig = new_figure(figsize=(size_px[0] / dpi, size_px[1] / dpi), dpi=dpi)
        ax = fig.add_subplot(projection="3d")
        for o in obstacles:
            if picked and o.name == c.carried:
                continue
            colour = content.colours.get(o.name) or KIND_COLOURS.get(o.kind, KIND_COLOURS["other"])
            _draw_shape(o.shape, o.pose, colour, 0.6, "k", lo, hi, persp=ax)
        for shape, T, colour in robot:
            _draw_shape(shape, T, colour, 0.95, "#5a2a10", lo, hi, persp=ax)
        inside = np.all((tool >= lo) & (tool <= hi), axis=1)
        ax.plot(*tool[inside].T, color=PATH_COLOUR, lw=1.5)
        _set_3d(ax, lo, hi)
        ax.set_axis_off()
        ax.set_title(f"{c.label}   t = {t:.2f} s / {duration:.2f} s", fontsize=10)
        fig.subplots_adjust(0, 0, 1, 0.94)
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        images.append(Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3]).quantize(colors=128))
    frame_ms = int(round(1000 * duration / (frames - 1))) if duration > 0 else int(1000 / fps)  # real time
    images[0].save(out, save_all=True, append_images=images[1:], duration=frame_ms, loop=0, optimize=True)
    log.info("wrote %s (%d frames)", out, len(images))
    return out
