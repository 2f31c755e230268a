"""Ingest's fast paths: the PNG decoder (tgg_cli/recording/png.py) against OpenCV and
against pixels filtered by hand, its refusals; the image messages encoded without
copies against foxglove-sdk; and that ingest's output does not change."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest
from mcap.reader import make_reader

from tgg_cli.recording import png
from tgg_cli.recording import protobuf as pb
from tgg_cli.recording import schemas as S
from tgg_cli.recording.ingest import IngestConfig, ingest
from tgg_cli.recording.mcap_io import McapStreamWriter
from tgg_cli.recording.sources.base import (
    BadFrameError,
    depth_units_to_mm,
    read_color_image,
    read_depth_image,
)
from tgg_cli.recording.synthetic import make_tum_folder

needs_isal = pytest.mark.skipif(not png.available(), reason="isal not installed")

FILTERS = {
    "none": cv2.IMWRITE_PNG_FILTER_NONE,
    "sub": cv2.IMWRITE_PNG_FILTER_SUB,
    "up": cv2.IMWRITE_PNG_FILTER_UP,
    "avg": cv2.IMWRITE_PNG_FILTER_AVG,
    "paeth": cv2.IMWRITE_PNG_FILTER_PAETH,
    "fast": cv2.IMWRITE_PNG_FAST_FILTERS,
    "all": cv2.IMWRITE_PNG_ALL_FILTERS,
}


def _opencv(data: bytes) -> np.ndarray:
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if img.ndim == 3:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB if img.shape[2] == 3 else cv2.COLOR_BGRA2RGBA)
    return img


def _image(shape, dtype, rng) -> np.ndarray:
    top = 256 if dtype == np.uint8 else 65536
    return cv2.GaussianBlur(rng.integers(0, top, shape).astype(dtype), (5, 5), 0)


def _filter_types(data: bytes) -> set[int]:
    """Filter byte of every row of a PNG (8-bit RGB or 16-bit grey written by OpenCV)."""
    i, idat, ihdr = 8, [], None
    while True:
        n, kind = struct.unpack_from(">I4s", data, i)
        if kind == b"IHDR":
            ihdr = struct.unpack_from(">IIBB", data, i + 8)
        elif kind == b"IDAT":
            idat.append(data[i + 8 : i + 8 + n])
        elif kind == b"IEND":
            break
        i += 12 + n
    w, h, depth, ctype = ihdr
    bpp = {0: 1, 2: 3, 6: 4}[ctype] * depth // 8
    rows = np.frombuffer(zlib.decompress(b"".join(idat)), np.uint8).reshape(h, w * bpp + 1)
    return set(rows[:, 0].tolist())


def _chunk(kind: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def _hand_png(
    img: np.ndarray, filters: np.ndarray, interlace: int = 0, idat_parts: int = 1
) -> bytes:
    """A PNG of ``img`` (H, W, 3) uint8 with row filters None/Sub/Up chosen per row."""
    h, w, _ = img.shape
    rows = img.reshape(h, w * 3).astype(np.int16)
    out = np.empty((h, w * 3 + 1), np.uint8)
    for r in range(h):
        f = int(filters[r])
        if f == 0:
            d = rows[r]
        elif f == 1:
            d = rows[r] - np.concatenate((np.zeros(3, np.int16), rows[r][:-3]))
        else:
            d = rows[r] - (rows[r - 1] if r else 0)
        out[r, 0] = f
        out[r, 1:] = (d % 256).astype(np.uint8)
    z = zlib.compress(out.tobytes(), 6)
    cut = np.linspace(0, len(z), idat_parts + 1).astype(int)
    return (
        png.SIGNATURE
        + _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, interlace))
        + _chunk(b"tEXt", b"Software\x00test")
        + b"".join(_chunk(b"IDAT", z[a:b]) for a, b in zip(cut[:-1], cut[1:], strict=True))
        + _chunk(b"IEND", b"")
    )


@needs_isal
@pytest.mark.parametrize(
    "shape,dtype",
    [
        ((19, 23, 3), np.uint8),
        ((19, 23), np.uint16),
        ((19, 23), np.uint8),
        ((19, 23, 4), np.uint8),
        ((19, 23, 3), np.uint16),
    ],
)
@pytest.mark.parametrize("name", sorted(FILTERS))
def test_matches_opencv_for_every_filter(shape, dtype, name):
    rng = np.random.default_rng(len(shape) * 7 + FILTERS[name])
    ok, buf = cv2.imencode(
        ".png", _image(shape, dtype, rng), [cv2.IMWRITE_PNG_FILTER, FILTERS[name]]
    )
    data = buf.tobytes()
    got, want = png.decode_png(data), _opencv(data)
    assert got is not None
    assert got.dtype == want.dtype and got.shape == want.shape
    np.testing.assert_array_equal(got, want)
    assert got.flags.writeable and got.flags.c_contiguous


@needs_isal
def test_the_files_take_the_paths_they_are_meant_to():
    """OpenCV's default writes Sub rows (numpy path); 'all' gives Paeth/Average rows
    (the stored-stream path through libpng); 'fast' mixes None/Sub/Up in runs."""
    rng = np.random.default_rng(1)
    img = _image((40, 50, 3), np.uint8, rng)
    assert _filter_types(cv2.imencode(".png", img)[1].tobytes()) == {1}
    assert _filter_types(
        cv2.imencode(".png", img, [cv2.IMWRITE_PNG_FILTER, FILTERS["all"]])[1].tobytes()
    ) & {3, 4}
    assert (
        len(
            _filter_types(
                cv2.imencode(".png", img, [cv2.IMWRITE_PNG_FILTER, FILTERS["fast"]])[1].tobytes()
            )
        )
        >= 2
    )


@needs_isal
def test_hand_filtered_runs_and_split_idat():
    rng = np.random.default_rng(2)
    img = rng.integers(0, 256, (30, 17, 3)).astype(np.uint8)
    filters = np.array([2, 0, 0, 1, 1, 1, 2, 2, 1, 0, 2] + [1] * 5 + [2] * 7 + [0, 1] * 3 + [2])
    data = _hand_png(img, filters, idat_parts=4)
    np.testing.assert_array_equal(png.decode_png(data), img)
    np.testing.assert_array_equal(_opencv(data), img)  # the test's own encoder is right


@needs_isal
def test_refuses_what_it_does_not_decode():
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (8, 9, 3)).astype(np.uint8)
    good = _hand_png(img, np.ones(8, int))
    assert png.decode_png(good) is not None
    assert png.decode_png(b"GIF89a" + good[6:]) is None  # not a PNG
    assert png.decode_png(_hand_png(img, np.ones(8, int), interlace=1)) is None
    damaged = bytearray(good)
    damaged[-20] ^= 0x40  # inside IDAT
    assert png.decode_png(bytes(damaged)) is None  # CRC fails
    assert png.decode_png(good[:-12]) is None  # no IEND
    assert png.decode_png(good[:60]) is None  # cut short
    bilevel = cv2.imencode(".png", img[..., 0], [cv2.IMWRITE_PNG_BILEVEL, 1])[1].tobytes()
    assert bilevel[24] == 1 and png.decode_png(bilevel) is None  # 1 bit per sample
    i = good.index(b"tEXt") - 4
    with_trns = good[:i] + _chunk(b"tRNS", b"\x00\x01\x00\x02\x00\x03") + good[i:]
    assert png.decode_png(with_trns) is None  # transparency
    huge = good.replace(
        good[8:33], _chunk(b"IHDR", struct.pack(">IIBBBBB", 100_000, 100_000, 8, 2, 0, 0, 0))
    )
    assert png.decode_png(huge) is None  # left to OpenCV


def test_without_isal_returns_none(monkeypatch):
    img = np.zeros((4, 4, 3), np.uint8)
    data = _hand_png(img, np.zeros(4, int))
    monkeypatch.setattr(png, "_isal", None)
    assert png.decode_png(data) is None


@pytest.mark.parametrize("n", [0, 1, 65535, 65536, 200_001])
def test_stored_zlib_round_trips(n):
    raw = np.random.default_rng(n).integers(0, 256, n).astype(np.uint8).tobytes()
    assert zlib.decompress(png.stored_zlib(raw)) == raw


def test_tum_depth_scale_is_exact_for_every_value():
    raw = np.arange(65536, dtype=np.uint16).reshape(256, 256)
    np.testing.assert_array_equal(
        depth_units_to_mm(raw, 5000.0), ((raw.astype(np.uint32) + 2) // 5).astype(np.uint16)
    )


def _readers_agree(tmp_path: Path, monkeypatch):
    rng = np.random.default_rng(4)
    color = _image((48, 64, 3), np.uint8, rng)
    depth = _image((48, 64), np.uint16, rng)
    for k, flt in enumerate(("sub", "all")):
        cv2.imwrite(str(tmp_path / f"c{k}.png"), color, [cv2.IMWRITE_PNG_FILTER, FILTERS[flt]])
        cv2.imwrite(str(tmp_path / f"d{k}.png"), depth, [cv2.IMWRITE_PNG_FILTER, FILTERS[flt]])
    fast = [
        (read_color_image(tmp_path / f"c{k}.png"), read_depth_image(tmp_path / f"d{k}.png", 5000.0))
        for k in range(2)
    ]
    monkeypatch.setattr(png, "_isal", None)
    slow = [
        (read_color_image(tmp_path / f"c{k}.png"), read_depth_image(tmp_path / f"d{k}.png", 5000.0))
        for k in range(2)
    ]
    return fast, slow


@needs_isal
def test_image_readers_give_the_same_arrays_with_and_without(tmp_path, monkeypatch):
    fast, slow = _readers_agree(tmp_path, monkeypatch)
    for (c1, d1), (c2, d2) in zip(fast, slow, strict=True):
        np.testing.assert_array_equal(c1, c2)
        np.testing.assert_array_equal(d1, d2)
        assert d1.dtype == np.uint16 and c1.dtype == np.uint8 and c1.shape == (48, 64, 3)


def test_corrupt_png_is_still_a_bad_frame(tmp_path):
    p = tmp_path / "c.png"
    cv2.imwrite(str(p), np.full((20, 20, 3), 90, np.uint8))
    data = bytearray(p.read_bytes())
    data[60] ^= 0xFF
    p.write_bytes(bytes(data))
    with pytest.raises(BadFrameError, match="c.png"):
        read_color_image(p)
    with pytest.raises(BadFrameError, match="c.png"):
        read_depth_image(p)


@needs_isal
def test_ingest_output_is_byte_identical_with_and_without(tmp_path, monkeypatch):
    tum = make_tum_folder(tmp_path / "tum", n_frames=4, width=40, height=30, seed=5)
    cfg = IngestConfig(intrinsics="50,50,20,15")
    ingest(tum, tmp_path / "fast.mcap", cfg)
    monkeypatch.setattr(png, "_isal", None)
    ingest(tum, tmp_path / "slow.mcap", cfg)
    assert (tmp_path / "fast.mcap").read_bytes() == (tmp_path / "slow.mcap").read_bytes()


# --- image messages without copies ------------------------------------------------------------


@pytest.mark.parametrize("ns", [0, 5, 10**9, 1305031102175304000, 2**40 + 7])
@pytest.mark.parametrize("n", [0, 1, 127, 128, 16383, 16384, 300_000])
def test_compressed_image_parts_are_foxglove_bytes(ns, n):
    data = np.random.default_rng(n).integers(0, 256, n).astype(np.uint8)
    for fmt in ("jpeg", "png"):
        parts = pb.compressed_image_parts(ns, data, fmt, S.CAMERA_FRAME)
        assert b"".join(bytes(p) for p in parts) == S.encode_compressed_image(
            ns, data.tobytes(), fmt
        )


@pytest.mark.parametrize("ns", [0, 7, 1305031102175304000])
@pytest.mark.parametrize("hw", [(1, 1), (2, 3), (480, 640), (0, 0)])
def test_raw_image_parts_are_foxglove_bytes(ns, hw):
    h, w = hw
    depth = np.random.default_rng(h).integers(0, 65536, (h, w)).astype(np.uint16)
    parts = pb.raw_image_parts(ns, w, h, "16UC1", 2 * w, depth, S.CAMERA_FRAME)
    assert b"".join(bytes(p) for p in parts) == S.encode_depth(ns, depth)
    decoded = pb.decode_raw_image(b"".join(bytes(p) for p in parts))
    assert (decoded.width, decoded.height, decoded.step, decoded.encoding) == (w, h, 2 * w, "16UC1")


def test_chunk_buffer_copies_parts_grows_and_validates(tmp_path):
    """Messages given as parts are copied at once (the caller may reuse its arrays), a
    message larger than the chunk buffer grows it, and every chunk's CRC checks out."""
    rng = np.random.default_rng(6)
    path = tmp_path / "m.mcap"
    sent = []
    with open(path, "wb") as f:
        w = McapStreamWriter(f, chunk_size=50_000)
        w.start()
        sid = w.register_schema("x", "jsonschema", b"{}")
        cid = w.register_channel("/x", "json", sid)
        arr = np.empty(0, np.uint16)
        for k in range(40):
            n = int(rng.integers(0, 20_000)) if k != 17 else 400_000  # one oversized
            arr = rng.integers(0, 65536, n).astype(np.uint16)
            head = bytes([k])
            w.add_message(cid, 1000 + k, (head, arr, b"end"))
            sent.append(head + arr.tobytes() + b"end")
            arr[:] = 0  # reused by caller
        w.add_message(cid, 2000, b"plain bytes")
        sent.append(b"plain bytes")
        w.finish()
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        got = [m.data for _, _, m in reader.iter_messages(log_time_order=True)]
        assert reader.get_summary().statistics.chunk_count > 5
    assert got == sent
