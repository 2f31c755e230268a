"""A fast PNG decoder for ingest, on ISA-L's inflate (the ``isal`` package).

Decoding a 640x480 PNG is mostly zlib's inflate (about three quarters of OpenCV's time
on TUM-style frames), and ISA-L inflates the same stream about three times faster.  The rows are then
unfiltered here with numpy where that vectorises (filter types None, Sub and Up: whole
runs of rows at once), or handed to libpng through OpenCV as a stored (uncompressed)
zlib stream where it does not (Average, Paeth: each byte depends on the one before it),
so every filter type decodes, and libpng never inflates.

Only what ingest meets is decoded here: non-interlaced greyscale, RGB or RGBA at 8 or 16
bits per sample.  :func:`decode_png` returns None for anything else (palette, grey+alpha,
interlaced, transparency chunks, a damaged or truncated file, ``isal`` missing), and the
caller decodes with OpenCV as before, which also gives its usual error for a bad file.
Every chunk's CRC and the zlib stream's Adler-32 are checked, as libpng does.
"""

from __future__ import annotations

import struct
import sys
import zlib

import numpy as np

try:  # optional: without it decode_png always returns None (OpenCV decodes)
    from isal import isal_zlib as _isal
except ImportError:  # pragma: no cover - depends on the environment
    _isal = None

SIGNATURE = b"\x89PNG\r\n\x1a\n"
_IEND = b"\x00\x00\x00\x00IEND\xaeB`\x82"
_CHANNELS = {0: 1, 2: 3, 6: 4}  # colour type -> samples per pixel
# chunks that do not change the decoded samples (OpenCV ignores them too)
_HARMLESS = frozenset(
    {
        b"gAMA",
        b"cHRM",
        b"sRGB",
        b"iCCP",
        b"pHYs",
        b"tEXt",
        b"zTXt",
        b"iTXt",
        b"tIME",
        b"bKGD",
        b"sBIT",
        b"hIST",
        b"sPLT",
        b"eXIf",
    }
)
_FILTER_NONE, _FILTER_SUB, _FILTER_UP = 0, 1, 2
_LITTLE = sys.byteorder == "little"
_MAX_BYTES = 1 << 28  # larger images (by their IHDR) go to OpenCV

crc32 = _isal.crc32 if _isal is not None else zlib.crc32


def available() -> bool:
    """True when the fast path is on (``isal`` importable)."""
    return _isal is not None


def decode_png(data: bytes | memoryview) -> np.ndarray | None:
    """PNG bytes -> samples in the file's channel order, or None if not handled here.

    Returns uint8 or native-endian uint16; shape (H, W) for greyscale, (H, W, 3) RGB,
    (H, W, 4) RGBA.  The array is freshly allocated and writable.
    """
    if _isal is None:
        return None
    buf = memoryview(data)
    if bytes(buf[:8]) != SIGNATURE:
        return None
    ihdr = None
    ihdr_chunk = b""
    idat: list[memoryview] = []
    i, n = 8, len(buf)
    while True:
        if i + 12 > n:
            return None  # truncated: no IEND
        length, kind = struct.unpack_from(">I4s", buf, i)
        end = i + 8 + length
        if end + 4 > n:
            return None  # chunk cut short
        (crc,) = struct.unpack_from(">I", buf, end)
        if crc32(buf[i + 4 : end]) != crc:
            return None  # damaged
        if kind == b"IHDR":
            if length != 13 or ihdr is not None:
                return None
            ihdr = struct.unpack_from(">IIBBBBB", buf, i + 8)
            ihdr_chunk = bytes(buf[i : end + 4])
        elif kind == b"IDAT":
            idat.append(buf[i + 8 : end])
        elif kind == b"IEND":
            break
        elif kind not in _HARMLESS:
            return None  # PLTE, tRNS, APNG, unknown: not here
        i = end + 4
    if ihdr is None or not idat:
        return None
    width, height, bit_depth, colour_type, compression, filter_method, interlace = ihdr
    channels = _CHANNELS.get(colour_type)
    if (
        channels is None
        or bit_depth not in (8, 16)
        or compression
        or filter_method
        or interlace
        or width == 0
        or height == 0
    ):
        return None
    bpp = channels * bit_depth // 8  # bytes per pixel
    stride = width * bpp
    expected = height * (stride + 1)
    if expected > _MAX_BYTES:
        return None  # OpenCV applies its own size limits
    try:  # an output buffer of the right size at once (the default starts at 16 kB)
        raw = _isal.decompress(b"".join(idat) if len(idat) > 1 else idat[0], 15, expected + 64)
    except Exception:  # isal raises its own error type
        return None
    if len(raw) != expected:
        return None
    rows = np.frombuffer(raw, np.uint8).reshape(height, stride + 1)
    filters = rows[:, 0]
    if filters.max() > 4:
        return None
    if ((filters == 3) | (filters == 4)).any():
        return _decode_stored(ihdr_chunk, raw, height, width, channels, bit_depth)
    out = np.empty((height, stride), np.uint8)
    _unfilter(rows[:, 1:], filters, out, width, bpp, bit_depth)
    if bit_depth == 16:
        samples = out.view("<u2" if _LITTLE else ">u2")  # lanes were swapped while unfiltering
    else:
        samples = out
    if channels == 1:
        return samples.reshape(height, width)
    return samples.reshape(height, width, channels)


