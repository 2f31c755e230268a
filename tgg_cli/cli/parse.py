"""`tgg parse "TEXT"` — show the imperative and declarative forms of an utterance."""

from __future__ import annotations

import typer

from tgg_cli.cli._common import handle_errors, out_console, plain, print_json, printable, warn


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.command("parse")(parse_command)


@handle_errors
def parse_command(
    text: str = typer.Argument(..., help='The utterance, e.g. "pick up the box I put down".'),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Parse an utterance into clauses of predicates over variables (paper §3.3.1)."""
    from tgg_cli.errors import InputError
    from tgg_cli.language import parse

    try:
        text.encode("utf-8")
    except UnicodeEncodeError as e:  # bytes that are not UTF-8 reach Python as surrogates
        raise InputError(f"TEXT {printable(text)!r} is not UTF-8 (position {e.start})") from None
    parsed = parse(text)
    if parsed.dropped:
        warn("unknown modifier(s) dropped: " + ", ".join(parsed.dropped))
    if json_out:
        print_json(parsed.to_json())
        return
    for i, clause in enumerate(parsed.clauses, 1):
        out_console.print(
            plain(f"{i}. {clause.mood}", "bold") + plain(f": {clause.text}"), highlight=False
        )
        out_console.print(plain(f"   {clause.logical_form}"), highlight=False)
        if clause.mood == "imperative":
            line = f"   action {clause.action}, target {', '.join(clause.target)}"
            if clause.destination is not None:
                line += f", destination {clause.destination}"
            out_console.print(plain(line), highlight=False)
        if clause.asserts:
            out_console.print(
                plain("   asserts " + ", ".join(str(a) for a in clause.asserts)), highlight=False
            )
        tenses = {p.tense for p in clause.predicates if p.tense}
        if tenses:
            out_console.print(plain("   tense " + ", ".join(sorted(tenses))), highlight=False)
        if clause.plural:
            out_console.print(plain("   plural " + ", ".join(clause.plural)), highlight=False)
