"""Bad input, every command (issue 18): one line on stderr, exit 2, no traceback, and no
file created, changed or left behind.

The cases are a table: each names a command line (``{name}`` stands for a file of the
``work`` folder below) and words its one-line error must contain.  Groups: what used to
end in a traceback, what used to be accepted silently, outputs that cannot be written or
already exist (caught before the work starts), markup and control characters, usage
errors, interrupts.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.planning import robot as R
from tgg_cli.recording import RecordingWriter
from tgg_cli.recording.synthetic import make_tum_folder, synthetic_frame
from tgg_cli.recording.types import WorldObject
from tgg_cli.scene import Intrinsics, camera_pose, default_intrinsics

runner = CliRunner()
W, H = 32, 24
SEED = 0


# --- the inputs, built once ---------------------------------------------------------------


def _recording(
    path: Path,
    *,
    odd_frame: int | None = None,
    depth_of_other_size: bool = False,
    world: list[WorldObject] | None = None,
    intrinsics: Intrinsics | None = None,
    text: str = "the green fruit is mine",
) -> Path:
    rng = np.random.default_rng(SEED)
    with RecordingWriter(path) as w:
        w.write_calibration(0.0, intrinsics or default_intrinsics(W, H))
        w.write_transform(0.0, camera_pose())
        w.write_world_model(
            0.0,
            world or [WorldObject("o1", "fruit", "green", "small", (0.8, 0.1, -0.12), (0.06,) * 3)],
        )
        for i in range(6):
            c, d = synthetic_frame(i, *((16, 12) if i == odd_frame else (W, H)), 6, rng)
            if depth_of_other_size and i == 2:
                w.write_frame(i / 15.0, c, None)
                w.write_frame(i / 15.0, None, synthetic_frame(i, 16, 12, 6, rng)[1])
            else:
                w.write_frame(i / 15.0, c, d)
        w.write_utterance(0.1, text, "alice")
    return path


def _corrupt_frame_index(src: Path, dst: Path) -> Path:
    """A copy of ``src`` whose first colour message-index entry is a minute late."""
    from mcap.reader import SeekingReader

    with open(src, "rb") as f:
        summary = SeekingReader(f).get_summary()
    colour = next(c for c, ch in summary.channels.items() if ch.topic == "/camera/color")
    offset = summary.chunk_indexes[0].message_index_offsets[colour] + 15
    data = bytearray(src.read_bytes())
    (t,) = struct.unpack_from("<Q", data, offset)
    struct.pack_into("<Q", data, offset, t + 60_000_000_000)
    dst.write_bytes(bytes(data))
    return dst


def _plan(**change) -> dict:
    """A well-formed PLAN.json with a trajectory (nothing is planned when it is read)."""
    names = [*R.arm_joint_names("left"), R.finger_joint("left")]
    times = np.linspace(0.0, 2.0, 11)
    doc = {
        "action": "pick-up",
        "arm": "left",
        "joint_names": names,
        "targets": [
            {"id": "o1", "class": "box", "position": [0.72, 0.12, -0.09], "size": [0.06, 0.1, 0.12]}
        ],
        "objects": [],
        "times": times.tolist(),
        "q": np.zeros((11, 8)).tolist(),
        "events": [{"t": 1.0, "gripper": "close", "target": "o1", "arm": "left"}],
    }
    doc.update(change)
    return doc


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    """The folder every case runs in, with one file or folder per kind of bad input."""
    d = tmp_path_factory.mktemp("work")
    rec = _recording(d / "rec.mcap")
    _recording(d / "odd.mcap", odd_frame=3)
    _recording(d / "depthsize.mcap", depth_of_other_size=True)
    _recording(
        d / "nanworld.mcap",
        world=[WorldObject("o1", "cup", None, None, (float("nan"), 0.0, 0.0), (0.06,) * 3)],
    )
    _recording(d / "nancalib.mcap", intrinsics=Intrinsics(float("nan"), 27.0, 16.0, 12.0, W, H))
    _recording(d / "[red]x.mcap")
    (d / "trunc.mcap").write_bytes(rec.read_bytes()[:1000])
    _corrupt_frame_index(rec, d / "badindex.mcap")
    make_tum_folder(d / "tum", n_frames=3, width=W, height=H, seed=SEED)
    nolist = make_tum_folder(d / "rgbd_dataset_freiburg1_nolist", n_frames=2, width=W, height=H)
    (nolist / "rgb.txt").unlink()
    imgs = make_tum_folder(d / "imgs", n_frames=3, width=W, height=H)
    for f in ("rgb.txt", "depth.txt"):
        (imgs / f).unlink()
    sorted((imgs / "rgb").iterdir())[1].write_bytes(b"")  # a 0-byte PNG
    (d / "dir").mkdir()
    (d / "afile").write_text("not a folder\n")
    files = {
        "objs_nan.json": '[{"id": "a", "position": [NaN, 0, 0]}]',
        "objs_extent.json": '[{"id": "a", "position": [0.7, 0, 0], "extent": [-0.1, 0.1, 0.1]}]',
        "objs_noid.json": '[{"id": " ", "position": [0.7, 0, 0]}]',
        "cam_nan.yaml": "image_width: 32\nimage_height: 24\n"
        "camera_matrix: {data: [.nan, 0, 16, 0, 27, 12, 0, 0, 1]}\n",
        "talk_late.jsonl": '{"t": 1e300, "text": "pick it up"}\n',
        "talk_1e10.jsonl": '{"t": 1e10, "text": "pick it up"}\n',
        "talk_surrogate.jsonl": '{"t": 0.05, "text": "pick up \\ud800 it"}\n',
        "K_deep.json": "[" * 100_000 + "]" * 100_000,
        "K_nofacts.json": '{"schema_version": 1}',
        "K_v2.json": '{"schema_version": 2, "facts": {}}',
        "K_belief.json": '{"schema_version": 1, "facts": {"Mine": {"o1": 1.5}}}',
        "K_nan.json": '{"schema_version": 1, "facts": {"Mine": {"o1": NaN}}}',
        "plan.json": json.dumps(_plan()),
        "plan_nan.json": json.dumps(
            _plan(targets=[{"id": "o1", "position": [float("nan"), 0, 0]}])
        ),
        "plan_events.json": json.dumps(_plan(events=[3, {"t": "soon"}])),
        "plan_hour.json": json.dumps(_plan(times=np.linspace(0.0, 3600.0, 11).tolist())),
        "plan_dest.json": json.dumps(_plan(action="place", destination=[0.7, "inf", 0])),
    }
    for name, text in files.items():
        (d / name).write_text(text)
    (d / "binary.json").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    plans = d / "plans"
    plans.mkdir()
    (plans / "PLAN_000_0001.00.json").write_text("{}\n")
    for name in ("old.mcap", "old.rrd", "old.mp4", "old.json", "old.png", "old.yaml"):
        (d / name).write_text("an earlier output\n")
    return d


@pytest.fixture(scope="module")
def unwritable(tmp_path_factory) -> Path:
    """A folder nothing can be written in (a read-only folder; as root, /sys)."""
    d = tmp_path_factory.mktemp("readonly")
    d.chmod(0o555)
    try:
        (d / "probe").touch()
    except OSError:
        return d
    (d / "probe").unlink()
    d.chmod(0o755)
    if Path("/sys").is_dir() and _cannot_write("/sys"):  # root writes anywhere but there
        return Path("/sys")
    pytest.skip("no folder here that this user cannot write")


def _cannot_write(folder: str) -> bool:
    try:
        Path(folder, ".tgg-test-probe").touch()
    except OSError:
        return True
    Path(folder, ".tgg-test-probe").unlink()
    return False


def _snapshot(folder: Path) -> dict[str, tuple[int, int] | None]:
    """Every path below ``folder``: a file's size and mtime, None for a folder."""
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        if p.is_file()
        else None
        for p in sorted(folder.rglob("*"))
    }


