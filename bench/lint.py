"""Files linted per second: `secrun lint`'s work beside bare ``yaml.safe_load`` of the same files.

Usage: ``python bench/lint.py [--copies 100] [--rounds 5]``

The library (actions/*.yaml) is replicated into a temporary folder, ``copies`` times (one sub-folder per
copy, so every file keeps its stem and lints clean): 10 actions x 100 = 1,000 files by default. Each
stage reads and processes every file. The stages run interleaved, alternating every 10 files, so a noisy
neighbour on the shared cores hits all of them alike; the table gives each stage's median over rounds,
in files per second and as its cost relative to ``yaml.safe_load`` measured in the same run.

Stages: ``yaml.safe_load`` (the baseline: PyYAML's pure-Python safe loader, no positions), the located
load (``load_text``: positions, alias and depth limits, duplicate keys), load + schema validation, and the
whole ``lint_file`` (load + validate + semantic lint), which is what ``secrun lint`` runs per file.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import yaml
from rich.console import Console
from rich.table import Table

from secrun.paths import ACTIONS
from secrun.spec import Action, lint_file, load_text, validate


def replicate(folder: Path, copies: int) -> list[Path]:
    """Copy every action file ``copies`` times into ``folder``; returns the copies."""
    files = []
    for i in range(copies):
        target = folder / f"copy_{i:04d}"
        target.mkdir()
        for source in sorted(ACTIONS.glob("*.yaml")):
            files.append(Path(shutil.copy(source, target)))
    return files


def _safe_load(path: Path) -> object:
    return yaml.safe_load(path.read_bytes())


def _located_load(path: Path) -> object:
    return load_text(path.read_bytes(), path)


def _load_and_validate(path: Path) -> object:
    return validate(load_text(path.read_bytes(), path), Action)


def _lint(path: Path) -> object:
    findings = lint_file(path)
    if findings:
        raise SystemExit(f"bench input is not clean: {findings[0]}")
    return findings


STAGES: dict[str, Callable[[Path], object]] = {
    "yaml.safe_load (baseline)": _safe_load,
    "located load (load_text)": _located_load,
    "load + schema (validate)": _load_and_validate,
    "secrun lint (lint_file)": _lint,
}


def _round(files: list[Path], chunk: int) -> dict[str, float]:
    """One round: every stage over every file, interleaved chunk by chunk so load bursts hit all alike."""
    spent = dict.fromkeys(STAGES, 0.0)
    for first in range(0, len(files), chunk):
        part = files[first : first + chunk]
        for name, stage in STAGES.items():
            start = time.perf_counter()
            for path in part:
                stage(path)
            spent[name] += time.perf_counter() - start
    return spent


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--copies", type=int, default=100, help="copies of the library (default 100)")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds (default 5)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="secrun-bench-lint-") as tmp:
        files = replicate(Path(tmp), args.copies)
        for stage in STAGES.values():  # warm the file cache and the imports once, untimed
            stage(files[0])
        times: dict[str, list[float]] = {name: [] for name in STAGES}
        for _ in range(args.rounds):
            for name, seconds in _round(files, chunk=10).items():
                times[name].append(seconds)
    baseline = statistics.median(times["yaml.safe_load (baseline)"])
    table = Table(
        title=f"{len(files)} action files ({args.copies} copies of the library), median of "
        f"{args.rounds} interleaved rounds"
    )
    table.add_column("stage")
    table.add_column("files/s", justify="right")
    table.add_column("ms/file", justify="right")
    table.add_column("x yaml.safe_load", justify="right")
    for name, seconds in times.items():
        median = statistics.median(seconds)
        table.add_row(
            name,
            f"{len(files) / median:,.0f}",
            f"{median / len(files) * 1e3:.3f}",
            f"{median / baseline:.2f}",
        )
    Console().print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
