"""How fast an action's generated failure-injection suite runs: cases per second, 1 and 2 processes (issue 8).

Measured side by side in one run, for each action given (default: all):

* nominal: one fault-free run of the action in its default scene, in this process (the baseline: what a
  case would cost if it were nothing but a run);
* suite, 1 process and 2 processes: ``run_suite`` with every detectable and undetectable case and the
  recovery runs, wall time from the nominal profiling run to the last verdict.

Printed: runs, wall seconds, runs per second, the cost of one run beside the nominal one (× nominal), and
the 2-process speed-up. The goal: one action's suite in under a minute on 2 cores.

    python bench/inject.py [ACTION ...]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from secrun.paths import ACTIONS
from secrun.runs.suites import run_case, run_suite


def _nominal(path: Path) -> float:
    began = time.perf_counter()
    observed = run_case(str(path), None, None, "")
    if not observed.success:
        raise SystemExit(f"{path.stem} fails without faults: {observed.sentence}")
    return time.perf_counter() - began


def _suite(path: Path, jobs: int) -> tuple[float, int, bool]:
    runs = 0

    def count(done: int, total: int, fault: str) -> None:
        nonlocal runs
        runs = total

    began = time.perf_counter()
    coverage = run_suite(path, jobs=jobs, progress=count)
    return time.perf_counter() - began, runs + 1, coverage.passed  # + the nominal profiling run


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("actions", nargs="*", help="action names (default: every action)")
    args = parser.parse_args()
    names = args.actions or sorted(p.stem for p in ACTIONS.glob("*.yaml"))
    table = Table(title="generated suite per action: runs per second, 1 and 2 processes")
    for column in (
        "action",
        "runs",
        "nominal s",
        "1 proc s",
        "runs/s",
        "× nominal",
        "2 procs s",
        "runs/s",
        "speed-up",
        "all correct",
    ):
        table.add_column(column, justify="left" if column == "action" else "right")
    for name in names:
        path = ACTIONS / f"{name}.yaml"
        nominal = _nominal(path)
        one, runs, ok1 = _suite(path, 1)
        two, _, ok2 = _suite(path, 2)
        table.add_row(
            name,
            str(runs),
            f"{nominal:.2f}",
            f"{one:.1f}",
            f"{runs / one:.2f}",
            f"{one / runs / nominal:.2f}",
            f"{two:.1f}",
            f"{runs / two:.2f}",
            f"{one / two:.2f}",
            "yes" if ok1 and ok2 else "NO",
        )
    Console(width=150).print(table)


if __name__ == "__main__":
    main()
