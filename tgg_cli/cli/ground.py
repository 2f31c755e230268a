"""`tgg ground REC.mcap` — the temporal grounding filter over a recording's utterances."""

from __future__ import annotations

import contextlib
from pathlib import Path

import typer

from tgg_cli.cli._common import err_console, handle_errors, note, out_console, plain, print_json


@handle_errors
def ground(
    recording: Path = typer.Argument(
        ...,
        help="A recording (.mcap) with utterances and a world model.",
        exists=True,
        dir_okay=False,
    ),
    state: Path = typer.Option(
        None,
        "--state",
        help="Fact state K (JSON): loaded before the run when it exists, saved after it.",
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
    plans: Path = typer.Option(
        None,
        "--plans",
        help="Write a PLAN.json per grounded command into this folder.",
        file_okay=False,
    ),
    beam: int = typer.Option(8, "--beam", min=1, help="DCG beam width."),
    graph: bool = typer.Option(
        False, "--graph", help="With --json: include each command's DCG grounding graph."
    ),
    simulate: bool = typer.Option(
        False,
        "--simulate",
        help="Simulate each grounded command's Baxter plan in MuJoCo (implies a plans folder).",
    ),
    rrd: Path = typer.Option(
        None,
        "--rrd",
        help="Write a Rerun recording of the run here (open it with `rerun OUT.rrd`).",
        dir_okay=False,
    ),
    force: bool = typer.Option(
        False,
        "--force",
        "-f",
        help="Overwrite the --rrd file and the PLAN files of an earlier run in --plans.",
    ),
) -> None:
    """Ground every utterance in what was seen and said before it, in time order.

    Two runs with the same --state take turns: the second waits, then starts from the
    facts the first saved."""
    from tgg_cli.atomic import check_output, check_writable_folder, locked
    from tgg_cli.errors import InputError
    from tgg_cli.grounding import ground_recording
    from tgg_cli.knowledge import FactState

    if state is not None:
        check_output(state, force=True)  # read if it exists, then replaced
    if rrd is not None:
        check_output(rrd, force=force)
    if plans is not None:
        check_writable_folder(plans)
        earlier = sorted(plans.glob("PLAN_*.json")) if plans.is_dir() else []
        if earlier and not force:
            raise InputError(
                f"{plans}: holds the plans of an earlier run ({earlier[0].name}, "
                f"...); use --force to overwrite them"
            )
    with (
        locked(state, on_wait=lambda: note(f"waiting for another run that uses {state}"))
        if state is not None
        else contextlib.nullcontext()
    ):
        k = FactState.load(state) if state is not None and state.exists() else FactState()
        k0 = k.copy()
        report = ground_recording(
            recording, state=k, beam=beam, plan=plans is not None or simulate or rrd is not None
        )
        if state is not None:
            k.save(state)
            note(f"saved fact state to {state}")
    if plans is not None:
        report.write_plans(plans)
    sims = simulate_steps(report) if simulate else {}
    if rrd is not None:
        from tgg_cli.viz.episode import write_grounding_rrd

        write_grounding_rrd(recording, report, rrd, sims=sims, initial_state=k0)
        note(f"wrote {rrd} — open it with `rerun {rrd}`")
    if json_out:
        doc = report.to_json(graph=graph)
        for i, r in sims.items():
            doc["steps"][i]["simulation"] = {
                "success": r.success,
                "checks": r.checks,
                "ik_error_m": r.ik_error_m,
                "message": r.message,
            }
        print_json(doc)
        return
    print_grounding_table(report, recording.name, sims)


def simulate_steps(report) -> dict:
    """Simulate the plan of every grounded command; step index -> SimResult."""
    from tgg_cli.planning import simulate as run_sim

    out = {}
    for i, s in enumerate(report.steps):
        if s.plan is not None:
            res = run_sim(s.plan)
            out[i] = res
            style = "green" if res.success else "red"
            err_console.print(
                plain(f"simulated {s.action} {', '.join(s.targets)}: ") + plain(res.message, style),
                highlight=False,
            )
        elif s.plan_error:
            err_console.print(
                plain("no plan", "red") + plain(f" for {s.utterance!r}: {s.plan_error}"),
                highlight=False,
            )
    return out


def print_grounding_table(report, name: str, sims: dict | None = None) -> None:
    """The readable form of a grounding report: an utterance a row, then the facts."""
    from rich.table import Table

    table = Table(title=plain(f"grounding {name}"), show_lines=False)
    sims = sims or {}
    cols = ["t [s]", "utterance", "status", "grounding", "conf.", "evidence"]
    if sims:
        cols.append("simulation")
    for col in cols:
        table.add_column(col, overflow="fold", min_width=20 if col == "utterance" else None)
    for i, s in enumerate(report.steps):
        if s.mood == "imperative":
            what = f"{s.action} {', '.join(s.targets)}".strip()
            if s.destination:
                what += f" → {s.destination.removeprefix('region:')}"
            if s.question:
                what = s.question
            elif s.status != "ok" and s.message:
                what = s.message  # a refusal: its reason
        elif s.facts:
            what = "; ".join(
                f"{'¬' if f['negated'] else ''}{f['fact']}: "
                + ", ".join(
                    o
                    for o, p in sorted(f["referent"].items(), key=lambda kv: -kv[1])[:3]
                    if p >= 0.05
                )
                for f in s.facts
            )
        elif s.pending:
            what = "pending: waits for the event"
        else:
            what = s.message or ""
        conf = f"{s.confidence:.2f}" if s.confidence is not None else ""
        ev = (
            f"{s.evidence['t0']:.1f}-{s.evidence['t1']:.1f} {s.evidence['source']}"
            if s.evidence and s.evidence.get("t0") is not None
            else ""
        )
        style = {"ok": "green", "ambiguous": "yellow"}.get(s.status, "red")
        row = [
            plain(f"{s.t:.1f}"),
            plain(s.utterance),
            plain(s.status, style),
            plain(what),
            plain(conf),
            plain(ev),
        ]
        if sims:
            r = sims.get(i)
            row.append(
                plain("")
                if r is None
                else plain("success", "green")
                if r.success
                else plain("failed", "red") + plain(f" {r.message}")
            )
        table.add_row(*row)
    out_console.print(table)
    if report.facts:
        facts = Table(title="facts (belief)")
        facts.add_column("fact")
        facts.add_column("objects")
        for f, t in report.facts.items():
            facts.add_row(
                plain(f),
                plain(
                    ", ".join(f"{o} {b:.2f}" for o, b in sorted(t.items(), key=lambda kv: -kv[1]))
                ),
            )
        out_console.print(facts)


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.command("ground")(ground)