def _invoke(argv: list[str], paths: dict[str, Path]):
    return runner.invoke(app, [a.format(**{k: str(v) for k, v in paths.items()}) for a in argv])


def _assert_one_line_error(r, says: tuple[str, ...], *, after_warnings: bool = False) -> str:
    """Exit 2, no traceback, nothing on stdout, one line ``error: ...`` on stderr holding
    every word of ``says`` (``after_warnings``: warnings of the work done before it)."""
    out = r.stdout + r.stderr
    assert "Traceback" not in out, out
    assert r.exception is None or isinstance(r.exception, SystemExit), repr(r.exception)
    assert r.exit_code == 2, out
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    if after_warnings:
        assert all(ln.startswith("warning: ") for ln in lines[:-1]), r.stderr
        lines = lines[-1:]
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("error: "), lines
    for word in says:
        assert word in lines[0], (word, lines[0])
    assert r.stdout == "", r.stdout
    return lines[0]


# --- 1. what used to end in a traceback ----------------------------------------------------

TRACEBACKS = [
    (
        "ingest --objects DIR",
        ["ingest", "{tum}", "-o", "o.mcap", "--objects", "dir"],
        ("dir", "is a folder"),
    ),
    (
        "ingest --intrinsics DIR",
        ["ingest", "{tum}", "-o", "o.mcap", "--intrinsics", "dir"],
        ("dir", "is a folder"),
    ),
    (
        "ingest --utterances DIR",
        ["ingest", "{tum}", "-o", "o.mcap", "-u", "dir"],
        ("dir", "is a folder"),
    ),
    (
        "ingest --camera-pose DIR",
        ["ingest", "{tum}", "-o", "o.mcap", "--camera-pose", "dir"],
        ("dir", "is a folder"),
    ),
    (
        "ingest 0-byte PNG",
        ["ingest", "imgs", "-o", "o.mcap", "--fps", "10", "--intrinsics", "30,30,16,12"],
        ("0 bytes",),
    ),
    (
        "ingest --say 1e10",
        ["ingest", "{tum}", "-o", "o.mcap", "--say", "1e10:pick it up"],
        ("--say", "1e+10"),
    ),
    (
        "ingest --say 1e300",
        ["ingest", "{tum}", "-o", "o.mcap", "--say", "1e300:pick it up"],
        ("--say", "1e+300"),
    ),
    (
        "ingest JSONL t=1e300",
        ["ingest", "{tum}", "-o", "o.mcap", "-u", "talk_late.jsonl"],
        ("talk_late.jsonl:1", "1e+300"),
    ),
    (
        "ingest JSONL t=1e10",
        ["ingest", "{tum}", "-o", "o.mcap", "-u", "talk_1e10.jsonl"],
        ("talk_1e10.jsonl:1", "1e+10"),
    ),
    (
        "ingest JSONL lone surrogate",
        ["ingest", "{tum}", "-o", "o.mcap", "-u", "talk_surrogate.jsonl"],
        ("talk_surrogate.jsonl:1", "surrogate"),
    ),
    (
        "corpus build --spec REC.mcap",
        ["corpus", "build", "--spec", "rec.mcap", "-o", "c"],
        ("rec.mcap", "not UTF-8"),
    ),
    (
        "corpus build --write-spec DIR",
        ["corpus", "build", "--write-spec", "dir"],
        ("dir", "is a folder"),
    ),
    (
        "ground --state DEEP.json",
        ["ground", "rec.mcap", "--state", "K_deep.json"],
        ("K_deep.json", "nested too deeply"),
    ),
    ("ground --state DIR", ["ground", "rec.mcap", "--state", "dir"], ("dir", "is a folder")),
    (
        "ground --state under a file",
        ["ground", "rec.mcap", "--state", "afile/K.json"],
        ("afile/K.json", "is a file"),
    ),
    ("simulate NaN position", ["simulate", "plan_nan.json"], ("plan_nan.json", "finite")),
    (
        "simulate malformed events",
        ["simulate", "plan_events.json"],
        ("plan_events.json", "event 0"),
    ),
    ("simulate DIR", ["simulate", "dir"], ("dir", "is a folder")),
    ("simulate binary file", ["simulate", "binary.json"], ("binary.json", "not UTF-8")),
    ("parse '[/]'", ["parse", "[/]"], ("[/]",)),
    ("info truncated", ["info", "trunc.mcap"], ("trunc.mcap", "truncated")),
    ("info DIR", ["info", "dir"], ("dir", "folder")),
    ("ground truncated", ["ground", "trunc.mcap"], ("trunc.mcap", "truncated")),
    ("detect truncated", ["detect", "trunc.mcap"], ("trunc.mcap", "truncated")),
    ("simulate truncated", ["simulate", "trunc.mcap"], ("trunc.mcap", "truncated")),
    ("corpus check DIR without index", ["corpus", "check", "dir"], ("dir", "index.json")),
    (
        "eval corpus DIR without index",
        ["eval", "corpus", "dir", "--no-build"],
        ("dir", "no corpus"),
    ),
    ("train tracker DIR without index", ["train", "tracker", "dir", "-o", "t.json"], ("dir",)),
    ("train dcg DIR without data", ["train", "dcg", "dir", "-o", "d.json"], ("dir",)),
]

