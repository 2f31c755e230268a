"""Transcripts: what was said and when, from SRT, WebVTT, JSONL or plain text.

Every format gives :class:`Utterance` objects whose ``t`` is the *end* of speech in
seconds from the recording's start (the first frame); subtitle cues use their end
time.  A line that cannot be read raises :class:`InputError` naming the file and line.

Formats
-------
SRT    ``1`` / ``00:00:10,000 --> 00:00:12,500`` / text lines / blank line
WebVTT ``WEBVTT`` header, cues ``00:10.000 --> 00:12.500`` (hours optional), optional
       cue ids and settings, ``NOTE`` blocks; ``<v Name>`` voice tags give the speaker
JSONL  one object a line: ``{"t": 12.5, "text": "...", "speaker": "..."}``
plain  ``SECONDS TEXT`` a line; blank lines and ``#`` comments are skipped
"""

from __future__ import annotations

import math
import re
from pathlib import Path

from tgg_cli.errors import InputError
from tgg_cli.inputs import parse_json, read_text
from tgg_cli.recording.types import Utterance

FORMATS = frozenset({"srt", "vtt", "jsonl", "plain"})
MAX_SECONDS = 1e6  # an utterance time beyond this (11.6 days) is refused

_SUFFIXES = {
    ".srt": "srt",
    ".vtt": "vtt",
    ".webvtt": "vtt",
    ".jsonl": "jsonl",
    ".ndjson": "jsonl",
    ".txt": "plain",
}

_TS = r"(?:(\d+):)?(\d{1,2}):(\d{2})[.,](\d{1,3})"
_CUE = re.compile(rf"^\s*{_TS}\s*-->\s*{_TS}(?:\s+.*)?$")
_VOICE = re.compile(r"<v(?:\.[^ >]*)?\s+([^>]+)>")
_TAG = re.compile(r"</?[^>]+>")


def _seconds(h, m, s, frac) -> float:
    return int(h or 0) * 3600 + int(m) * 60 + int(s) + int(frac.ljust(3, "0")) / 1000.0


def detect_format(path: Path, text: str) -> str:
    """The transcript format from the file suffix, else from its first line."""
    fmt = _SUFFIXES.get(path.suffix.lower())
    if fmt:
        return fmt
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    if not lines:
        return "plain"
    if lines[0].lstrip("\ufeff").startswith("WEBVTT"):
        return "vtt"
    if lines[0].startswith("{"):
        return "jsonl"
    if len(lines) > 1 and lines[0].isdigit() and "-->" in lines[1]:
        return "srt"
    return "plain"


def read_transcript(path, fmt: str | None = None) -> list[Utterance]:
    """Read a transcript file; ``fmt`` in FORMATS or None to detect it.  Sorted by time."""
    p = Path(path)
    text = read_text(p, "transcript")
    fmt = fmt or detect_format(p, text)
    if fmt not in FORMATS:
        raise InputError(f"unknown transcript format {fmt!r}; expected one of {sorted(FORMATS)}")
    parse = {"srt": parse_srt, "vtt": parse_vtt, "jsonl": parse_jsonl, "plain": parse_plain}[fmt]
    out = parse(text, str(p))
    return sorted(out, key=lambda u: u.t)


def _check_time(t: float, where: str) -> float:
    if not math.isfinite(t) or not 0 <= t <= MAX_SECONDS:
        raise InputError(
            f"{where}: time {t:g} must be a number of seconds from 0 to "
            f"{MAX_SECONDS:g} (the recording's start to {MAX_SECONDS / 86400:.0f} "
            f"days after it)"
        )
    return t


