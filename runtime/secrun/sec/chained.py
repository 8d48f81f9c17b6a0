"""Chained tasks made up from the library's chains, without physics: the samples a run of several actions
in one world would give, with their ground truth (the parser's tests and benchmarks without MuJoCo).

:func:`chained_task` keeps a world of things that touch (a set of touching pairs, the hidden things, what
covers what): a hand, a table and some objects, all on the table at first, a few stacked. Each step draws
an action and role bindings (tool = the hand, place = the table, obj1 and obj2 among the objects) whose
first column holds in the world as it is (on the action's rows that are not dont_care) and whose objects
touch nothing else (lifting a cup would carry what stands on it); the action's columns then change the
world one after the other, each held for a random time, the first (the approach) and the last (the way
home) longer. An action whose tool is held (cut with a knife, stir with a spoon: :func:`held_tool_actions`)
binds the tool to a tool of its own, which the hand takes before the action's first change and puts back
(into a rack, touching nothing else) after its last: the hand holds it, the tool does the action's
rows. A thing is hidden while every watched row it is on is A (hide's obj2), and it is hidden
under its cover, which only uncover may take off it. Dont_care rows change nothing: the world keeps what
it had, as the robot keeps the table untouched.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass
from itertools import combinations, permutations
from pathlib import Path

import numpy as np

from secrun.exceptions import ChainError, SpecError
from secrun.sec.chain import Sec
from secrun.sec.long_chain import HAND, LongChain, Step, long_chain_of
from secrun.sec.pair import Pair
from secrun.spec import load_scene_file

#: The table every object stands on at first: the place of every step.
TABLE = "table"
#: Samples per second of the made-up run, as a trace's snapshots come [Hz].
RATE = 20
#: How long a column is held [s]: the first (approach), the inner ones, the last (back home); the arm's
#: way home and to the next thing took 5 s and more in the shipped tasks' traces.
APPROACH, INNER, RETREAT = (1.5, 3.0), (0.3, 1.5), (1.0, 2.0)
#: How the tools of held-tool actions are named (``tool_cut``): they stand in a rack, touching nothing.
TOOL = "tool_"
#: Tries at drawing a whole task before giving up.
ATTEMPTS = 200


@dataclass(frozen=True)
class Chained:
    """A made-up chained task.

    Attributes:
        objects: the scene's things, the hand and the table first.
        samples: ``(t [s], {Pair: "N"|"T"|"A"})`` over every pair of things, :data:`RATE` per second.
        steps: what ran when (ground truth).
    """

    objects: tuple[str, ...]
    samples: tuple[tuple[float, dict[Pair, str]], ...]
    steps: tuple[Step, ...]

    def long_chain(self, *, noise: float = 0.0, seed: int = 0) -> LongChain:
        """The task's unlabelled long chain (:func:`secrun.sec.long_chain.long_chain_of`)."""
        return long_chain_of(self.samples, self.objects, steps=self.steps, noise=noise, seed=seed)


class _World:
    """What touches what, what is hidden and under which cover."""

    def __init__(self, objects: Sequence[str], rng: np.random.Generator) -> None:
        self.objects = tuple(objects)
        self.touching: set[Pair] = set()
        self.hidden: set[str] = set()
        self.cover: dict[str, str] = {}  # hidden thing -> what covers it
        loose = [o for o in objects[2:] if not o.startswith(TOOL)]
        for k, thing in enumerate(loose):
            below = [o for o in loose[:k] if Pair(o, TABLE) in self.touching and not self._above(o)]
            if below and rng.random() < 0.3:
                self.touching.add(Pair(thing, str(rng.choice(below))))
            else:
                self.touching.add(Pair(thing, TABLE))

    def _above(self, thing: str) -> bool:
        return any(thing in (p.first, p.second) and TABLE not in (p.first, p.second) for p in self.touching)

    def value(self, a: str, b: str) -> str:
        if a in self.hidden or b in self.hidden:
            return "A"
        return "T" if Pair(a, b) in self.touching else "N"

    def relations(self) -> dict[Pair, str]:
        return {Pair(a, b): self.value(a, b) for a, b in combinations(self.objects, 2)}

    def fits(self, sec: Sec, binding: dict[str, str]) -> bool:
        """Whether the action can start with ``binding``: its first column holds, its objects touch no
        thing it does not bind, and a cover is moved only by uncover, off what it covers."""
        bound = set(binding.values())
        for role in ("obj1", "obj2"):
            thing = binding.get(role)
            if thing is None:
                continue
            others = [p for p in self.touching if thing in (p.first, p.second)]
            if any(p.first not in bound or p.second not in bound for p in others):
                return False
            covering = [h for h, c in self.cover.items() if c == thing]
            if covering and not (role == "obj1" and binding.get("obj2") in covering):
                return False
        return all(
            self.value(binding[p.first], binding[p.second]) == row[0] for p, row in _watched(sec, binding)
        )

    def enter(self, sec: Sec, binding: dict[str, str], column: int) -> None:
        """The world as column ``column`` of the action says, on its watched rows."""
        rows = _watched(sec, binding)
        for p, row in rows:
            a, b = binding[p.first], binding[p.second]
            if row[column] == "T":
                self.touching.add(Pair(a, b))
            elif row[column] == "N":
                self.touching.discard(Pair(a, b))
        for role in ("obj1", "obj2"):
            thing = binding.get(role)
            mine = [row[column] for p, row in rows if role in (p.first, p.second)]
            if thing is None or not mine:
                continue
            if all(v == "A" for v in mine):
                if thing not in self.hidden:
                    self.hidden.add(thing)
                    self.cover[thing] = binding["obj1"]
            elif thing in self.hidden:
                self.hidden.discard(thing)
                self.cover.pop(thing, None)


