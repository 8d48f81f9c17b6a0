"""Writing a matplotlib figure to a file the way every secrun picture is written (a plot, a heatmap).

The extension is checked before any drawing, so a typo costs nothing; an SVG has no date and a fixed id
salt, so the same input gives a byte-identical file.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
from matplotlib.figure import Figure

from secrun.exceptions import SecrunError

#: The picture formats matplotlib draws without a system library.
FORMATS = (".png", ".svg")


def checked_output(out: str | Path) -> Path:
    """``out`` as a path, once its extension is one of :data:`FORMATS`.

    Raises:
        SecrunError: another extension, or none.
    """
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in FORMATS:
        raise SecrunError(f"{out}: cannot write '{suffix or 'no extension'}'; choose {', '.join(FORMATS)}")
    return out


def save_figure(fig: Figure, out: Path, *, salt: str) -> Path:
    """Write ``fig`` to ``out`` (checked by :func:`checked_output`); ``salt`` names the kind of picture.

    Raises:
        SecrunError: the file cannot be written.
    """
    suffix = out.suffix.lower()
    metadata = {"Date": None} if suffix == ".svg" else {}
    try:
        with matplotlib.rc_context({"svg.hashsalt": salt}):
            fig.savefig(out, format=suffix[1:], dpi=150, metadata=metadata)
    except OSError as err:
        raise SecrunError(f"{out}: cannot write: {err.strerror or err}") from err
    return out
