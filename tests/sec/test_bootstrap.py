"""Structural bootstrapping (seed 000 Algorithm 1): the library memory accommodates what is new and
assimilates what is type-similar, keeping only the descriptors it lacks; `secrun learn` on the command line.

The worked example of docs/sec.md §5: cut learnt first, chop assimilated into it, stir accommodated."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from secrun.cli import main
from secrun.paths import ACTIONS
from secrun.sec.encoder import Encoding, encode_action, encode_trace
from secrun.sec.memory import INDEX, LibraryError, Memory
from tests.support.traces import ShippedTrace

CUT, CHOP, STIR = (ACTIONS / f"{name}.yaml" for name in ("cut", "chop", "stir"))


def _load(path: Path) -> dict:
    return json.loads(path.read_text())


def test_cut_then_chop_is_assimilated_and_stir_accommodated(tmp_path: Path) -> None:
    memory = Memory(tmp_path / "library")
    cut, chop, stir = (memory.learn(encode_action(p)) for p in (CUT, CHOP, STIR))

    assert cut.accommodated and cut.model == "cut" and cut.best is None
    assert not chop.accommodated and chop.model == "cut" and chop.similarity is not None
    assert chop.similarity >= 65.0  # 87.5 %: chop's events are cut's, twice
    assert stir.accommodated and stir.model == "stir" and stir.best == "cut"
    assert (
        stir.similarity is not None and stir.similarity < 65.0
    )  # 25 %: the liquid in the bowl is no cucumber
    # An action file has d1 alone, by role, and chop's roles are cut's: nothing new to keep.
    assert chop.added == dict.fromkeys(("objects", "pose", "trajectory", "wrench"), 0)

    folder = tmp_path / "library"
    assert sorted(p.name for p in folder.iterdir()) == ["cut.json", INDEX, "stir.json"]
    assert chop.files == (folder / "cut.json", folder / INDEX)
    index = _load(folder / INDEX)
    assert [(m["model"], m["file"], m["sources"]) for m in index["models"]] == [
        ("cut", "cut.json", [str(CUT), str(CHOP)]),
        ("stir", "stir.json", [str(STIR)]),
    ]
    model = _load(folder / "cut.json")
    assert model["chain"] == {"tool-obj1": "N T N", "obj1-place": "T T T"}
    assert [(e["pair"], e["column"], e["transition"]) for e in model["events"]] == [
        ("tool-obj1", 2, "NT"),
        ("tool-obj1", 3, "TN"),
    ]
    assert model["events"][0]["objects"] == [
        {"source": str(CUT), "value": {"roles": ["tool", "obj1"], "objects": None}}
    ]


def test_the_memory_reads_back_what_it_wrote_and_goes_on_learning(tmp_path: Path) -> None:
    first = Memory(tmp_path)
    for path in (CUT, STIR):
        first.learn(encode_action(path))
    again = Memory(tmp_path)
    assert [(m.name, m.sec, m.sources) for m in again.models] == [
        (m.name, m.sec, m.sources) for m in first.models
    ]
    learned = again.learn(encode_action(CHOP))
    assert (learned.accommodated, learned.model) == (False, "cut")
    assert Memory(tmp_path).models[0].sources == [str(CUT), str(CHOP)]


def test_a_new_model_never_takes_a_name_already_there(tmp_path: Path) -> None:
    memory = Memory(tmp_path)
    memory.learn(encode_action(CUT))
    stir = encode_action(STIR)
    renamed = memory.learn(Encoding(stir.sec.named("cut"), stir.events, None, "stir named cut"))
    assert renamed.accommodated and renamed.model == "cut-2"
    assert (tmp_path / "cut-2.json").is_file()


def test_the_threshold_decides(tmp_path: Path) -> None:
    memory = Memory(tmp_path, type_similar=90.0)
    memory.learn(encode_action(CUT))
    chop = memory.learn(encode_action(CHOP))
    assert chop.accommodated and chop.model == "chop" and chop.best == "cut"


def test_events_the_model_lacks_are_kept_aside(tmp_path: Path) -> None:
    memory = Memory(tmp_path, type_similar=0.0)  # everything is type-similar to the first model
    memory.learn(encode_action(CUT))
    put_on = memory.learn(encode_action(ACTIONS / "put_on.yaml"))
    assert not put_on.accommodated
    # put_on's grasp and release are cut's touch and lift; its cup never meets a cucumber's row.
    extra = _load(tmp_path / "cut.json")["extra"]
    assert [(e["pair"], e["column"], e["transition"]) for e in extra] == [
        ("obj1-place", 3, "TN"),
        ("obj1-obj2", 4, "NT"),
    ]


def test_a_model_file_that_lacks_its_chain_is_refused(tmp_path: Path) -> None:
    Memory(tmp_path).learn(encode_action(CUT))
    model = _load(tmp_path / "cut.json")
    del model["chain"]
    (tmp_path / "cut.json").write_text(json.dumps(model))
    with pytest.raises(LibraryError, match=r"cut.json: not a model of the library memory \('chain'\)"):
        Memory(tmp_path)


@pytest.mark.parametrize(
    ("content", "match"),
    [
        ("not json", "not JSON"),
        ('{"format": "secrun-library", "version": 99}', "version 1"),
        ('{"format": "secrun-library", "version": 1, "models": [{"file": "gone.json"}]}', "gone.json"),
    ],
)
def test_a_folder_that_is_not_a_library_memory_is_refused(tmp_path: Path, content: str, match: str) -> None:
    (tmp_path / INDEX).write_text(content)
    with pytest.raises(LibraryError, match=match):
        Memory(tmp_path)


# --- from MuJoCo runs: descriptors that differ are kept ---------------------------------------------------


@pytest.fixture(scope="module")
def traces(shipped_trace: ShippedTrace) -> dict[str, Path]:
    return {name: shipped_trace(name) for name in ("cut", "chop", "stir")}


def test_traced_runs_cut_then_chop_then_stir(traces: dict[str, Path], tmp_path: Path) -> None:
    memory = Memory(tmp_path)
    cut, chop, stir = (memory.learn(encode_trace(traces[n])) for n in ("cut", "chop", "stir"))
    assert cut.accommodated and stir.accommodated and stir.model == "stir"
    assert stir.similarity is not None and stir.similarity < 65.0
    assert not chop.accommodated and chop.model == "cut"
    assert chop.similarity is not None and chop.similarity >= 65.0
    assert chop.added["objects"] == 2  # the cleaver and the carrot, at both of cut's events
    # The edge rests on the vegetable alike, and the wrist feels the same within 2 N.
    assert chop.added["pose"] == chop.added["wrench"] == 0
    release = next(e for e in memory.models[0].events if e.transition == "TN")
    # Seed 000's example: at the release, the sawing and the strike are both kept (chop's second strike is
    # its first again); the names too.
    assert [v.source for v in release.variants["trajectory"]] == [str(traces["cut"]), str(traces["chop"])]
    assert [v.value["objects"] for v in release.variants["objects"]] == [
        ["knife", "cucumber"],
        ["cleaver", "carrot"],
    ]
    # Learning the same run again keeps nothing more.
    again = memory.learn(encode_trace(traces["chop"]))
    assert not again.accommodated and sum(again.added.values()) == 0
    # The action files say nothing their runs have not said already.
    for path in (CUT, CHOP):
        learned = memory.learn(encode_action(path))
        assert (learned.model, sum(learned.added.values())) == ("cut", 0)
    written = _load(tmp_path / "cut.json")
    weights = written["events"][1]["trajectory"][0]["value"]["weights"]
    assert len(weights) == 6 and all(len(row) == 15 for row in weights)


# --- secrun learn ----------------------------------------------------------------------------------------


def test_secrun_learn_prints_what_it_did_with_each_input(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    library = tmp_path / "lib"
    assert main(["learn", str(CUT), str(CHOP), str(STIR), "--library", str(library)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines == [
        f"{CUT}: accommodated as cut (the library was empty); "
        f"wrote {library / 'cut.json'}, {library / INDEX}",
        f"{CHOP}: assimilated into cut (87.5 % >= 65 %); no new descriptors; "
        f"wrote {library / 'cut.json'}, {library / INDEX}",
        f"{STIR}: accommodated as stir (most similar: cut, 25.0 % < 65 %); "
        f"wrote {library / 'stir.json'}, {library / INDEX}",
    ]


def test_secrun_learn_reads_every_input_before_it_writes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    old = tmp_path / "old.jsonl"
    old.write_text('{"event": "start", "t": 0.0, "action": "cut"}\n')
    library = tmp_path / "lib"
    assert main(["learn", str(CUT), str(old), "--library", str(library)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"secrun: {old}:1:1: old-trace: ") and "\n" not in err
    assert not library.exists()


@pytest.mark.parametrize(
    ("make", "expected"),
    [
        (lambda d: d / "missing.yaml", "secrun learn: error: {p}: no such file"),
        (lambda d: d, "secrun learn: error: {p}: a folder, not a file"),
        (lambda d: _write(d / "notes.txt", "just some words\n"), "secrun: {p}:1:1: not-a-trace: "),
        (lambda d: _write(d / "noise.jsonl", b"\xff\xfe\x00"), "secrun: {p}:1:1: not-a-trace: "),
        (lambda d: _write(d / "empty.jsonl", ""), "secrun: {p}:1:1: old-trace: "),
        (lambda d: _write(d / "bad.yaml", "name: [\n"), "secrun: {p}:"),
    ],
    ids=["missing", "folder", "neither", "binary", "empty", "bad-action"],
)
def test_secrun_learn_refuses_bad_input_with_one_located_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], make, expected: str
) -> None:
    path = make(tmp_path)
    assert main(["learn", str(path), "--library", str(tmp_path / "lib")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(expected.format(p=path)), err
    assert len(err.splitlines()) == 1


def test_secrun_learn_refuses_a_folder_that_is_no_library(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / INDEX).write_text("[]")
    assert main(["learn", str(CUT), "--library", str(tmp_path)]) == 2
    assert "not a library memory file" in capsys.readouterr().err


def test_the_library_folder_is_made_only_where_a_folder_exists(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    deep = tmp_path / "no" / "such" / "lib"
    assert main(["learn", str(CUT), "--library", str(deep)]) == 2
    assert capsys.readouterr().err.strip() == (
        f"secrun: {deep}: cannot make the library memory's folder: its folder does not exist"
    )
    assert not (tmp_path / "no").exists()
    afile = _write(tmp_path / "lib", "")
    assert main(["learn", str(CUT), "--library", str(afile)]) == 2
    assert capsys.readouterr().err.strip() == f"secrun: {afile}: a file, not a library memory's folder"


@pytest.mark.parametrize("value", ["abc", "101", "-1"])
def test_secrun_learn_takes_a_percentage_for_the_threshold(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], value: str
) -> None:
    assert main(["learn", str(CUT), "--type-similar", value, "--library", str(tmp_path)]) == 2
    assert "percentage" in capsys.readouterr().err


def _write(path: Path, content: str | bytes) -> Path:
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    return path