# --- 2. what used to be accepted silently ----------------------------------------------------

SILENT = [
    (
        "detect a 16x12 frame in a 32x24 recording",
        ["detect", "odd.mcap", "--json"],
        ("odd.mcap", "frame 3", "16x12", "32x24"),
    ),
    (
        "detect depth of another size than colour",
        ["detect", "depthsize.mcap", "--json"],
        ("depthsize.mcap", "frame 2", "depth image is 16x12"),
    ),
    (
        "info with a corrupt message index",
        ["info", "badindex.mcap"],
        ("badindex.mcap", "corrupt message index"),
    ),
    (
        "ingest TUM folder without rgb.txt",
        ["ingest", "rgbd_dataset_freiburg1_nolist", "-o", "o.mcap"],
        ("rgbd_dataset_freiburg1_nolist", "rgb.txt"),
    ),
    ("ingest --fps inf", ["ingest", "imgs", "-o", "o.mcap", "--fps", "inf"], ("--fps", "inf")),
    ("ingest --fps nan", ["ingest", "imgs", "-o", "o.mcap", "--fps", "nan"], ("--fps", "nan")),
    (
        "ingest --depth-scale inf",
        ["ingest", "{tum}", "-o", "o.mcap", "--depth-scale", "inf"],
        ("--depth-scale",),
    ),
    (
        "ingest NaN intrinsics",
        ["ingest", "{tum}", "-o", "o.mcap", "--intrinsics", "nan,30,16,12"],
        ("--intrinsics", "finite"),
    ),
    (
        "ingest infinite intrinsics",
        ["ingest", "{tum}", "-o", "o.mcap", "--intrinsics", "30,30,inf,12"],
        ("--intrinsics", "finite"),
    ),
    (
        "ingest NaN intrinsics YAML",
        ["ingest", "{tum}", "-o", "o.mcap", "--intrinsics", "cam_nan.yaml"],
        ("cam_nan.yaml", "finite"),
    ),
    (
        "ingest NaN camera pose",
        ["ingest", "{tum}", "-o", "o.mcap", "--camera-pose", ",".join(["nan"] + ["0"] * 15)],
        ("--camera-pose",),
    ),
    (
        "ingest NaN object position",
        ["ingest", "{tum}", "-o", "o.mcap", "--objects", "objs_nan.json"],
        ("objs_nan.json", "position", "finite"),
    ),
    (
        "ingest negative extent",
        ["ingest", "{tum}", "-o", "o.mcap", "--objects", "objs_extent.json"],
        ("objs_extent.json", "extent"),
    ),
    (
        "ingest object without id",
        ["ingest", "{tum}", "-o", "o.mcap", "--objects", "objs_noid.json"],
        ("objs_noid.json", "id"),
    ),
    (
        "ground K.json without facts",
        ["ground", "rec.mcap", "--state", "K_nofacts.json"],
        ("K_nofacts.json", "facts"),
    ),
    (
        "ground K.json of another version",
        ["ground", "rec.mcap", "--state", "K_v2.json"],
        ("K_v2.json", "schema_version"),
    ),
    (
        "ground K.json belief 1.5",
        ["ground", "rec.mcap", "--state", "K_belief.json"],
        ("K_belief.json", "[0, 1]"),
    ),
    ("ground K.json NaN belief", ["ground", "rec.mcap", "--state", "K_nan.json"], ("K_nan.json",)),
    ("ground NaN world object", ["ground", "nanworld.mcap"], ("nanworld.mcap", "world model")),
    ("detect NaN intrinsics", ["detect", "nancalib.mcap"], ("nancalib.mcap", "calibration")),
    (
        "simulate an hour-long plan",
        ["simulate", "plan_hour.json"],
        ("plan_hour.json", "at most 120 s"),
    ),
    (
        "simulate an infinite destination",
        ["simulate", "plan_dest.json"],
        ("plan_dest.json", "destination"),
    ),
]

