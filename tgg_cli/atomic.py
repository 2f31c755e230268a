"""Writing a file: the output rule, a file that appears only when complete, and a lock.

Every file tgg writes goes through :class:`atomic_path`: the writer writes a temporary
file beside the target (``.NAME.PID.XXXXXXXX.part`` plus NAME's suffix, so that libraries
that choose a format by the file name still can), which is renamed over the target only
when the writer finished without an exception.  On an exception -- KeyboardInterrupt,
SIGTERM and SIGHUP included -- the temporary file is removed, and so are the folders made
for it: a target is either as it was or complete.  A temporary file left by a process
that no longer runs (killed with SIGKILL, a power cut) is removed by the next write of
the same target.

The output rule, the same for every command (README, "Output files"): before any work
starts, :func:`check_output` refuses a file that exists (unless ``force``), a folder
where a file is wanted, and a place that cannot be written; missing parent folders are
created when the file is written.

:func:`locked` serialises the read-modify-write of one file by several processes (two
``tgg ground --state K.json`` at once).
"""

from __future__ import annotations

import atexit
import errno
import fcntl
import glob
import json
import os
import signal
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from tgg_cli.errors import InputError

# temporary files and lock files in use: path -> id of the process that made it (a forked
# child inherits the table and must not remove its parent's files)
_LIVE: dict[str, int] = {}


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_umask()  # what open() would give a new file (mkstemp gives 0600)


def _remove_live() -> None:
    pid = os.getpid()
    for path, owner in list(_LIVE.items()):
        if owner == pid:
            try:
                os.unlink(path)
            except OSError:
                pass
            _LIVE.pop(path, None)


def _on_signal(signum: int, frame: Any) -> None:
    """SIGTERM / SIGHUP: remove this process's temporary files, then end as interrupted."""
    _remove_live()
    raise SystemExit(128 + signum)


