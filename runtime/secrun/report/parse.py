"""``secrun parse``: a trace's long chain parsed into the library's actions, shown beside the ground truth
(docs/parse.md).

:func:`parse_trace` reads the trace (:func:`secrun.sec.long_chain.read_long_chain`, with label noise when
asked), the library's action files as role-free models (:func:`secrun.sec.recognise.library_models`), and
parses (:func:`secrun.sec.parse.parse`); :func:`parse_table` and :func:`parse_record` show the result for
people (a rich table) and for machines (JSON). The ground truth (which object each segment is, which action
each step ran) comes from the trace, is never read by the parser, and is shown only beside its answer.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rich import box
from rich.console import Group
from rich.table import Table
from rich.text import Text

from secrun.exceptions import TraceFormatError
from secrun.paths import ACTIONS
from secrun.sec.evaluation import Evaluation, evaluate
from secrun.sec.files import library_chains
from secrun.sec.long_chain import LongChain, read_long_chain
from secrun.sec.parse import Parse, parse
from secrun.sec.recognise import library_models


@dataclass(frozen=True)
class ParsedTrace:
    """A trace parsed, with its evaluation against the trace's own ground truth.

    Attributes:
        trace: the trace file.
        library: the folder of action files the models came from.
        noise: the label noise added [probability per sample]; seed: its seed.
        parse: the parse.
        evaluation: how it compares with the trace's steps.
    """

    trace: Path
    library: Path
    noise: float
    seed: int
    parse: Parse
    evaluation: Evaluation


def parse_trace(
    trace: str | Path, *, library: str | Path | None = None, noise: float = 0.0, seed: int = 0
) -> ParsedTrace:
    """Parse the trace at ``trace`` against the action files under ``library`` (default: the shipped ones).

    Raises:
        TraceFormatError: a missing file, or one that is not a trace of this version, located
            (``TRACE:line:col: code: message``).
        ChainError: a bad noise rate, a library folder without action files.
        SpecError: an action file of the library that does not load (located).
    """
    path = Path(trace)
    if not path.is_file():
        raise TraceFormatError(
            path,
            1,
            1,
            "no-trace",
            "no such file: write a trace with secrun task TASK --trace, or secrun ACTION --scene --trace",
        )
    folder = Path(library) if library is not None else ACTIONS
    models = library_models(library_chains(folder))
    chain = read_long_chain(path, noise=noise, seed=seed)
    result = parse(chain, models)
    return ParsedTrace(path, folder, noise, seed, result, evaluate(result))


def _segment(chain: LongChain, segment: str) -> str:
    """``3 (cup)``: the id, and in brackets the object it is (ground truth)."""
    name = chain.names.get(segment)
    return f"{segment} ({name})" if name else segment


def parse_table(parsed: ParsedTrace) -> Group:
    """The fragments as a table: where each is (columns of the filtered chain, sim time), its primary and
    secondary objects, its label and similarity, and the step of the trace it is paired with."""
    result, evaluation = parsed.parse, parsed.evaluation
    chain = result.raw
    manipulator = result.manipulator
    noise = f", label noise {parsed.noise:g} per sample (seed {parsed.seed})" if parsed.noise else ""
    how = (
        "given"
        if result.threshold_given
        else "Otsu's method over the models' and the fragments' similarities"
    )
    head = Text.assemble(
        (f"{parsed.trace}", "bold"),
        f": {chain.sec.n_columns} columns over {len(chain.segments)} segments{noise}\n",
        "manipulator ",
        (_segment(chain, manipulator.segment), "bold"),
        f" (Algorithm 1: p = {manipulator.probability[manipulator.segment]:.2f})\n",
        f"τ = {result.threshold:.1f} % ({how}); models from {parsed.library}",
    )
    table = Table(box=box.SIMPLE_HEAD, padding=(0, 1), pad_edge=False)
    for name, justify in (
        ("#", "right"),
        ("columns", "left"),
        ("time [s]", "left"),
        ("primary", "left"),
        ("secondary", "left"),
        ("label", "left"),
        ("sim %", "right"),
        ("ground truth", "left"),
    ):
        table.add_column(name, justify=justify)  # type: ignore[arg-type]
    step_of = {s.fragment: s for s in evaluation.steps if s.fragment is not None}
    for k, fragment in enumerate(result.fragments):
        f = fragment.fragment
        truth = step_of.get(k)
        shown = "—"
        if truth is not None:
            mark = "✓" if truth.correct else f"✗ expected {truth.expected}"
            objects = " ".join(v for r, v in truth.step.bindings.items() if r in ("obj1", "obj2"))
            shown = f"{truth.step.index + 1}: {truth.step.action} {objects}  {mark}"
        streams = " + ".join(
            f"{r.label}" + (f" (tool {_segment(chain, s.manipulator)})" if s.held_tool else "")
            for s, r in fragment.streams
        )
        table.add_row(
            str(k + 1),
            f"{f.first}–{f.last}",
            f"{f.begin:.2f}–{f.end:.2f}",
            _segment(chain, fragment.primary),
            ", ".join(_segment(chain, s) for s in fragment.secondary) or "—",
            streams,
            f"{fragment.recognition.similarity:.1f}",
            shown,
        )
    for s in evaluation.steps:
        if s.fragment is None:
            table.add_row(
                "—",
                "",
                f"{s.step.start:.2f}–{s.step.end:.2f}",
                "",
                "",
                "",
                "",
                f"{s.step.index + 1}: {s.step.action}  ✗ missed",
            )
    parts: list[Any] = [head, table]
    if evaluation.steps:
        right, count = sum(s.correct for s in evaluation.steps), len(evaluation.steps)
        parts.append(
            Text(
                f"manipulator {'found' if evaluation.manipulator_found else 'NOT the hand'}; "
                f"decomposition {100 * evaluation.frame_accuracy:.1f} % of frames; "
                f"recognition {right} of {count} steps ({100 * evaluation.recognition_accuracy:.0f} %)"
            )
        )
    return Group(*parts)


def parse_record(parsed: ParsedTrace) -> dict[str, Any]:
    """The parse as plain JSON data (``secrun parse --format json``)."""
    result, evaluation = parsed.parse, parsed.evaluation
    chain = result.raw
    step_of = {s.fragment: s for s in evaluation.steps if s.fragment is not None}

    def segment(s: str) -> dict[str, Any]:
        return {"segment": s, "object": chain.names.get(s)}

    fragments = []
    for k, fragment in enumerate(result.fragments):
        f = fragment.fragment
        truth = step_of.get(k)
        fragments.append(
            {
                "columns": [f.first, f.last],
                "time": [f.begin, f.end],
                "confidence": f.confidence,
                "primary": segment(fragment.primary),
                "secondary": [segment(s) for s in fragment.secondary],
                "label": fragment.label,
                "similarity": fragment.recognition.similarity,
                "hypotheses": fragment.hypotheses,
                "streams": [
                    {
                        "manipulator": segment(s.manipulator),
                        "held_tool": s.held_tool,
                        "secondary": [segment(x) for x in s.secondary],
                        "label": r.label,
                        "best": r.best,
                        "similarity": r.similarity,
                    }
                    for s, r in fragment.streams
                ],
                "step": truth.step.index if truth is not None else None,
            }
        )
    return {
        "trace": str(parsed.trace),
        "library": str(parsed.library),
        "noise": parsed.noise,
        "seed": parsed.seed,
        "columns": chain.sec.n_columns,
        "segments": {s: chain.names.get(s) for s in chain.segments},
        "manipulator": {
            **segment(result.manipulator.segment),
            "probability": result.manipulator.probability[result.manipulator.segment],
            "found": evaluation.manipulator_found,
        },
        "threshold": result.threshold,
        "models": [{"name": m.name, "actions": list(m.members)} for m in result.models],
        "fragments": fragments,
        "steps": [
            {
                "index": s.step.index,
                "action": s.step.action,
                "bindings": dict(s.step.bindings),
                "time": [s.step.start, s.step.end],
                "fragment": s.fragment,
                "expected": s.expected,
                "predicted": s.predicted,
                "correct": s.correct,
            }
            for s in evaluation.steps
        ],
        "frame_accuracy": evaluation.frame_accuracy,
        "recognition_accuracy": evaluation.recognition_accuracy,
    }


__all__ = ("ParsedTrace", "parse_record", "parse_table", "parse_trace")
