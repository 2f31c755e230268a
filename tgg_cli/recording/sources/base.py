"""What every source shares: the frame record, image reading, timestamp association."""

from __future__ import annotations

import re
import struct
import zlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.recording.png import decode_png
from tgg_cli.recording.writer import EncodedColor
from tgg_cli.scene import Intrinsics

IMAGE_SUFFIXES = frozenset({".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm", ".pgm"})


class BadFrameError(InputError):
    """One frame's image cannot be read (``--skip-bad`` skips the frame)."""


@dataclass
class SourceFrame:
    """One frame of a source, not yet loaded.

    t_ns : capture time [ns] on the source's own clock
    name : where it comes from, for messages ("rgb/1305.2.png", "clip.mp4 frame 12")
    load : () -> (color RGB uint8 (H, W, 3) or None, depth uint16 mm (H, W) or None);
           raises BadFrameError
    depth_offset_ns : the depth image's capture time minus the colour's [ns] (paired
           nearest in time; 0 when stamped together)
    """

    t_ns: int
    name: str
    load: Callable[[], tuple[np.ndarray | None, np.ndarray | None]]
    depth_offset_ns: int = 0


class Source:
    """Base class: ``frames()`` in time order, ``n_frames`` (None if unknown),
    ``calibration`` (``(Intrinsics, D)`` or None) once the first frame is known."""

    kind = "source"
    n_frames: int | None = None

    def frames(self) -> Iterator[SourceFrame]:  # pragma: no cover - interface
        raise NotImplementedError

    def calibration(self, width: int, height: int) -> tuple[Intrinsics, tuple] | None:
        return None

    def warnings(self) -> list[str]:
        """Things worth telling the user about the source (e.g. unpaired frames)."""
        return []


_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_passthrough(data: bytes, where) -> EncodedColor | None:
    """``data`` as an :class:`EncodedColor` if it is an 8-bit RGB PNG, else None.

    Every chunk's CRC is checked and IEND must be present, so a truncated or damaged
    file is still caught (BadFrameError) without decoding the pixels.
    """
    if not data.startswith(_PNG_SIGNATURE):
        return None
    i, n = len(_PNG_SIGNATURE), len(data)
    width = height = 0
    ok_kind = seen_idat = False
    while True:
        if i + 12 > n:
            raise BadFrameError(f"{where}: truncated PNG (no IEND)")
        length, kind = struct.unpack_from(">I4s", data, i)
        end = i + 8 + length
        if end + 4 > n:
            raise BadFrameError(f"{where}: truncated PNG (chunk {kind!r} cut short)")
        (crc,) = struct.unpack_from(">I", data, end)
        if zlib.crc32(data[i + 4 : end]) != crc:
            raise BadFrameError(f"{where}: corrupt PNG (chunk {kind!r} fails its CRC)")
        if kind == b"IHDR":
            width, height, depth, colour_type = struct.unpack_from(">IIBB", data, i + 8)
            ok_kind = depth == 8 and colour_type == 2
        elif kind == b"IDAT":
            seen_idat = True
        elif kind == b"IEND":
            break
        i = end + 4
    if not seen_idat or width == 0 or height == 0:
        raise BadFrameError(f"{where}: PNG without image data")
    return EncodedColor(data, "png", width, height) if ok_kind else None


def read_color_image(path: Path, keep_png: bool = False) -> np.ndarray | EncodedColor:
    """An image file -> RGB uint8, shape (H, W, 3).  Raises BadFrameError.

    keep_png : return an 8-bit RGB PNG undecoded (:class:`EncodedColor`, CRC-checked),
               for recordings that store colour as PNG anyway
    """
    data = _read_bytes(path)
    if keep_png:
        kept = png_passthrough(data, path)
        if kept is not None:
            return kept
    fast = decode_png(data)  # RGB order; None: not a PNG the fast decoder takes
    if fast is not None:
        return _png_to_rgb8(fast)
    return to_rgb8(_imdecode(data, path), path)


def _png_to_rgb8(img: np.ndarray) -> np.ndarray:
    """:func:`decode_png`'s grey / RGB / RGBA, 8 or 16 bit -> RGB uint8 (H, W, 3)."""
    if img.dtype == np.uint16:
        img = (img >> 8).astype(np.uint8)
    if img.ndim == 2:
        return cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
    if img.shape[2] == 4:
        return cv2.cvtColor(img, cv2.COLOR_RGBA2RGB)
    return img


