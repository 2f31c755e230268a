"""`tgg train detector|tracker|dcg` — fit the shipped models from the corpus."""

from __future__ import annotations

from pathlib import Path

import typer

from tgg_cli.cli._common import handle_errors, note

train_app = typer.Typer(
    help="Train the detector, the sentence tracker or the DCG; the "
    "parameters are written into tgg_cli/models/.",
    no_args_is_help=True,
)

DEFAULT_CORPUS = Path("recordings/corpus")


@train_app.command("detector")
@handle_errors
def detector(
    corpus_dirs: list[Path] | None = typer.Argument(
        None,
        help="Built corpora (tgg corpus build); default: recordings/corpus and "
        "recordings/detector-cans, the can scenes, built from "
        "corpus/detector/cans.yaml if missing.",
    ),
    out: Path = typer.Option(None, "-o", "--out", help="Model file (default: the shipped one)."),
    seed: int = typer.Option(0, help="Random seed."),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite OUT if it exists."),
) -> None:
    """Train the colour-histogram SVM detector from the label frames of one or more corpora."""
    from tgg_cli.perception.detector import DEFAULT_MODEL
    from tgg_cli.perception.training import (
        CANS_SPEC,
        DEFAULT_CORPUS_DIRS,
        ensure_can_scenes,
        train_detector,
    )

    _check_out(out, force, default=DEFAULT_MODEL)
    if not corpus_dirs:
        cans = DEFAULT_CORPUS_DIRS[1]
        if not (cans / "index.json").is_file():
            note(
                f"{cans} is missing: building the detector's can scenes from {CANS_SPEC} "
                f"first (under a minute)"
            )
            ensure_can_scenes(cans)
        corpus_dirs = list(DEFAULT_CORPUS_DIRS)
    note("training the detector on " + ", ".join(map(str, corpus_dirs)))
    path = train_detector(corpus_dirs, out=out, seed=seed)
    note(f"wrote {path}")


@train_app.command("tracker")
@handle_errors
def tracker(
    corpus_dir: Path = typer.Argument(DEFAULT_CORPUS, help="A built corpus (tgg corpus build)."),
    out: Path = typer.Option(
        None, "-o", "--out", help="Parameter file (default: the shipped one)."
    ),
    seed: int = typer.Option(0, help="Random seed."),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite OUT if it exists."),
) -> None:
    """Learn the predicate HMMs by EM from captioned seed clips (no track labels)."""
    from tgg_cli.tracker.model import DEFAULT_PATH
    from tgg_cli.tracker.training import train_tracker

    _check_out(out, force, default=DEFAULT_PATH)
    path = train_tracker(corpus_dir, out=out, seed=seed)
    note(f"wrote {path}")


@train_app.command("dcg")
@handle_errors
def dcg(
    data_dir: Path = typer.Argument(Path("corpus/dcg"), help="DCG training instructions."),
    out: Path = typer.Option(None, "-o", "--out", help="Weight file (default: the shipped one)."),
    l2: float = typer.Option(1.0, help="L2 regularisation strength."),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite OUT if it exists."),
) -> None:
    """Fit the DCG's log-linear factors with L-BFGS."""
    from tgg_cli.imperative.dcg import DEFAULT_PATH
    from tgg_cli.imperative.training import train_dcg

    _check_out(out, force, default=DEFAULT_PATH)
    path = train_dcg(data_dir, out=out, l2=l2)
    note(f"wrote {path}")


def _check_out(out: Path | None, force: bool, default: Path) -> None:
    """Before training: ``-o OUT`` follows the output rule; without it the shipped model
    file ``default`` is the one replaced (that is what training is for)."""
    from tgg_cli.atomic import check_output

    check_output(out if out is not None else default, force=force or out is None)


def register(app: typer.Typer) -> None:
    app.add_typer(train_app, name="train")
