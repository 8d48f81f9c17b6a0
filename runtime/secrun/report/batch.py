"""What a batch of randomised episodes leaves (``secrun batch``): the JSONL of its episodes, written as each
one finishes, its table, and a picture of success over the randomised pose range.

The JSONL file has one line per episode (:meth:`secrun.runs.episode.Episode.as_dict`), in the order they
finished, each whole (:class:`~secrun.report.jsonl.JsonLines`): a batch interrupted at any moment leaves
a valid file of the episodes done.
"""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure
from matplotlib.patches import Rectangle
from rich.table import Table

from secrun.exceptions import SecrunError
from secrun.report.figures import checked_output, save_figure
from secrun.report.jsonl import JsonLines
from secrun.runs.batch import SUCCESS, Batch, Episode
from secrun.spec import Role
from secrun.spec.scene import Scene

__all__ = ("EpisodeWriter", "batch_table", "pictured_role", "success_figure", "write_success_figure")

#: Marker colour of each outcome in the picture; other outcomes take the fallback.
_COLOURS = {
    SUCCESS: "#2e9e44",
    "constant_violation": "#d62728",
    "postcondition": "#ff7f0e",
    "unexpected_change": "#9467bd",
    "misplaced": "#1f77b4",
    "precondition": "#8c564b",
    "primitive": "#e377c2",
    "timeout": "#17becf",
    "error": "#444444",
}
_FALLBACK = "#bcbd22"


class BatchOutputError(SecrunError):
    """The episodes file cannot be opened or written."""


class EpisodeWriter:
    """Appends each episode to a JSONL file as one whole line, as it finishes."""

    def __init__(self, path: str | Path) -> None:
        """Opens (truncates) ``path``; its folder must exist.

        Raises:
            BatchOutputError: the file cannot be opened.
        """
        self.path = Path(path)
        self._out = JsonLines(self.path, self._error)

    def _error(self, err: OSError) -> BatchOutputError:
        return BatchOutputError(f"cannot write the episodes {self.path}: {err.strerror or err}")

    def write(self, episode: Episode) -> None:
        self._out.write(episode.as_dict())

    def close(self) -> None:
        self._out.close()

    def __enter__(self) -> EpisodeWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _seconds(value: float | None, unit: str = "s") -> str:
    return "-" if value is None else f"{value:.3f} {unit}" if value < 10 else f"{value:.1f} {unit}"


def batch_table(batch: Batch) -> Table:
    """The batch's figures: episodes, each outcome (count and %), median sim and wall time per episode,
    the real-time factor and the episodes per second."""
    s = batch.summary()
    faults = f"; every one with {' '.join(s['faults'])}" if s["faults"] else ""
    seeds = f"seeds {s['seeds'][0]} to {s['seeds'][1]}" if s["seeds"] else "no episodes"
    table = Table(
        title=f"{s['action']}: {s['episodes']} randomised episodes, {s['engine']} engine, "
        f"{s['jobs']} job{'s' if s['jobs'] != 1 else ''}",
        caption=f"{seeds}{faults}",
        title_justify="left",
        caption_justify="left",
    )
    table.add_column("", no_wrap=True)
    table.add_column("episodes", justify="right")
    table.add_column("%", justify="right")
    table.add_row("episodes", str(s["episodes"]), "100.0" if s["episodes"] else "-")
    for outcome, figures in s["outcomes"].items():
        table.add_row(outcome, str(figures["count"]), f"{figures['percent']:.1f}")
    table.add_section()
    rtf = s["real_time_factor"]
    eps = s["episodes_per_second"]
    table.add_row("median sim time / episode", _seconds(s["median_sim_time"]), "")
    table.add_row("median wall time / episode (build, settle, run)", _seconds(s["median_wall_time"]), "")
    table.add_row("real-time factor (sim / wall of the runs)", "-" if rtf is None else f"{rtf:.1f}x", "")
    table.add_row("episodes per second (all workers)", "-" if eps is None else f"{eps:.2f}", "")
    table.add_row("batch wall time (workers' start-up)", f"{s['elapsed']:.1f} s ({s['start_up']:.1f} s)", "")
    return table


def pictured_role(scene: Scene) -> str | None:
    """The role whose x/y offsets the picture shows: obj1 when randomised in x or y, else the first such."""
    roles = [
        role
        for role in ("obj1", "obj2", "place")
        if (v := scene.randomize.of(role)) is not None and (v.x is not None or v.y is not None)
    ]
    return roles[0] if roles else None


def success_figure(batch: Batch, scene: Scene, role: str) -> Figure:
    """Every episode at ``role``'s drawn (x, y) offset [cm], coloured by outcome, in the randomised range."""
    variation = scene.randomize.of(role)
    assert variation is not None
    fig = Figure(figsize=(6.4, 5.6), layout="constrained")
    ax = fig.add_subplot()
    x_range = variation.x or (0.0, 0.0)
    y_range = variation.y or (0.0, 0.0)
    ax.add_patch(
        Rectangle(
            (100 * x_range[0], 100 * y_range[0]),
            100 * (x_range[1] - x_range[0]),
            100 * (y_range[1] - y_range[0]),
            fill=False,
            linestyle="--",
            edgecolor="#888888",
            label="randomised range",
        )
    )
    counts = batch.counts()
    for outcome, count in counts.items():
        points = [e.offsets.get(role, (0.0, 0.0)) for e in batch.episodes if e.outcome == outcome]
        if not points:
            continue
        xs, ys = zip(*points, strict=True)
        ax.scatter(
            [100 * x for x in xs],
            [100 * y for y in ys],
            s=28,
            marker="o" if outcome == SUCCESS else "X",
            color=_COLOURS.get(outcome, _FALLBACK),
            label=f"{outcome} ({count})",
            zorder=3,
        )
    s = batch.summary()
    ok = s["outcomes"][SUCCESS]
    ax.set_title(
        f"{s['action']}: {ok['count']} of {s['episodes']} episodes succeed ({ok['percent']:.1f} %)",
        fontsize=11,
    )
    name = getattr(scene.objects.of(Role(role)), "name", role)
    ax.set_xlabel(f"{role} ({name}) x offset [cm]")
    ax.set_ylabel(f"{role} ({name}) y offset [cm]")
    margin = 0.5
    ax.set_xlim(100 * x_range[0] - margin, 100 * x_range[1] + margin)
    ax.set_ylim(100 * y_range[0] - margin, 100 * y_range[1] + margin)
    ax.set_aspect("equal", adjustable="box")
    ax.grid(True, color="#eeeeee", zorder=0)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    return fig


def write_success_figure(batch: Batch, scene: Scene, out: str | Path) -> Path:
    """Draws :func:`success_figure` for the pictured role into ``out`` (.png or .svg).

    Raises:
        SecrunError: the scene randomises no pose, a bad extension, or the file cannot be written.
    """
    path = checked_output(out)
    role = pictured_role(scene)
    if role is None:
        raise SecrunError(f"{out}: the scene randomises no object's x or y, so there is no range to draw")
    return save_figure(success_figure(batch, scene, role), path, salt="secrun-batch")
