"""Fuzzing the loader: whatever the bytes, checking an action or scene file gives located findings, never an
exception.

The mutations and their vocabulary are tests/support/mutants.py's (tags, huge and odd numbers, YAML 1.1
booleans, unicode line breaks, every key and enum value of the JSON Schemas), driven here by hypothesis: text,
value and tree mutations of the library's action, scene and task files, and random YAML or bytes. Each is
checked as `secrun lint` checks it (:func:`secrun.spec.lint_text`), a clean action also compiled as `secrun
FILE` does. A number written as a boolean or a string anywhere is refused where it stands. A small sweep
(tests/support/mutants.py through the command line, scenes and tasks built and settled) runs in CI; ``-m
slow`` runs the full one: 100,000 action mutants, 2,000 scene mutants and 1,000 task mutants.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from secrun.exceptions import SpecError
from secrun.fsm import compile_action
from secrun.paths import ACTIONS, SCENES, TASKS
from secrun.spec import Action, lint_text, load_text, validate
from secrun.spec.library import file_kind
from tests.support import mutants

FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
FILES = sorted(ACTIONS.glob("*.yaml")) + sorted(SCENES.glob("*.yaml")) + sorted(TASKS.glob("*.yaml"))
#: (kind, stem) of every file of the library: actions, scenes and tasks.
LIBRARY = (
    [("action", stem) for stem in mutants.ACTION_TEXTS]
    + [("scene", stem) for stem in mutants.SCENE_TEXTS]
    + [("task", stem) for stem in mutants.TASK_TEXTS]
)
TOKENS = st.sampled_from(mutants.TOKENS)


def _source(kind: str, stem: str) -> tuple[str, Path]:
    if kind == "scene":
        return mutants.SCENE_TEXTS[stem], SCENES / f"{stem}.yaml"
    if kind == "task":
        return mutants.TASK_TEXTS[stem], TASKS / f"{stem}.yaml"
    return mutants.ACTION_TEXTS[stem], ACTIONS / f"{stem}.yaml"


def check(text: str | bytes, path: Path) -> list[SpecError]:
    """The findings of ``text`` read as the file ``path``, each located on one line; a clean action compiles.

    Raises:
        Exception: what secrun raised that it did not mean (the cause of an ``internal-error``).
    """
    findings = lint_text(text, path)
    for finding in findings:
        mutants.check_finding(finding)
    if not any(not f.is_warning for f in findings):
        doc = load_text(text, path)
        if file_kind(path, doc.data) == "action":
            compile_action(validate(doc, Action), source=path)
    return findings


@pytest.mark.parametrize("path", FILES, ids=[f"{p.parent.name}/{p.stem}" for p in FILES])
def test_the_unmutated_files_are_clean(path: Path) -> None:
    assert check(path.read_text(), path) == []


@FUZZ
@given(st.sampled_from(LIBRARY), st.sampled_from(sorted(mutants.MUTATIONS)), st.randoms())
def test_mutations_give_located_findings(file: tuple[str, str], mutation: str, rng: random.Random) -> None:
    text, path = _source(*file)
    if mutation == "values":
        check(mutants.mutate_values(text, rng, file[0]), path)
    else:
        check(mutants.MUTATIONS[mutation](text, rng), path)


@FUZZ
@given(st.sampled_from(LIBRARY), st.randoms())
def test_values_the_schema_allows_give_located_findings(file: tuple[str, str], rng: random.Random) -> None:
    text, path = _source(*file)
    check(mutants.mutate_values(text, rng, file[0], allowed=True), path)


@FUZZ
@given(
    st.text(max_size=300) | st.lists(TOKENS, max_size=40).map("".join),
    st.sampled_from([ACTIONS, SCENES, TASKS]),
)
def test_random_text_gives_located_findings(text: str, folder: Path) -> None:
    check(text, folder / "fuzzed.yaml")


@FUZZ
@given(st.binary(max_size=300))
def test_random_bytes_give_located_findings(data: bytes) -> None:
    check(data, ACTIONS / "fuzzed.yaml")


NOT_NUMBERS = st.sampled_from([*mutants.BOOLEANS, "'0.1'", '"2"', "'1e-3'"])


@FUZZ
@given(st.sampled_from(LIBRARY), NOT_NUMBERS, st.randoms())
def test_a_number_written_as_a_boolean_or_a_string_is_refused_where_it_stands(
    file: tuple[str, str], written: str, rng: random.Random
) -> None:
    text, path = _source(*file)
    doc = load_text(text, path)
    values = {p: mutants.value_at(doc.data, p) for p in doc.scalars}
    number = rng.choice(
        [p for p, v in values.items() if isinstance(v, int | float) and not isinstance(v, bool)]
    )
    mark, old = doc.values[number], doc.scalars[number]
    lines = text.split("\n")
    line = lines[mark.line - 1]
    assert line[mark.col - 1 :].startswith(old)
    lines[mark.line - 1] = line[: mark.col - 1] + written + line[mark.col - 1 + len(old) :]
    findings = check("\n".join(lines), path)
    assert ("bad-type", mark.line, mark.col) in [(f.code, f.line, f.col) for f in findings], findings


def test_the_vocabulary_has_every_key_of_the_schemas() -> None:
    assert {"height", "retry", "tool-obj1", "approach_speed", "mass", "rests_on", "fill", "in"} <= set(
        mutants.SCHEMA_KEYS
    )
    assert {"open_box", "held_tool", "toward_goal", "dont_care"} <= set(mutants.SCHEMA_VALUES)
    assert {"!!int", "!!binary", "!!timestamp", "yes", "on", "\u2028", "\x85", "1e999", ".nan"} <= set(
        mutants.TOKENS
    )
    assert any(len(t) > 4300 and t.isdigit() for t in mutants.TOKENS)


def _assert_nothing_broke(tallies: dict[str, mutants.Tally]) -> None:
    problems = [p for t in tallies.values() for p in t.problems]
    assert all(t.tracebacks == t.unlocated == t.warnings == 0 for t in tallies.values()), "\n".join(problems)
    assert tallies["actions"].passed > 0 and tallies["scenes"].built > 0, mutants.table(tallies)
    assert tallies["tasks"].built > 0, mutants.table(tallies)


def test_a_sample_sweep_gives_no_traceback_and_no_unlocated_line(capsys: pytest.CaptureFixture) -> None:
    tallies = mutants.sweep(400, 20, 20, jobs=1)
    with capsys.disabled():
        print("\n" + mutants.table(tallies))
    _assert_nothing_broke(tallies)


@pytest.mark.slow
def test_the_full_sweep_gives_no_traceback_and_no_unlocated_line(capsys: pytest.CaptureFixture) -> None:
    tallies = mutants.sweep(100_000, 2_000, 1_000, jobs=2)
    with capsys.disabled():
        print("\n" + mutants.table(tallies))
    _assert_nothing_broke(tallies)
