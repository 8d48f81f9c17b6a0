"""Tables of failure-injection coverage (`secrun inject`): the fault catalogue, a plan, its results."""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from typing import Any

from rich.table import Table
from rich.text import Text

from secrun.runs.suites import Coverage, Verdict
from secrun.sim.faults import TRIGGER_KEYS, describe_catalogue
from secrun.sim.faults.suite import Case, Status

_VERDICT_STYLE = {
    Verdict.CORRECT: "green",
    Verdict.CLEAN: "green",
    Verdict.WRONG: "bold red",
    Verdict.MISSED: "bold red",
    Verdict.ALARM: "bold red",
    Verdict.ERROR: "bold red",
    Verdict.NOT_MADE: "yellow",
}


def _default(value: Any) -> str:
    return str(getattr(value, "value", value))


def catalogue_text() -> Text:
    """Every fault with its parameters and defaults, then the trigger keys they all take (plain lines)."""
    out = Text("faults: --inject NAME[@STATE][:key=value,...]\n\n", style="bold")
    for entry in describe_catalogue():
        out.append(f"{entry['name']}", style="bold")
        out.append(f"  ({'simulation' if entry['physical'] else 'one relation row'})  {entry['summary']}\n")
        for p in entry["parameters"]:
            value = "(required)" if p["required"] else _default(p["default"])
            out.append(f"    {p['name']}={value}", style="cyan")
            out.append(f"  {p['doc']}  [{p['type']}]\n", style="dim")
    out.append("\nevery fault also takes the trigger keys:\n", style="bold")
    for key, doc in TRIGGER_KEYS.items():
        out.append(f"    {key}", style="cyan")
        out.append(f"  {doc}\n", style="dim")
    return out


def plan_table(cases: Sequence[Case], title: str) -> Table:
    """The generated cases of one action: cell, fault, and the predicted diagnosis or the reason."""
    table = Table(title=title)
    for column in ("cell", "fault kind", "status", "fault", "predicts / reason"):
        table.add_column(column)
    for case in cases:
        predicts = str(case.expected) if case.expected is not None else case.reason
        style = {"detectable": "", "undetectable": "cyan", "inapplicable": "dim"}[case.status.value]
        table.add_row(case.cell, case.kind, Text(case.status.value, style=style), case.fault, predicts)
    return table


def _seconds(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def coverage_table(results: Sequence[Coverage]) -> Table:
    """One row per action: cases, detected, correctly / wrongly attributed, missed, latency, recovery."""
    table = Table(title="failure-injection coverage (detectable cases; latency = failure time - fault onset)")
    columns = [
        "action",
        "cases",
        "detected",
        "correct",
        "wrong",
        "missed",
        "not made",
        "latency med [s]",
        "latency max [s]",
        "undetectable (clean)",
        "inapplicable",
        "recovered",
    ]
    for column in columns:
        table.add_column(column, justify="left" if column == "action" else "right")
    totals: dict[str, Any] = {
        k: 0
        for k in (
            "cases",
            "detected",
            "correct",
            "wrong",
            "missed",
            "not_made",
            "undetectable",
            "clean",
            "inapplicable",
            "recovery_cases",
            "recovered",
        )
    }
    latencies: list[float] = []
    for coverage in results:
        s = coverage.summary()
        for key in totals:
            totals[key] += s[key]
        latencies += coverage.latencies
        table.add_row(*_row(coverage.action, s))
    if len(results) > 1:
        totals["latency_median"] = statistics.median(latencies) if latencies else None
        totals["latency_max"] = max(latencies) if latencies else None
        table.add_row(*_row("all", totals), style="bold")
    return table


def _row(name: str, s: dict[str, Any]) -> list[str]:
    recovered = f"{s['recovered']}/{s['recovery_cases']}" if s["recovery_cases"] else "-"
    wrong = Text(str(s["wrong"]), style="bold red" if s["wrong"] else "")
    missed = Text(str(s["missed"]), style="bold red" if s["missed"] else "")
    return [
        name,
        str(s["cases"]),
        str(s["detected"]),
        str(s["correct"]),
        wrong,
        missed,
        str(s["not_made"]),
        _seconds(s["latency_median"]),
        _seconds(s["latency_max"]),
        f"{s['undetectable']} ({s['clean']})",
        str(s["inapplicable"]),
        recovered,
    ]  # type: ignore[list-item]


def latency_table(results: Sequence[Coverage]) -> Table:
    """Detection latency (failure time - fault onset) by fault kind, over every detected case."""
    by_kind: dict[str, list[float]] = {}
    for coverage in results:
        for r in coverage.detectable:
            if r.verdict is Verdict.CORRECT and r.latency is not None:
                by_kind.setdefault(r.case.kind, []).append(r.latency)
    table = Table(title="detection latency by fault kind [s] (sim time from onset to the failure)")
    for column in ("fault kind", "cases", "min", "median", "90 %", "max"):
        table.add_column(column, justify="left" if column == "fault kind" else "right")
    for kind, values in sorted(by_kind.items()):
        ordered = sorted(values)
        p90 = ordered[min(len(ordered) - 1, int(round(0.9 * (len(ordered) - 1))))]
        table.add_row(
            kind,
            str(len(values)),
            f"{ordered[0]:.2f}",
            f"{statistics.median(ordered):.2f}",
            f"{p90:.2f}",
            f"{ordered[-1]:.2f}",
        )
    return table


def cases_table(coverage: Coverage, *, everything: bool = False) -> Table | None:
    """The cases of one action that need a look (wrong, missed, alarms, not made, errors), or all of them."""
    rows = [
        r for r in coverage.results if everything or r.verdict not in (Verdict.CORRECT, Verdict.CLEAN, None)
    ]
    if not rows:
        return None
    table = Table(title=f"{coverage.action}: {'every case' if everything else 'cases to look at'}")
    for column in ("cell", "fault", "verdict", "predicted", "observed"):
        table.add_column(column)
    for r in rows:
        o = r.observed
        if o is None:
            observed = r.case.reason
        elif o.not_made:
            observed = f"not made: {o.not_made}"
        elif o.success:
            observed = "success"
        else:
            observed = f"{o.kind} in {o.state}: {o.sentence}"
        verdict = Text(
            r.verdict.value if r.verdict else r.case.status.value,
            style=_VERDICT_STYLE.get(r.verdict, "dim") if r.verdict else "dim",
        )
        table.add_row(r.case.cell, r.case.fault, verdict, str(r.case.expected or r.case.reason), observed)
    return table


def not_covered_table(results: Sequence[Coverage]) -> Table:
    """Every case not counted as covered, with its reason: undetectable and inapplicable ones."""
    table = Table(title="not counted as covered, and why")
    for column in ("action", "cell", "fault kind", "status", "reason"):
        table.add_column(column)
    for coverage in results:
        for r in coverage.results:
            if r.case.status is Status.DETECTABLE:
                continue
            table.add_row(coverage.action, r.case.cell, r.case.kind, r.case.status.value, r.case.reason)
    return table


__all__ = (
    "cases_table",
    "catalogue_text",
    "coverage_table",
    "latency_table",
    "not_covered_table",
    "plan_table",
)
