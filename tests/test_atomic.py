"""tgg_cli.atomic: the one way tgg writes a file, the output rule, the lock."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from tgg_cli.atomic import (
    atomic_path,
    check_output,
    check_writable_folder,
    locked,
    write_json_atomic,
    write_text_atomic,
)
from tgg_cli.errors import InputError

ROOT = Path(__file__).resolve().parents[1]


def names(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_the_file_appears_only_when_the_writer_is_done(tmp_path):
    out = tmp_path / "a.mcap"
    with atomic_path(out) as tmp:
        assert tmp.parent == tmp_path and tmp.name.startswith(f".a.mcap.{os.getpid()}.")
        assert tmp.name.endswith(".part.mcap")  # libraries that go by the suffix
        tmp.write_text("new")
        assert not out.exists()
    assert out.read_text() == "new" and names(tmp_path) == ["a.mcap"]


def test_an_exception_leaves_the_old_file_and_nothing_else(tmp_path):
    out = tmp_path / "a.json"
    out.write_text("old")
    for exc in (ValueError, KeyboardInterrupt):
        with pytest.raises(exc), atomic_path(out) as tmp:
            tmp.write_text("half")
            raise exc()
    assert out.read_text() == "old" and names(tmp_path) == ["a.json"]


def test_folders_made_for_a_failed_write_are_removed(tmp_path):
    with pytest.raises(RuntimeError), atomic_path(tmp_path / "x" / "y" / "a.txt") as tmp:
        assert tmp.parent.is_dir()
        raise RuntimeError
    assert names(tmp_path) == []
    write_text_atomic(tmp_path / "x" / "y" / "a.txt", "kept")
    assert (tmp_path / "x" / "y" / "a.txt").read_text() == "kept"


def test_no_overwrite_refuses_a_file_that_appeared_meanwhile(tmp_path):
    out = tmp_path / "r.mcap"
    w = atomic_path(out, overwrite=False)
    w.open().write_text("mine")
    out.write_text("theirs")
    with pytest.raises(InputError, match="already exists"):
        w.commit()
    assert out.read_text() == "theirs" and names(tmp_path) == ["r.mcap"]


def test_json_is_written_with_the_usual_file_mode(tmp_path):
    p = write_json_atomic(tmp_path / "k.json", {"a": [1, 2]})
    assert json.loads(p.read_text()) == {"a": [1, 2]}
    umask = os.umask(0)
    os.umask(umask)
    assert p.stat().st_mode & 0o777 == 0o666 & ~umask


def test_a_dead_process_leftovers_go_with_the_next_write(tmp_path):
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True
    ).stdout.strip()
    stale = tmp_path / f".a.txt.{dead}.abcd1234.part.txt"
    live = tmp_path / f".a.txt.{os.getpid()}.efgh5678.part.txt"  # a writer still at it
    other = tmp_path / f".b.txt.{dead}.abcd1234.part.txt"  # another target's
    for p in (stale, live, other):
        p.write_text("half")
    write_text_atomic(tmp_path / "a.txt", "done")
    assert names(tmp_path) == sorted(["a.txt", live.name, other.name])


def test_sigterm_leaves_no_temporary_file(tmp_path):
    code = textwrap.dedent(f"""
        import os, signal
        from tgg_cli.atomic import atomic_path
        with atomic_path({str(tmp_path / "sub" / "a.bin")!r}) as tmp:
            tmp.write_bytes(b"half")
            os.kill(os.getpid(), signal.SIGTERM)
            raise SystemExit("not reached")
    """)
    p = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        timeout=60,
    )
    assert p.returncode == 128 + signal.SIGTERM, p.stderr
    assert names(tmp_path) == []


@pytest.mark.parametrize(
    "make, says",
    [
        (lambda d: (d / "out.mcap").write_text("x"), "already exists"),
        (lambda d: (d / "out.mcap").mkdir(), "is a folder"),
    ],
)
def test_check_output_refuses(tmp_path, make, says):
    make(tmp_path)
    with pytest.raises(InputError, match=says):
        check_output(tmp_path / "out.mcap")


def test_check_output_forced_and_missing_folders(tmp_path):
    (tmp_path / "out.mcap").write_text("x")
    assert check_output(tmp_path / "out.mcap", force=True) == tmp_path / "out.mcap"
    assert check_output(tmp_path / "new" / "dir" / "out.mcap") == tmp_path / "new/dir/out.mcap"
    assert names(tmp_path) == ["out.mcap"]  # the check makes no folder


def test_check_writable_folder_under_a_file_or_a_broken_link(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(InputError, match="f is a file"):
        check_writable_folder(tmp_path / "f" / "sub")
    (tmp_path / "link").symlink_to(tmp_path / "nowhere")
    with pytest.raises(InputError, match="broken link"):
        check_output(tmp_path / "link" / "a.json")


def test_lock_serialises_read_modify_write(tmp_path):
    """Two writers adding to one count: with the lock no update is lost."""
    path = tmp_path / "K.json"
    write_json_atomic(path, {"n": 0})
    waited = []

    def add(k: int) -> None:
        for _ in range(k):
            with locked(path, on_wait=lambda: waited.append(1)):
                n = json.loads(path.read_text())["n"]
                time.sleep(0.002)
                write_json_atomic(path, {"n": n + 1})

    threads = [threading.Thread(target=add, args=(15,)) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert json.loads(path.read_text())["n"] == 30
    assert waited  # they did take turns
    assert names(tmp_path) == ["K.json"]  # the lock file went with the lock
