"""``secrun batch``: randomised episodes on local processes and on a Dask cluster the test starts.

Records are plain and picklable, the table's counts add up, the JSONL has one whole line per episode,
the same seeds give the same outcomes on both engines, a fault makes its failure kind, an interrupted batch
keeps whole lines and exits 130, and bad options are one line, exit 2.
"""

from __future__ import annotations

import json
import pickle
import re
import shlex
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path

import pytest

from secrun.cli import main, options
from secrun.paths import ACTIONS, ROOT
from secrun.runs.action import run_files
from secrun.runs.batch import DASK_INSTALL, SUCCESS, Episode, LocalEngine, plan_batch, run_batch
from secrun.spec import Role, load_scene_file
from secrun.spec.layout import draw
from tests.support.cli import SECRUN

POKE = str(ACTIONS / "poke.yaml")
PUT_ON = str(ACTIONS / "put_on.yaml")
#: The first few seeds of poke, a short action (about 5 s of sim time, a fraction of a second of wall).
N, JOBS, SEED = 4, 2, 7


def _episodes(path: Path) -> list[dict[str, object]]:
    text = path.read_text()
    assert text.endswith("\n"), "the last line is cut off"
    return [json.loads(line) for line in text.splitlines()]


def _batch(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, dict, str]:
    code = main(["batch", *args, "--json"])
    out, err = capsys.readouterr()
    return code, json.loads(out) if out else {}, err


