"""Failure injection: list the faults, show an action's generated suite, or run it and measure detection.

    secrun inject --list                          every fault, its parameters and the trigger keys
    secrun inject ACTION.yaml...                  the suite generated from each action's matrix (the plan)
    secrun inject ACTION.yaml... --all            run it: coverage table, latency, recovery
        --jobs N  --scene SCENE  --seed N  --json  --cases
        --engine dask [--address tcp://HOST:8786]  the cases on a Dask scheduler, as `secrun batch` runs

ACTION may be a folder (every action in it). Exit 0 when every detectable case that could be made is
detected and correctly attributed and no undetectable case raises an alarm, 1 otherwise (with one line on
stderr per suite that fails), 2 on bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from secrun.cli import options
from secrun.spec.library import action_files

if TYPE_CHECKING:
    from secrun.runs.suites import Coverage


#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun inject ACTION.yaml... [--all] | --list      failure injection: the generated suite"
ORDER = 3


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("actions", nargs="*", metavar="ACTION", help="action files or folders")
    parser.add_argument("--list", action="store_true", help="list the faults and their parameters")
    parser.add_argument("--all", action="store_true", help="run every generated case")
    parser.add_argument("--scene", metavar="SCENE", help="the scene (one action only; default its own)")
    parser.add_argument(
        "--seed",
        type=options.seed,
        default=None,
        help=f"the scene's randomised variant, {options.SEED_RANGE[0]} to {options.SEED_RANGE[1]}",
    )
    options.add_engine(parser, what="the cases")
    options.add_robot(parser)
    parser.add_argument("--json", action="store_true", help="print the results as JSON (for CI)")
    parser.add_argument(
        "--cases", action="store_true", help="list every case's verdict, not only the odd ones"
    )


def _usage(message: str) -> int:
    print(f"secrun inject: error: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    # Imported here: the suite needs the physics stack, `secrun --help` does not.
    from secrun.report.coverage import (
        cases_table,
        catalogue_text,
        coverage_table,
        latency_table,
        not_covered_table,
        plan_table,
    )
    from secrun.runs.engines import make_engine
    from secrun.runs.suites import plan, run_suite
    from secrun.sim.faults import describe_catalogue

    # Piped into a log, the tables keep their columns rather than shrinking to 80 characters.
    console = Console(highlight=False, width=None if sys.stdout.isatty() else 160)
    if args.list:
        if args.json:
            print(json.dumps(describe_catalogue(), indent=2))
        else:
            console.print(catalogue_text())
        return 0
    if not args.actions:
        return _usage("give ACTION files or folders (or --list)")
    files, missing = action_files(args.actions)
    if missing:
        return _usage(f"{missing[0]}: no such file or directory")
    if not files:
        return _usage(f"no action files in {', '.join(args.actions)}")
    if args.scene is not None and (len(files) != 1 or not Path(args.scene).is_file()):
        return _usage("--scene takes one existing scene file, for one action")

    if not args.all:
        for path in files:
            cases, timing = plan(path, args.scene, args.seed, args.robot)
            if not timing.outcome.success:
                failure = timing.outcome.failure
                print(f"secrun inject: {path}: the nominal run fails: {failure}", file=sys.stderr)
                return 1
            if args.json:
                print(json.dumps([c.as_dict() for c in cases], indent=2))
            else:
                console.print(plan_table(cases, f"{path}: {len(cases)} generated cases"))
        return 0

    stderr = Console(stderr=True, highlight=False)
    results = []
    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=stderr,
        transient=True,
    ) as bar:
        for path in files:
            task = bar.add_task(f"{Path(path).stem}: nominal run", total=None)

            def advance(
                done: int, total: int, fault: str, task: int = task, name: str = Path(path).stem
            ) -> None:
                bar.update(task, completed=done, total=total, description=f"{name}: {fault[:40]}")

            suite = run_suite(
                path,
                args.scene,
                seed=args.seed,
                progress=advance,
                robot=args.robot,
                engine=make_engine(args.engine, args.jobs, args.address),
            )
            results.append(suite)
            bar.update(task, description=f"{Path(path).stem}: done")
    failed_nominal = [c for c in results if not c.nominal.success]
    if args.json:
        print(json.dumps([c.as_dict() for c in results], indent=2))
    else:
        for coverage in failed_nominal:
            console.print(
                f"[bold red]{coverage.action}[/]: the nominal run fails: {coverage.nominal.sentence}"
            )
        console.print(coverage_table(results))
        console.print(latency_table(results))
        for coverage in results:
            table = cases_table(coverage, everything=args.cases)
            if table is not None:
                console.print(table)
        if args.cases:
            console.print(not_covered_table(results))
    failed = [c for c in results if not (c.passed and c.nominal.success)]
    for coverage in failed:
        # A script that reads only stderr learns which suite failed, and how, in one line each.
        print(f"secrun inject: {coverage.action}: {_verdict(coverage)}", file=sys.stderr)
    return 1 if failed else 0


def _verdict(coverage: Coverage) -> str:
    """Why a suite failed, in one line: the nominal run's failure, or the counts that are wrong."""
    if not coverage.nominal.success:
        return f"the nominal run fails: {' '.join(coverage.nominal.sentence.split())}"
    s = coverage.summary()
    made = s["cases"] - s["not_made"]
    return (
        f"{s['correct']} of {made} detectable cases correctly attributed ({s['wrong']} wrong, "
        f"{s['missed']} missed), {s['alarms']} false alarm(s), {s['errors']} error(s)"
    )
