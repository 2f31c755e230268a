"""A grounded command's Baxter plan, with every object where it is at the command.

Each object is followed from its known initial pose through the detections
(:func:`~tgg_cli.grounding.follower.objects_at`); "place … on the table" picks the
free workspace spot farthest from the other objects.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from tgg_cli.grounding.follower import objects_at
from tgg_cli.recording.types import FrameDetections, WorldObject
from tgg_cli.scene import BIN_CENTRE, TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y

if TYPE_CHECKING:
    from tgg_cli.planning import Plan


def destination_point(
    dest: str | None, targets: Sequence[str], world: Sequence[WorldObject]
) -> tuple[float, float, float] | None:
    """Where a "place" command puts its object: the bin, on another object, or the
    free spot of the table farthest from every other object (world frame, metres)."""
    if dest is None:
        return None
    if dest == "region:bin":
        return (float(BIN_CENTRE[0]), float(BIN_CENTRE[1]), float(BIN_CENTRE[2]))
    objects = {o.id: o for o in world}
    if dest.startswith("region:on:"):
        o = objects[dest.split(":", 2)[2]]
        return (o.position[0], o.position[1], o.position[2] + o.extent[2] / 2)
    others = [o for o in world if o.id not in targets]
    best, best_d = (0.8, 0.0), -1.0
    for i in range(8):
        for j in range(8):
            x = WORKSPACE_X[0] + (WORKSPACE_X[1] - WORKSPACE_X[0]) * i / 7
            y = WORKSPACE_Y[0] + (WORKSPACE_Y[1] - WORKSPACE_Y[0]) * j / 7
            d = min(
                ((x - o.position[0]) ** 2 + (y - o.position[1]) ** 2 for o in others), default=1.0
            )
            if d > best_d:
                best, best_d = (x, y), d
    return (best[0], best[1], TABLE_TOP_Z)


def plan_command(
    world: list[WorldObject],
    frames: Sequence[FrameDetections],
    t: float,
    action: str,
    targets: Sequence[str],
    dest: str | None,
) -> Plan:
    """The Baxter plan of a grounded command said at ``t`` (raises PlanningError)."""
    from tgg_cli.planning import make_plan

    now = objects_at(world, frames, t)
    return make_plan(
        action,
        [now[o] for o in targets],
        list(now.values()),
        destination_point(dest, targets, world) if action == "place" else None,
    )