# --- 3. outputs: a folder that cannot be written (before the work starts), existing files ---

OUTPUTS = [
    ("ingest -o", ["ingest", "{tum}", "-o", "{out}.mcap"], "old.mcap"),
    ("detect --cache -o", ["detect", "rec.mcap", "--cache", "-o", "{out}.mcap"], "old.mcap"),
    ("ground --rrd", ["ground", "rec.mcap", "--rrd", "{out}.rrd"], "old.rrd"),
    ("simulate --rrd", ["simulate", "plan.json", "--rrd", "{out}.rrd"], "old.rrd"),
    ("simulate --video", ["simulate", "plan.json", "--video", "{out}.mp4"], "old.mp4"),
    ("corpus build --write-spec", ["corpus", "build", "--write-spec", "{out}.json"], "old.json"),
    ("train detector -o", ["train", "detector", "dir", "-o", "{out}.json"], "old.json"),
    ("train tracker -o", ["train", "tracker", "dir", "-o", "{out}.json"], "old.json"),
    ("train dcg -o", ["train", "dcg", "dir", "-o", "{out}.json"], "old.json"),
    ("eval corpus --rrd", ["eval", "corpus", "dir", "--rrd", "{out}.rrd"], "old.rrd"),
    ("bench scaling --plot", ["bench", "scaling", "--plot", "{out}.png"], "old.png"),
]
ONLY_UNWRITABLE = [
    ("ground --state", ["ground", "rec.mcap", "--state", "{out}.json"]),
    ("ground --plans", ["ground", "rec.mcap", "--plans", "{out}"]),
    (
        "corpus build -o",
        ["corpus", "build", "--spec", "{spec}", "-o", "{out}", "--max-frames", "2"],
    ),
]
# what starts the work of each command: none of it may run when an output is refused
WORK = [
    "tgg_cli.grounding.ground_recording",
    "tgg_cli.perception.detect_recording",
    "tgg_cli.planning.simulate",
    "tgg_cli.corpus.build_corpus",
    "tgg_cli.corpus.export_spec",
    "tgg_cli.perception.training.train_detector",
    "tgg_cli.tracker.training.train_tracker",
    "tgg_cli.imperative.training.train_dcg",
    "tgg_cli.evaluation.evaluate_corpus",
    "tgg_cli.evaluation.scaling.run_scaling",
    "tgg_cli.recording.ingest.open_source",
]