def to_rgb8(img: np.ndarray, where) -> np.ndarray:
    """BGR / BGRA / grey, 8 or 16 bit (as OpenCV decodes) -> RGB uint8 (H, W, 3)."""
    if img.dtype == np.uint16:
        img = (img >> 8).astype(np.uint8)
    elif img.dtype != np.uint8:
        raise BadFrameError(f"{where}: colour image of type {img.dtype} (expected 8-bit)")
    if img.ndim == 2:
        return cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
    if img.shape[2] == 4:
        return cv2.cvtColor(img, cv2.COLOR_BGRA2RGB)
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def read_depth_image(path: Path, units_per_metre: float = 1000.0) -> np.ndarray:
    """A 16-bit single-channel depth image -> uint16 millimetres, shape (H, W).

    units_per_metre : what one metre reads as in the file (TUM: 5000, millimetre PNGs: 1000)
    """
    data = _read_bytes(path)
    img = decode_png(data)
    if img is None or img.ndim != 2 or img.dtype != np.uint16:
        img = _imdecode(data, path)
    if img.ndim != 2 or img.dtype != np.uint16:
        raise BadFrameError(
            f"{path}: depth must be a 16-bit single-channel image, got "
            f"{img.dtype} with {1 if img.ndim == 2 else img.shape[2]} channels"
        )
    return depth_units_to_mm(img, units_per_metre)


def depth_units_to_mm(raw: np.ndarray, units_per_metre: float) -> np.ndarray:
    """Rescale integer depth readings to millimetres (rounded; 0 stays 0)."""
    if units_per_metre == 1000.0:
        return raw
    if units_per_metre == 5000.0:  # TUM: mm = round(raw / 5), exact (raw / 5 is never x.5,
        # and OpenCV's float product is within 0.002 of it; checked for all 65536 values)
        return cv2.addWeighted(raw, 0.2, raw, 0.0, 0.0)
    mm = np.rint(raw.astype(np.float64) * (1000.0 / units_per_metre))
    return np.clip(mm, 0, 65535).astype(np.uint16)


def _read_bytes(path: Path) -> bytes:
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise BadFrameError(f"{path}: no such file") from None
    except OSError as e:
        raise BadFrameError(f"{path}: cannot be read ({e.strerror})") from None
    if not data:
        raise BadFrameError(f"{path}: empty file (0 bytes)")
    return data


def imdecode(data: bytes) -> np.ndarray | None:
    """``cv2.imdecode(..., IMREAD_UNCHANGED)``; None for what it cannot decode (no bytes too)."""
    if not data:
        return None
    try:
        return cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    except cv2.error:
        return None


def _imdecode(data: bytes, path: Path) -> np.ndarray:
    img = imdecode(data)
    if img is None:
        raise BadFrameError(f"{path}: unreadable or corrupt image")
    return img


def associate(
    a_ns: np.ndarray, b_ns: np.ndarray, max_diff_ns: int = 20_000_000
) -> list[tuple[int, int]]:
    """Pair two timestamp lists one to one, as TUM's ``associate.py`` does.

    All pairs closer than ``max_diff_ns`` are candidates; the closest are taken first,
    each index at most once.  Returns ``(i, j)`` index pairs sorted by ``a``'s index.
    a_ns, b_ns : int arrays, shape (n,), (m,), sorted ascending
    """
    a = np.asarray(a_ns, np.int64)
    b = np.asarray(b_ns, np.int64)
    cand = []
    lo = np.searchsorted(b, a - max_diff_ns, side="right")
    hi = np.searchsorted(b, a + max_diff_ns, side="left")
    for i in range(len(a)):
        for j in range(lo[i], hi[i]):
            cand.append((abs(int(a[i]) - int(b[j])), i, j))
    cand.sort()
    used_a: set[int] = set()
    used_b: set[int] = set()
    pairs = []
    for _, i, j in cand:
        if i in used_a or j in used_b:
            continue
        used_a.add(i)
        used_b.add(j)
        pairs.append((i, j))
    pairs.sort()
    return pairs


_NUMBER = re.compile(r"^\d+(\.\d+)?$")


def natural_key(path: Path):
    """Sort key: digits compare as numbers ("frame_2" < "frame_10")."""
    return [int(s) if s.isdigit() else s for s in re.split(r"(\d+)", path.name)]


def list_images(folder: Path) -> list[Path]:
    if not folder.exists():
        raise InputError(f"{folder}: no such folder")
    if not folder.is_dir():
        raise InputError(f"{folder}: not a folder")
    files = sorted(
        (
            p
            for p in folder.iterdir()
            if p.suffix.lower() in IMAGE_SUFFIXES and not p.name.startswith(".")
        ),
        key=natural_key,
    )
    if not files:
        raise InputError(f"{folder}: no images ({', '.join(sorted(IMAGE_SUFFIXES))})")
    return files


def stamp_from_name(path: Path) -> int | None:
    """Capture time [ns] from a file name, or None.

    ``1305031102.175304.png`` -> seconds with a fraction; an integer of 16+ digits ->
    nanoseconds; 13 digits -> milliseconds.  A plain counter ("000123") is no time.
    """
    stem = path.stem
    if not _NUMBER.match(stem):
        return None
    if "." in stem:
        whole, frac = stem.split(".")
        return int(whole) * 1_000_000_000 + int(frac.ljust(9, "0")[:9])
    if len(stem) >= 16:
        return int(stem)
    if len(stem) == 13:
        return int(stem) * 1_000_000
    return None