def _check_text(text: str, where: str) -> str:
    """Refuse text that cannot be written as UTF-8 (a lone surrogate, e.g. ``\\ud800``)."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as e:
        bad = text[e.start]
        raise InputError(
            f"{where}: text holds {ascii(bad)}, a lone surrogate that is not a character"
        ) from None
    return text


def _cue_blocks(text: str):
    """(line number of first line, [lines]) for each blank-line-separated block."""
    block: list[str] = []
    start = 0
    for i, line in enumerate(text.splitlines(), 1):
        if line.strip():
            if not block:
                start = i
            block.append(line.rstrip())
        elif block:
            yield start, block
            block = []
    if block:
        yield start, block


def parse_srt(text: str, name: str = "<srt>") -> list[Utterance]:
    out = []
    for start, block in _cue_blocks(text):
        lines = block
        if lines[0].strip().isdigit():
            lines = lines[1:]
            start += 1
        if not lines:
            raise InputError(f"{name}:{start}: cue number without a time line")
        m = _CUE.match(lines[0])
        if not m:
            raise InputError(
                f"{name}:{start}: expected 'HH:MM:SS,mmm --> HH:MM:SS,mmm', got "
                f"{lines[0].strip()!r}"
            )
        end = _seconds(*m.groups()[4:])
        words = " ".join(_TAG.sub("", ln).strip() for ln in lines[1:]).strip()
        if not words:
            raise InputError(f"{name}:{start}: cue without text")
        out.append(Utterance(_check_time(end, f"{name}:{start}"), words))
    return out


def parse_vtt(text: str, name: str = "<vtt>") -> list[Utterance]:
    out = []
    blocks = list(_cue_blocks(text))
    if not blocks or not blocks[0][1][0].lstrip("\ufeff").startswith("WEBVTT"):
        raise InputError(f"{name}:1: a WebVTT file starts with 'WEBVTT'")
    for start, block in blocks[1:]:
        head = block[0].strip()
        if head.startswith(("NOTE", "STYLE", "REGION")):
            continue
        lines = block
        if "-->" not in lines[0]:  # a cue identifier
            lines = lines[1:]
            start += 1
        if not lines:
            raise InputError(f"{name}:{start}: cue identifier without a time line")
        m = _CUE.match(lines[0])
        if not m:
            raise InputError(
                f"{name}:{start}: expected 'MM:SS.mmm --> MM:SS.mmm', got {lines[0].strip()!r}"
            )
        end = _seconds(*m.groups()[4:])
        body = " ".join(ln.strip() for ln in lines[1:])
        v = _VOICE.search(body)
        speaker = v.group(1).strip() if v else "person"
        words = re.sub(r"\s+", " ", _TAG.sub("", body)).strip()
        if not words:
            raise InputError(f"{name}:{start}: cue without text")
        out.append(Utterance(_check_time(end, f"{name}:{start}"), words, speaker))
    return out


def parse_jsonl(text: str, name: str = "<jsonl>") -> list[Utterance]:
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        where = f"{name}:{i}"
        d = parse_json(line, where, "transcript line")
        if not isinstance(d, dict) or "t" not in d or "text" not in d:
            raise InputError(f'{where}: expected {{"t": SECONDS, "text": "...", "speaker": ...}}')
        try:
            t = float(d["t"])
        except (TypeError, ValueError):
            raise InputError(f"{where}: t={d['t']!r} is not a number") from None
        if not isinstance(d["text"], str) or not d["text"].strip():
            raise InputError(f"{where}: text must be a non-empty string")
        out.append(
            Utterance(
                _check_time(t, where),
                _check_text(d["text"].strip(), where),
                _check_text(str(d.get("speaker") or "person"), where),
            )
        )
    return out


def parse_plain(text: str, name: str = "<text>") -> list[Utterance]:
    out = []
    for i, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        head, _, rest = s.partition(" ")
        try:
            t = float(head.rstrip(":"))
        except ValueError:
            raise InputError(f"{name}:{i}: expected 'SECONDS TEXT', got {s!r}") from None
        if not rest.strip():
            raise InputError(f"{name}:{i}: no text after the time {head}")
        out.append(Utterance(_check_time(t, f"{name}:{i}"), rest.strip()))
    return out


def parse_say(value: str) -> Utterance:
    """``--say "12.5:pick up the cup"`` -> Utterance(12.5, "pick up the cup")."""
    head, sep, text = value.partition(":")
    try:
        t = float(head)
    except ValueError:
        t = float("nan")
    if not sep or not text.strip() or not math.isfinite(t) or t < 0:
        raise InputError(f"--say {value!r}: expected SECONDS:TEXT, e.g. '12.5:pick up the cup'")
    where = f"--say {ascii(value)}"
    return Utterance(_check_time(t, where), _check_text(text.strip(), where))
