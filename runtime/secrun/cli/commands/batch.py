"""Run an action (or a task) in N randomised variants of its scene, across processes, and count how it fares.

    secrun batch ACTION.yaml --n 200 --jobs 2                episodes with seeds 0..199, 2 local processes
    secrun batch tasks/tidy_table.yaml --n 20                a task: its scene is in the task file
        --scene SCENE  --seed S                              episode k runs the variant of seed S+k
        --inject knock@S3:role=obj2                          a fault in every episode (repeatable; a
                                                             task's names its step: 2/slip@S3)
        --out episodes.jsonl  --png success.png  --json      one line per episode; the picture; JSON
        --engine dask [--address tcp://HOST:8786]            on a Dask scheduler (pip install 'secrun[dask]')

A progress bar on stderr, then a table: episodes, success and each failure kind (count and %), median sim
and wall time per episode, real-time factor, episodes per second. Episode k is ``secrun ACTION.yaml --scene
SCENE --seed S+k`` (a task's ``secrun task TASK --seed S+k``), run again alone. Ctrl-C keeps the episodes
done: --out has one whole line for each.

Exit 0 every episode succeeded, 1 some failed (one line on stderr with the counts), 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import yaml
from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from secrun.cli import options
from secrun.paths import action_file, default_scene_path, task_file
from secrun.report.output import output_problem
from secrun.spec.library import file_kind

if TYPE_CHECKING:
    from secrun.runs.batch import Episode


#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun batch ACTION|TASK --n N [--jobs J]          randomised episodes: success statistics"
ORDER = 9


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "action",
        metavar="ACTION|TASK",
        help="the action file or a shipped action's name; or a task file or a shipped task's name",
    )
    parser.add_argument(
        "--scene", metavar="SCENE", help="the scene (default: scenes/<action stem>.yaml beside the action)"
    )
    parser.add_argument(
        "--n",
        type=options.episodes,
        required=True,
        help=f"episodes, {options.EPISODES_RANGE[0]} to {options.EPISODES_RANGE[1]}",
    )
    parser.add_argument(
        "--seed",
        type=options.seed,
        default=0,
        help=f"the first episode's seed (episode k: S+k), {options.SEED_RANGE[0]} to {options.SEED_RANGE[1]}"
        " (default 0)",
    )
    parser.add_argument(
        "--inject",
        action="append",
        default=[],
        metavar="FAULT[@STATE][:k=v,...]",
        help="inject a fault into every episode, a task's naming its step (2/slip@S3) (repeatable; "
        "`secrun inject --list` lists them)",
    )
    options.add_retry(parser)
    options.add_robot(parser)
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--out", metavar="EPISODES.jsonl", help="write each episode as a JSON line")
    parser.add_argument("--png", metavar="SUCCESS.png|svg", help="draw success over the randomised poses")
    options.add_engine(parser, what="episodes")


def _usage(message: str) -> int:
    print(f"secrun batch: error: {message}", file=sys.stderr)
    return 2


def _work_file(name: str) -> tuple[Path, bool]:
    """The file a batch runs and whether it is a task: an action's path or name, else a task's."""

    action = action_file(name)
    if action.is_file():
        return action, file_kind(action, _top_level(action)) == "task"
    task = task_file(name)
    return task, task.is_file()


def _top_level(path: Path) -> object:
    """The file's top-level YAML value, or None when it is not YAML (then the folder decides its kind)."""
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return None


def run(args: argparse.Namespace) -> int:
    action, is_task = _work_file(args.action)
    if not action.is_file():
        return _usage(f"{action}: no such action or task file")
    if is_task and args.scene is not None:
        return _usage(f"--scene {args.scene}: {action} is a task; its scene is in the task file")
    if is_task and args.png:
        return _usage(
            f"--png {args.png}: the picture is of an action's scene; a task's episodes are in --out"
        )
    scene = action if is_task else Path(args.scene) if args.scene is not None else default_scene_path(action)
    if not scene.is_file():
        return _usage(f"--scene {scene}: no such scene file")
    inputs = {"the task file" if is_task else "the action file": action, "the scene file": scene}
    outputs = {"--out": args.out, "--png": args.png}
    for option, out in outputs.items():
        problem = out and output_problem(out, inputs)
        if problem:
            return _usage(f"{option} {out}: {problem}")
    if args.out and args.png and Path(args.out).resolve() == Path(args.png).resolve():
        return _usage("--out and --png name the same file")
    # Imported for a batch only, so that `secrun batch --help` never loads MuJoCo.
    from secrun.report.batch import EpisodeWriter, batch_table, pictured_role, write_success_figure
    from secrun.report.figures import checked_output
    from secrun.runs.batch import SUCCESS, make_engine, plan_batch, run_batch
    from secrun.spec import load_scene_file

    if args.png:
        checked_output(args.png)
        if pictured_role(load_scene_file(scene)) is None:
            return _usage(f"--png {args.png}: the scene randomises no object's x or y: no range to draw")
    tasks = plan_batch(
        action,
        None if is_task else scene,
        n=args.n,
        seed=args.seed,
        faults=args.inject,
        retry=args.retry,
        max_seed=options.SEED_RANGE[1],
        robot=args.robot,
    )
    engine = make_engine(args.engine, args.jobs, args.address)
    writer = EpisodeWriter(args.out) if args.out else None
    stderr = Console(stderr=True, highlight=False)
    try:
        with Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            console=stderr,
            transient=True,
            disable=not stderr.is_terminal,  # a log gets the table, not a bar's last frame
        ) as bar:
            task = bar.add_task(f"{action.stem}: starting {args.jobs} worker(s)", total=len(tasks))
            done = {"ok": 0, "failed": 0}

            def finished(episode: Episode) -> None:
                if writer is not None:
                    writer.write(episode)
                done["ok" if episode.success else "failed"] += 1
                bar.update(
                    task, advance=1, description=f"{action.stem}: {done['ok']} ok, {done['failed']} failed"
                )

            batch = run_batch(tasks, engine, finished)
    finally:
        if writer is not None:
            writer.close()
    if args.json:
        print(json.dumps(batch.as_dict(), indent=2))
    else:
        # Piped into a log, the table keeps its columns rather than shrinking to 80 characters.
        Console(highlight=False, width=None if sys.stdout.isatty() else 120).print(batch_table(batch))
    if args.png:
        write_success_figure(batch, load_scene_file(scene), args.png)
    counts = batch.counts()
    failed = len(batch.episodes) - counts[SUCCESS]
    if failed:
        kinds = ", ".join(f"{kind} {count}" for kind, count in counts.items() if kind != SUCCESS)
        print(
            f"secrun batch: {batch.summary()['action']} failed in {failed} of {len(batch.episodes)} "
            f"episodes ({kinds})",
            file=sys.stderr,
        )
        return 1
    return 0