@pytest.fixture
def in_work(work, monkeypatch):
    monkeypatch.chdir(work)
    before = _snapshot(work)
    yield work
    assert _snapshot(work) == before, "a file was created, changed or left behind"


@pytest.fixture
def no_work(monkeypatch):
    import importlib

    def started(*a, **k):
        raise AssertionError("the work started before the output was checked")

    for target in WORK:
        module, name = target.rsplit(".", 1)
        monkeypatch.setattr(importlib.import_module(module), name, started)


@pytest.mark.parametrize("argv, says", [c[1:] for c in TRACEBACKS], ids=[c[0] for c in TRACEBACKS])
def test_no_traceback(in_work, argv, says):
    _assert_one_line_error(_invoke(argv, {"tum": "tum"}), says)


@pytest.mark.parametrize("argv, says", [c[1:] for c in SILENT], ids=[c[0] for c in SILENT])
def test_not_accepted_silently(in_work, argv, says):
    # a damaged frame is found by reading the frames: the detector may warn before it
    _assert_one_line_error(_invoke(argv, {"tum": "tum"}), says, after_warnings=argv[0] == "detect")


SPEC = Path(__file__).resolve().parents[1] / "corpus" / "examples" / "c_box_and_can_snack.yaml"


@pytest.mark.parametrize(
    "argv",
    [c[1] for c in OUTPUTS] + [c[1] for c in ONLY_UNWRITABLE],
    ids=[c[0] for c in OUTPUTS] + [c[0] for c in ONLY_UNWRITABLE],
)
def test_unwritable_output_refused_before_the_work(in_work, no_work, unwritable, argv):
    out = unwritable / "tgg-out"
    line = _assert_one_line_error(
        _invoke(argv, {"tum": "tum", "out": out, "spec": SPEC}), (str(out), "cannot write")
    )
    assert str(unwritable) in line
    assert not list(unwritable.glob("tgg-out*"))


