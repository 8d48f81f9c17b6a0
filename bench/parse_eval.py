"""Seed 001's evaluation, on secrun's own executions (issue 13): learn the models from executed single
actions, then decompose and recognise generated chained tasks run in MuJoCo, with noisy segment labels.

1. **Learning** (seed 001 §III-D, §IV-A): every library action but one (``--held-out``, default uncover,
   as the seed's chained tasks held the novel Pouring) runs in its own scene with ``--per-action`` seeds
   (``secrun ACTION --scene --seed S --trace``); each trace's chain, with label noise, is one sample of
   the on-line unsupervised learner, in a random order. Its models with at least 2 samples and its τ are
   what the tasks are recognised against.
2. **Tasks**: ``--tasks`` chained tasks of 3 to 8 steps are drawn in the tidy_table scene (a cup and a
   bucket, a box, a cover and a block): each step is drawn among the steps the world allows next (the cup
   put on the bucket, taken down to where it stood or aside, carried aside and back; the box pushed to
   the far or near spot, or poked; the block hidden under the cover and uncovered, carried aside and
   back), on the seed's randomised poses, and run by
   ``secrun task TASK --seed S --trace`` (``secrun.runs.task.run_task``), two at a time. A task whose step
   fails is reported and replaced by another draw.
3. **Parsing**: each task trace's long chain with label noise (``--noise`` per snapshot), parsed against
   the learnt models and τ; measured against the trace's step records: manipulator estimation rate,
   frame-wise decomposition accuracy (mean over tasks), recognition accuracy over all steps (a step is
   right when it gets the model most of its action's learning samples went into, the held-out action's
   when Unknown), and the confusion matrix, drawn to ``--png``.

    python bench/parse_eval.py [--tasks 20] [--per-action 3] [--noise 0.02] [--seed 0] [--png FILE]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import yaml
from rich.console import Console
from rich.table import Table

from secrun.paths import ACTIONS, TASKS
from secrun.report.confusion import confusion, write_confusion
from secrun.sec.evaluation import evaluate
from secrun.sec.files import library_chains
from secrun.sec.learning import OnlineLearner
from secrun.sec.long_chain import read_long_chain
from secrun.sec.parse import parse, sample_chain
from secrun.sec.recognise import UNKNOWN

#: What seed 001 reports (§IV): manipulator, decomposition, recognition [%], and its learnt τ [%].
SEED = {"manipulator": 100.0, "decomposition": 91.0, "recognition": 92.0, "tau": 72.0}
HAND = {"tool": "hand", "place": "table"}
#: Where the cup and the box stand, by name (tidy_table's lanes).
CUP_HOME, CUP_ASIDE = [0.45, -0.20], [0.45, -0.30]
BOX_NEAR, BOX_FAR = [0.50, -0.05], [0.50, 0.07]
COVER_HOME = [0.45, 0.20]
BLOCK = {"home": [0.60, 0.18], "aside": [0.60, 0.28]}


def _step(action: str, obj1: str, obj2: str | None = None, goal: list[float] | None = None) -> dict:
    bind = {**HAND, "obj1": obj1, **({"obj2": obj2} if obj2 else {})}
    return {"action": action, "bind": bind, **({"goal": goal} if goal else {})}


def _next_steps(state: dict[str, str]) -> list[tuple[dict, dict[str, str]]]:
    """The steps the world allows next, each with the state it leaves: where the cup is (home, aside, on
    the bucket), the box (near, far), the block (home, aside) and whether it is hidden."""
    cup, box, block, hidden = state["cup"], state["box"], state["block"], state["hidden"]
    spots = {"home": CUP_HOME, "aside": CUP_ASIDE}
    if cup == "bucket":
        steps = [(_step("take_down", "cup", "bucket", spots[s]), {"cup": s}) for s in spots]
    else:
        other = "aside" if cup == "home" else "home"
        steps = [
            (_step("put_on", "cup", "bucket"), {"cup": "bucket"}),
            (_step("pick_place", "cup", goal=spots[other]), {"cup": other}),
        ]
    spot, goal = ("near", BOX_NEAR) if box == "far" else ("far", BOX_FAR)
    steps += [(_step("push", "box", goal=goal), {"box": spot}), (_step("poke", "box"), {})]
    if hidden == "yes":
        steps.append((_step("uncover", "cover", "block", COVER_HOME), {"hidden": "no"}))
    else:
        other = "aside" if block == "home" else "home"
        steps += [
            (_step("hide", "cover", "block"), {"hidden": "yes"}),
            (_step("pick_place", "block", goal=BLOCK[other]), {"block": other}),
        ]
    return steps


def draw_task(rng: np.random.Generator, name: str) -> dict:
    """A chained task of 3 to 8 steps in tidy_table's scene, each step an action drawn among those the
    world allows next, then one of the ways it allows it (which object, which goal)."""
    base = yaml.safe_load((TASKS / "tidy_table.yaml").read_text(encoding="utf-8"))
    base["scene"]["objects"]["block"]["capabilities"] = ["graspable", "object"]  # carried aside and back
    state = {"cup": "home", "box": "near", "block": "home", "hidden": "no"}
    steps = []
    for _ in range(int(rng.integers(3, 9))):
        options = _next_steps(state)
        # An action first, then one of its ways: poke, always possible, would crowd the rest out.
        actions = sorted({step["action"] for step, _ in options})
        action = actions[int(rng.integers(len(actions)))]
        ways = [option for option in options if option[0]["action"] == action]
        step, change = ways[int(rng.integers(len(ways)))]
        steps.append(step)
        state = {**state, **change}
    return {
        "name": name,
        "description": "drawn by bench/parse_eval.py",
        "scene": base["scene"],
        "steps": steps,
    }


def _succeeded(trace: Path) -> bool:
    """Whether ``trace`` is a whole trace of a run that succeeded (its last line a successful summary)."""
    try:
        last = json.loads(trace.read_text(encoding="utf-8").splitlines()[-1])
    except (OSError, IndexError, ValueError):
        return False
    return isinstance(last, dict) and last.get("event") == "summary" and last.get("success") is True


def _run(command: Sequence[str]) -> int:
    if _succeeded(Path(command[-1])):  # the trace of an earlier run kept in --work (same --seed)
        return 0
    run = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return run.returncode


def run_commands(commands: list[list[str]], jobs: int) -> list[int]:
    """Run the commands, ``jobs`` at a time; their exit codes in order."""
    with ThreadPoolExecutor(jobs) as pool:
        return list(pool.map(_run, commands))


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--tasks", type=int, default=20, help="chained tasks to parse (default 20)")
    parser.add_argument("--per-action", type=int, default=3, help="learning runs per action (default 3)")
    parser.add_argument("--noise", type=float, default=0.02, help="label noise per snapshot (default 0.02)")
    parser.add_argument(
        "--held-out", default="uncover", help="the action left out of learning (default uncover)"
    )
    parser.add_argument("--seed", type=int, default=0, help="draws the tasks, their scenes and the noise")
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    parser.add_argument("--png", default="docs/parse_confusion.png", help="the confusion matrix picture")
    parser.add_argument(
        "--work", help="keep the task files and traces here; its successful runs are reused (same --seed)"
    )
    args = parser.parse_args()
    console = Console(highlight=False)
    rng = np.random.default_rng(args.seed)
    secrun = str(Path(sys.executable).with_name("secrun"))
    began = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="parse_eval_") as tmp:
        work = Path(args.work or tmp)
        work.mkdir(parents=True, exist_ok=True)
        # 1. Learning runs, and a first round of tasks, in one pool.
        actions = [s.name for s in library_chains(ACTIONS) if s.name != args.held_out]
        learning = [(a, s, work / f"{a}_{s}.jsonl") for a in actions for s in range(1, args.per_action + 1)]
        commands = [[secrun, a, "--scene", "--seed", str(s), "--trace", str(t)] for a, s, t in learning]
        drawn: list[tuple[Path, Path, int]] = []
        good: list[tuple[Path, int]] = []
        failed = 0
        while len(good) < args.tasks and len(drawn) < 2 * args.tasks:
            want = args.tasks - len(good)
            batch = []
            for _ in range(want):
                k = len(drawn)
                task, trace = work / f"task_{k:02d}.yaml", work / f"task_{k:02d}.jsonl"
                task.write_text(
                    yaml.safe_dump(draw_task(rng, f"drawn_{k:02d}"), sort_keys=False), encoding="utf-8"
                )
                drawn.append((task, trace, k))
                batch.append((task, trace, k))
            codes = run_commands(
                commands
                + [[secrun, "task", str(t), "--seed", str(k + 1), "--trace", str(tr)] for t, tr, k in batch],
                args.jobs,
            )
            learnt_codes, task_codes = codes[: len(commands)], codes[len(commands) :]
            if commands and any(learnt_codes):
                bad = [f"{a} seed {s}" for (a, s, _), c in zip(learning, learnt_codes, strict=True) if c]
                console.print(f"[yellow]learning runs that failed (left out): {', '.join(bad)}[/]")
            commands = []
            for (_, trace, k), code in zip(batch, task_codes, strict=True):
                if code == 0:
                    good.append((trace, k))
                else:
                    failed += 1
        runs = time.perf_counter() - began
        # 2. Learning, in a random order, with label noise.
        samples = []
        for k, (action, _, trace) in enumerate(learning):
            if trace.is_file():
                chain = read_long_chain(trace, noise=args.noise, seed=1000 + k)
                samples.append((sample_chain(chain), action))
        learner = OnlineLearner()
        for i in rng.permutation(len(samples)):
            learner.learn(*samples[i])
        models = learner.models()
        # 3. Parsing every task against the learnt models and τ.
        found, frames, pairs, steps, wrong = [], [], [], 0, []
        given: dict[str, Counter] = {}  # per step action, the labels its steps got
        for trace, k in good:
            chain = read_long_chain(trace, noise=args.noise, seed=k)
            result = parse(chain, models, threshold=learner.tau)
            evaluation = evaluate(result)
            found.append(evaluation.manipulator_found)
            frames.append(evaluation.frame_accuracy)
            for s in evaluation.steps:
                # A trained action's model even when too small to be offered: then it cannot be right.
                expected = UNKNOWN if s.step.action == args.held_out else learner.home(s.step.action)
                pairs.append((expected, s.predicted))
                given.setdefault(s.step.action, Counter())[s.predicted] += 1
                if expected != s.predicted:
                    r = result.fragments[s.fragment].recognition if s.fragment is not None else None
                    similarity = f", {r.similarity:.1f} % to {r.best} (τ {r.threshold:.1f} %)" if r else ""
                    wrong.append(
                        f"{trace.stem} step {s.step.index + 1} {s.step.action}: {s.predicted}{similarity}"
                    )
            steps += len(evaluation.steps)
    total = time.perf_counter() - began
    matrix = confusion(pairs, [m.name for m in models])
    png = write_confusion(
        matrix, args.png, f"{len(good)} chained tasks, {steps} steps; accuracy {100 * matrix.accuracy:.1f} %"
    )
    learnt = Table(
        title=f"learnt models ({len(samples)} samples, {len(learner.learnt)} models)", title_justify="left"
    )
    for column in ("model", "samples", "actions"):
        learnt.add_column(column)
    for name, count, tags in sorted(learner.counts(), key=lambda c: -c[1]):
        learnt.add_row(name, str(count), ", ".join(f"{t} {n}" for t, n in sorted(tags.items())))
    console.print(learnt)
    actions = Table(title="per action: the labels its steps got", title_justify="left")
    for column in ("action", "steps", "recognised as"):
        actions.add_column(column)
    for action, labels in sorted(given.items()):
        shown = ", ".join(f"{label} {n}" for label, n in labels.most_common())
        actions.add_row(action, str(sum(labels.values())), shown)
    console.print(actions)
    table = Table(
        title=f"seed 001's measures on {len(good)} chained tasks ({steps} steps, label noise {args.noise:g})",
        title_justify="left",
    )
    for column in ("measure", "secrun", "seed 001"):
        table.add_column(column, justify="right" if column != "measure" else "left")
    table.add_row("manipulator estimation", f"{100 * np.mean(found):.1f} %", f"{SEED['manipulator']:.0f} %")
    table.add_row(
        "decomposition (frame-wise)", f"{100 * np.mean(frames):.1f} %", f"{SEED['decomposition']:.0f} %"
    )
    table.add_row("recognition", f"{100 * matrix.accuracy:.1f} %", f"{SEED['recognition']:.0f} %")
    table.add_row("learnt τ", f"{learner.tau:.1f} %", f"{SEED['tau']:.0f} %")
    console.print(table)
    for line in wrong:
        console.print(f"  wrong: {line}")
    console.print(
        f"tasks drawn {len(drawn)}, failed in MuJoCo {failed}; {len(learning)} learning runs "
        f"(held out: {args.held_out}); runs {runs:.0f} s, total {total:.0f} s on {args.jobs} processes; "
        f"confusion matrix: {png}"
    )


if __name__ == "__main__":
    main()