def _watched(sec: Sec, binding: dict[str, str]) -> list[tuple[Pair, str]]:
    """The action's rows that are not dont_care and whose roles are both bound."""
    return [
        (p, row)
        for p, row in zip(sec.pairs, sec.rows, strict=True)
        if p not in sec.dont_care and p.first in binding and p.second in binding
    ]


def _roles(sec: Sec) -> tuple[str, ...]:
    """The object roles the action needs bound: obj1, and obj2 when a watched row names it."""
    watched = {r for p in sec.pairs if p not in sec.dont_care for r in (p.first, p.second)}
    return ("obj1", "obj2") if "obj2" in watched else ("obj1",)


def held_tool_actions(folder: str | Path) -> frozenset[str]:
    """The actions under ``folder`` whose default scene (``scenes/<name>.yaml``) puts a held tool in the
    hand (cut, chop, stir in the shipped library); an action without a readable scene is not one."""
    held = set()
    for scene in sorted(Path(folder, "scenes").glob("*.yaml")):
        try:
            tool = load_scene_file(scene).objects.tool
        except (SpecError, OSError):
            continue
        if tool is not None and tool.held:
            held.add(scene.stem)
    return frozenset(held)


def _bindings(
    world: _World, sec: Sec, rng: np.random.Generator, held: Collection[str]
) -> dict[str, str] | None:
    """A random binding the action can start with, or None."""
    loose = [o for o in world.objects[2:] if not o.startswith(TOOL)]
    roles = _roles(sec)
    choices = list(permutations(loose, len(roles)))
    tool = TOOL + sec.name if sec.name in held else HAND
    for k in rng.permutation(len(choices)):
        binding = {"tool": tool, "place": TABLE, **dict(zip(roles, choices[k], strict=True))}
        if world.fits(sec, binding):
            return binding
    return None


def chained_task(
    library: Sequence[Sec],
    steps: int,
    rng: np.random.Generator,
    *,
    objects: int = 5,
    plan: Sequence[Sec | None] = (),
    held: Collection[str] = (),
) -> Chained:
    """A chained task of ``steps`` actions from ``library``, in random order and on random objects.

    Args:
        library: the actions' chains (role rows, as :func:`secrun.sec.sec_of_action` gives them).
        steps: how many actions (≥ 1).
        rng: where every draw comes from.
        objects: how many objects besides the hand and the table.
        plan: per step, the action it must be (None or past its end: any that can start).
        held: the actions whose tool the hand holds (:func:`held_tool_actions`).

    Raises:
        ChainError: no task of that many steps could be drawn (too few objects for the plan).
    """
    if steps < 1 or not library:
        raise ChainError(f"a chained task needs a step and an action, not {steps} of {len(library)}")
    tools = [TOOL + s.name for s in library if s.name in held]
    names = (HAND, TABLE, *(f"thing{k}" for k in range(1, objects + 1)), *tools)
    for _ in range(ATTEMPTS):
        task = _draw(library, steps, rng, names, list(plan), held)
        if task is not None:
            return task
    raise ChainError(f"no chained task of {steps} steps could be drawn with {objects} objects")


def action_sample(
    library: Sequence[Sec], action: Sec, rng: np.random.Generator, *, held: Collection[str] = ()
) -> LongChain:
    """One made-up execution of ``action`` alone: the long chain of its step in a task that leads up to
    it (uncover needs a hide first), rows that never change in it dropped.

    Raises:
        ChainError: the action cannot be reached in a few steps.
    """
    for before in range(4):
        try:
            task = chained_task(library, before + 1, rng, plan=[*[None] * before, action], held=held)
        except ChainError:
            continue
        step = task.steps[-1]
        return task.long_chain().window(step.start, step.end)
    raise ChainError(f"{action.name} cannot be reached in a made-up task of up to 4 steps")


def _draw(
    library: Sequence[Sec],
    steps: int,
    rng: np.random.Generator,
    names: tuple[str, ...],
    plan: list,
    held: Collection[str],
) -> Chained | None:
    world = _World(names, rng)
    samples: list[tuple[float, dict[Pair, str]]] = []
    done: list[tuple[int, str, dict[str, str], float]] = []
    time = 0.0
    for k in range(steps):
        wanted = plan[k] if k < len(plan) else None
        candidates = [wanted] if wanted is not None else [library[i] for i in rng.permutation(len(library))]
        chosen = next(((s, b) for s in candidates if (b := _bindings(world, s, rng, held)) is not None), None)
        if chosen is None:
            return None
        sec, binding = chosen
        done.append((k, sec.name, binding, time))
        tool = binding["tool"] if binding["tool"] != HAND else None
        # A held tool: the approach, the hand takes the tool, the action's changes, puts it back, home.
        plan_columns: list[int | str] = (
            [0, "take", *range(1, sec.n_columns), "put"] if tool else [*range(sec.n_columns)]
        )
        for n, column in enumerate(plan_columns):
            if column in ("take", "put"):
                world.touching.symmetric_difference_update({Pair(HAND, str(tool))})
            else:
                world.enter(sec, binding, int(column))
            span = APPROACH if n == 0 else RETREAT if n == len(plan_columns) - 1 else INNER
            count = max(1, round(float(rng.uniform(*span)) * RATE))
            relations = world.relations()
            samples += [(round(time + i / RATE, 6), relations) for i in range(count)]
            time += count / RATE
    samples.append((round(time, 6), world.relations()))
    ends = [start for *_, start in done[1:]] + [time]
    return Chained(
        names,
        tuple(samples),
        tuple(Step(k, a, b, start, end) for (k, a, b, start), end in zip(done, ends, strict=True)),
    )


__all__ = ("RATE", "TABLE", "TOOL", "Chained", "action_sample", "chained_task", "held_tool_actions")
