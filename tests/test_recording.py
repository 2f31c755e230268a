"""The recording layer: writer, lazy reader, format details."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tgg_cli.errors import InputError, RecordingError
from tgg_cli.recording import (
    COLOR_TOPIC,
    DEPTH_TOPIC,
    DETECTIONS_TOPIC,
    Recording,
    RecordingWriter,
    copy_with_detections,
    salvage,
)
from tgg_cli.recording import protobuf as pb
from tgg_cli.recording import schemas as S
from tgg_cli.recording.types import (
    Annotation,
    Detection,
    FrameDetections,
    WorldObject,
)
from tgg_cli.scene import Intrinsics, camera_pose, default_intrinsics

SEED = 0
H, W = 48, 64


def _frames(n, seed=SEED):
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:H, 0:W]
    out = []
    for i in range(n):
        base = np.dstack([(xx * 4 + i) % 256, (yy * 5) % 256, (xx + yy) % 256]).astype(np.uint8)
        depth = rng.integers(0, 4000, (H, W)).astype(np.uint16)
        depth[0, 0] = 0
        out.append((base, depth))
    return out


def _write(path, n=6, fps=10.0, **kw):
    frames = _frames(n)
    with RecordingWriter(path, **kw) as w:
        w.write_calibration(0.0, default_intrinsics(W, H), distortion=(0.1, -0.02, 0, 0, 0.001))
        w.write_transform(0.0, camera_pose())
        w.write_world_model(
            0.0, [WorldObject("o1", "cup", "red", "small", (0.7, 0.1, -0.1), (0.06, 0.06, 0.1))]
        )
        for i, (c, d) in enumerate(frames):
            w.write_frame(i / fps, c, d)
            if i == 2:
                w.write_utterance(i / fps, "pick up the cup", "alice")
        w.write_utterance(0.45, "it is mine")
        w.write_annotation(
            0.5, Annotation(0.5, "pick up the cup", "pick-up", ["o1"], episode="e1", kind="short")
        )
    return frames


def test_round_trip_frames_and_channels(tmp_path):
    p = tmp_path / "r.mcap"
    frames = _write(p, png=True)
    rec = Recording(p)
    assert rec.start_ns == 0
    assert rec.n_frames() == 6
    assert rec.duration_s == pytest.approx(0.5)
    got = list(rec.frames())
    assert [f.index for f in got] == list(range(6))
    assert [f.t for f in got] == [i / 10.0 for i in range(6)]  # exact: start_ns = 0
    for f, (c, d) in zip(got, frames, strict=True):
        np.testing.assert_array_equal(f.color, c)  # PNG is lossless, RGB order kept
        np.testing.assert_array_equal(f.depth_mm, d)  # 16UC1 exact
        assert f.depth_mm.dtype == np.uint16 and f.color.dtype == np.uint8
    k = rec.calibration()
    assert k == Intrinsics(*(float(v) for v in (k.fx, k.fy, k.cx, k.cy)), W, H)
    assert k.fx == pytest.approx(default_intrinsics(W, H).fx)
    np.testing.assert_allclose(rec.distortion(), [0.1, -0.02, 0, 0, 0.001])
    np.testing.assert_allclose(rec.camera_pose(), camera_pose(), atol=1e-12)
    utts = rec.utterances()
    assert [(u.t, u.text, u.speaker) for u in utts] == [
        (0.2, "pick up the cup", "alice"),
        (0.45, "it is mine", "person"),
    ]
    assert rec.world_model()[0].position == (0.7, 0.1, -0.1)
    assert rec.annotations()[0].targets == ["o1"]
    assert rec.detections() is None


def test_jpeg_default_is_close_and_rgb(tmp_path):
    p = tmp_path / "j.mcap"
    red = np.zeros((H, W, 3), np.uint8)
    red[..., 0] = 200
    with RecordingWriter(p, jpeg_quality=95) as w:
        w.write_frame(0.0, red, None)
    f = next(Recording(p).frames())
    assert f.depth_mm is None
    assert abs(int(f.color[..., 0].mean()) - 200) <= 3 and f.color[..., 2].mean() < 5
    assert Recording(p).color_format() == "jpeg"


def test_frames_window_and_index(tmp_path):
    p = tmp_path / "r.mcap"
    _write(p, n=10)
    rec = Recording(p)
    window = list(rec.frames(0.3, 0.6))
    assert [f.index for f in window] == [3, 4, 5, 6]  # both ends inclusive
    assert [f.t for f in rec.frames(start=0.85)] == [0.9]


def test_start_ns_offsets_times(tmp_path):
    p = tmp_path / "r.mcap"
    with RecordingWriter(p, start_ns=1_700_000_000_123_456_789) as w:
        w.write_frame(0.25, None, np.ones((4, 5), np.uint16))
        w.write_utterance(1.5, "hello")
    rec = Recording(p)
    # the writer's epoch is kept in metadata, so a first message at 0.25 s stays at 0.25 s
    assert rec.start_ns == 1_700_000_000_123_456_789
    assert next(rec.frames()).t == pytest.approx(0.25, abs=1e-9)
    assert rec.utterances()[0].t == pytest.approx(1.5, abs=1e-9)


def test_existing_output_needs_force_and_is_untouched(tmp_path):
    p = tmp_path / "r.mcap"
    p.write_bytes(b"old")
    with pytest.raises(InputError, match="already exists"):
        RecordingWriter(p)
    assert p.read_bytes() == b"old"
    _write(p, n=2, force=True)
    assert Recording(p).n_frames() == 2


def test_error_inside_writer_leaves_nothing(tmp_path):
    p = tmp_path / "r.mcap"
    p.write_bytes(b"old")
    with pytest.raises(KeyboardInterrupt), RecordingWriter(p, force=True) as w:
        w.write_frame(0.0, None, np.ones((4, 4), np.uint16))
        raise KeyboardInterrupt
    assert p.read_bytes() == b"old"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["r.mcap"]  # no temp file left


def test_bad_frames_rejected(tmp_path):
    with RecordingWriter(tmp_path / "r.mcap") as w:
        with pytest.raises(InputError, match="differ in size"):
            w.write_frame(0.0, np.zeros((4, 4, 3), np.uint8), np.zeros((4, 5), np.uint16))
        with pytest.raises(InputError, match="uint16"):
            w.write_frame(0.0, None, np.zeros((4, 4), np.float32))
        with pytest.raises(InputError, match="RGB"):
            w.write_frame(0.0, np.zeros((4, 4), np.uint8), None)
        with pytest.raises(InputError, match="finite"):
            w.write_utterance(float("nan"), "x")


def test_copy_with_detections_replaces_channel(tmp_path):
    src = tmp_path / "a.mcap"
    _write(src, n=4)
    det = Detection(
        (1, 2, 3, 4),
        {"cup": 0.9, "hand": 0.1},
        {"red": 1.0},
        {"small": 1.0},
        (0.7, 0.0, -0.1),
        (0.05, 0.05, 0.1),
        0.8,
    )
    dets = [FrameDetections(0.1, [det]), FrameDetections(0.0, [])]
    dst = copy_with_detections(src, tmp_path / "b.mcap", dets)
    rec = Recording(dst)
    got = rec.detections()
    assert [d.t for d in got] == [0.0, 0.1]
    assert got[1].detections[0] == Detection.from_json(det.to_json())
    assert rec.n_frames() == 4 and len(rec.utterances()) == 2
    # again over itself: the old channel is replaced, not appended to
    copy_with_detections(dst, dst, [FrameDetections(0.2, [])], force=True)
    rec = Recording(dst)
    assert [d.t for d in rec.detections()] == [0.2]
    assert rec.count(DETECTIONS_TOPIC) == 1
    np.testing.assert_array_equal(
        next(rec.frames()).depth_mm, next(Recording(src).frames()).depth_mm
    )


def test_summary_keys(tmp_path):
    p = tmp_path / "r.mcap"
    _write(p)
    s = Recording(p).summary()
    json.dumps(s)
    assert s["frames"] == 6 and s["fps"] == pytest.approx(10.0)
    assert s["frame_size"] == [W, H]
    assert s["channels"][COLOR_TOPIC] == {
        "schema": "foxglove.CompressedImage",
        "encoding": "protobuf",
        "count": 6,
    }
    assert s["channels"][DEPTH_TOPIC]["schema"] == "foxglove.RawImage"
    assert s["channels"]["/world/objects"]["schema"] == "tgg.WorldModel"
    assert s["utterances"][0] == {"t": 0.2, "text": "pick up the cup", "speaker": "alice"}
    assert s["objects"][0]["class"] == "cup"


def test_missing_and_not_mcap(tmp_path):
    with pytest.raises(RecordingError, match="no such file"):
        Recording(tmp_path / "nope.mcap")
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"hello world, not an mcap at all" * 4)
    with pytest.raises(RecordingError, match="not an MCAP"):
        Recording(bad)


def test_truncated_file_is_reported_and_salvaged(tmp_path):
    p = tmp_path / "r.mcap"
    _write(p, n=10, chunk_size=8000)  # several chunks, so some survive the cut
    data = p.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) * 2 // 3])
    with pytest.raises(RecordingError, match="cut.mcap: truncated"):
        Recording(cut)
    s = salvage(cut)
    assert s["error"] and "truncated" in s["error"]
    assert 0 < s["channels"][COLOR_TOPIC]["count"] < 10
    assert s["utterances"][0]["text"] == "pick up the cup"


def test_corrupt_chunk_names_the_file(tmp_path):
    p = tmp_path / "r.mcap"
    _write(p, n=3)
    data = bytearray(p.read_bytes())
    i = data.find(b"zstd") + 20  # inside the first chunk's compressed data
    data[i : i + 64] = bytes(64)
    p.write_bytes(bytes(data))
    with pytest.raises(RecordingError, match="r.mcap"):
        list(Recording(p).frames())


def test_protobuf_field_numbers_match_foxglove():
    from foxglove.messages import Log, LogLevel, RawImage, Timestamp

    raw = RawImage(
        timestamp=Timestamp(sec=3, nsec=7),
        frame_id="cam",
        width=2,
        height=1,
        encoding="16UC1",
        step=4,
        data=b"\x01\x00\x02\x00",
    ).encode()
    m = pb.decode_raw_image(raw)
    assert (m.timestamp_ns, m.frame_id, m.width, m.height, m.encoding, m.step, bytes(m.data)) == (
        3_000_000_007,
        "cam",
        2,
        1,
        "16UC1",
        4,
        b"\x01\x00\x02\x00",
    )
    log = pb.decode_log(Log(level=LogLevel.Info, message="hi", name="bob").encode())
    assert (log.level, log.message, log.name) == (2, "hi", "bob")


@pytest.mark.parametrize("seed", range(5))
def test_quaternion_round_trip(seed):
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R = q * np.sign(np.linalg.det(q))  # noqa: N806
    np.testing.assert_allclose(
        S.quaternion_to_rotation(*S.rotation_to_quaternion(R)), R, atol=1e-12
    )


def test_writer_dropped_without_close_leaves_nothing(tmp_path):
    import gc

    w = RecordingWriter(tmp_path / "r.mcap")
    w.write_frame(0.0, None, np.ones((4, 4), np.uint16))
    assert len(list(tmp_path.iterdir())) == 1  # only the temporary file
    del w
    gc.collect()
    assert list(tmp_path.iterdir()) == []