@pytest.mark.parametrize("argv, existing", [c[1:] for c in OUTPUTS], ids=[c[0] for c in OUTPUTS])
def test_existing_output_refused_without_force(in_work, no_work, argv, existing):
    out = Path(existing).with_suffix("")
    _assert_one_line_error(
        _invoke(argv, {"tum": "tum", "out": out}), (existing, "already exists", "--force")
    )


def test_plans_of_an_earlier_run_refused_without_force(in_work, no_work):
    _assert_one_line_error(
        _invoke(["ground", "rec.mcap", "--plans", "plans"], {}), ("plans", "earlier run", "--force")
    )


def test_force_overwrites(work, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    old = tmp_path / "spec.json"
    old.write_text("an earlier output\n")
    r = runner.invoke(
        app, ["corpus", "build", "--spec", str(SPEC), "--write-spec", str(old), "--force"]
    )
    assert r.exit_code == 0, r.output
    assert json.loads(old.read_text())["episodes"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["spec.json"]


def test_missing_output_folders_are_made(work, tmp_path):
    out = tmp_path / "new" / "deeper" / "r.mcap"
    r = runner.invoke(
        app, ["ingest", str(work / "tum"), "-o", str(out), "--intrinsics", "30,30,16,12"]
    )
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in out.parent.iterdir()) == ["r.mcap"]


def test_a_failed_write_removes_the_folders_it_made(work, tmp_path):
    out = tmp_path / "new" / "deeper" / "r.mcap"
    r = runner.invoke(
        app,
        [
            "ingest",
            str(work / "imgs"),
            "-o",
            str(out),
            "--fps",
            "10",
            "--intrinsics",
            "30,30,16,12",
        ],
    )
    assert r.exit_code == 2
    assert list(tmp_path.iterdir()) == []


# --- 4. markup and control characters --------------------------------------------------------


def test_bracketed_file_names_survive(in_work):
    _assert_one_line_error(
        _invoke(["info", "[red]missing.mcap"], {}), ("[red]missing.mcap", "no such file")
    )
    r = _invoke(["info", "[red]x.mcap"], {})
    assert r.exit_code == 0 and "[red]x.mcap" in r.stdout


def test_bracketed_text_in_messages_survives(in_work):
    line = _assert_one_line_error(
        _invoke(["ingest", "{tum}", "-o", "o.mcap", "--objects", "objs_nan.json"], {"tum": "tum"}),
        (),
    )
    assert "[x, y, z]" in line


def test_utterance_text_reaches_the_terminal_escaped(tmp_path):
    rec = _recording(tmp_path / "r.mcap", text="the \x1b[31mred\x1b[0m [bold]box[/] is\tmine")
    r = runner.invoke(app, ["info", str(rec)])
    assert r.exit_code == 0, r.output
    assert "\x1b" not in r.stdout and "\t" not in r.stdout
    assert "\\x1b[31mred" in r.stdout and "[bold]box[/]" in r.stdout
    doc = json.loads(runner.invoke(app, ["info", str(rec), "--json"]).stdout)
    assert doc["utterances"][0]["text"].startswith("the \x1b[31mred")  # --json keeps it as it is


def test_parse_keeps_brackets_and_refuses_bytes_that_are_not_utf8():
    r = runner.invoke(app, ["parse", "pick up the [red] box"])
    assert r.exit_code == 0 and "Traceback" not in r.output
    _assert_one_line_error(runner.invoke(app, ["parse", "pick up the b\udcffox"]), ("not UTF-8",))


# --- 5. usage errors: one line, not a box ------------------------------------------------------


USAGE = [
    ("unknown option", ["info", "--bogus"], ("tgg info", "No such option: --bogus")),
    ("missing option", ["ingest", "x"], ("tgg ingest", "Missing option")),
    ("missing file", ["detect", "missing.mcap"], ("missing.mcap", "does not exist")),
    ("unknown command", ["frob"], ("No such command 'frob'",)),
    ("out of range", ["ground", "rec.mcap", "--beam", "0"], ("--beam",)),
    ("not a choice", ["simulate", "--example", "juggle"], ("--example", "juggle")),
]


@pytest.mark.parametrize("argv, says", [c[1:] for c in USAGE], ids=[c[0] for c in USAGE])
def test_usage_errors_are_one_line(in_work, argv, says):
    _assert_one_line_error(_invoke(argv, {}), says)


# --- 6. native libraries' chatter --------------------------------------------------------------


def test_library_chatter_is_kept_out_and_folded_into_the_error(capfd):
    import typer

    from tgg_cli.cli._common import TggGroup, handle_errors
    from tgg_cli.errors import InputError

    demo = typer.Typer(cls=TggGroup)

    @demo.command()
    @handle_errors
    def chatter(fail: bool = False) -> None:
        os.write(2, b"libpng warning: iCCP: known incorrect sRGB profile\n")
        if fail:
            raise InputError("x.png: unreadable")

    @demo.command()
    def other() -> None:
        pass

    assert runner.invoke(demo, ["chatter"]).exit_code == 0
    r = runner.invoke(demo, ["chatter", "--fail"])
    assert r.exit_code == 2
    assert r.stderr.strip() == (
        "error: x.png: unreadable (library message: libpng warning: "
        "iCCP: known incorrect sRGB profile)"
    )
    assert "libpng" not in capfd.readouterr().err


# --- 7. interrupts and concurrent runs ---------------------------------------------------------


def test_sigterm_during_ingest_leaves_nothing(work, tmp_path):
    """A real `tgg ingest` killed with SIGTERM while it writes: no .part file is left."""
    src = make_tum_folder(tmp_path / "src", n_frames=30, width=W, height=H, seed=SEED)
    out = tmp_path / "out" / "r.mcap"
    code = textwrap.dedent(f"""
        import os, signal, sys
        from tgg_cli.recording import writer
        put = writer.RecordingWriter.write_frame
        def write_frame(self, *a, **k):
            put(self, *a, **k)
            if self.n_frames == 10:
                os.kill(os.getpid(), signal.SIGTERM)
        writer.RecordingWriter.write_frame = write_frame
        from tgg_cli.cli import app
        sys.argv = ["tgg", "ingest", {str(src)!r}, "-o", {str(out)!r}, "--intrinsics", "1,1,1,1"]
        app()
    """)
    p = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])},
    )
    assert p.returncode == 128 + signal.SIGTERM, p.stderr
    assert not (tmp_path / "out").exists()  # neither the file nor the folder made for it


