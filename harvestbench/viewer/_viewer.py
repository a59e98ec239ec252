"""The interactive viewer: a viser server with the scene, play / pause, a time slider, the speed, the
current joint values and what to show; one `Viewer` per server (a context manager: it stops on exit).

The server listens on `host` (127.0.0.1: this machine only; reach it over SSH with
`ssh -L 8080:localhost:8080 HOST`) at `port`, or the next free port above it (`Viewer.url` says which).
"""

from __future__ import annotations

import contextlib
import io
import logging
import math
import socket
import threading
import time

import numpy as np

from .._errors import HarvestBenchError, Terminated
from ._content import ViewContent
from ._scene3d import SceneView

log = logging.getLogger(__name__)

FRAME_RATE_HZ = 30.0
SPEEDS = ("0.25x", "0.5x", "1x", "2x", "4x")


@contextlib.contextmanager
def _quiet():
    """viser prints a banner on start and a line on stop; the library logs them instead."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        yield
    for line in out.getvalue().splitlines():
        if line.strip(" ╭╮╰╯│─╷╵"):
            log.debug("viser: %s", line.strip(" │"))


def start_server(host: str, port: int):
    """A viser server on `host`:`port` (or the next free port), quietly; an address this machine cannot
    listen on is an error (viser would wait for it forever)."""
    import viser

    try:
        family = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0][0]
        with socket.socket(family, socket.SOCK_STREAM) as probe:
            probe.bind((host, 0))
    except OSError as exc:
        raise HarvestBenchError(f"--host {host}: this machine cannot listen there ({exc}); use 127.0.0.1 (this "
                                "machine only) or 0.0.0.0 (every interface)") from None

    with _quiet():
        return viser.ViserServer(host=host, port=port, verbose=False)


def stop_server(server) -> None:
    with _quiet():
        server.stop()


def joint_table(robot, q: np.ndarray) -> str:
    """Markdown table of joint values: degrees for revolute joints, metres for prismatic ones."""
    lines = ["| joint | value |", "|---|---:|"]
    for name, kind, value in zip(robot.joint_names, robot.joint_types, q):
        lines.append(f"| {name} | {value:.3f} m |" if kind == "prismatic" else f"| {name} | {np.degrees(value):.1f} deg |")
    return "\n".join(lines)


class Viewer:
    """A running viewer of `content` (see the module docstring). `visual`: start with the URDF's
    visual meshes shown (where it has them); `autoplay`: start playing. Stop it with `stop()` or use
    it as a context manager; `wait()` blocks until Ctrl-C."""

    def __init__(self, content: ViewContent, *, host: str = "127.0.0.1", port: int = 8080, visual: bool = False,
                 autoplay: bool = False):
        self.content = content
        self.server = start_server(host, port)
        self.port = int(self.server.get_port())
        self.url = f"http://{'localhost' if host in ('127.0.0.1', '0.0.0.0') else host}:{self.port}"
        self._lock = threading.RLock()
        self._stopped = threading.Event()
        self._playing = autoplay
        self._time = 0.0
        has_visual = bool(content.robot.visual_geometries()) if visual else False
        try:
            self.view = SceneView(self.server, content, visual=has_visual)
            self._build_gui(has_visual)
        except BaseException:
            stop_server(self.server)
            raise
        self._thread = threading.Thread(target=self._play_loop, name="harvestbench-viewer", daemon=True)
        self._thread.start()
        log.info("viewer of %s at %s", content.title, self.url)

    # ----------------------------------------------------------------- GUI
    def _build_gui(self, has_visual: bool) -> None:
        gui = self.server.gui
        gui.configure_theme(control_width="large")
        gui.add_markdown(f"**{self.content.title}**\n\n" + "\n\n".join(self.content.notes))
        clips = self.content.clips
        if len(clips) > 1:
            self.clip_choice = gui.add_dropdown("motion", [c.label for c in clips], initial_value=clips[0].label)
            self.clip_choice.on_update(lambda _: self.select(self.clip_choice.options.index(self.clip_choice.value)))
        self.info = gui.add_markdown(self.view.clip.info if len(clips) > 1 else "")
        self.play_button = gui.add_button("Pause" if self._playing else "Play")
        self.play_button.on_click(lambda _: self.play(not self._playing))
        self.slider = gui.add_slider("time [s]", min=0.0, max=self._slider_max(), step=0.01, initial_value=0.0)
        self.slider.on_update(lambda _: self.seek(self.slider.value))
        self.speed = gui.add_dropdown("speed", SPEEDS, initial_value="1x")
        with gui.add_folder("show"):
            self.show_collision = gui.add_checkbox("collision geometry", True)
            self.show_visual = gui.add_checkbox("visual meshes", has_visual, disabled=not has_visual,
                                                hint=None if has_visual else "start the viewer with visual meshes on")
            self.show_ghosts = gui.add_checkbox("start and goal", True)
            self.show_path = gui.add_checkbox("tool path", True)
            perceived = self.content.truth is not None
            self.show_truth = gui.add_checkbox("true scene", perceived, disabled=not perceived)
            self.show_points = gui.add_checkbox("camera points", perceived, disabled=self.content.points is None)
        for box in (self.show_collision, self.show_visual, self.show_ghosts, self.show_path, self.show_truth,
                    self.show_points):
            box.on_update(lambda _: self._apply_visibility())
        with gui.add_folder("joints"):
            self.joints = gui.add_markdown(joint_table(self.view.clip.segments[0].robot, self.view.clip.start))

    def _slider_max(self) -> float:
        return max(math.ceil(self.view.clip.duration * 100) / 100, 0.01)

    def _apply_visibility(self) -> None:
        with self._lock:
            self.view.set_visibility(collision=self.show_collision.value, visual=self.show_visual.value,
                                     ghosts=self.show_ghosts.value, path=self.show_path.value,
                                     truth=self.show_truth.value, points=self.show_points.value)

    # ----------------------------------------------------------------- control
    def select(self, index: int) -> None:
        """Show clip `index` at its start (playing on if the playback was on); the dropdown follows."""
        with self._lock:
            if len(self.content.clips) > 1 and self.clip_choice.value != self.content.clips[index].label:
                self.clip_choice.value = self.content.clips[index].label  # its callback comes back here
                if self.view.clip is self.content.clips[index]:
                    return
            self.view.select(index)
            self._apply_visibility()
            self.info.content = self.view.clip.info
            self._time = 0.0
            self.slider.max = self._slider_max()
            self.slider.value = 0.0
            self._refresh()

    def play(self, on: bool = True) -> None:
        """Start (from the beginning, if at the end) or pause the playback."""
        with self._lock:
            if on and self._time >= self.view.clip.duration:
                self._time = 0.0
            self._playing = on and self.view.clip.duration > 0
            self.play_button.label = "Pause" if self._playing else "Play"

    def seek(self, t: float) -> None:
        """Show time `t` [s] of the selected clip (the slider follows)."""
        with self._lock:
            if abs(t - self._time) < 0.006:  # the slider echoing what was set here (0.01 s steps)
                return
            self._time = min(max(float(t), 0.0), self.view.clip.duration)
            if abs(self.slider.value - self._time) >= 0.006:
                self.slider.value = round(self._time, 2)
            self._refresh()

    def _refresh(self) -> None:
        q = self.view.show(self._time)
        segment, _ = self.view.clip.at(self._time)
        self.joints.content = joint_table(segment.robot, q)

    def _play_loop(self) -> None:
        last = time.perf_counter()
        while not self._stopped.wait(1.0 / FRAME_RATE_HZ):
            now = time.perf_counter()
            with self._lock:
                if self._playing:
                    speed = float(self.speed.value.rstrip("x"))
                    self._time = min(self._time + (now - last) * speed, self.view.clip.duration)
                    self.slider.value = round(self._time, 2)
                    self._refresh()
                    if self._time >= self.view.clip.duration:
                        self.play(False)
            last = now

    # ----------------------------------------------------------------- lifetime
    def stop(self) -> None:
        """Stop the playback thread and the server (the port is free again)."""
        if self._stopped.is_set():
            return
        self._stopped.set()
        self._thread.join(timeout=5.0)
        stop_server(self.server)
        log.info("viewer at %s stopped", self.url)

    def wait(self) -> None:
        """Serve until Ctrl-C, then stop."""
        try:
            while not self._stopped.wait(0.5):
                pass
        except KeyboardInterrupt as exc:
            if isinstance(exc, Terminated):  # SIGTERM: the command line says so (exit 143)
                raise
        finally:
            self.stop()

    def __enter__(self) -> "Viewer":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