def _unfilter(
    data: np.ndarray, filters: np.ndarray, out: np.ndarray, width: int, bpp: int, bit_depth: int
) -> None:
    """Undo filter types None/Sub/Up, a run of equal-filter rows at a time.

    data, out : shape (H, stride) uint8 (filter bytes removed); filters : shape (H,).
    16-bit samples come out in native byte order: PNG filters work byte by byte, so the
    two bytes of each sample are unfiltered as separate lanes and written swapped.
    """
    h = data.shape[0]
    src = data.reshape(h, width, bpp)
    dst = out.reshape(h, width, bpp)
    if bit_depth == 16 and _LITTLE:  # big-endian file -> little-endian samples
        src = src.reshape(h, width, bpp // 2, 2)[..., ::-1]
        dst = dst.reshape(h, width, bpp // 2, 2)
    edges = np.flatnonzero(np.diff(filters)) + 1
    starts = np.concatenate(([0], edges)).tolist()
    ends = np.concatenate((edges, [h])).tolist()
    for s, e in zip(starts, ends, strict=True):
        kind = int(filters[s])
        if kind == _FILTER_NONE:
            dst[s:e] = src[s:e]
        elif kind == _FILTER_SUB:  # each byte adds the one bpp to its left
            np.cumsum(src[s:e], axis=1, dtype=np.uint8, out=dst[s:e])
        else:  # _FILTER_UP: each byte adds the one above
            np.cumsum(src[s:e], axis=0, dtype=np.uint8, out=dst[s:e])
            if s > 0:
                dst[s:e] += dst[s - 1]


def _decode_stored(
    ihdr_chunk: bytes, raw: bytes, height: int, width: int, channels: int, bit_depth: int
) -> np.ndarray | None:
    """Average/Paeth rows: libpng unfilters, from a stored (uncompressed) zlib stream."""
    import cv2

    z = stored_zlib(raw)
    body = b"IDAT" + z
    png = b"".join(
        (
            SIGNATURE,
            ihdr_chunk,
            struct.pack(">I", len(z)),
            body,
            struct.pack(">I", crc32(body)),
            _IEND,
        )
    )
    img = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        return None
    if channels == 3:
        return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    if channels == 4:
        return cv2.cvtColor(img, cv2.COLOR_BGRA2RGBA)
    expected = np.uint16 if bit_depth == 16 else np.uint8
    return img if img.dtype == expected and img.shape == (height, width) else None


def stored_zlib(raw: bytes) -> bytes:
    """``raw`` as a zlib stream of stored deflate blocks (no compression)."""
    mv = memoryview(raw)
    n = len(raw)
    parts = [b"\x78\x01"]
    for s in range(0, max(n, 1), 65535):
        block = mv[s : s + 65535]
        parts.append(
            struct.pack("<BHH", 1 if s + 65535 >= n else 0, len(block), len(block) ^ 0xFFFF)
        )
        parts.append(block)
    adler = (_isal.adler32 if _isal is not None else zlib.adler32)(raw)
    parts.append(struct.pack(">I", adler))
    return b"".join(parts)
