"""`tgg bench` — performance figures the paper reports, measured on this machine."""

from __future__ import annotations

import math
from pathlib import Path

import typer

from tgg_cli.cli._common import err_console, handle_errors, out_console, plain, print_json

bench_app = typer.Typer(help="Benchmarks: the paper's Table 2 scaling.", no_args_is_help=True)

MAX_OBJECTS = 8  # the synthetic table holds 8 objects 14 cm apart (the corpus has 8)
QUICK = {"n_utterances": 6, "repeats": 2, "tuple_objects": (3, 5, 8), "tuple_utterances": 2}


@bench_app.command("scaling")
@handle_errors
def scaling(
    utterances: int = typer.Option(
        12, "--utterances", "-n", min=1, max=40, help="History length N (utterances t = 1..N)."
    ),
    objects: int = typer.Option(
        5, "--objects", "-o", min=2, max=MAX_OBJECTS, help="Objects on the table."
    ),
    seed: int = typer.Option(0, "--seed", help="Scenario seed."),
    repeats: int = typer.Option(
        3,
        "--repeats",
        min=1,
        max=20,
        help="Passes over the history; each step's time is the minimum.",
    ),
    joint_cap: int = typer.Option(
        500_000,
        "--joint-cap",
        min=1,
        help="Most joint assignments the no-state strategy enumerates.",
    ),
    tuple_objects: str = typer.Option(
        "3,4,5,6,8", "--tuple-objects", help="Object counts of the storage-vs-tuples sweep."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
    plot: Path | None = typer.Option(
        None, "--plot", dir_okay=False, help="Write the figure (PNG) here."
    ),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite the --plot file."),
    quick: bool = typer.Option(
        False, "--quick", help="A smaller run (6 utterances, two passes) in well under a minute."
    ),
) -> None:
    """Grounding time and stored state as utterances accrue (paper Table 2).

    Three strategies over one synthetic history: no state keeping (re-ground all
    past utterances jointly), TGG (facts only, lazy perception) and full state
    keeping (every perceptual predicate over every object tuple, eagerly).
    """
    from tgg_cli.atomic import check_output
    from tgg_cli.errors import InputError
    from tgg_cli.evaluation.scaling import plot_scaling, run_scaling

    try:
        sweep = tuple(int(x) for x in tuple_objects.split(",") if x.strip())
    except ValueError:
        raise InputError(
            f"--tuple-objects takes numbers like 3,5,8; got {tuple_objects!r}"
        ) from None
    if not sweep or min(sweep) < 2 or max(sweep) > MAX_OBJECTS:
        raise InputError(
            f"--tuple-objects takes object counts from 2 to {MAX_OBJECTS} "
            f"(what the synthetic table holds); got {tuple_objects!r}"
        )
    kw: dict = {"n_utterances": utterances, "repeats": repeats, "tuple_objects": sweep}
    if quick:
        kw.update(QUICK)
        kw["n_utterances"] = min(utterances, QUICK["n_utterances"])
    if plot is not None:
        if plot.suffix.lower() != ".png":
            raise InputError(f"--plot writes a PNG; got {plot}")
        check_output(plot, force=force)
    with err_console.status("running the three strategies ...") as status:
        result = run_scaling(
            n_objects=objects, seed=seed, joint_cap=joint_cap, log=lambda m: status.update(m), **kw
        )
    if plot is not None:
        result.plot = str(plot_scaling(result, plot))
    if json_out:
        print_json(result.to_json())
        return
    _print_table(result)


def _fmt_bytes(n: int) -> str:
    if n == 0:
        return "0"
    if n < 10_000:
        return f"{n} B"
    return f"{n / 1024:.1f} KiB"


def _print_table(result) -> None:
    from rich.table import Table

    out_console.print("History (one utterance after each action):", highlight=False)
    for k, text in enumerate(result.utterances):
        out_console.print(f"  t={k + 1:<2d} {text}", highlight=False)
    t = Table(
        title="Table 2, measured: CPU time per step \\[ms] and stored state", title_justify="left"
    )
    t.add_column("t", justify="right")
    t.add_column("no-state\nms", justify="right")
    t.add_column("joint", justify="right")
    t.add_column("TGG\nms", justify="right")
    t.add_column("full\nms", justify="right")
    t.add_column("full\nupdate", justify="right")
    t.add_column("TGG\nstate", justify="right")
    t.add_column("full\nstate", justify="right")
    t.add_column("refs", justify="center")
    for k, step in enumerate(result.t):
        refs = [result.referents[s][k] for s in ("no_state", "tgg", "full_state")]
        same = "=" if len(set(refs)) == 1 else "≠"
        ok = "✓" if refs[1] == result.truth[k] else "✗"
        joint = f"{result.joint_enumerated[k]:,}"
        if result.joint_enumerated[k] < result.joint_size[k]:
            joint += "*"
        t.add_row(
            str(step),
            f"{result.ms['no_state'][k]:.1f}",
            joint,
            f"{result.ms['tgg'][k]:.1f}",
            f"{result.ms['full_state'][k]:.2f}",
            f"{result.update_ms[k]:.0f}",
            _fmt_bytes(result.state_bytes["tgg"][k]),
            _fmt_bytes(result.state_bytes["full_state"][k]),
            f"{same} {ok}",
        )
    out_console.print(t)
    out_console.print(
        f"joint: assignments the no-state MAP enumerated (* = capped at "
        f"{result.joint_cap:,}; the full joint is o^t).  full update: eager "
        "evaluation of the stretch of frames before the utterance.  state: JSON "
        "size of what is carried (no state keeping carries none).  refs: = the "
        "three strategies agree, ✓ TGG's referent is the truth.",
        highlight=False,
    )
    g = Table(title="Growth (least-squares slope of log y on log x)", title_justify="left")
    g.add_column("quantity")
    g.add_column("slope", justify="right")
    g.add_column("paper (Table 2)")
    paper = {
        "no_state_ms_vs_t": "exponential in t",
        "tgg_ms_vs_t": "linear (1)",
        "full_state_ms_vs_t": "constant (0)",
        "full_state_update_ms_vs_t": "—",
        "tgg_bytes_vs_t": "≤ linear",
        "full_state_bytes_vs_t": "linear (1)",
        "full_state_bytes_vs_tuples": "linear in tuples (1)",
        "no_state_event_ms_vs_t": "exponential in t",
        "tgg_event_ms_vs_t": "linear (1)",
        "tgg_ms_linear_r2": "(R² of a line)",
        "no_state_ms_vs_t_late": "exponential in t",
    }
    for k, v in result.slopes.items():
        g.add_row(k, "nan" if not math.isfinite(v) else f"{v:.2f}", paper.get(k, ""))
    out_console.print(g)
    tu = result.tuples
    out_console.print(
        "storage vs tuples: "
        + ", ".join(
            f"o={o}: {n} tuples → {_fmt_bytes(b)}"
            for o, n, b in zip(tu["objects"], tu["tuples"], tu["full_state_bytes"], strict=True)
        ),
        highlight=False,
    )
    out_console.print(
        "checks: " + ", ".join(f"{k} {'✓' if v else '✗'}" for k, v in result.checks.items()),
        highlight=False,
    )
    for n in result.notes:
        out_console.print(f"note: {n}", highlight=False)
    if result.plot:
        out_console.print(plain(f"plot: {result.plot}"), highlight=False)


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.add_typer(bench_app, name="bench")
