"""`tgg corpus build|check` — render the evaluation corpus, and replay its ground truth."""

from __future__ import annotations

import os
from pathlib import Path

import typer

from tgg_cli.cli._common import handle_errors, note, print_json, printable, warn
from tgg_cli.errors import InputError

corpus_app = typer.Typer(
    help="The evaluation corpus: a simulated tabletop, rendered RGB-D "
    "recordings with annotations (paper §4.2).",
    no_args_is_help=True,
)


@corpus_app.command("build")
@handle_errors
def build(
    out: Path | None = typer.Option(
        None,
        "-o",
        "--out",
        help="Folder to write index.json, clips/, episodes/, labels/ "
        "into [default: recordings/corpus, or recordings/SPEC "
        "for --spec SPEC.yaml].",
    ),
    seed: int = typer.Option(0, "--seed", help="Seed of the built-in corpus."),
    episodes: int | None = typer.Option(
        None, "--episodes", min=0, help="Only the first N episodes (and N seed clips)."
    ),
    clips: int | None = typer.Option(None, "--clips", min=0, help="Only the first N seed clips."),
    spec: Path | None = typer.Option(
        None,
        "--spec",
        exists=True,
        dir_okay=False,
        help="Render the episodes of this spec file instead (docs/corpus.md).",
    ),
    workers: int = typer.Option(
        min(2, os.cpu_count() or 1), "--workers", "-j", min=1, help="Parallel render processes."
    ),
    max_frames: int | None = typer.Option(
        None, "--max-frames", min=1, help="Cut every recording at N frames (quick tests)."
    ),
    fresh: bool = typer.Option(
        False,
        "--fresh",
        help="Render everything again (default: keep unchanged "
        "recordings of an earlier build in the folder).",
    ),
    write_spec: Path | None = typer.Option(
        None, "--write-spec", help="Write the plan as a spec file; render nothing."
    ),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite the --write-spec file."),
    dry_run: bool = typer.Option(
        False, "--dry-run", help="Print what would be rendered; render nothing."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
) -> None:
    """Render the corpus: one MCAP per seed clip and per episode, labels, and index.json."""
    from tgg_cli import corpus
    from tgg_cli.atomic import check_output, check_writable_folder

    if write_spec is not None:
        check_output(write_spec, force=force)
        p = corpus.export_spec(write_spec, seed=seed, episodes=episodes, clips=clips, spec=spec)
        if json_out:
            print_json({"spec": str(p)})
        else:
            note(f"wrote {p}")
        return
    if dry_run:
        doc = corpus.dry_run(seed=seed, episodes=episodes, clips=clips, spec=spec)
        if json_out:
            print_json(doc)
        else:
            for e in doc["episodes"]:
                says = " / ".join(s["text"] for s in e["sentences"])
                typer.echo(
                    printable(
                        f"{e['id']:6s} {e['kind']:5s} {len(e['clips'])} clip(s)  "
                        f"{says + ' / ' if says else ''}{e['command']['text']}  "
                        f"-> {e['expected']['action'] if e['expected'] else '?'} "
                        f"{e['expected']['targets'] if e['expected'] else ''}"
                    )
                )
            typer.echo(f"{len(doc['clips'])} seed clips, {len(doc['episodes'])} episodes")
        return
    if out is None:
        out = Path("recordings") / spec.stem if spec is not None else corpus.DEFAULT_DIR
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: is a file, expected a folder to build the corpus in")
    check_writable_folder(out)
    index = corpus.build_corpus(
        out,
        seed=seed,
        episodes=episodes,
        clips=clips,
        spec=spec,
        workers=workers,
        progress=not json_out,
        max_frames=max_frames,
        reuse=not fresh,
    )
    doc = corpus.load_index(out)
    fig = doc["figures"]
    if json_out:
        print_json({"index": str(index), **fig})
        return
    note(
        f"wrote {fig['recordings']} recordings ({fig['frames']} frames, "
        f"{fig['disk_mb']:.1f} MB) in {fig['build_minutes']:.2f} min -> {index}"
    )
    if fig["ill_posed"]:
        warn(
            f"commands not picking out one object in the simulation: {', '.join(fig['ill_posed'])}"
        )
    if fig["disagree_with_spec"]:
        warn(
            f"the simulation disagrees with the spec's expected answer: "
            f"{', '.join(fig['disagree_with_spec'])}"
        )


@corpus_app.command("check")
@handle_errors
def check(
    corpus_dir: Path = typer.Argument(
        Path("recordings/corpus"), exists=True, file_okay=False, help="A built corpus folder."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
) -> None:
    """Replay each episode's simulated ground truth and confirm its annotation (exit 1 if not)."""
    from tgg_cli import corpus

    rep = corpus.check_corpus(corpus_dir)
    if json_out:
        print_json(rep)
    else:
        for p in rep["problems"]:
            typer.echo(printable(f"problem: {p}"))
        typer.echo(
            f"episodes {rep['episodes_ok']}/{rep['episodes']} confirmed, "
            f"seed clips {rep['clips_ok']}/{rep['clips']} show their action"
        )
    if not rep["ok"]:
        raise typer.Exit(1)


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.add_typer(corpus_app, name="corpus")
