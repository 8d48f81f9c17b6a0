"""Seed 000's action encoder: at each event of a chain, d1 objects, d2 relative pose, d3 the DMP of the
tool's movement since the previous event, d4 the wrench; an action file gives d1 alone."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from secrun.exceptions import ChainError, SpecError, TraceFormatError
from secrun.paths import ACTIONS
from secrun.sec import Pair, observe
from secrun.sec.encoder import Descriptors, Snapshot, encode, encode_action, encode_file, encode_trace
from secrun.sec.observed import Observed
from secrun.sec.trajectory import SAME_TRAJECTORY
from tests.support.traces import ShippedTrace

KNIFE_DOWN = (0.0, 0.0, 1.0, 0.0)
CUCUMBER = (0.55, 0.0, 0.02, 1.0, 0.0, 0.0, 0.0)
BINDINGS = {"tool": "knife", "obj1": "cucumber", "place": "table"}


def _snapshots() -> list[Snapshot]:
    """A knife lowered onto a cucumber in 1 s, sawing 1 s, lifted in 1 s; 20 Hz."""
    shots = []
    for t in np.round(np.arange(0.0, 3.0 + 1e-9, 0.05), 6):
        height = 0.15 - 0.07 * min(t, 1.0) + 0.07 * max(t - 2.0, 0.0)
        x = 0.55 + (0.015 * np.sin(2 * np.pi * 2 * (t - 1.0)) if 1.0 <= t <= 2.0 else 0.0)
        touching = 1.0 <= t < 2.05
        knife = (x, 0.0, height, *KNIFE_DOWN)
        relations = {
            Pair("knife", "cucumber"): "T" if touching else "N",
            Pair("cucumber", "table"): "T",
            Pair("knife", "table"): "N",
        }
        wrench = (0.0, 0.0, -8.0 if touching else -1.2, 0.0, 0.0, 0.0)
        shots.append(Snapshot(float(t), relations, {"knife": knife, "cucumber": CUCUMBER}, knife, wrench))
    return shots


def test_a_run_is_encoded_at_each_event_of_its_chain() -> None:
    shots = _snapshots()
    seen = observe((s.time, s.relations) for s in shots)
    roles = Observed(seen.sec.relabelled({name: role for role, name in BINDINGS.items()}), seen.times)
    encoding = encode(roles, shots, bindings=BINDINGS, source="made up")
    assert encoding.times == (0.0, 1.0, 2.05)
    assert [str(e.event) for e in encoding.events] == ["tool-obj1 NT at column 2", "tool-obj1 TN at column 3"]
    touch, release = (e.descriptors for e in encoding.events)
    # d1: by role and by name.
    assert touch.roles == ("tool", "obj1") and touch.objects == ("knife", "cucumber")
    # d2: the cucumber 6 cm below the knife's edge, in the knife's frame (edge down: z flipped, x flipped).
    assert touch.pose is not None
    assert touch.pose[:3] == pytest.approx((0.0, 0.0, 0.06), abs=1e-9)
    assert np.linalg.norm(touch.pose[3:]) == pytest.approx(np.pi)
    # d3: the movement since the previous event, from its time to the event's.
    assert touch.trajectory is not None and release.trajectory is not None
    assert touch.trajectory.duration == pytest.approx(1.0) and release.trajectory.duration == pytest.approx(
        1.05
    )
    assert touch.trajectory.cosine(release.trajectory) < 0.5
    # d4: the wrench at the event.
    assert touch.wrench == (0.0, 0.0, -8.0, 0.0, 0.0, 0.0)
    assert release.wrench == (0.0, 0.0, -1.2, 0.0, 0.0, 0.0)
    # The chain keeps what it asserts: the rows that never change (by role) too.
    assert encoding.sec.row("tool-obj1") == "NTN" and encoding.sec.row("obj1-place") == "TTT"
    assert encoding.sec.row("tool-place") == "NNN"


def test_a_run_needs_snapshots() -> None:
    observed = observe([(0.0, {"a-b": "N"})])
    with pytest.raises(ChainError, match="snapshots"):
        encode(observed, [])


def test_an_action_file_gives_d1_alone_by_role() -> None:
    encoding = encode_action(ACTIONS / "chop.yaml")
    assert encoding.name == "chop" and encoding.times is None
    assert [str(e.event) for e in encoding.events] == [
        "tool-obj1 NT at column 2",
        "tool-obj1 TN at column 3",
        "tool-obj1 NT at column 4",
        "tool-obj1 TN at column 5",
    ]
    assert {e.descriptors for e in encoding.events} == {Descriptors(("tool", "obj1"))}
    # What the file asserts: its variable and constant rows, not its dont_care ones.
    assert [str(p) for p in encoding.sec.pairs] == ["tool-obj1", "obj1-place"]


def test_a_file_is_read_as_an_action_or_as_a_trace(tmp_path: Path) -> None:
    assert encode_file(ACTIONS / "cut.yaml").name == "cut"
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [\n")
    with pytest.raises(SpecError):
        encode_file(bad)
    old = tmp_path / "old.jsonl"
    old.write_text('{"event": "start", "t": 0.0}\n')
    with pytest.raises(TraceFormatError, match="old-trace"):
        encode_file(old)
    binary = tmp_path / "noise.dat"
    binary.write_bytes(bytes(range(128, 256)))
    with pytest.raises(TraceFormatError, match="not-a-trace"):
        encode_file(binary)


# --- from MuJoCo runs ------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def runs(shipped_trace: ShippedTrace) -> dict[str, Path]:
    return {"cut": shipped_trace("cut"), "cut again": shipped_trace("cut", 3), "chop": shipped_trace("chop")}


def test_a_traced_run_is_encoded_with_all_four_descriptors(runs: dict[str, Path]) -> None:
    encoding = encode_trace(runs["chop"])
    assert encoding.name == "chop"
    assert encoding.sec.row("tool-obj1") == "NTNTN"
    for encoded in encoding.events:
        d = encoded.descriptors
        assert d.roles == ("tool", "obj1") and d.objects == ("cleaver", "carrot")
        assert d.pose is not None and d.trajectory is not None and d.wrench is not None
        # The cleaver's edge rests on the carrot: a few centimetres apart, straight below.
        assert 0.03 < np.linalg.norm(d.pose[:3]) < 0.12


def test_a_real_sawing_stroke_is_not_a_real_chop(runs: dict[str, Path]) -> None:
    cut, again, chop = (encode_trace(runs[n]) for n in ("cut", "cut again", "chop"))
    sawing = cut.events[1].descriptors.trajectory  # from the knife's touch to its lift: the sawing
    strike = chop.events[1].descriptors.trajectory  # from the cleaver's touch to its lift: the strike
    assert sawing is not None and strike is not None
    assert sawing.cosine(strike) < 0.5  # measured 0.11
    # The same action in a randomised variant of its scene saws the same way.
    redone = again.events[1].descriptors.trajectory
    assert redone is not None and sawing.cosine(redone) >= SAME_TRAJECTORY  # measured 0.999
