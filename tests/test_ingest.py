"""`tgg ingest`: sources, transcripts, options and every bad-input case of issue 2."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.errors import InputError
from tgg_cli.recording import Recording
from tgg_cli.recording.ingest import IngestConfig, ingest
from tgg_cli.recording.sources import associate
from tgg_cli.recording.synthetic import make_tum_folder
from tgg_cli.recording.transcripts import parse_say, read_transcript

runner = CliRunner()
SEED = 0


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def error_line(result) -> str:
    """The one-line error a command printed (stderr and stdout are mixed by CliRunner)."""
    lines = [ln for ln in result.output.splitlines() if ln.strip()]
    assert "Traceback" not in result.output
    return lines[-1] if lines else ""


def files_in(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


@pytest.fixture
def tum(tmp_path):
    return make_tum_folder(
        tmp_path / "rgbd_dataset_freiburg1_xyz", n_frames=8, width=32, height=24, seed=SEED
    )


# --- TUM -------------------------------------------------------------------------------------


def test_tum_ingest_pairs_and_scales_depth(tum, tmp_path):
    out = tmp_path / "out" / "r.mcap"
    r = run("ingest", tum, "-o", out, "--png", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["frames"] == 8 and doc["format"] == "tum"
    rec = Recording(out)
    frames = list(rec.frames())
    # depth PNG units are 1/5000 m; the recording holds millimetres
    raw = cv2.imread(str(sorted((tum / "depth").iterdir())[3]), cv2.IMREAD_UNCHANGED)
    np.testing.assert_array_equal(frames[3].depth_mm, (raw.astype(np.uint32) + 2) // 5)
    col = cv2.cvtColor(cv2.imread(str(sorted((tum / "rgb").iterdir())[3])), cv2.COLOR_BGR2RGB)
    np.testing.assert_array_equal(frames[3].color, col)  # --png: lossless, RGB
    assert frames[1].t == pytest.approx(1 / 30, abs=1e-6)  # times from rgb.txt
    k = rec.calibration()
    assert (k.fx, k.cy, k.width, k.height) == (517.3, 255.3, 32, 24)  # freiburg1 from name
    assert rec.camera_pose() is not None


def test_tum_pairing_within_20ms_like_associate():
    a = np.array([0, 33, 66, 100]) * 1_000_000
    b = np.array([5, 30, 90, 140]) * 1_000_000
    assert associate(a, b) == [(0, 0), (1, 1), (3, 2)]  # 66 ms has no partner within 20 ms
    # one to one: the closest pair wins
    assert associate(np.array([0, 10]) * 1_000_000, np.array([9]) * 1_000_000) == [(1, 0)]


def test_utterances_say_objects_and_intrinsics(tum, tmp_path):
    srt = tmp_path / "talk.srt"
    srt.write_text(
        "1\n00:00:00,000 --> 00:00:00,100\nthe red block is mine\n\n"
        "2\n00:00:00,120 --> 00:00:00,200\npick up\nmy snack\n"
    )
    objs = tmp_path / "objects.json"
    objs.write_text(
        json.dumps(
            [
                {
                    "id": "o1",
                    "class": "box",
                    "colour": "red",
                    "size": "small",
                    "position": [0.7, 0.0, -0.1],
                    "name": "cracker box",
                }
            ]
        )
    )
    out = tmp_path / "r.mcap"
    r = run(
        "ingest",
        tum,
        "-o",
        out,
        "-u",
        srt,
        "--say",
        "0.05:hello",
        "--objects",
        objs,
        "--intrinsics",
        "100,101,15.5,11.5",
    )
    assert r.exit_code == 0, r.output
    rec = Recording(out)
    assert [(u.t, u.text) for u in rec.utterances()] == [
        (0.05, "hello"),
        (0.1, "the red block is mine"),
        (0.2, "pick up my snack"),
    ]
    assert rec.world_model()[0].id == "o1" and rec.world_model()[0].name == "cracker box"
    info = run("info", out)
    assert info.exit_code == 0 and "cracker box" in info.output
    k = rec.calibration()
    assert (k.fx, k.fy, k.cx, k.cy, k.width) == (100, 101, 15.5, 11.5, 32)
    assert "utterances" in r.output and "the red block is mine" in r.output  # summary screen


def test_camera_info_yaml(tum, tmp_path):
    y = tmp_path / "cam.yaml"
    y.write_text(
        "image_width: 32\nimage_height: 24\ncamera_name: c\n"
        "camera_matrix: {rows: 3, cols: 3, data: [50, 0, 16, 0, 51, 12, 0, 0, 1]}\n"
        "distortion_model: plumb_bob\n"
        "distortion_coefficients: {rows: 1, cols: 5, data: [0.1, 0, 0, 0, 0]}\n"
    )
    out = tmp_path / "r.mcap"
    assert run("ingest", tum, "-o", out, "--intrinsics", y).exit_code == 0
    rec = Recording(out)
    assert rec.calibration().fy == 51 and rec.distortion()[0] == pytest.approx(0.1)
    y.write_text(y.read_text().replace("image_width: 32", "image_width: 640"))
    r = run("ingest", tum, "-o", tmp_path / "s.mcap", "--intrinsics", y)
    assert r.exit_code == 2 and "640x24" in error_line(r)


# --- other sources ---------------------------------------------------------------------------


def test_image_folders_with_fps(tmp_path):
    c, d = tmp_path / "c", tmp_path / "d"
    c.mkdir()
    d.mkdir()
    rng = np.random.default_rng(SEED)
    for i in (1, 2, 10):  # natural order: 1, 2, 10
        cv2.imwrite(str(c / f"frame_{i}.png"), np.full((6, 8, 3), i, np.uint8))
        cv2.imwrite(str(d / f"frame_{i}.png"), rng.integers(1, 3000, (6, 8)).astype(np.uint16))
    out = tmp_path / "r.mcap"
    r = run("ingest", "--color", c, "--depth", d, "--fps", 5, "-o", out, "--png")
    assert r.exit_code == 0, r.output
    frames = list(Recording(out).frames())
    assert [f.t for f in frames] == [0.0, 0.2, 0.4]
    assert [int(f.color[0, 0, 0]) for f in frames] == [1, 2, 10]
    # without --fps, names that hold no time are refused
    r = run("ingest", "--color", c, "-o", tmp_path / "s.mcap")
    assert r.exit_code == 2 and "give --fps" in error_line(r)


def test_image_folders_timestamps_from_names(tmp_path):
    c, d = tmp_path / "rgb", tmp_path / "depth"
    c.mkdir()
    d.mkdir()
    for k, t in enumerate((10.0, 10.1, 10.2)):
        cv2.imwrite(str(c / f"{t:.6f}.png"), np.full((4, 4, 3), 10 * k, np.uint8))
        cv2.imwrite(str(d / f"{t + 0.003:.6f}.png"), np.full((4, 4), 1000 + k, np.uint16))
    out = tmp_path / "r.mcap"
    assert run("ingest", tmp_path, "-o", out).exit_code == 0  # rgb/ + depth/ detected
    frames = list(Recording(out).frames())
    assert [round(f.t, 6) for f in frames] == [0.0, 0.1, 0.2]
    assert [int(f.depth_mm[0, 0]) for f in frames] == [1000, 1001, 1002]


def test_video_with_depth_folder(tmp_path):
    path = tmp_path / "clip.avi"
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (16, 12))
    assert vw.isOpened()
    for i in range(4):
        vw.write(np.full((12, 16, 3), 40 * i, np.uint8))
    vw.release()
    d = tmp_path / "d"
    d.mkdir()
    for i in range(4):
        cv2.imwrite(str(d / f"{i:04d}.png"), np.full((12, 16), 500 + i, np.uint16))
    out = tmp_path / "r.mcap"
    r = run("ingest", path, "--depth", d, "-o", out)
    assert r.exit_code == 0, r.output
    frames = list(Recording(out).frames())
    assert [f.t for f in frames] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert [int(f.depth_mm[0, 0]) for f in frames] == [500, 501, 502, 503]
    assert abs(int(frames[2].color.mean()) - 80) < 6


_TIME = "int32 sec\nuint32 nanosec\n"
_HEADER = "builtin_interfaces/Time stamp\nstring frame_id\n"
_SEP = "=" * 80 + "\n"
_DEPS = f"{_SEP}MSG: std_msgs/Header\n{_HEADER}{_SEP}MSG: builtin_interfaces/Time\n{_TIME}"
IMAGE_DEF = (
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\n"
    "uint8 is_bigendian\nuint32 step\nuint8[] data\n" + _DEPS
)
COMPRESSED_DEF = "std_msgs/Header header\nstring format\nuint8[] data\n" + _DEPS
INFO_DEF = (
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\n"
    "float64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\n"
    "uint32 binning_y\nsensor_msgs/RegionOfInterest roi\n"
    + _SEP
    + "MSG: sensor_msgs/RegionOfInterest\nuint32 x_offset\nuint32 y_offset\n"
    "uint32 height\nuint32 width\nbool do_rectify\n" + _DEPS
)


def _ros_bag(path: Path, n=3, compressed=False, bad_frame=None):
    from mcap_ros2.writer import Writer

    w, h = 8, 6
    with open(path, "wb") as f:
        bag = Writer(f)
        img = bag.register_msgdef("sensor_msgs/msg/Image", IMAGE_DEF)
        comp = bag.register_msgdef("sensor_msgs/msg/CompressedImage", COMPRESSED_DEF)
        info = bag.register_msgdef("sensor_msgs/msg/CameraInfo", INFO_DEF)
        t0 = 1_700_000_000_000_000_000
        hdr = {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "cam"}
        bag.write_message(
            "/camera/color/camera_info",
            info,
            {
                "header": hdr,
                "height": h,
                "width": w,
                "distortion_model": "plumb_bob",
                "d": [0.0] * 5,
                "k": [40.0, 0, 3.5, 0, 41.0, 2.5, 0, 0, 1],
                "r": [1.0, 0, 0, 0, 1, 0, 0, 0, 1],
                "p": [0.0] * 12,
                "binning_x": 0,
                "binning_y": 0,
                "roi": {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0, "do_rectify": False},
            },
            log_time=t0,
        )
        for i in range(n):
            t = t0 + i * 100_000_000
            rgb = np.zeros((h, w, 3), np.uint8)
            rgb[..., 0] = 50 * i + 10  # red channel
            if compressed:
                ok, buf = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
                data = buf.tobytes() if i != bad_frame else b"not a png"
                bag.write_message(
                    "/camera/color/image_raw/compressed",
                    comp,
                    {"header": hdr, "format": "png", "data": data},
                    log_time=t,
                )
            else:
                bag.write_message(
                    "/camera/color/image_raw",
                    img,
                    {
                        "header": hdr,
                        "height": h,
                        "width": w,
                        "encoding": "rgb8",
                        "is_bigendian": 0,
                        "step": 3 * w,
                        "data": rgb.tobytes(),
                    },
                    log_time=t,
                )
            depth = np.full((h, w), 700 + i, np.uint16)
            bag.write_message(
                "/camera/depth/image_rect_raw",
                img,
                {
                    "header": hdr,
                    "height": h,
                    "width": w,
                    "encoding": "16UC1",
                    "is_bigendian": 0,
                    "step": 2 * w,
                    "data": depth.tobytes(),
                },
                log_time=t + 5_000_000,
            )
        bag.finish()
    return path


@pytest.mark.parametrize("compressed", [False, True])
def test_ros2_bag(tmp_path, compressed):
    bag = _ros_bag(tmp_path / "bag.mcap", compressed=compressed)
    out = tmp_path / "r.mcap"
    r = run("ingest", bag, "-o", out, "--png")
    assert r.exit_code == 0, r.output
    rec = Recording(out)
    frames = list(rec.frames())
    assert [int(f.color[0, 0, 0]) for f in frames] == [10, 60, 110]
    assert [int(f.depth_mm[0, 0]) for f in frames] == [700, 701, 702]
    assert [f.t for f in frames] == pytest.approx([0.0, 0.1, 0.2])
    assert rec.calibration().fy == 41.0  # from CameraInfo


def test_ros2_topics_checked(tmp_path):
    bag = _ros_bag(tmp_path / "bag.mcap")
    r = run("ingest", bag, "-o", tmp_path / "r.mcap", "--color-topic", "/nope")
    assert r.exit_code == 2 and "/nope is not an image topic" in error_line(r)


# --- transcripts -----------------------------------------------------------------------------


def test_transcript_formats(tmp_path):
    vtt = tmp_path / "a.vtt"
    vtt.write_text(
        "WEBVTT\n\nNOTE a comment\n\ncue-1\n00:01.000 --> 00:02.500 align:start\n"
        "<v Alice>pick up the cup</v>\n\n01:00:00.000 --> 01:00:01.000\nlater\n"
    )
    assert [(u.t, u.text, u.speaker) for u in read_transcript(vtt)] == [
        (2.5, "pick up the cup", "Alice"),
        (3601.0, "later", "person"),
    ]
    jl = tmp_path / "a.jsonl"
    jl.write_text('{"t": 3, "text": "b", "speaker": "bob"}\n\n{"t": 1.5, "text": "a"}\n')
    assert [(u.t, u.text, u.speaker) for u in read_transcript(jl)] == [
        (1.5, "a", "person"),
        (3.0, "b", "bob"),
    ]
    plain = tmp_path / "a.txt"
    plain.write_text("# times in seconds\n12.5 pick up the cup\n3 put it down\n")
    assert [(u.t, u.text) for u in read_transcript(plain)] == [
        (3.0, "put it down"),
        (12.5, "pick up the cup"),
    ]
    assert parse_say("12.5:pick up: the cup").text == "pick up: the cup"


@pytest.mark.parametrize(
    "name, text, where",
    [
        ("bad.srt", "1\n00:00:01,000 --> 00:00:02,000\nok\n\n2\n00:00:03 -> 4\nbad\n", "bad.srt:6"),
        ("bad.vtt", "WEBVTT\n\n00:01.000 --> 00:02.000\nok\n\nnot a time\n", "bad.vtt:7"),
        ("bad.jsonl", '{"t": 1, "text": "a"}\n{"t": 2, "text": \n', "bad.jsonl:2"),
        ("bad.txt", "1.0 fine\nsoon pick it up\n", "bad.txt:2"),
        ("neg.txt", "-1 too early\n", "neg.txt:1"),
    ],
)
def test_malformed_transcript_line(tum, tmp_path, name, text, where):
    f = tmp_path / name
    f.write_text(text)
    out = tmp_path / "r.mcap"
    r = run("ingest", tum, "-o", out, "-u", f)
    assert r.exit_code == 2
    assert where in error_line(r)
    assert not out.exists()


def test_bad_say(tum, tmp_path):
    r = run("ingest", tum, "-o", tmp_path / "r.mcap", "--say", "soon:pick it up")
    assert r.exit_code == 2 and "SECONDS:TEXT" in error_line(r)


# --- bad input (issue 2) ---------------------------------------------------------------------


def test_missing_path(tmp_path):
    r = run("ingest", tmp_path / "nothing", "-o", tmp_path / "r.mcap")
    assert r.exit_code == 2 and "nothing: no such file" in error_line(r)
    assert files_in(tmp_path) == []


def test_folder_of_no_known_layout(tmp_path):
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk" / "notes.txt").write_text("hi")
    r = run("ingest", tmp_path / "junk", "-o", tmp_path / "r.mcap")
    assert r.exit_code == 2 and "no known layout" in error_line(r)
    assert not (tmp_path / "r.mcap").exists()


def test_corrupt_image_names_file_and_skip_bad(tum, tmp_path):
    bad = sorted((tum / "rgb").iterdir())[2]
    bad.write_bytes(b"\x89PNG\r\n\x1a\n garbage")
    out = tmp_path / "r.mcap"
    r = run("ingest", tum, "-o", out)
    assert r.exit_code == 2
    assert bad.name in error_line(r) and "corrupt" in error_line(r)
    assert files_in(tmp_path) == [tum.name]  # no output, no temp file
    r = run("ingest", tum, "-o", out, "--skip-bad", "--json")
    assert r.exit_code == 0, r.output
    assert "warning" in r.output and bad.name in r.output
    doc = json.loads(r.stdout)
    assert doc["frames"] == 7 and len(doc["skipped"]) == 1


def test_depth_and_colour_of_different_sizes(tum, tmp_path):
    d = sorted((tum / "depth").iterdir())[4]
    cv2.imwrite(str(d), np.ones((10, 10), np.uint16))
    out = tmp_path / "r.mcap"
    r = run("ingest", tum, "-o", out)
    assert r.exit_code == 2
    line = error_line(r)
    assert "differ in size" in line and "10x10" in line and "32x24" in line
    assert not out.exists()


def test_existing_out_without_force_is_untouched(tum, tmp_path):
    out = tmp_path / "r.mcap"
    out.write_bytes(b"precious")
    r = run("ingest", tum, "-o", out)
    assert r.exit_code == 2 and "already exists" in error_line(r)
    assert out.read_bytes() == b"precious"
    assert run("ingest", tum, "-o", out, "--force").exit_code == 0
    assert Recording(out).n_frames() == 8


def test_interrupt_leaves_no_file(tum, tmp_path, monkeypatch):
    from tgg_cli.recording.sources import tum as tum_mod

    calls = {"n": 0}
    real = tum_mod.read_depth_image

    def flaky(path, scale):
        calls["n"] += 1
        if calls["n"] == 4:
            raise KeyboardInterrupt
        return real(path, scale)

    monkeypatch.setattr(tum_mod, "read_depth_image", flaky)
    with pytest.raises(KeyboardInterrupt):
        ingest(tum, tmp_path / "r.mcap")
    assert files_in(tmp_path) == [tum.name]


def test_bad_objects_file(tum, tmp_path):
    objs = tmp_path / "o.json"
    objs.write_text('[{"id": "o1"}]')
    r = run("ingest", tum, "-o", tmp_path / "r.mcap", "--objects", objs)
    assert r.exit_code == 2 and "o.json: object 0" in error_line(r)


def test_bad_intrinsics_string(tum, tmp_path):
    with pytest.raises(InputError, match="fx,fy,cx,cy"):
        ingest(tum, tmp_path / "r.mcap", IngestConfig(intrinsics="1,2,x,4"))
    assert files_in(tmp_path) == [tum.name]


def test_png_passthrough_checks_crc(tum, tmp_path):
    bad = sorted((tum / "rgb").iterdir())[5]
    data = bytearray(bad.read_bytes())
    data[len(data) // 2] ^= 0xFF  # damage inside IDAT: only the CRC can tell
    bad.write_bytes(bytes(data))
    r = run("ingest", tum, "-o", tmp_path / "r.mcap", "--png")
    assert r.exit_code == 2 and bad.name in error_line(r) and "CRC" in error_line(r)
    assert not (tmp_path / "r.mcap").exists()


def test_workers_give_the_same_recording(tum, tmp_path):
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    assert run("ingest", tum, "-o", a).exit_code == 0
    assert run("ingest", tum, "-o", b, "--workers", "3").exit_code == 0
    fa, fb = list(Recording(a).frames()), list(Recording(b).frames())
    assert [f.t for f in fa] == [f.t for f in fb]
    for x, y in zip(fa, fb, strict=True):
        np.testing.assert_array_equal(x.color, y.color)
        np.testing.assert_array_equal(x.depth_mm, y.depth_mm)


def test_format_override(tum, tmp_path):
    # the TUM folder also has rgb/ + depth/ image folders, but their names carry times
    out = tmp_path / "r.mcap"
    r = run("ingest", tum, "--format", "images", "-o", out, "--depth-scale", 5000, "--json")
    assert r.exit_code == 0, r.output
    assert json.loads(r.stdout)["format"] == "images"
    assert Recording(out).n_frames() == 8
    r = run("ingest", tum / "rgb", "--format", "tum", "-o", tmp_path / "s.mcap")
    assert r.exit_code == 2 and "rgb.txt: no such file" in error_line(r)
    r = run("ingest", tum, "--format", "video", "-o", tmp_path / "s.mcap")
    assert r.exit_code == 2 and "must be a file" in error_line(r)


def test_max_frames_and_late_utterance_warning(tum, tmp_path):
    out = tmp_path / "r.mcap"
    r = run("ingest", tum, "-o", out, "--max-frames", 3, "--say", "9:far too late", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["frames"] == 3
    assert any("after the last frame" in w for w in doc["warnings"])
    assert Recording(out).utterances()[0].t == 9.0


def test_ros2_bad_frame_is_named_and_skippable(tmp_path):
    bag = _ros_bag(tmp_path / "bag.mcap", n=4, compressed=True, bad_frame=2)
    r = run("ingest", bag, "-o", tmp_path / "r.mcap")
    assert r.exit_code == 2
    assert "bag.mcap frame 2" in error_line(r) and "cannot be decoded" in error_line(r)
    assert not (tmp_path / "r.mcap").exists()
    r = run("ingest", bag, "-o", tmp_path / "r.mcap", "--skip-bad")
    assert r.exit_code == 0, r.output
    assert [int(f.depth_mm[0, 0]) for f in Recording(tmp_path / "r.mcap").frames()] == [
        700,
        701,
        703,
    ]
