"""`tgg ground REC.mcap` — the temporal grounding filter over a recording's utterances."""

from __future__ import annotations

from pathlib import Path

import typer

from tgg_cli.cli._common import err_console, handle_errors, out_console, print_json


@handle_errors
def ground(
    recording: Path = typer.Argument(..., help="A recording (.mcap) with utterances and a "
                                     "world model.", exists=True, dir_okay=False),
    state: Path = typer.Option(None, "--state", help="Fact state K (JSON): loaded before the "
                               "run when it exists, saved after it."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
    plans: Path = typer.Option(None, "--plans", help="Write a PLAN.json per grounded command "
                               "into this folder.", file_okay=False),
    beam: int = typer.Option(8, "--beam", min=1, help="DCG beam width."),
    graph: bool = typer.Option(False, "--graph", help="With --json: include each command's "
                               "DCG grounding graph."),
) -> None:
    """Ground every utterance in what was seen and said before it, in time order."""
    from tgg_cli.grounding import ground_recording
    from tgg_cli.knowledge import FactState

    k = FactState.load(state) if state is not None and state.exists() else FactState()
    report = ground_recording(recording, state=k, beam=beam, plans_dir=plans)
    if state is not None:
        k.save(state)
        err_console.print(f"saved fact state to {state}")
    if json_out:
        print_json(report.to_json(graph=graph))
        return
    from rich.table import Table

    table = Table(title=f"grounding {recording.name}", show_lines=False)
    for col in ("t [s]", "utterance", "status", "grounding", "conf.", "evidence"):
        table.add_column(col, overflow="fold")
    for s in report.steps:
        if s.mood == "imperative":
            what = f"{s.action} {', '.join(s.targets)}".strip()
            if s.destination:
                what += f" → {s.destination.removeprefix('region:')}"
            if s.question:
                what = s.question
        elif s.facts:
            what = "; ".join(
                f"{'¬' if f['negated'] else ''}{f['fact']}: "
                + ", ".join(o for o, p in sorted(f["referent"].items(), key=lambda kv: -kv[1])[:3]
                            if p >= 0.05) for f in s.facts)
        elif s.pending:
            what = "pending: waits for the event"
        else:
            what = s.message or ""
        conf = f"{s.confidence:.2f}" if s.confidence is not None else ""
        ev = f"{s.evidence['t0']:.1f}-{s.evidence['t1']:.1f} {s.evidence['source']}" \
            if s.evidence else ""
        style = {"ok": "green", "ambiguous": "yellow"}.get(s.status, "red")
        table.add_row(f"{s.t:.1f}", s.utterance, f"[{style}]{s.status}[/]", what, conf, ev)
    out_console.print(table)
    if report.facts:
        facts = Table(title="facts (belief)")
        facts.add_column("fact")
        facts.add_column("objects")
        for f, t in report.facts.items():
            facts.add_row(f, ", ".join(f"{o} {b:.2f}" for o, b in
                                       sorted(t.items(), key=lambda kv: -kv[1])))
        out_console.print(facts)


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.command("ground")(ground)
