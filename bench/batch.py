"""How well a batch uses a second core: episodes per second with 1 process and with 2 (issue 12).

Measured side by side in one run, in rounds that alternate 1 and 2 jobs (so a neighbour's load falls on
both alike): ``run_batch`` of the same N seeded episodes on the local engine, episodes per second over the
batch's wall time once its workers have started (one job runs in this process, two in spawned workers).
Each figure is the best round's. Printed: episodes, wall seconds, episodes per second, the speed-up, and
the efficiency, 2-job rate / (2 x 1-job rate); the goal is at least 90 %.

    python bench/batch.py [--action put_on] [--n 40] [--rounds 2]
"""

from __future__ import annotations

import argparse

from rich.console import Console
from rich.table import Table

from secrun.paths import ACTIONS
from secrun.runs.batch import LocalEngine, plan_batch, run_batch

GOAL = 0.90


def _rate(tasks: list, jobs: int) -> tuple[float, float, int]:
    """(episodes per second, wall seconds, successes) of one batch of ``tasks`` on ``jobs`` processes."""
    batch = run_batch(tasks, LocalEngine(jobs))
    ok = sum(e.success for e in batch.episodes)
    return len(batch.episodes) / batch.elapsed, batch.elapsed, ok


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--action", default="put_on", help="a shipped action's name (default put_on)")
    parser.add_argument("--n", type=int, default=40, help="episodes per batch (default 40)")
    parser.add_argument("--rounds", type=int, default=2, help="rounds of 1 then 2 jobs (default 2)")
    args = parser.parse_args()
    tasks = plan_batch(ACTIONS / f"{args.action}.yaml", n=args.n, seed=0)
    best: dict[int, tuple[float, float, int]] = {}
    for _ in range(args.rounds):
        for jobs in (1, 2):
            measured = _rate(tasks, jobs)
            if jobs not in best or measured[0] > best[jobs][0]:
                best[jobs] = measured
    table = Table(
        title=f"{args.action}: {args.n} randomised episodes, 1 vs 2 local processes "
        f"(best of {args.rounds} alternating rounds)",
        title_justify="left",
    )
    for column in ("jobs", "episodes", "succeeded", "wall s", "episodes/s", "speed-up", "efficiency"):
        table.add_column(column, justify="right")
    one = best[1][0]
    for jobs, (rate, wall, ok) in sorted(best.items()):
        table.add_row(
            str(jobs),
            str(args.n),
            str(ok),
            f"{wall:.2f}",
            f"{rate:.2f}",
            f"{rate / one:.2f}x",
            f"{rate / (jobs * one):.0%}",
        )
    efficiency = best[2][0] / (2 * one)
    verdict = "meets" if efficiency >= GOAL else "misses"
    table.caption = (
        f"efficiency = 2-job rate / (2 x 1-job rate) = {efficiency:.0%}: {verdict} the {GOAL:.0%} goal"
    )
    Console(width=120).print(table)


if __name__ == "__main__":
    main()
