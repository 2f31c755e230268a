"""The ``tgg`` command line: one thin module per command group (typer).

Each module has ``register(app)``; commands parse arguments and call a library
function.  Heavy imports happen inside the commands so that ``tgg --help`` is fast.
"""

from __future__ import annotations

import os

import typer

from tgg_cli import __version__
from tgg_cli.cli._common import TggGroup

os.environ.setdefault("MUJOCO_GL", "egl")

app = typer.Typer(
    name="tgg",
    cls=TggGroup,
    help="Temporal Grounding Graphs: ground what a person says in what the robot has "
    "seen and been told (Paul et al., IJCAI 2017).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"tgg {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Temporal Grounding Graphs for a tabletop robot."""


from tgg_cli.cli import (  # noqa: E402
    bench,
    corpus,
    detect,
    evaluate,
    ground,
    ingest,
    parse,
    simulate,
    train,
)

for _module in (ingest, corpus, detect, parse, ground, simulate, evaluate, train, bench):
    _module.register(app)