def test_eval_reports_a_truncated_episode_as_its_failure(tiny_corpus, tmp_path):
    c = tmp_path / "c"
    shutil.copytree(tiny_corpus, c)
    ep = next((c / "episodes").iterdir())
    ep.write_bytes(ep.read_bytes()[:1000])
    r = runner.invoke(app, ["eval", "corpus", str(c), "--no-simulate", "--json", "-j", "1"])
    assert r.exit_code == 0 and "Traceback" not in r.output
    fail = json.loads(r.stdout)["failures"][0]
    assert fail["stage"] == "recording" and "truncated" in fail["detail"]


def test_train_detector_on_truncated_labels(tiny_corpus, tmp_path):
    c = tmp_path / "c"
    shutil.copytree(tiny_corpus, c)
    lab = next((c / "labels").iterdir())
    lab.write_bytes(lab.read_bytes()[:500])
    r = runner.invoke(app, ["train", "detector", str(c), "-o", str(tmp_path / "d.json")])
    assert r.exit_code == 2 and "Traceback" not in r.output
    line = r.stderr.splitlines()[-1]  # after "training the detector on ..."
    assert line.startswith("error: ") and lab.name in line and "truncated or damaged" in line
    assert not (tmp_path / "d.json").exists()


@pytest.fixture(scope="module")
def tiny_corpus(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("corpus") / "c"
    r = runner.invoke(
        app, ["corpus", "build", "--spec", str(SPEC), "-o", str(d), "--max-frames", "4", "-j", "1"]
    )
    if r.exit_code != 0:
        pytest.skip(f"cannot render the corpus here: {r.output}")
    return d
