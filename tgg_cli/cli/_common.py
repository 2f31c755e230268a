"""What every command shares: error handling, consoles, JSON output, safe text.

:func:`handle_errors` is the one place where an expected error becomes a one-line
message on stderr and exit code 2: a :class:`TggError` from the library, an ``OSError``
(a file that cannot be read or written), and -- through :class:`TggGroup` -- typer's own
usage errors.  Messages and untrusted text (utterances, names from files) are printed as
plain text: never read as Rich markup, control characters escaped.
"""

from __future__ import annotations

import codecs
import functools
import json
import os
import re
import sys
import tempfile
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any, TypeVar

import typer
from rich.console import Console
from rich.text import Text
from typer._click.exceptions import ClickException
from typer.core import TyperGroup

from tgg_cli.errors import TggError

F = TypeVar("F", bound=Callable[..., Any])

# progress bars, logs and warnings go to stderr so that --json output stays clean
err_console = Console(stderr=True)
out_console = Console()

# C0 and C1 controls (tab and newline too: a message is one line), line and paragraph
# separators, bidirectional overrides, and lone surrogates (not encodable)
_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069\ud800-\udfff]")


def printable(text: object) -> str:
    """``text`` with control characters written as escapes (``\\x1b``, ``\\n``)."""
    return _UNPRINTABLE.sub(lambda m: repr(m.group())[1:-1], str(text))


def plain(text: object, style: str = "") -> Text:
    """Untrusted text as a Rich renderable: no markup, control characters escaped."""
    return Text(printable(text), style=style)


def error(msg: object) -> None:
    """``error: MSG`` on stderr, one line."""
    err_console.print(
        Text.assemble(("error:", "bold red"), " ", printable(msg)), highlight=False, soft_wrap=True
    )


def warn(msg: object) -> None:
    """``warning: MSG`` on stderr, one line."""
    err_console.print(
        Text.assemble(("warning:", "yellow"), " ", printable(msg)), highlight=False, soft_wrap=True
    )


def note(msg: object) -> None:
    """A progress or result line on stderr (``wrote FILE``), as plain text."""
    err_console.print(plain(msg), highlight=False, soft_wrap=True)


def one_line(e: BaseException) -> str:
    """An exception's message on one line (an OSError: ``FILE: what went wrong``)."""
    if isinstance(e, OSError) and e.strerror:
        names = [str(n) for n in (e.filename, e.filename2) if n is not None]
        msg = f"{' -> '.join(names)}: {e.strerror}" if names else e.strerror
    else:
        msg = str(e).strip()
    return " ".join(ln.strip() for ln in msg.splitlines() if ln.strip()) or type(e).__name__


def handle_errors(fn: F) -> F:
    """Run a command: a TggError or OSError becomes one line on stderr and exit code 2.

    What C libraries write on the process's stderr meanwhile (libpng, libjpeg, ffmpeg,
    Rerun) is kept out of tgg's output; when the command fails, the last such line is
    added to the message.
    """

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        native: list[str] = []
        try:
            with native_stderr_folded(native):
                return fn(*args, **kwargs)
        except (TggError, OSError) as e:
            msg = one_line(e)
            if native:
                msg += f" (library message: {native[-1]})"
            error(msg)
            raise typer.Exit(2) from None
        except KeyboardInterrupt:
            note("interrupted")
            raise typer.Exit(130) from None
        except BaseException:
            if native:  # a bug: show what the libraries said before the traceback
                sys.stderr.write("\n".join(native) + "\n")
            raise

    return wrapper  # type: ignore[return-value]


@contextmanager
def native_stderr_folded(lines: list[str]) -> Iterator[None]:
    """Send file descriptor 2 (where C libraries write) to a temporary file for the
    block, Python's ``sys.stderr`` still to the terminal; the lines caught are appended
    to ``lines`` at the end."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError, AttributeError):
        yield
        return
    python_stderr = sys.stderr
    swapped = False
    with tempfile.TemporaryFile() as caught:
        try:
            if python_stderr.fileno() == 2:
                sys.stderr = open(
                    os.dup(saved),
                    "w",
                    buffering=1,  # noqa: SIM115
                    encoding=getattr(python_stderr, "encoding", None) or "utf-8",
                    errors="backslashreplace",
                )
                swapped = True
        except (OSError, ValueError, AttributeError):
            pass
        os.dup2(caught.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            if swapped:
                sys.stderr.close()
                sys.stderr = python_stderr
            caught.seek(0)
            said = caught.read().decode("utf-8", "replace")
            lines += [printable(ln.strip()) for ln in said.splitlines() if ln.strip()]


class TggGroup(TyperGroup):
    """The root command: typer's usage errors as one line (not a boxed panel)."""

    def main(
        self,
        args: Sequence[str] | None = None,
        prog_name: str | None = None,
        complete_var: str | None = None,
        standalone_mode: bool = True,
        **extra: Any,
    ) -> Any:
        if not standalone_mode:
            return super().main(args, prog_name, complete_var, False, **extra)
        try:
            code = super().main(args, prog_name, complete_var, False, **extra)
        except ClickException as e:
            if type(e).__name__ == "NoArgsIsHelpError":  # the help is the answer
                e.show()
            else:
                ctx = getattr(e, "ctx", None)
                where = f"{ctx.command_path}: " if ctx is not None else ""
                hint = f" (see {ctx.command_path} --help)" if ctx is not None else ""
                error(f"{where}{e.format_message()}{hint}")
            sys.exit(e.exit_code)
        except typer.Abort:
            note("interrupted")
            sys.exit(130)
        sys.exit(code if isinstance(code, int) else 0)


def print_json(doc: Any) -> None:
    """Print one JSON document on stdout, and nothing else there."""
    out = sys.stdout
    utf8 = codecs.lookup(getattr(out, "encoding", None) or "utf-8").name == "utf-8"
    text = json.dumps(doc, indent=2, ensure_ascii=not utf8, default=_default) + "\n"
    if hasattr(out, "buffer"):
        out.flush()
        out.buffer.write(text.encode("utf-8", "backslashreplace"))  # lone surrogate: \udcff
        out.buffer.flush()
    else:
        out.write(text)
        out.flush()


def _default(o: Any) -> Any:
    import numpy as np

    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, tuple | set | frozenset):
        return list(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
