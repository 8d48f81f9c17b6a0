"""A video of a run (``--record out.mp4|out.gif``): the scene's camera, offscreen, with where the run is.

:class:`Recorder` is a hook: it renders a frame at the start and then on the first control tick at or
after each 1/fps s of sim time (never on the ticks between), draws :class:`RunStatus`'s lines over it and
appends it to the file as it goes. So a run of T seconds gives ``floor(T * fps) + 1`` frames.

MP4 is H.264 through imageio and the ffmpeg binary that imageio-ffmpeg ships (no system ffmpeg); a GIF is
written by Pillow, whole, when the recorder is closed. MuJoCo must have been
imported with an offscreen backend (:func:`secrun.report.gl.choose_backend`; ``MUJOCO_GL=egl``). Shadows
and reflections are off: on a software renderer (llvmpipe) they make a frame about five times dearer.
"""

from __future__ import annotations

import contextlib
import errno
from pathlib import Path
from typing import Any

import imageio.v2 as imageio
import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from secrun.fsm import Event, Execution, Hook, Machine, Outcome
from secrun.report.gl import RenderError
from secrun.report.status import RunStatus
from secrun.sim.world import MujocoWorld

__all__ = ("FORMATS", "Recorder", "RecordingError", "draw_lines")

#: The video formats, by file suffix.
FORMATS = (".mp4", ".gif")


class RecordingError(RenderError):
    """The video cannot be written (its format, a full disk, ffmpeg gone) or its settings are wrong."""