@pytest.fixture(scope="module")
def local_run(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[int, dict, Path, Path]]:
    folder = tmp_path_factory.mktemp("local")
    out, png = folder / "episodes.jsonl", folder / "success.png"
    args = ["batch", POKE, "--n", str(N), "--jobs", str(JOBS), "--seed", str(SEED), "--json"]
    done = subprocess.run(
        [SECRUN, *args, "--out", str(out), "--png", str(png)],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.stderr == "", done.stderr
    yield done.returncode, json.loads(done.stdout), out, png


def test_a_local_batch_counts_every_episode_once(local_run: tuple[int, dict, Path, Path]) -> None:
    code, result, out, png = local_run
    summary = result["summary"]
    assert code == 0 and summary["engine"] == "local" and summary["jobs"] == JOBS
    assert summary["episodes"] == N == sum(o["count"] for o in summary["outcomes"].values())
    assert summary["outcomes"][SUCCESS] == {"count": N, "percent": 100.0}
    assert summary["seeds"] == [SEED, SEED + N - 1]
    assert summary["median_sim_time"] > 1.0 and summary["real_time_factor"] > 0
    assert summary["episodes_per_second"] > 0
    assert [e["seed"] for e in result["episodes"]] == [SEED + k for k in range(N)]
    lines = _episodes(out)
    assert sorted(e["index"] for e in lines) == list(range(N)), "one line per episode"
    assert sorted(lines, key=lambda e: e["index"]) == result["episodes"]
    assert all(set(e["offsets"]) == {"obj1"} for e in lines), "poke randomises obj1's pose"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_episode_is_a_plain_record_of_the_run_its_seed_makes() -> None:
    tasks = plan_batch(POKE, n=1, seed=SEED)
    (episode,) = run_batch(tasks, LocalEngine(1)).episodes
    assert pickle.loads(pickle.dumps(episode)) == episode
    assert Episode.from_dict(json.loads(json.dumps(episode.as_dict()))).as_dict() == episode.as_dict()
    alone = run_files(POKE, seed=SEED)  # secrun poke.yaml --scene --seed 7
    assert (episode.outcome, episode.sim_time) == (SUCCESS, alone.sim_time)
    drawn, nominal = alone.world.built.placements[Role.OBJ1], draw(load_scene_file(tasks[0].scene), None)
    offset = (drawn.x - nominal[Role.OBJ1].x, drawn.y - nominal[Role.OBJ1].y)
    assert episode.offsets["obj1"] == pytest.approx(offset, abs=1e-12), "the offsets are the run's own draw"


@pytest.fixture(scope="module")
def cluster() -> Iterator[str]:
    """A Dask LocalCluster of two worker processes, started by the test, as an existing scheduler."""
    distributed = pytest.importorskip("distributed")
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", module=r"distributed(\.|$)")
        warnings.filterwarnings("ignore", category=ResourceWarning)
        with distributed.LocalCluster(
            n_workers=JOBS, threads_per_worker=1, processes=True, dashboard_address=None
        ) as local:
            yield local.scheduler_address


def _same(episode: dict) -> tuple:
    """What a seed decides: the outcome, where it ended, when, and the drawn poses."""
    return episode["seed"], episode["outcome"], episode["state"], episode["sim_time"], episode["offsets"]


def test_a_dask_cluster_runs_the_same_seeds_to_the_same_outcomes(
    cluster: str, local_run: tuple[int, dict, Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "dask.jsonl"
    args = [POKE, "--n", str(N), "--seed", str(SEED), "--engine", "dask", "--address", cluster]
    code, result, err = _batch([*args, "--out", str(out)], capsys)
    assert code == 0 and err == "", err
    assert result["summary"]["engine"] == "dask" and result["summary"]["jobs"] == JOBS
    assert len(_episodes(out)) == N
    assert [_same(e) for e in result["episodes"]] == [_same(e) for e in local_run[1]["episodes"]]


def test_without_an_address_the_dask_engine_starts_its_own_cluster(
    capsys: pytest.CaptureFixture[str],
) -> None:
    pytest.importorskip("distributed")
    code, result, err = _batch([POKE, "--n", "2", "--jobs", "2", "--engine", "dask"], capsys)
    assert code == 0 and err == "", err
    assert result["summary"]["outcomes"][SUCCESS]["count"] == 2


def test_a_fault_in_every_episode_is_its_failure_kind(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "knocked.jsonl"
    code, result, err = _batch(
        [PUT_ON, "--n", "2", "--inject", "knock@S3:role=obj2,after=1", "--out", str(out)], capsys
    )
    assert code == 1
    assert err == "secrun batch: put_on failed in 2 of 2 episodes (constant_violation 2)\n"
    assert result["summary"]["outcomes"] == {
        SUCCESS: {"count": 0, "percent": 0.0},
        "constant_violation": {"count": 2, "percent": 100.0},
    }
    assert all(e["state"] == "S3" and "bucket" in e["sentence"] for e in _episodes(out))


def test_the_table_names_each_outcome_with_its_share(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["batch", PUT_ON, "--n", "1", "--inject", "knock@S3:role=obj2,after=1"])
    out = capsys.readouterr().out
    assert code == 1
    for row in ("episodes", "success", "constant_violation", "real-time factor", "episodes per second"):
        assert re.search(rf"│ {row}\b", out), row
    assert re.search(r"│ constant_violation +│ +1 │ 100\.0 │", out), out


def test_an_interrupted_batch_keeps_the_episodes_done_as_whole_lines(tmp_path: Path) -> None:
    out = tmp_path / "episodes.jsonl"
    proc = subprocess.Popen(
        [SECRUN, "batch", PUT_ON, "--n", "200", "--jobs", "2", "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not (out.is_file() and out.stat().st_size):
        assert proc.poll() is None and time.monotonic() < deadline, "no episode was written"
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130 and stderr == "secrun: interrupted\n", stderr
    assert stdout == "", "no table for an interrupted batch"
    lines = _episodes(out)
    assert 1 <= len(lines) < 200 and len({e["index"] for e in lines}) == len(lines)


TOO_MANY = options.SEED_RANGE[1] - 1


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--n", "0"], "argument --n: 0 is out of range; give a number of episodes, 1 to 1000000"),
        (["--n", "2", "--jobs", "0"], "argument --jobs: 0 is out of range; give a whole number of processes"),
        (
            ["--n", "2", "--jobs", "65"],
            "argument --jobs: 65 is out of range; give a whole number of processes",
        ),
        (["--n", "x"], "argument --n: 'x' is not a whole number"),
        ([], "the following arguments are required: --n"),
        (["--n", "3", "--seed", str(TOO_MANY)], f"--seed {TOO_MANY} with --n 3 would run seeds up to"),
        (["--n", "2", "--address", "tcp://127.0.0.1:1"], "--address is the Dask scheduler's"),
        (["--n", "2", "--engine", "ray"], "argument --engine: invalid choice: 'ray'"),
        (["--n", "2", "--inject", "knok@S3"], "knok"),
        (["--n", "2", "--png", "success.jpg"], "success.jpg: cannot write '.jpg'; choose .png, .svg"),
        (["--n", "2", "--out", "/no/such/folder/e.jsonl"], "--out /no/such/folder/e.jsonl: the folder"),
        (["--n", "2", "--out", PUT_ON], "would overwrite the action file"),
    ],
)
def test_bad_options_are_one_line_exit_2(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["batch", PUT_ON, *args]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and message in err, err


def test_without_dask_the_dask_engine_says_how_to_install_it(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed now raises ImportError
    assert main(["batch", PUT_ON, "--n", "2", "--engine", "dask"]) == 2
    err = capsys.readouterr().err
    assert err == f"secrun: --engine dask needs Dask distributed: {DASK_INSTALL}\n"


def test_the_readme_batch_table_is_made_by_the_command_beside_it(tmp_path: Path) -> None:
    """The README's batch command runs as written (with fewer episodes), and its table is the one shown."""
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Batch runs") :]
    block = re.search(r"^```text\n(.*?)^```", section, flags=re.MULTILINE | re.DOTALL)
    assert block is not None
    command, *table = block.group(1).splitlines()
    argv = shlex.split(command)
    assert argv[:3] == ["secrun", "batch", "actions/put_on.yaml"]
    n = argv[argv.index("--n") + 1]
    assert re.search(rf"put_on: {n} randomised episodes", table[0]), table[0]
    argv[argv.index("--n") + 1] = "2"
    argv = [a if not a.endswith(".png") else str(tmp_path / Path(a).name) for a in argv]
    done = subprocess.run(
        [SECRUN, *argv[1:]], cwd=ROOT, capture_output=True, text=True, timeout=300, check=False
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "put_on: 2 randomised episodes" in done.stdout
    picture = next(a for a in shlex.split(command) if a.endswith(".png"))
    assert (ROOT / picture).is_file() and f"]({picture})" in section, "the README shows the picture made"


def test_a_shipped_action_runs_by_its_name_from_any_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    code, result, err = _batch(["poke", "--n", "1"], capsys)
    assert code == 0 and err == "" and result["summary"]["action"] == "poke"


def test_a_picture_of_a_scene_that_randomises_no_pose_is_refused_before_the_batch(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scene = (ACTIONS / "scenes" / "poke.yaml").read_text()
    fixed = tmp_path / "poke_fixed.yaml"
    fixed.write_text(scene[: scene.index("randomize:")])
    png = tmp_path / "success.png"
    assert main(["batch", POKE, "--scene", str(fixed), "--n", "1", "--png", str(png)]) == 2
    err = capsys.readouterr().err
    assert (
        err
        == f"secrun batch: error: --png {png}: the scene randomises no object's x or y: no range to draw\n"
    )
    assert not png.exists()


def test_a_batch_runs_a_task_each_episode_as_secrun_task_runs_its_seed(tmp_path: Path) -> None:
    # A task's episodes: the fault names its step, each episode ends in that step, and its record says
    # which step, the failure's rows and when the fault set in.
    out = tmp_path / "episodes.jsonl"
    args = ["batch", "cup_round_trip", "--n", "2", "--jobs", "2", "--retry", "0", "--out", str(out)]
    done = subprocess.run(
        [SECRUN, *args, "--inject", "take_down/slip@S3:after=0.2", "--json"],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert done.returncode == 1, done.stderr
    summary = json.loads(done.stdout)["summary"]
    assert summary["action"] == "cup_round_trip" and summary["episodes"] == 2
    episodes = _episodes(out)
    assert sorted(e["seed"] for e in episodes) == [0, 1]
    for episode in episodes:
        assert episode["outcome"] == "unexpected_change" and episode["step"] == 1 and episode["state"] == "S3"
        assert episode["rows"] and episode["onset"] > 0
        assert set(episode["offsets"]) == {"cup", "bucket"}, "a task's offsets are by object name"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--scene", PUT_ON], "is a task; its scene is in the task file"),
        (["--inject", "slip@S3"], "a task's fault names its step, STEP/FAULT"),
        (["--png", "success.png"], "the picture is of an action's scene"),
    ],
)
def test_a_task_batch_refuses_what_a_task_cannot_take(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["batch", "cup_round_trip", "--n", "2", *args]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and message in err, err
