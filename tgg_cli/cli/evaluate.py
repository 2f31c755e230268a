"""`tgg eval corpus` — the whole pipeline on the whole corpus, beside the paper's table."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Any

import typer

from tgg_cli.cli._common import err_console, handle_errors, note, out_console, plain, print_json

eval_app = typer.Typer(
    help="Evaluate the pipeline on the corpus (paper §4.2).", no_args_is_help=True
)


class Executor(StrEnum):
    process = "process"
    ray = "ray"
    serial = "serial"


@eval_app.command("corpus")
@handle_errors
def corpus(
    corpus_dirs: list[Path] = typer.Argument(
        None,
        help="Built corpus folders, each an evaluation set reported on its own line "
        "(default recordings/corpus/; e.g. also recordings/adversarial/, built with "
        "`tgg corpus build --spec corpus/sets/adversarial.yaml -o recordings/adversarial`).",
    ),
    workers: int = typer.Option(2, "--workers", "-j", min=1, help="Worker processes."),
    executor: Executor = typer.Option(Executor.process, help="Where episodes run."),
    address: str = typer.Option(None, help="Ray cluster HOST:PORT (with --executor ray)."),
    simulate: bool = typer.Option(
        True, "--simulate/--no-simulate", help="Simulate the plans of correctly grounded commands."
    ),
    limit: int = typer.Option(None, min=1, help="Only the first N episodes."),
    build: bool = typer.Option(
        True, "--build/--no-build", help="Build the corpus first when DIR has none."
    ),
    rrd: Path = typer.Option(
        None,
        "--rrd",
        help="Write a Rerun recording of the first failing episode (or the first episode) here.",
        dir_okay=False,
    ),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite the --rrd file."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Ground every corpus episode and compare action + targets with the annotation.

    An ill-posed command (it refers to nothing, or to several objects where it means
    one) is correct only when refused; a wrong action is a command executed on the
    wrong objects or executed when it should have been refused.
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from tgg_cli.atomic import check_output, check_writable_folder
    from tgg_cli.errors import InputError
    from tgg_cli.evaluation import evaluate_corpus

    corpus_dirs = list(corpus_dirs or [Path("recordings/corpus")])
    corpus_dir = corpus_dirs[0]
    if rrd is not None:
        check_output(rrd, force=force)
    for d in corpus_dirs[1:]:
        if not (d / "index.json").exists():
            raise InputError(
                f"{d}: no corpus here; build it with `tgg corpus build --spec SPEC -o {d}`"
            )
    if not (corpus_dir / "index.json").exists():
        if not build:
            raise InputError(
                f"{corpus_dir}: no corpus here; build it with `tgg corpus build -o {corpus_dir}`"
            )
        check_writable_folder(corpus_dir)
        note(f"no corpus at {corpus_dir}: building it first (`tgg corpus build -o {corpus_dir}`)…")
        from tgg_cli.corpus import build_corpus

        build_corpus(corpus_dir, workers=workers, progress=True)

    with Progress(
        TextColumn("[bold]eval"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[acc]}"),
        TimeElapsedColumn(),
        console=err_console,
        transient=True,
    ) as bar:
        task = bar.add_task("eval", total=None, acc="")
        seen = {"n": 0, "ok": 0}

        def on_result(r: dict[str, Any]) -> None:
            seen["n"] += 1
            seen["ok"] += int(r["correct"])
            bar.update(task, advance=1, acc=f"{seen['ok']}/{seen['n']} correct")

        from tgg_cli.evaluation.runner import episode_paths

        n = sum(min(len(episode_paths(d)), limit or 10**9) for d in corpus_dirs)
        bar.update(task, total=n)
        report = evaluate_corpus(
            corpus_dirs,
            workers=workers,
            executor=executor.value,
            address=address,
            simulate=simulate,
            limit=limit,
            on_result=on_result,
        )
    doc = report.to_json()
    if rrd is not None:
        from tgg_cli.grounding import ground_recording

        eps = report.episodes
        pick = next((e for e in eps if not e["correct"]), eps[0] if eps else None)
        if pick is not None:
            from tgg_cli.viz.episode import write_grounding_rrd

            rep = ground_recording(pick["path"], plan=True)
            write_grounding_rrd(pick["path"], rep, rrd)
            note(f"wrote {rrd} ({pick['episode']}); open it with `rerun {rrd}`")
    if json_out:
        print_json(doc)
    else:
        print_report(doc)


def print_report(doc: dict[str, Any]) -> None:
    from rich.table import Table

    acc = doc["accuracy_detail"]
    t = Table(title=f"tgg eval corpus — {doc['episodes']} episodes", title_justify="left")
    for c in ("", "correct", "accuracy", "95 % CI", "paper"):
        t.add_column(c, justify="right" if c else "left")
    for k, label in (("all", "overall"), ("short", "short"), ("long", "long")):
        a = acc[k]
        t.add_row(
            label,
            f"{a['correct']}/{a['n']}",
            f"{100 * a['accuracy']:.1f} %",
            f"{100 * a['ci95'][0]:.1f}–{100 * a['ci95'][1]:.1f} %",
            f"{100 * doc['paper'][k]:.1f} %",
        )
    t.add_row("chance", "", f"{100 * doc['chance']:.1f} %", "", "3.7 %")
    if doc["plan_success"] is not None:
        s = doc["plan_success_detail"]
        t.add_row(
            "plan success",
            f"{s['correct']}/{s['n']}",
            f"{100 * s['accuracy']:.1f} %",
            f"{100 * s['ci95'][0]:.1f}–{100 * s['ci95'][1]:.1f} %",
            "",
        )
    out_console.print(t)
    st = Table(title="evaluation sets", title_justify="left")
    for c in ("set", "episodes", "accuracy", "well-posed", "refused_right", "wrong_actions"):
        st.add_column(c, justify="left" if c == "set" else "right")
    for name, s in doc["sets"].items():
        st.add_row(
            plain(name or "corpus"),
            str(s["episodes"]),
            f"{100 * s['accuracy']:.1f} %",
            f"{100 * s['well_posed_accuracy']:.1f} % of {s['well_posed']}",
            "—"
            if s["refused_right"] is None
            else f"{100 * s['refused_right']:.1f} % of {s['ill_posed']}",
            str(s["wrong_actions"]),
        )
    out_console.print(st)
    for title, key in (("per action", "per_action"), ("per construction", "per_construction")):
        tt = Table(title=title, title_justify="left")
        tt.add_column("")
        tt.add_column("correct", justify="right")
        tt.add_column("accuracy", justify="right")
        for name, a in doc[key].items():
            tt.add_row(plain(name), f"{a['correct']}/{a['n']}", f"{100 * a['accuracy']:.1f} %")
        out_console.print(tt)
    if doc["failures"]:
        ft = Table(title=f"failures ({len(doc['failures'])})", title_justify="left")
        for c in ("episode", "stage", "utterance", "expected", "got", "detail"):
            ft.add_column(c, overflow="fold")
        for f in doc["failures"]:
            exp = (
                f"{f['expected']['action']} {','.join(f['expected']['targets'])}"
                if f.get("well_posed", True)
                else "refusal"
            )
            got = (
                f"{f['got']['action']} {','.join(f['got']['targets'])}"
                if f["got"] and f["status"] == "ok"
                else f["status"]
            )
            got_cell = (
                plain(f"{got} (wrong action)", "red") if f.get("wrong_action") else plain(got)
            )
            ft.add_row(
                plain(f["episode"]),
                plain(f["stage"]),
                plain(f["utterance"]),
                plain(exp),
                got_cell,
                plain(f["detail"] or f.get("message") or ""),
            )
        out_console.print(ft)
    out_console.print(
        f"{doc['seconds']:.1f} s in all, {doc['seconds_per_episode']:.2f} s "
        "per episode (worker time)"
    )


def register(app: typer.Typer) -> None:
    app.add_typer(eval_app, name="eval")
