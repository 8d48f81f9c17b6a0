"""Fuzzing the loader: whatever the bytes, loading gives a model or a located SpecError, nothing else.

Three sources of input: text mutations of the real action files (cut, duplicate, insert, replace), tree
mutations of their data (any node replaced by random plain data, then dumped back to YAML), and random
YAML or bytes. Each is loaded, validated and linted the way `secrun lint` and `load_action` do.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from secrun.exceptions import SpecError
from secrun.paths import ACTIONS
from secrun.spec import Action, lint_action, load_text, validate

FILES = sorted(ACTIONS.glob("*.yaml"))
TEXTS = {p.stem: p.read_text() for p in FILES}
LOCATED = re.compile(r"^[^\n]+:\d+:\d+: [a-z-]+: .+", flags=re.DOTALL)
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

#: Fragments a user might really type: the vocabulary, YAML punctuation, aliases, tags, numbers.
TOKENS = st.sampled_from(
    [
        "N",
        "T",
        "A",
        "X",
        "N T",
        "variable",
        "constant",
        "dont_care",
        "tactile",
        "vision",
        "force",
        "move",
        "exert",
        "grasp",
        "open",
        "unused",
        "home",
        "goal",
        "obj1",
        "obj2",
        "S1",
        "S9",
        "-",
        ":",
        ": ",
        "[",
        "]",
        "{",
        "}",
        ",",
        "&a",
        "*a",
        "!!python/name:os.system",
        "!!str",
        "? ",
        "---",
        "...",
        "\t",
        "\n",
        "  ",
        "#",
        "'",
        '"',
        "|",
        ">",
        "%YAML 1.1",
        "0",
        "-1",
        "1e309",
        ".nan",
        ".inf",
        "~",
        "null",
        "true",
        "yes",
        "on",
        "2026-12-14",
        "0x1F",
        "1_000",
        "\u00e9",
        "\ufeff",
        "\x00",
    ]
)


def load_like_the_cli(text: str | bytes, stem: str = "fuzzed") -> Action | None:
    """Load, validate and lint; the model when clean, None when lint has findings.

    Raises:
        SpecError: from loading or validation, which is the only exception allowed to escape.
    """
    doc = load_text(text, f"{stem}.yaml")
    action = validate(doc, Action)
    findings = lint_action(action, doc)
    for finding in findings:
        check_located(finding)
    return None if findings else action


def check_located(error: SpecError) -> None:
    assert error.line >= 1 and error.col >= 1
    assert LOCATED.match(str(error)), str(error)


def outcome(text: str | bytes, stem: str = "fuzzed") -> None:
    try:
        load_like_the_cli(text, stem)
    except SpecError as error:
        check_located(error)


@st.composite
def mutated_text(draw: st.DrawFn) -> tuple[str, str]:
    stem = draw(st.sampled_from(sorted(TEXTS)))
    lines = TEXTS[stem].splitlines(keepends=True)
    for _ in range(draw(st.integers(1, 4))):
        if not lines:
            break
        i = draw(st.integers(0, len(lines) - 1))
        kind = draw(st.sampled_from(["drop", "duplicate", "insert", "replace", "truncate", "indent"]))
        line = lines[i]
        if kind == "drop":
            del lines[i]
        elif kind == "duplicate":
            lines.insert(i, line)
        elif kind == "insert":
            at = draw(st.integers(0, len(line)))
            lines[i] = line[:at] + draw(TOKENS) + line[at:]
        elif kind == "replace":
            words = re.findall(r"[\w.-]+", line)
            if words:
                lines[i] = line.replace(draw(st.sampled_from(words)), draw(TOKENS | st.text(max_size=8)), 1)
        elif kind == "truncate":
            lines[i] = line[: draw(st.integers(0, len(line)))]
        else:
            lines[i] = draw(st.sampled_from(["", " ", "  ", "\t"])) + line.lstrip()
    return stem, "".join(lines)


PLAIN = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=12) | TOKENS,
    lambda children: (
        st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4)
    ),
    max_leaves=12,
)


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(node, dict):
        for key, value in node.items():
            out += _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            out += _paths(value, (*prefix, i))
    return out


def _replace(node: Any, path: tuple, value: Any) -> Any:
    if not path:
        return value
    head, rest = path[0], path[1:]
    if isinstance(node, dict):
        return {**node, head: _replace(node[head], rest, value)}
    copy = list(node)
    copy[head] = _replace(copy[head], rest, value)
    return copy


@st.composite
def mutated_tree(draw: st.DrawFn) -> tuple[str, str]:
    stem = draw(st.sampled_from(sorted(TEXTS)))
    data = yaml.safe_load(TEXTS[stem])
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(_paths(data)))
        if path and draw(st.booleans()) and isinstance(parent := _at(data, path[:-1]), dict):
            data = _replace(data, path[:-1], {k: v for k, v in parent.items() if k != path[-1]})
        else:
            data = _replace(data, path, draw(PLAIN))
    return stem, yaml.safe_dump(data, allow_unicode=True, sort_keys=False)


def _at(node: Any, path: tuple) -> Any:
    for part in path:
        node = node[part]
    return node


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_the_unmutated_files_load_clean(path: Path) -> None:
    assert isinstance(load_like_the_cli(path.read_text(), path.stem), Action)


@FUZZ
@given(mutated_text())
def test_text_mutations_give_a_model_or_a_located_error(case: tuple[str, str]) -> None:
    outcome(case[1], case[0])


@FUZZ
@given(mutated_tree())
def test_tree_mutations_give_a_model_or_a_located_error(case: tuple[str, str]) -> None:
    outcome(case[1], case[0])


@FUZZ
@given(st.text(max_size=300) | st.lists(TOKENS, max_size=40).map("".join))
def test_random_text_gives_a_model_or_a_located_error(text: str) -> None:
    outcome(text)


@FUZZ
@given(st.binary(max_size=300))
def test_random_bytes_give_a_model_or_a_located_error(data: bytes) -> None:
    outcome(data)