def _install_signal_cleanup() -> None:
    """Clean up on SIGTERM and SIGHUP too (their default action skips ``finally``).

    Only from the main thread, and only where nobody has set a handler of their own.
    """
    if threading.current_thread() is not threading.main_thread():
        return
    for sig in (signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(sig) is signal.SIG_DFL:
            signal.signal(sig, _on_signal)


atexit.register(_remove_live)


# --- the output rule ------------------------------------------------------------------------


def check_output(path: str | os.PathLike, *, force: bool = False) -> Path:
    """Refuse an output file that exists (unless ``force``), is a folder, or cannot be
    written; returns the Path.  Call it for every output before the work starts."""
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{p}: is a folder, expected a file name to write")
    if (p.exists() or p.is_symlink()) and not force:
        raise InputError(f"{p}: already exists (use --force to overwrite)")
    check_writable_folder(p.parent, target=p)
    return p


def check_writable_folder(
    folder: str | os.PathLike, *, target: str | os.PathLike | None = None
) -> Path:
    """Refuse a folder that cannot be made or written in; returns the Path.

    A folder that does not exist yet is fine when its nearest existing parent can be
    written (it is made when the first file is written into it).  ``target`` (the file
    to be written, default the folder) is what the message names first.
    """
    f = Path(folder)
    what = Path(target) if target is not None else f
    existing = f
    while not existing.exists():
        if existing.is_symlink():
            raise InputError(f"{what}: cannot write it, {existing} is a broken link")
        existing = existing.parent
    if not existing.is_dir():
        raise InputError(f"{what}: cannot write it, {existing} is a file, not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=".tgg-probe-", dir=existing)
    except OSError as e:
        raise InputError(f"{what}: cannot write in {existing} ({e.strerror or e})") from None
    os.close(fd)
    os.unlink(probe)
    return f


# --- the atomic write -----------------------------------------------------------------------


class atomic_path:  # noqa: N801 - used like a function: ``with atomic_path(p) as tmp``
    """A temporary path beside ``path`` that becomes ``path`` when the writer is done.

    ``with atomic_path(out) as tmp: write(tmp)``: on a normal exit ``tmp`` is renamed
    over ``out``; on an exception it is removed (with the folders made for it) and
    ``out`` is left as it was.  :meth:`commit` and :meth:`discard` do the same for a
    writer that cannot live inside one ``with`` block (:class:`RecordingWriter`).

    Parameters
    ----------
    path : the file to write
    overwrite : replace an existing ``path``; with False, a file that appeared at
        ``path`` meanwhile is an :class:`InputError` and is left untouched
    """

    def __init__(self, path: str | os.PathLike, *, overwrite: bool = True) -> None:
        self.path = Path(path)
        self.overwrite = overwrite
        self.tmp: Path | None = None
        self._made: list[Path] = []

    def __enter__(self) -> Path:
        return self.open()

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.commit()
        else:
            self.discard()

    def open(self) -> Path:
        """Make the temporary file (and the missing folders above it); returns its path."""
        parent = self.path.parent
        try:
            self._made = _make_folders(parent)
            _remove_stale(self.path)
            fd, tmp = tempfile.mkstemp(
                prefix=f".{self.path.name}.{os.getpid()}.",
                suffix=".part" + self.path.suffix,
                dir=parent,
            )
        except OSError as e:
            self.discard()
            raise InputError(f"{self.path}: cannot write there ({e.strerror or e})") from None
        os.close(fd)
        _LIVE[tmp] = os.getpid()
        _install_signal_cleanup()
        self.tmp = Path(tmp)
        return self.tmp

    def commit(self) -> Path:
        """Move the finished temporary file into place; returns the path."""
        tmp = self.tmp
        if tmp is None:
            raise RuntimeError("atomic_path: nothing to commit")
        try:
            os.chmod(tmp, _FILE_MODE)
            if self.overwrite:
                os.replace(tmp, self.path)
            else:
                _move_new(tmp, self.path)
        except BaseException as e:
            self.discard()
            if isinstance(e, OSError):
                raise InputError(f"{self.path}: cannot write ({e.strerror or e})") from None
            raise
        _LIVE.pop(str(tmp), None)
        self.tmp = None
        self._made = []
        return self.path

    def discard(self) -> None:
        """Remove the temporary file and the folders made for it; the target stays as it was."""
        if self.tmp is not None:
            try:
                self.tmp.unlink(missing_ok=True)
            except OSError:
                pass
            _LIVE.pop(str(self.tmp), None)
            self.tmp = None
        for folder in reversed(self._made):
            try:
                folder.rmdir()
            except OSError:
                break
        self._made = []


def _remove_stale(path: Path) -> None:
    """Remove temporary files of ``path`` whose writing process is gone."""
    head = f".{path.name}."
    for p in path.parent.glob(glob.escape(head) + "*.part*"):
        pid = p.name[len(head) :].split(".", 1)[0]
        if pid.isdigit() and not _running(int(pid)):
            try:
                p.unlink()
            except OSError:
                pass


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def _make_folders(folder: Path) -> list[Path]:
    """Make ``folder`` and its missing parents; returns those made, outermost first."""
    missing = []
    f = folder
    while not f.exists():
        missing.append(f)
        f = f.parent
    made = []
    for m in reversed(missing):
        try:
            m.mkdir()
        except FileExistsError:
            continue
        made.append(m)
    return made


def _move_new(tmp: Path, path: Path) -> None:
    """Move ``tmp`` to ``path`` only if nothing is there (a hard link fails if it exists)."""
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise InputError(f"{path}: already exists (use --force to overwrite)") from None
    except OSError as e:
        if e.errno not in (errno.EPERM, errno.ENOTSUP, errno.EXDEV, errno.EMLINK):
            raise
        if path.exists():  # a file system without hard links: check, then rename
            raise InputError(f"{path}: already exists (use --force to overwrite)") from None
        os.replace(tmp, path)
        return
    os.unlink(tmp)


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return Path(path)


def write_json_atomic(
    path: str | os.PathLike, doc: Any, *, indent: int | None = 2, sort_keys: bool = False
) -> Path:
    """Write ``doc`` as JSON to ``path`` atomically; on any error nothing is left behind."""
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=indent, sort_keys=sort_keys)
        f.write("\n")
    return Path(path)


# --- a lock for read-modify-write -----------------------------------------------------------


@contextmanager
def locked(path: str | os.PathLike, *, on_wait=None) -> Iterator[None]:
    """Hold an exclusive lock on ``path`` for the ``with`` block (other processes wait).

    The lock is a file ``.NAME.lock`` beside ``path``, removed when the block ends, so
    nothing is left behind.  ``on_wait()`` is called once if another process holds it.
    """
    p = Path(path)
    lock = p.with_name(f".{p.name}.lock")
    check_writable_folder(p.parent)
    made = _make_folders(p.parent)
    while True:
        fd = os.open(lock, os.O_RDWR | os.O_CREAT, _FILE_MODE)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if on_wait is not None:
                on_wait()
                on_wait = None
            fcntl.flock(fd, fcntl.LOCK_EX)
        try:
            same = os.fstat(fd).st_ino == os.stat(lock).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)  # the holder removed the file as we waited on it: take a new one
    _LIVE[str(lock)] = os.getpid()
    _install_signal_cleanup()
    try:
        yield
    finally:
        _LIVE.pop(str(lock), None)
        try:
            os.unlink(lock)
        except OSError:
            pass
        os.close(fd)
        for folder in reversed(made):  # folders made for a file that was never written
            try:
                folder.rmdir()
            except OSError:
                break
