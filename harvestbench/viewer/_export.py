"""Exports of one clip's animation: a self-contained HTML page (viser's recorded scene and its own
client in one file: no server and no network needed to view it) and an animated GIF (matplotlib
frames, for papers and READMEs)."""

from __future__ import annotations

import io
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


def export_info(content: ViewContent, clip: int = 0) -> str:
    """The exported page's info line, as the live page's panel has it: the content's notes (scenario,
    planner and seed, its outcome; the title where there are none), the clip's own line where there are
    several clips, and the motion's duration."""
    c = content.clips[_clip_index(content, clip)]
    parts = [n.replace("**", "") for n in content.notes] or [content.title]
    if len(content.clips) > 1:
        parts += [c.label, c.info]
    return " | ".join([p for p in parts if p] + [f"motion {c.duration:.2f} s"])


def export_html(content: ViewContent, out: str | Path, *, clip: int = 0, fps: float = 20.0,
                visual: bool = False) -> Path:
    """Write clip `clip` of `content` as a self-contained HTML page `out` (*.html) that plays the
    motion with a timeline (play / pause, seek, speed) at `fps` frames per second; returns the path.
    `visual`: draw the URDF's visual meshes instead of the collision geometry (where it has them).
    The live page's GUI panel is not part of viser's recording (the scene is): the page gets a panel
    of its own with `export_info`, at the top of the window."""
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
        html = _with_info_panel(recording.as_html(), export_info(content, index))
    finally:
        stop_server(server)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(html, encoding="utf-8")
    tmp.replace(out)
    log.info("wrote %s (%d frames, %.1f s, %.1f MB)", out, frames, duration, out.stat().st_size / 1e6)
    return out


def _with_info_panel(html: str, info: str) -> str:
    """viser's page `html` with a fixed panel holding `info` (escaped) at the top centre of the window."""
    import html as markup

    panel = ('<div id="harvestbench-info" style="position:fixed;top:8px;left:50%;transform:translateX(-50%);'
             'z-index:1000;padding:4px 10px;background:rgba(255,255,255,0.85);border-radius:4px;'
             f'font:13px sans-serif;color:#222;pointer-events:none">{markup.escape(info)}</div>')
    end = html.rfind("</body>")
    return html + panel if end < 0 else html[:end] + panel + html[end:]


def export_gif(content: ViewContent, out: str | Path, *, clip: int = 0, fps: float = 8.0,
               size_px: tuple[int, int] = (720, 540), max_frames: int = 120) -> Path:
    """Write clip `clip` of `content` as an animated GIF `out` (*.gif): a perspective view of the scene
    and the robot (matplotlib), `fps` frames per second (at most `max_frames`, spread over the clip so
    that it plays in real time), `size_px` (width, height) pixels; returns the path. The frames are
    drawn at twice the size and cropped to what any of them shows (the motion fills the picture, not a
    corner of it), then scaled into `size_px` under a title line."""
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
    drawn, union = [], None
    dpi = 90
    for (robot, picked), t in zip(parts, times):
        fig = new_figure(figsize=(2 * size_px[0] / dpi, 2 * size_px[1] / dpi), dpi=dpi)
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
        fig.subplots_adjust(0, 0, 1, 1)
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        pixels = np.asarray(canvas.buffer_rgba())[..., :3]
        mask = np.any(pixels < 250, axis=2)
        union = mask if union is None else union | mask
        encoded = io.BytesIO()  # (kept as PNG until the crop is known: 120 raw frames at 2x are 0.5 GB)
        Image.fromarray(pixels).save(encoded, format="PNG", compress_level=1)
        drawn.append(encoded.getvalue())
    box = _drawn_box(union)
    images = [_framed(np.asarray(Image.open(io.BytesIO(png)).convert("RGB")), box, size_px,
                      f"{c.label}   t = {t:.2f} s / {duration:.2f} s") for png, t in zip(drawn, times)]
    frame_ms = int(round(1000 * duration / (frames - 1))) if duration > 0 else int(1000 / fps)  # real time
    images[0].save(out, save_all=True, append_images=images[1:], duration=frame_ms, loop=0, optimize=True)
    log.info("wrote %s (%d frames)", out, len(images))
    return out


def _drawn_box(drawn: np.ndarray, margin_px: int = 12) -> tuple[int, int, int, int]:
    """(top, bottom, left, right) pixel bounds of the drawn (not white) pixels `drawn` (H, W) of all the
    frames, widened by `margin_px`; the whole frame where nothing is drawn."""
    height, width = drawn.shape
    rows, cols = np.flatnonzero(drawn.any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    if not len(rows):
        return 0, height, 0, width
    return (max(0, rows[0] - margin_px), min(height, rows[-1] + 1 + margin_px),
            max(0, cols[0] - margin_px), min(width, cols[-1] + 1 + margin_px))


def _framed(image: np.ndarray, box: tuple[int, int, int, int], size_px: tuple[int, int], title: str):
    """The frame cropped to `box`, scaled to fit `size_px` below a title line (white around it), with
    128 colours."""
    from PIL import Image, ImageDraw, ImageFont

    title_px = max(14, size_px[1] // 18)
    top, bottom, left, right = box
    crop = Image.fromarray(image[top:bottom, left:right])
    scale = min(size_px[0] / crop.width, (size_px[1] - title_px - 4) / crop.height)
    crop = crop.resize((max(1, int(crop.width * scale)), max(1, int(crop.height * scale))), Image.LANCZOS)
    frame = Image.new("RGB", size_px, "white")
    frame.paste(crop, ((size_px[0] - crop.width) // 2, title_px + 4 + (size_px[1] - title_px - 4 - crop.height) // 2))
    try:
        font = ImageFont.load_default(size=int(title_px * 0.8))
    except TypeError:  # Pillow before 10.1: its one bitmap font
        font = ImageFont.load_default()
    ImageDraw.Draw(frame).text((size_px[0] // 2, 2), title, fill="black", font=font, anchor="ma")
    return frame.quantize(colors=128)
