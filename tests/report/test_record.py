"""``--record out.mp4|out.gif``: the backend chosen before MuJoCo loads, frames at the recording rate only,
the overlay's text, and one line (exit 2) where nothing can render.

The recordings run through the console script: MuJoCo takes its OpenGL backend when it is imported, and
this test process imported it long ago without one.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path

import imageio_ffmpeg
import numpy as np
import pytest
from PIL import Image

from secrun.fsm import Event, EventKind, Hook, execute
from secrun.paths import ACTIONS
from secrun.report.gl import BACKENDS, RenderError, choose_backend
from secrun.report.status import RunStatus
from secrun.report.video import draw_lines
from secrun.spec import RelationValue
from secrun.testing.scripted import ScriptedWorld
from tests.support.cli import SECRUN

PUT_ON = ACTIONS / "put_on.yaml"
N, T = RelationValue.N, RelationValue.T


# -- the backend -------------------------------------------------------------------------------------------


def test_egl_is_tried_first_and_osmesa_is_the_fallback() -> None:
    tried: list[str] = []

    def works(backend: str) -> str | None:
        tried.append(backend)
        return "no EGL display" if backend == "egl" else None

    environ: dict[str, str] = {}
    assert choose_backend(environ, works) == "osmesa"
    assert tried == ["egl", "osmesa"] == list(BACKENDS)
    assert environ["MUJOCO_GL"] == "osmesa"


def test_a_backend_the_user_set_is_the_only_one_tried() -> None:
    tried: list[str] = []
    environ = {"MUJOCO_GL": "OSMesa "}
    with pytest.raises(RenderError, match=r"\(osmesa: gone\); MUJOCO_GL=osmesa is set; unset it to try egl"):
        choose_backend(environ, lambda backend: tried.append(backend) or "gone")
    assert tried == ["osmesa"]


def test_no_backend_names_each_reason_and_the_packages() -> None:
    with pytest.raises(RenderError) as err:
        choose_backend({}, lambda backend: f"{backend} is missing")
    message = str(err.value)
    assert "\n" not in message
    assert "(egl: egl is missing; osmesa: osmesa is missing)" in message
    assert "install libegl1 libgl1 libgl1-mesa-dri (or libosmesa6)" in message


def test_egl_renders_on_this_machine() -> None:
    """The README's set-up (and .ci/run) install what EGL needs; without it no recording test could pass."""
    environ: dict[str, str] = {}
    assert choose_backend(environ) == "egl"


# -- what a frame says -------------------------------------------------------------------------------------


class _Snapshots(Hook):
    """The status's lines at every transition and at the end."""

    def __init__(self, status: RunStatus) -> None:
        self.status = status
        self.seen: list[list[str]] = []

    def on_event(self, event: Event) -> None:
        if event.kind in (EventKind.TRANSITION, EventKind.END):
            self.seen.append(self.status.lines())


def test_the_overlay_follows_the_state_the_expected_column_and_the_last_change(machine) -> None:  # noqa: ANN001
    status = RunStatus(machine)
    snapshots = _Snapshots(status)
    outcome = execute(machine, ScriptedWorld.nominal(machine), hooks=[status, snapshots])
    assert outcome.success
    # S1 -> S2: the hand touched the cup (R1 N->T); S3 expects the cup off the table (R5 N), R2 R3 unwatched.
    first = snapshots.seen[0]
    assert first[0].startswith("put_on  S2  t ")
    assert first[1] == "next S3 expects  T . . N N T"
    assert first[2] == "relations  [T] N N N T T"
    assert first[3].startswith("last change ") and first[3].endswith(" s: R1 r(tool,obj1) N->T")
    last = snapshots.seen[-1]
    assert last[0].startswith("put_on  S5  t ") and last[1] == "success"
    assert last[2] == "relations  [N] N N T N T"
    assert all(line.isascii() for lines in snapshots.seen for line in lines)


def test_before_any_change_the_overlay_says_so(machine) -> None:  # noqa: ANN001
    status = RunStatus(machine)
    assert status.lines() == [
        "put_on  S1  t 0.00 s",
        "next S2 expects  T . . N T T",
        "relations  - - - - - -",
        "last change: none yet",
    ]