def draw_lines(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """``frame`` (H × W × 3, uint8) with ``lines`` written bottom left on a dark translucent band (the
    scene's camera frames the arm and the objects above it)."""
    height = frame.shape[0]
    image = Image.fromarray(frame)
    draw = ImageDraw.Draw(image, "RGBA")
    font = ImageFont.load_default(size=max(10, height // 32))
    step = round(font.size * 1.25)
    margin = max(2, step // 4)
    width = max((draw.textlength(line, font=font) for line in lines), default=0)
    top = height - len(lines) * step - 2 * margin
    draw.rectangle((0, top, width + 2 * margin, height), fill=(0, 0, 0, 150))
    for i, line in enumerate(lines):
        draw.text((margin, top + margin + i * step), line, font=font, fill=(255, 255, 255, 255))
    return np.asarray(image)


class Recorder(Hook):
    """Records a run to an MP4 or GIF file, frames at the recording rate only; use as a context manager or
    call :meth:`close`.

    Attributes:
        path: the video file. fps: frames per second of sim time. size: (width, height) [px].
        status: what the overlay shows. frames: frames rendered so far (each written when the next one is
        rendered, the last at the end of the run, showing how it ended).
    """

    def __init__(
        self,
        world: MujocoWorld,
        path: str | Path,
        machine: Machine,
        *,
        fps: int = 25,
        size: tuple[int, int] = (640, 480),
    ) -> None:
        """Opens the renderer on ``world``'s scene camera and the video file.

        Args:
            world: the settled world the run will step (not a wrapper of it: its MuJoCo data is rendered).
            path: ``.mp4`` or ``.gif``.
            machine: the machine that runs (for the overlay).
            fps: frames per second of sim time, at most one per control tick.
            size: (width, height) in pixels; even numbers (H.264 needs them).

        Raises:
            RecordingError: a format other than MP4 or GIF, an fps above the control rate, an odd size, or
                a file that cannot be opened.
            RenderError: MuJoCo cannot render offscreen in this process.
        """
        self.path, self.fps, self.size = Path(path), fps, size
        suffix = self.path.suffix.lower()
        if suffix not in FORMATS:
            raise RecordingError(f"{path}: a video must end in {' or '.join(FORMATS)}")
        rate = round(1.0 / world.dt)
        if not 1 <= fps <= rate:
            raise RecordingError(f"fps {fps}: give 1 to {rate} (one frame at most per control tick)")
        width, height = size
        if width % 2 or height % 2 or width < 2 or height < 2:
            raise RecordingError(f"size {width}x{height}: give even numbers of pixels")
        self.world = world
        self.status = RunStatus(machine)
        self.frames = 0
        # Frames are timed on the sim clock from the settled world, so the steps of a task, each with its
        # own execution clock, make one film (:meth:`follow`).
        self._origin = float(world.data.time)
        # The last frame rendered waits for the next before it is written: the run's last frame then shows
        # how it ended (the END event comes after the last tick).
        self._pending: tuple[np.ndarray, list[str]] | None = None
        self._renderer = _renderer(world.model, width, height)
        try:
            self._video = _VideoFile(self.path, fps)
        except BaseException:
            self._renderer.close()
            raise

    # -- the lifecycle ---------------------------------------------------------------------------------

    def follow(self, world: MujocoWorld, machine: Machine) -> Recorder:
        """The recorder of the next step of a task, in ``world`` (the same model and data, its roles bound
        anew) running ``machine``: the film goes on."""
        self.world, self.status = world, RunStatus(machine)
        return self

    def on_start(self, execution: Execution) -> None:
        self.status.on_start(execution)
        if self.frames == 0:
            self._frame()

    def on_state(self, index: int, name: str, attempt: int) -> None:
        self.status.on_state(index, name, attempt)

    def on_event(self, event: Event) -> None:
        self.status.on_event(event)

    def after_tick(self) -> None:
        self.status.after_tick()
        # A tick's time is a sum of 20 ms steps: a rounding error short of a frame's time counts as on it.
        if float(self.world.data.time) - self._origin + 1e-9 >= self.frames / self.fps:
            self._frame()

    def on_end(self, outcome: Outcome) -> None:
        if self._pending is not None:
            self._video.append(draw_lines(self._pending[0], self.status.lines()))
            self._pending = None

    # -- frames and the file ----------------------------------------------------------------------------

    def _frame(self) -> None:
        renderer = self._renderer
        renderer.update_scene(self.world.data, camera=self.world.built.camera)
        if self._pending is not None:
            self._video.append(draw_lines(*self._pending))
        self._pending = (renderer.render(), self.status.lines())
        self.frames += 1

    def close(self) -> None:
        """Finishes the file and frees the renderer (again: nothing)."""
        try:
            if self._pending is not None:  # a run that raised: its last frame as it was
                self._video.append(draw_lines(*self._pending))
                self._pending = None
            self._video.close()
        finally:
            self._renderer.close()

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _renderer(model: mujoco.MjModel, width: int, height: int) -> mujoco.Renderer:
    """A renderer of ``width`` × ``height`` on ``model``, its offscreen buffer grown to fit."""
    glob = model.vis.global_
    glob.offwidth, glob.offheight = max(glob.offwidth, width), max(glob.offheight, height)
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as err:  # the backend's own errors: ImportError, GLError, RuntimeError, ...
        reason = " ".join(str(err).split()) or type(err).__name__
        raise RenderError(
            f"cannot render offscreen (set MUJOCO_GL=egl before MuJoCo is imported): {reason}"
        ) from err
    for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION):
        renderer.scene.flags[flag] = 0
    return renderer


class _VideoFile:
    """An MP4 (streamed to ffmpeg as frames come) or a GIF (written by Pillow on close) of frames appended.

    After a write error the file takes nothing more and closing it reports nothing: the error was raised.
    """

    def __init__(self, path: Path, fps: int) -> None:
        self.path, self.fps = path, fps
        self._gif = path.suffix.lower() == ".gif"
        self._frames: list[Image.Image] = []  # a GIF's frames, as palette images (what Pillow writes)
        self._mp4: Any = None
        self._done = False
        if not self._gif:
            try:
                # macro_block_size 2: any even size goes in unscaled; ffmpeg is quiet: its errors are ours;
                # x264's veryfast preset: a fifth less wall time than its default here, and no bigger a file.
                self._mp4 = imageio.get_writer(
                    path,
                    format="FFMPEG",
                    fps=fps,
                    codec="libx264",
                    macro_block_size=2,
                    ffmpeg_log_level="quiet",
                    output_params=["-preset", "veryfast"],
                )
            except OSError as err:
                raise self._error(err) from err

    def append(self, frame: np.ndarray) -> None:
        if self._done:
            return
        if self._gif:
            self._frames.append(Image.fromarray(frame).convert("P", palette=Image.Palette.ADAPTIVE))
            return
        try:
            self._mp4.append_data(frame)
        except OSError as err:
            raise self._error(err) from err

    def close(self) -> None:
        if self._done:
            return
        self._done = True
        try:
            if self._gif and self._frames:
                # Pillow itself, not imageio's plugin: that one retries a failed write when it is collected.
                first, *rest = self._frames
                first.save(self.path, save_all=True, append_images=rest, duration=1000 / self.fps, loop=0)
            elif self._mp4 is not None:
                self._mp4.close()
        except OSError as err:
            raise self._error(err) from err
        finally:
            self._frames.clear()

    def _error(self, err: OSError) -> RecordingError:
        self._done = True
        if self._mp4 is not None:
            with contextlib.suppress(Exception):  # ffmpeg has gone; closing only says so again
                self._mp4.close()
        # imageio-ffmpeg raises a plain OSError while handling the pipe's BrokenPipeError.
        if errno.EPIPE in (err.errno, getattr(err.__context__, "errno", None)):
            reason = "ffmpeg stopped writing it (a full disk, a file it cannot write)"
        else:
            reason = err.strerror or str(err).splitlines()[0]
        return RecordingError(f"cannot write the video {self.path}: {reason}")
