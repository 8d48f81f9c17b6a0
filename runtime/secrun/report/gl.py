"""Which OpenGL backend renders offscreen (``--record``): EGL, falling back to OSMesa.

MuJoCo reads ``MUJOCO_GL`` once, when it is imported, and a backend that cannot work only fails when its
first context is made, at which point this process can no longer switch. So :func:`choose_backend` tries
each candidate in a child process (an 8×8 render, about 0.3 s) and sets the first that renders in this
process's environment, before MuJoCo is imported; a ``MUJOCO_GL`` the user set is the only candidate.
This module does not import MuJoCo.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable, MutableMapping

from secrun.exceptions import SecrunError

__all__ = ("BACKENDS", "PACKAGES", "RenderError", "choose_backend", "probe")

#: The offscreen backends tried when ``MUJOCO_GL`` is unset, in order: EGL (Mesa's llvmpipe without a
#: GPU), then OSMesa.
BACKENDS = ("egl", "osmesa")
#: The Debian packages each backend needs (the README's set-up installs them).
PACKAGES = {"egl": "libegl1 libgl1 libgl1-mesa-dri", "osmesa": "libosmesa6"}
#: The child's test: a MuJoCo model rendered once, as the recorder renders.
_PROBE = (
    "import mujoco\n"
    "renderer = mujoco.Renderer(mujoco.MjModel.from_xml_string('<mujoco/>'), 8, 8)\n"
    "renderer.render()\n"
    "renderer.close()\n"
)
#: The longest reason kept from a backend's failure, so that the error stays one readable line.
_REASON_CHARS = 120


class RenderError(SecrunError):
    """No OpenGL backend can render offscreen here (or the renderer cannot be made)."""


def probe(backend: str) -> str | None:
    """Why ``backend`` cannot render offscreen, tried in a child process; None when it renders."""
    env = {**os.environ, "MUJOCO_GL": backend}
    env.pop("PYOPENGL_PLATFORM", None)  # MuJoCo's EGL and OSMesa contexts set PyOpenGL's platform themselves
    try:
        done = subprocess.run(
            [sys.executable, "-c", _PROBE],
            env=env,
            stdin=subprocess.DEVNULL,
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
    except (OSError, subprocess.TimeoutExpired) as err:
        return str(err)
    if done.returncode == 0:
        return None
    lines = [line.strip() for line in done.stderr.splitlines() if line.strip()]
    reason = lines[-1] if lines else f"the test render exited with status {done.returncode}"
    return reason if len(reason) <= _REASON_CHARS else reason[: _REASON_CHARS - 1] + "…"


def choose_backend(
    environ: MutableMapping[str, str] | None = None, works: Callable[[str], str | None] = probe
) -> str:
    """Sets ``MUJOCO_GL`` in ``environ`` (default: this process's) to the first backend that renders.

    Call it before MuJoCo is imported. A ``MUJOCO_GL`` already set is the only backend tried.

    Args:
        environ: the environment to read and set.
        works: why a backend cannot render, or None when it can (default :func:`probe`).

    Returns:
        The backend chosen, e.g. ``"egl"``.

    Raises:
        RenderError: no candidate renders; the message names each one's reason and the packages to install.
    """
    environ = os.environ if environ is None else environ
    given = environ.get("MUJOCO_GL", "").strip().lower()
    reasons: list[str] = []
    for backend in (given,) if given else BACKENDS:
        reason = works(backend)
        if reason is None:
            environ["MUJOCO_GL"] = backend
            return backend
        reasons.append(f"{backend}: {reason}")
    if given:
        advice = f"MUJOCO_GL={given} is set; unset it to try {' and '.join(BACKENDS)}"
    else:
        advice = f"install {PACKAGES['egl']} (or {PACKAGES['osmesa']}) as the README's set-up says"
    raise RenderError(f"cannot record: no offscreen OpenGL backend works ({'; '.join(reasons)}); {advice}")
