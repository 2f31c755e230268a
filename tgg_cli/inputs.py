"""Reading a file a user named: text, JSON or YAML, every failure an InputError.

The one place that turns what can go wrong when opening and decoding an input file
(missing, a folder, unreadable, not UTF-8, not JSON, nested too deeply to parse) into a
one-line message that names the file.  What the document must contain is checked by
its reader (``FactState.from_json``, ``Plan.from_json``, ...).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from tgg_cli.errors import InputError


def read_bytes(path: str | os.PathLike, what: str = "file") -> bytes:
    """The bytes of ``path``; ``what`` says what it should be ("fact state")."""
    p = Path(path)
    try:
        return p.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{p}: no such file (expected a {what})") from None
    except IsADirectoryError:
        raise InputError(f"{p}: is a folder, expected a {what}") from None
    except OSError as e:
        raise InputError(f"{p}: cannot read the {what} ({e.strerror or e})") from None


def read_text(path: str | os.PathLike, what: str = "file") -> str:
    """The UTF-8 text of ``path`` (a byte-order mark is dropped)."""
    data = read_bytes(path, what)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError(
            f"{path}: not UTF-8 text (byte 0x{data[e.start]:02x} at offset "
            f"{e.start}), so not a {what}"
        ) from None


def parse_json(text: str, where: str, what: str = "document") -> Any:
    """``json.loads`` with the failures as InputErrors naming ``where``."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise InputError(f"{where}:{e.lineno}:{e.colno}: not a JSON {what} ({e.msg})") from None
    except RecursionError:
        raise InputError(f"{where}: JSON nested too deeply to read as a {what}") from None


def read_json(path: str | os.PathLike, what: str = "document") -> Any:
    """The JSON document in ``path``; ``what`` names it in messages ("plan")."""
    return parse_json(read_text(path, f"JSON {what}"), str(path), what)


def read_yaml(path: str | os.PathLike, what: str = "document") -> Any:
    """The YAML (or JSON) document in ``path``, safe loader."""
    import yaml

    text = read_text(path, f"YAML {what}")
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else str(path)
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(f"{where}: not a YAML {what} ({problem})") from None
    except RecursionError:
        raise InputError(f"{path}: YAML nested too deeply to read as a {what}") from None