def test_a_retry_and_a_failure_are_shown(machine) -> None:  # noqa: ANN001
    status = RunStatus(machine)
    status.on_state(2, "S3", 1)
    assert status.lines()[0] == "put_on  S3 (retry 1)  t 0.00 s"
    failed = RunStatus(machine)
    outcome = execute(
        machine, ScriptedWorld.nominal(machine, failing={"grasp": "the gripper is stuck"}), hooks=[failed]
    )
    assert not outcome.success
    assert failed.lines()[1] == "FAILED (primitive)"


def test_the_lines_are_drawn_on_the_frame_and_nothing_else_changes() -> None:
    frame = np.full((120, 160, 3), 200, np.uint8)
    drawn = draw_lines(frame, ["put_on  S1  t 0.00 s", "relations  N N N N T T"])
    assert drawn.shape == frame.shape and drawn.dtype == np.uint8
    assert (drawn[-10:, :40] != 200).any(), "the text band is at the bottom left"
    assert (drawn[:60] == 200).all(), "the top half (the arm and the objects) is left alone"


# -- recordings through the command line ------------------------------------------------------------------


def _secrun(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [SECRUN, *args], capture_output=True, text=True, timeout=300, check=False, env=env or dict(os.environ)
    )


def _sim_time(trace: Path) -> float:
    ends = [r for r in map(json.loads, trace.read_text().splitlines()) if r["event"] == "end"]
    return float(ends[0]["t"])


def _mp4(path: Path) -> tuple[int, tuple[int, int]]:
    frames, _ = imageio_ffmpeg.count_frames_and_secs(str(path))
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    reader.close()
    return frames, tuple(meta["size"])


def _gif(path: Path) -> tuple[int, tuple[int, int]]:
    with Image.open(path) as image:
        return image.n_frames, image.size


@pytest.mark.parametrize(("suffix", "read"), [(".mp4", _mp4), (".gif", _gif)])
def test_a_recording_has_duration_times_fps_frames_of_the_size_asked(tmp_path: Path, suffix, read) -> None:  # noqa: ANN001
    video, trace = tmp_path / f"put_on{suffix}", tmp_path / "put_on.jsonl"
    fps = 4
    done = _secrun(
        str(PUT_ON),
        "--scene",
        "--record",
        str(video),
        "--fps",
        str(fps),
        "--size",
        "96x64",
        "--trace",
        str(trace),
    )
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    frames, size = read(video)
    duration = _sim_time(trace)
    assert abs(frames - duration * fps) <= 1, (frames, duration)
    assert frames == math.floor(duration * fps + 1e-9) + 1, "a frame at the start and at every 1/fps s after"
    assert size == (96, 64)


def test_without_an_offscreen_backend_it_is_one_line_and_no_scene_is_built(tmp_path: Path) -> None:
    # glfw needs a display, and there is none: no backend can render.
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    video = tmp_path / "put_on.mp4"
    done = _secrun(str(PUT_ON), "--scene", "--record", str(video), env={**env, "MUJOCO_GL": "glfw"})
    assert done.returncode == 2
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("secrun: cannot record: no offscreen OpenGL backend works (glfw: ")
    assert lines[0].endswith("MUJOCO_GL=glfw is set; unset it to try egl and osmesa")
    assert done.stdout == "", "nothing ran"
    assert not video.exists()


def test_a_task_is_one_film_over_its_steps(tmp_path: Path) -> None:
    # One recorder handed from step to step: its frames are timed on the task's clock, so the film has a
    # frame at the start and every 1/fps s after, to the last step's end, with no step's start repeated.
    video, trace = tmp_path / "task.mp4", tmp_path / "task.jsonl"
    fps = 2
    done = _secrun(
        "task",
        "cup_round_trip",
        "--record",
        str(video),
        "--fps",
        str(fps),
        "--size",
        "96x64",
        "--trace",
        str(trace),
    )
    assert done.returncode == 0, done.stderr
    ends = [r for r in map(json.loads, trace.read_text().splitlines()) if r["event"] == "end"]
    assert len(ends) == 3, "three steps"
    frames, size = _mp4(video)
    assert frames == math.floor(float(ends[-1]["t"]) * fps + 1e-9) + 1
    assert size == (96, 64)
