"""`tgg simulate` — run a Baxter plan in MuJoCo and check that it did what it should."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Any

import typer

from tgg_cli.cli._common import handle_errors, note, out_console, plain, print_json


class Action(StrEnum):
    pick_up = "pick-up"
    place = "place"
    pack_up = "pack-up"
    point = "point"


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.command("simulate")(simulate_command)


@handle_errors
def simulate_command(
    source: Path | None = typer.Argument(
        None,
        metavar="PLAN.json|REC.mcap",
        help="PLAN.json, or a recording (.mcap) whose "
        "annotated commands are planned and simulated.",
    ),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
    video: Path | None = typer.Option(
        None, "--video", help="Write an .mp4 of the simulation (offscreen, MUJOCO_GL=egl)."
    ),
    example: Action | None = typer.Option(
        None,
        "--example",
        help="Print a valid PLAN.json for ACTION in a small example scene, and exit.",
    ),
    rrd: Path | None = typer.Option(
        None,
        "--rrd",
        help="Write a Rerun recording of the simulation (open it with `rerun OUT.rrd`).",
        dir_okay=False,
    ),
    force: bool = typer.Option(
        False, "--force", "-f", help="Overwrite the --video and --rrd files."
    ),
) -> None:
    """Plan and simulate a Baxter action: exit 0 when it succeeded, 1 when it ran and
    failed (or the target is out of reach), 2 for bad input."""
    from tgg_cli.atomic import check_output, check_writable_folder
    from tgg_cli.errors import InputError, PlanningError
    from tgg_cli.planning import example_plan

    if example is not None:
        print_json(example_plan(example.value).to_json())
        return
    if source is None:
        raise InputError("give PLAN.json or REC.mcap (or --example ACTION)")
    if not source.exists():
        raise InputError(f"{source}: no such file")
    if video is not None:
        if video.suffix.lower() != ".mp4":
            raise InputError(f"--video writes an .mp4 file; got {video}")
        check_writable_folder(video.parent, target=video)
    if rrd is not None:
        check_output(rrd, force=force)
    try:
        runs = _load(source)
    except PlanningError as e:
        _report([{"success": False, "checks": {}, "ik_error_m": None, "message": str(e)}], as_json)
        raise typer.Exit(1) from None
    videos = [
        video
        if video is None or len(runs) == 1
        else video.with_name(f"{video.stem}_{i}{video.suffix}")
        for i in range(len(runs))
    ]
    for v in videos:
        if v is not None:
            check_output(v, force=force)
    results = []
    simulated = []
    for i, (label, plan) in enumerate(runs):
        if isinstance(plan, PlanningError):
            results.append(
                {
                    "command": label,
                    "success": False,
                    "checks": {},
                    "ik_error_m": None,
                    "message": str(plan),
                }
            )
            continue
        from tgg_cli.planning import simulate

        note(
            f"simulating {plan.action} {', '.join(t.id for t in plan.targets)} "
            f"({plan.arm} arm, {plan.duration:.1f} s)"
        )
        res = simulate(plan, video=videos[i])
        simulated.append((plan, res))
        doc = res.to_json()
        if label is not None:
            doc["command"] = label
        results.append(doc)
    if rrd is not None and simulated:
        from tgg_cli.viz.episode import write_simulation_rrd

        write_simulation_rrd(simulated, rrd)
        note(f"wrote {rrd} — open it with `rerun {rrd}`")
    _report(results, as_json, recording=source.suffix.lower() == ".mcap")
    if not all(r["success"] for r in results):
        raise typer.Exit(1)


def _load(source: Path) -> list[tuple[str | None, Any]]:
    """(label, Plan or PlanningError) for each command to simulate."""
    from tgg_cli.errors import InputError, PlanningError
    from tgg_cli.inputs import read_json
    from tgg_cli.planning import Plan, make_plan

    if source.suffix.lower() == ".mcap":
        from tgg_cli.recording import Recording

        rec = Recording(source)
        objects = rec.world_model()
        anns = rec.annotations()
        if not anns:
            raise InputError(f"{source}: no annotated command (/corpus/annotation) to simulate")
        by_id = {o.id: o for o in objects}
        out: list[tuple[str | None, Any]] = []
        for a in anns:
            missing = [t for t in a.targets if t not in by_id]
            if missing:
                raise InputError(f"{source}: annotation names unknown objects {missing}")
            try:
                plan = make_plan(a.action, [by_id[t] for t in a.targets], objects, a.destination)
            except PlanningError as e:
                out.append((a.utterance, e))
                continue
            out.append((a.utterance, plan))
        return out
    doc = read_json(source, "plan")
    try:
        return [(None, Plan.from_json(doc))]
    except InputError as e:
        raise InputError(f"{source}: {e}") from None


def _report(results: list[dict], as_json: bool, recording: bool = False) -> None:
    if as_json:
        if len(results) == 1 and not recording:
            r = results[0]
            print_json(
                {
                    "success": r["success"],
                    "checks": r["checks"],
                    "ik_error_m": r["ik_error_m"],
                    "message": r["message"],
                }
            )
        else:
            iks = [r["ik_error_m"] for r in results if r["ik_error_m"] is not None]
            print_json(
                {
                    "success": all(r["success"] for r in results),
                    "checks": results[0]["checks"]
                    if len(results) == 1
                    else {
                        f"{i}:{k}": v for i, r in enumerate(results) for k, v in r["checks"].items()
                    },
                    "ik_error_m": max(iks) if iks else None,
                    "commands": results,
                }
            )
        return
    from rich.table import Table

    for r in results:
        if r.get("command"):
            out_console.print(plain(r["command"], "bold"), highlight=False)
        if r["checks"]:
            table = Table(show_header=True, header_style="bold")
            table.add_column("check")
            table.add_column("value", justify="right")
            for k, v in r["checks"].items():
                val = (
                    (plain("yes", "green") if v else plain("no", "red"))
                    if isinstance(v, bool)
                    else plain(f"{v:.4f}")
                )
                table.add_row(plain(k), val)
            out_console.print(table)
        colour = "green" if r["success"] else "red"
        out_console.print(plain(r["message"], colour), highlight=False)
